#pragma once
// What a cook's quality costs where it matters, in rendered novel views, as measured by `lightfield bench
// decode` (docs/benchmarks.md, "Cook quality"): for VP9 single-I at each measured CRF and pixel format, the
// mean PSNR that stride-k novel views rendered from the decoded inputs lose against the same views rendered
// from the uncooked inputs, on each dataset. The cook's default settings are the row chosen from this table;
// `lightfield cook` and `lightfield info` print the row of the settings an asset was cooked with.
#include "Codec/CodecTypes.hpp"

#include <optional>
#include <span>
#include <string>

namespace lf::cook {

struct MeasuredQuality {
    int crf = 0;
    codec::ChromaFormat chroma = codec::ChromaFormat::Yuv420;
    int bitDepth = 8;
    double cottonLossDb = 0.0;   // hci-cotton, stride 4
    double legoLossDb = 0.0;     // stanford-lego-knights-256, stride 4
    double capturesLossDb = 0.0; // the worse of the two bundled captures, stride 2
    double cottonKiB = 0.0;      // the cotton grid's views' packets, for scale
};

std::span<const MeasuredQuality> measuredQualities();

// The row for these settings, when they were measured (VP9, single-I, 8-bit, the CRF resolved).
std::optional<MeasuredQuality> measuredQuality(const codec::EncodeSettings& settings);

// "rendered novel views lose 0.21 dB (hci-cotton), 0.08 dB (lego), 0.30 dB (captures) against the uncooked
// views (measured, docs/benchmarks.md "Cook quality")", or a line that says these settings were not measured.
std::string expectedLossText(const codec::EncodeSettings& settings);
// The same for an asset: its stream, and the CRF from its cooker parameters ("... crf=20 ...").
std::string expectedLossText(const codec::StreamDescription& stream, const std::string& cookerParameters);

} // namespace lf::cook
