#pragma once
// What a cook's quality costs where it matters, in rendered novel views, as measured by `lightfield bench
// decode` (docs/benchmarks.md, "Cook quality"): for VP9 single-I at each measured CRF and pixel format, how
// much PSNR the stride-k novel views rendered from the decoded inputs lose against the same views rendered
// from the uncooked inputs, per dataset. The cook's fixed default (CookSettings.hpp, --quality fixed) is a
// row of this table; `lightfield cook` and `lightfield info` print the row of the settings an asset was
// cooked with, or, for a quality chosen by measurement (QualitySearch.hpp), the asset's own figure.
#include "Codec/CodecTypes.hpp"
#include "Cook/CookSettings.hpp"

#include <optional>
#include <span>
#include <string>

namespace lf::cook {

struct MeasuredQuality {
    int crf = 0;
    codec::ChromaFormat chroma = codec::ChromaFormat::Yuv420;
    int bitDepth = 8;
    double cottonLossDb = 0.0;   // hci-cotton, stride 4 (positive: worse than uncooked)
    double legoLossDb = 0.0;     // stanford-lego-knights-256, stride 4
    double capturesLossDb = 0.0; // the worse of the two bundled captures (depth_study, still_life), stride 2
};

std::span<const MeasuredQuality> measuredQualities();

// The row for these settings, when they were measured (VP9, single-I, the CRF resolved).
std::optional<MeasuredQuality> measuredQuality(const codec::EncodeSettings& settings);

// "rendered novel views lose 5.88 dB on hci-cotton, 0.56 dB on lego, 0.32 dB on the bundled captures
// (measured: docs/benchmarks.md "Cook quality")", or a line that says these settings were not measured.
std::string expectedLossText(const codec::EncodeSettings& settings);
// The same for the settings a cook encoded with: a quality chosen by measurement (sampleLossDb set) gets
// "chosen by measurement: CRF 12, 10-bit; novel views rendered from a sample of the decoded views lose
// 0.31 dB against the uncooked ones (target 0.50 dB)", fixed settings the line above.
std::string expectedLossText(const CookSettings& settings);
// The same for an asset: its stream and its cooker parameters ("... crf=26 ...", "quality=auto
// max-loss=0.50 ... sample-loss=0.31"). An asset whose parameters give no CRF (not cooked by this cooker)
// gets a line that says so.
std::string expectedLossText(const codec::StreamDescription& stream, const std::string& cookerParameters);

} // namespace lf::cook
