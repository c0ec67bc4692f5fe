#pragma once
// `--quality auto`, the cook's default (issue 15 item 4): the CRF and bit depth chosen per asset by
// measurement. No fixed CRF suits every asset (docs/benchmarks.md "Cook quality": CRF 26 / 4:4:4 loses
// 0.03 dB on still_life and 4.3 dB on cotton), so the cooker measures what each candidate costs where the
// user sees it — novel views rendered by the CPU reference from the decoded views, against the same views
// rendered from the uncooked ones — on a sample of the grid, and keeps the candidate of the fewest bytes
// within the target loss.
//
// The sample is a window about the reference (qualitySampleViews): 9 x 9 views at stride 4, the datasets'
// protocol stride, where the grid has 9 columns and rows or more, else up to 5 x 5 at stride 2; either way
// 3 x 3 inputs and 2 x 2 novel views, so the same cost. A function of the grid and the reference alone. Every
// shard of a sharded cook reads those views too, measures the same figures and so chooses the same settings;
// the chosen settings and the measured loss are part of the cooker parameters, so a merge refuses parts that
// chose differently (a machine whose arithmetic differs). A sharded cook had better search once, though, and
// hand the choice to its shards (QualityChoice.hpp).
#include "Codec/CodecTypes.hpp"
#include "Cook/CookSettings.hpp"
#include "Core/Grid.hpp"
#include "Core/Progress.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace lf::cook {

// One candidate as measured on the sample.
struct QualityCandidate {
    int crf = 0;
    int bitDepth = 8;
    std::uint64_t sampleBytes = 0; // the sample's packets (the reference and the window's inputs)
    double lossDb = 0.0;           // uncooked − decoded mean PSNR of the sample's rendered novel views
    double decodedPsnr = 0.0;      // mean PSNR of the sample's decoded inputs against their views (≤ 100)
};

// A candidate is within the target only if its decoded views keep this PSNR too. The sample's few novel
// views can miss what a coarse CRF costs where the renderer's own error is large: on still_life (28.6 dB
// renders) they said CRF 60 gains 0.17 dB, the whole stride-2 protocol measured a 1.55 dB loss, with views
// decoded at 29.5 dB (docs/benchmarks.md "Cook quality"). And a camera at a grid position sees nearly the
// decoded view itself. Every other measured asset's choice decodes above this floor.
inline constexpr double kMinDecodedPsnr = 38.0;

struct QualityChoice {
    codec::EncodeSettings encode; // the settings given, with the chosen CRF and bit depth
    double lossDb = 0.0;          // the chosen candidate's loss on the sample
    double maxLossDb = kDefaultMaxLossDb;
    bool met = false; // lossDb <= maxLossDb; false: no candidate met it and this is the lowest loss measured
    std::vector<QualityCandidate> tried; // in the order measured
};

// The views the search reads, view order: the reference and the window about it — 9 x 9 on a grid of 9 x 9
// views or more (inputs every 4th view, targets between them), else columns and rows each min(5, n) rounded
// down to odd (inputs every 2nd view). Empty when the grid has fewer than 3 columns or rows: such a grid has
// no novel view between its views to measure.
std::vector<std::uint32_t> qualitySampleViews(const GridMetadata& grid, std::uint32_t reference);

// Candidates: each of `bitDepths` (8 and 10 by default) at CRF 1..the codec's maximum; for each bit depth,
// the largest CRF within `maxLossDb` (and kMinDecodedPsnr) by bisection (the loss grows with the CRF), then
// the one of fewer sample bytes. `base` gives the codec, chroma, matrix and range (single-I). The sample's
// views must be loaded. Throws lf::Error when the grid cannot be sampled (qualitySampleViews empty). Progress
// per candidate.
QualityChoice chooseQuality(const LightField& lightField, std::uint32_t reference,
                            const codec::EncodeSettings& base, double maxLossDb,
                            const ProgressCallback& progress = {}, std::span<const int> bitDepths = {});

} // namespace lf::cook
