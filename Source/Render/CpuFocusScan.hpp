#pragma once
// The CPU reference of the focus scan (thesis Alg. 1) with every scan, metric, colour distance and edge
// mode of FocusSettings: the same maths as Shaders/focus_scan.comp (docs/method.md).
#include "Core/Grid.hpp"
#include "Core/Image.hpp"
#include "Render/CpuSampling.hpp"
#include "Render/FocusSettings.hpp"
#include "Render/Renderer.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace lf {

// The views at every level a scan may sample, converted once (per renderer) when first needed: RGB or
// YUV, full resolution or the pyramid's coarse level.
class CpuViewLevels {
public:
    explicit CpuViewLevels(std::vector<CpuView> rgb);
    const std::vector<CpuView>& rgb() const { return levels_[0][0]; }
    const std::vector<CpuView>& level(bool yuv, bool coarse);

private:
    std::vector<CpuView> levels_[2][2]; // [yuv][coarse]; [0][0] always present
};

struct CpuFocusScanResult {
    ImageF map;   // disparities, 1 channel
    ImageF guide; // the consensus colour at each texel's focus (when the filters need it)
    std::uint64_t costEvaluations = 0; // hypotheses costed over the whole map (both pyramid levels)
};

CpuFocusScanResult cpuFocusScan(CpuViewLevels& levels, const GridMetadata& grid, const NovelView& at,
                                const FocusSettings& settings, const FocusRange& range);

} // namespace lf
