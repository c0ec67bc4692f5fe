#pragma once
// The "stride k" evaluation protocol (shared/datasets/README.md) as a library function, so the CLI,
// benchmarks and tests measure quality the same way.
//
// Inputs are the views whose column and row are multiples of k (subGrid()); targets are the full-grid
// positions whose column and row are ≡ k/2 (mod k) and that lie inside a cell of inputs. Each target
// is rendered at sub-grid position (c/k, r/k) from its four corner views and compared with the real
// view: PSNR on RGB in [0, 1], SSIM on luma (Core/Metrics.hpp).
#include "Core/Grid.hpp"
#include "Core/Progress.hpp"
#include "Render/Renderer.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace lf {

// A target view, in full-grid coordinates.
struct EvaluationTarget {
    int column = 0;
    int row = 0;
    bool operator==(const EvaluationTarget&) const = default;
};

// A region of the views over which PSNR is also reported, e.g. the HCI benchmark's evaluation masks
// (depth discontinuities, smooth surfaces, planes: where the errors come from). `inside` holds one entry per
// pixel of a view, row major, non-zero inside. The same region is applied to every target: the HCI masks
// describe the centre view, which is the one target of a 9 x 9 grid at stride 8.
struct EvaluationMask {
    std::string name;
    std::vector<std::uint8_t> inside;
};

struct TargetResult {
    int column = 0; // full grid
    int row = 0;
    NovelView position; // where it was rendered on the sub-grid: (column / k, row / k)
    double psnr = 0.0;  // dB; +infinity when the rendering is identical to the real view
    double ssim = 0.0;
    std::vector<double> maskPsnr; // per EvaluationMask, in order; NaN for a mask with no pixel inside
    FocusRange range;             // the range the scan used, in sub-grid disparity units
    Timings timings;
    // CPU time of the process while it rendered, every thread (Core/CpuTime.hpp): on lavapipe the render's
    // own work, which the machine's other processes barely change.
    double renderCpuMs = 0.0;
    ImageF colour;   // the rendered view (RGBA), to look at (lightfield eval --out)
    ImageF focusMap; // its focus map, sub-grid disparity px
};

struct EvaluationResult {
    int stride = 0;
    int inputColumns = 0; // size of the sub-grid of inputs
    int inputRows = 0;
    std::vector<TargetResult> targets; // row by row, left to right
    double meanPsnr = 0.0;             // +infinity when any target is identical (the mean of dB is reported)
    double meanSsim = 0.0;
    std::vector<std::string> maskNames; // the masks evaluated, in order
    std::vector<double> meanMaskPsnr;   // mean over targets of TargetResult::maskPsnr, per mask
    // Median over targets of Timings::totalMs(): GPU time for a GPU renderer, wall clock for the CPU one.
    // The median, because the first render of a renderer may include one-off work (uploads, warm-up).
    double medianTotalMs = 0.0;
};

// Positions the protocol renders for a grid and stride (stride >= 2; throws lf::Error naming the problem
// when the stride leaves fewer than 2 x 2 inputs or no target).
std::vector<EvaluationTarget> strideTargets(const GridMetadata& grid, int stride);

// Builds a renderer for the sub-grid of inputs. The light field passed in outlives the renderer.
using RendererFactory = std::function<std::unique_ptr<Renderer>(const LightField& inputs)>;

// Runs the protocol on `full`. `settings` are in the units of the full grid (disparity per full-grid
// column step, as the dataset's focus range is): its explicit range and fixed focus are scaled by the
// stride for the sub-grid renderer, as subGrid() scales the grid's own range. `progress` is called with
// (finished targets, targets), once with 0 before the first. Each mask needs one entry per pixel of a view,
// else lf::Error before anything renders.
EvaluationResult evaluateStride(const LightField& full, int stride, const RendererFactory& makeRenderer,
                                const FocusSettings& settings, const ProgressCallback& progress = {},
                                std::span<const EvaluationMask> masks = {});

// The same with a renderer already built on subGrid(full, stride).
EvaluationResult evaluateStride(const LightField& full, int stride, Renderer& subGridRenderer,
                                const FocusSettings& settings, const ProgressCallback& progress = {});

// One target of the protocol rendered by a renderer built on subGrid(full, stride), with settings already
// in sub-grid units (settingsForSubGrid); what evaluateStride does per target, for callers that
// interleave targets of several configurations (the benchmark).
TargetResult evaluateTarget(const LightField& full, int stride, const EvaluationTarget& target,
                            Renderer& subGridRenderer, const FocusSettings& subGridSettings,
                            std::span<const EvaluationMask> masks = {});

// `settings` (full-grid units) expressed in the disparity units of the stride-k sub-grid.
FocusSettings settingsForSubGrid(const FocusSettings& settings, int stride);

} // namespace lf
