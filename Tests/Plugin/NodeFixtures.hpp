#pragma once
// Light fields, runners and nodes for the node tests: the CPU device with validation on, as every GPU test.
#include "Asset/SyntheticScene.hpp"
#include "Core/Metrics.hpp"
#include "Gpu/GpuTestSupport.hpp"
#include "Node/LightFieldNode.hpp"
#include "Runner/HostlessRunner.hpp"
#include "TestGrids.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace lf::test {

// 3 x 3 views at 0.1 m spacing, 0.8 rad field of view, zero-disparity plane at d0 = 3 (so every disparity of
// the range is at a finite depth). Range [−1.1, 2.0]: 32 hypotheses step by exactly 0.1.
inline GridMetadata nodeGrid(int size = 64) {
    GridMetadata grid = smallGrid(3, 3, size, size);
    grid.spacingX = 0.1;
    grid.spacingY = 0.1;
    grid.fovX = 0.8;
    grid.d0 = 3.0;
    grid.focusRange = FocusRange{-1.1f, 2.0f};
    return grid;
}

inline node::RunnerOptions runnerOptions(int size = 64, VkFormat colour = VK_FORMAT_R32G32B32A32_SFLOAT,
                                         node::DepthConvention depth = node::DepthConvention::Standard) {
    node::RunnerOptions options;
    options.context = testContextOptions();
    options.width = std::uint32_t(size);
    options.height = std::uint32_t(size);
    options.colourFormat = colour;
    options.depth = depth;
    return options;
}

inline std::unique_ptr<node::LightFieldNode> makeNode(node::HostlessRunner& runner,
                                                      const node::NodeSettings& settings = {}) {
    auto result =
        std::make_unique<node::LightFieldNode>(runner.hostVulkan(), testContextOptions().log, settings);
    result->compile(runner.compileDesc());
    return result;
}

inline void requireCleanValidation(node::HostlessRunner& runner, node::LightFieldNode& node) {
    requireNoValidationErrors(runner.context());
    requireNoValidationErrors(node.context());
}

// PSNR inside the frame's outer 2 px. There some corner view's sample lies within its 1 px aperture band
// (node_ray.glsl apertureBand), where the node hands its weight to views that saw the point fully or fades
// (DESIGN §3 "Captured aperture"): the alpha there depends on the exact depth, and the renderer, which reads
// the view's edge texels as its edge mode says, differs there by design.
inline double interiorPsnr(const ImageF& a, const ImageF& b) {
    constexpr int kBorder = 2;
    std::vector<std::uint8_t> mask(std::size_t(a.width) * std::size_t(a.height), 0);
    for (int y = kBorder; y < a.height - kBorder; ++y)
        for (int x = kBorder; x < a.width - kBorder; ++x)
            mask[std::size_t(y) * std::size_t(a.width) + std::size_t(x)] = 1;
    return maskedPsnr(a, b, mask);
}

} // namespace lf::test
