#pragma once
// `lightfield bench decode`: the single-I-frame scheme against all-intra, GOP-N and one-GOP (thesis
// §2.8, Table 2.3) on real datasets: size, per random view decode time after the reference is decoded,
// PSNR of the decoded views, and PSNR of stride-k novel views rendered from the decoded inputs.
#include "Asset/LightFieldLoader.hpp"
#include "Codec/CodecTypes.hpp"
#include "Core/Progress.hpp"
#include "Tools/CodecOptions.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/RendererBackend.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace lf::tools {

struct DecodeBenchPlan {
    std::vector<std::string> datasets;
    LoadOptions load;
    std::vector<codec::VideoCodec> codecs{codec::VideoCodec::Vp9, codec::VideoCodec::Hevc};
    std::vector<int> vp9Crfs{20, 32};
    std::vector<int> hevcCrfs{20, 28};
    std::vector<SchemeChoice> schemes{{codec::Scheme::SingleI, 0},
                                      {codec::Scheme::AllIntra, 0},
                                      {codec::Scheme::Gop, 30},
                                      {codec::Scheme::OneGop, 0}};
    codec::ChromaFormat chroma = codec::ChromaFormat::Yuv420;
    int bitDepth = 8;
    int randomViews = 40; // timed random views per repeat (the reference excluded)
    uint32_t seed = 1;
    int repeats = 1; // fresh decoders, the same random views
    int stride = 4;  // rendered PSNR: stride-k protocol; 0 = no rendering
    BackendChoice backend;
    bool hardware = false;
};

// One encoded stream of one dataset.
struct DecodeBenchRow {
    std::string dataset;
    codec::VideoCodec codec = codec::VideoCodec::Vp9;
    SchemeChoice scheme;
    int crf = 0;
    size_t sizeBytes = 0; // packets + parameter sets
    double encodeSeconds = 0.0;
    double referenceMs = 0.0;        // first decode after opening: the reference (single-I) or its GOP
    double randomViewMsMedian = 0.0; // per random view after that, over every repeat
    double randomViewMsMean = 0.0;
    double packetsPerRandomView = 0.0; // packets FFmpeg decoded per random view
    double decodedPsnr = 0.0;          // mean over all views, dB, against the originals
    double decodedPsnrMin = 0.0;
    double renderedPsnr = 0.0; // mean over stride-k targets rendered from decoded inputs; NaN when not run
    size_t viewYuvBytes = 0;   // one decoded view's planes
    size_t referenceBytes = 0; // the single-I reference kept by the decoder (0 for other schemes)
    bool hardware = false;
};

struct DecodeBenchDataset {
    std::string name;
    int columns = 0, rows = 0, width = 0, height = 0;
    double originalRenderedPsnr = 0.0; // the same protocol on the uncompressed views; NaN when not run
    size_t viewRgbaBytes = 0;          // one view as RGBA8
    size_t allViewsRgbaBytes = 0;      // every view decoded and kept
};

struct DecodeBenchOutcome {
    DecodeBenchPlan plan;
    std::string device; // the renderer's device
    std::vector<DecodeBenchDataset> datasets;
    std::vector<DecodeBenchRow> rows;
};

// Progress lines ("cotton vp9 crf 20 single-i: ...") go to `log`.
DecodeBenchOutcome runDecodeBenchmark(const DecodeBenchPlan& plan,
                                      const std::function<void(const std::string&)>& log);

// The random views of a repeat: `count` views drawn (with replacement) from every view but `reference`.
std::vector<uint32_t> randomViews(uint32_t viewCount, uint32_t reference, int count, uint32_t seed);

} // namespace lf::tools
