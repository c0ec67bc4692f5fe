#pragma once
// The CPU reference of the focus-map method: the same maths as the GPU passes, multithreaded, for
// tests and for machines without Vulkan. Slow by design; clarity over speed.
#include "Render/CpuFocusScan.hpp"
#include "Render/Renderer.hpp"

#include <cstdint>

#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace lf {

class CpuRenderer final : public Renderer {
public:
    explicit CpuRenderer(const LightField& lightField);
    ~CpuRenderer() override;
    RenderResult render(const NovelView& view, const FocusSettings& settings) override;

    // Building blocks, public so tests can compare them with the GPU passes one at a time.
    // Mean single-tap dispersion of the four views of the cell of `at` per 16 x 16 block and hypothesis.
    std::vector<float> blockCosts(const NovelView& at, std::span<const float> disparities) const;
    // Depends only on the light field (its central cell), so it is computed once and kept.
    FocusRange automaticRange() const;
    // The scan's focus map and the hypotheses it costed (RenderResult::costEvaluations).
    ImageF focusScan(const NovelView& view, const FocusSettings& settings, const FocusRange& range,
                     std::uint64_t* costEvaluations = nullptr);
    ImageF synthesise(const NovelView& view, const ImageF& focusMap, const ViewBlending& blending = {}) const;

private:
    const CpuView& view(int column, int row) const;
    GridMetadata grid_;
    CpuViewLevels levels_; // the views (RGB), and YUV / coarse copies made when a scan first needs them
    mutable std::optional<FocusRange> automaticRange_;
};

} // namespace lf
