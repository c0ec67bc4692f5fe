#pragma once
// Typed configuration of the focus-map method (DESIGN §2). Defaults are the measured best; see
// docs/method.md for what each option does and docs/benchmarks.md for the measurements.
#include "Core/Grid.hpp"

#include <optional>
#include <string>

namespace lf {

// How the focus of each output pixel is chosen.
enum class FocusMethod {
    PerPixel, // per-pixel focus scan (the method)
    Blend,    // fixed focus for every pixel: `fixedFocus`, default disparity 0
    Global,   // best single focus: the hypothesis with the lowest dispersion summed over the image
};

enum class BlockPattern {
    Single,    // one tap at the pixel
    Pinwheel5, // (0,0), (−1,+½), (+½,+1), (+1,−½), (−½,−1) × blockRadius
};

struct FocusSettings {
    FocusMethod method = FocusMethod::PerPixel;
    int hypotheses = 32; // N evenly spaced disparities, end points included
    // Scan range. Unset: the asset's range if it has one, else the automatic range (Alg. 4).
    std::optional<FocusRange> range;
    bool autoRange = false;  // force the automatic range even when the asset has one
    float fixedFocus = 0.0f; // disparity used by FocusMethod::Blend
    int dispersionViews = 4; // 4 or 16 nearest views measured for dispersion
    BlockPattern block = BlockPattern::Pinwheel5;
    float blockRadius = 0.0f;     // px at native resolution; 0 = automatic (see blockRadiusFor)
    bool saddleDetection = false; // Alg. 2
    float saddleSensitivity = 1.0f;
    bool borderDetection = false;   // Alg. 3
    int borderCheckCount = 3;       // checkNum
    float borderThreshold = 0.01f;  // dispersion below which a border tail counts as in focus
    float borderTolerance = 0.002f; // largest step inside the tail that still counts as flat
    int medianPasses = 1;           // 3 x 3 median passes over the focus map
    int mapDivisor = 1;             // focus map resolution = output / mapDivisor: 1, 2, 4 or 8
};

// The automatic block radius: linear in the pixel count as the thesis measured (2.5 px at 1920 x 1080,
// 10 px at 4K), but at least 3 px, the best measured on 256² and 512² grids (docs/benchmarks.md).
float blockRadiusFor(const FocusSettings& settings, int nativeWidth, int nativeHeight);

// The range a scan uses: explicit, else the asset's, else nullopt (caller runs the automatic range).
std::optional<FocusRange> configuredRange(const FocusSettings& settings, const GridMetadata& grid);

// Disparity of hypothesis k of n over the range, end points included.
inline float hypothesisDisparity(const FocusRange& range, int k, int n) {
    return n <= 1 ? 0.5f * (range.min + range.max)
                  : range.min + (range.max - range.min) * float(k) / float(n - 1);
}

// Checks the settings and names the first bad field ("hypotheses must be 2..256, got 0").
void validate(const FocusSettings& settings);

} // namespace lf
