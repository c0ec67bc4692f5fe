#pragma once
// The focus-map method on the GPU (Vulkan compute): views in one 2D array image, then focus scan →
// filters → synthesis → depth of field recorded into one submission and timed with timestamp queries.
// Hostless: it submits through Context::submitAndWait. The maths is CpuRenderer's (docs/method.md).
#include "Gpu/Buffer.hpp"
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/Sampler.hpp"
#include "Gpu/TimestampQueries.hpp"
#include "Gpu/UploadRing.hpp"
#include "Render/DepthOfFieldBlur.hpp"
#include "Render/GpuDepthOfField.hpp"
#include "Render/GpuMapFilters.hpp"
#include "Render/Renderer.hpp"
#include "lf_shared.h"

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <vector>

namespace lf {

class GpuRenderer final : public Renderer {
public:
    // Uploads every view; `context` must outlive the renderer.
    GpuRenderer(gpu::Context& context, const LightField& lightField);
    RenderResult render(const NovelView& view, const FocusSettings& settings) override;

    // Passes one at a time, for tests that compare them with CpuRenderer.
    std::vector<float> blockCosts(const NovelView& at, std::span<const float> disparities);
    // Depends only on the light field (its central cell), so it is computed once and kept.
    FocusRange automaticRange();
    // Synthesis only, from a given focus map (uploaded), then the depth of field when given.
    ImageF synthesise(const NovelView& at, const ImageF& focusMap, const ViewBlending& blending = {},
                      const std::optional<DefocusKernel>& depthOfField = std::nullopt);
    // The filter chain alone on a given map (uploaded), with the guide colours (3 channels at the map's size,
    // stored as RGBA16F) that a weighted median needs.
    ImageF filterMap(const ImageF& map, std::span<const MapFilter> filters, const ImageF* guide = nullptr,
                     float guideSigma = 0.05f);
    // GPU time of the latest synthesise(): the synthesis pass alone, without the map's upload.
    double lastSynthesisMs() const { return lastSynthesisMs_; }
    // GPU time of a copy of one view into an image of the output's size, one fetch per pixel: the unit
    // cost synthesis is compared with (docs/benchmarks.md, rendering from a given focus map).
    double singleTextureCopyMs();
    // Texture reads per output pixel of synthesis.comp for samples inside the views, counted from its
    // structure: 4 hardware-bilinear view taps, plus 1 map load when the map has the output's size or 4 (a
    // manual bilinear read) when smaller.
    static constexpr int synthesisFetchesPerPixel(bool mapAtOutputSize) {
        return 4 + (mapAtOutputSize ? 1 : 4);
    }
    static constexpr int singleTextureCopyFetchesPerPixel = 1;

    const gpu::Context& context() const { return context_; }
    const GridMetadata& grid() const { return grid_; }

private:
    shader::ViewSet viewSet(std::span<const WeightedView> views, const NovelView& at) const;
    void writeViewSet(gpu::Buffer& buffer, std::span<const WeightedView> views, const NovelView& at) const;
    gpu::Image makeMap(int width, int height, const char* name) const;
    gpu::Image makeColour() const;
    // The scan's two focus maps (scan + filter ping-pong) and guide at the given size, kept between renders.
    std::span<gpu::Image, 2> scanMaps(int width, int height);
    static std::optional<DefocusKernel> depthOfFieldKernel(const FocusSettings& settings,
                                                           const FocusRange& range);
    void recordSynthesis(VkCommandBuffer cmd, const NovelView& at, gpu::Image& map, gpu::Image& colour,
                         const ViewBlending& blending);
    // The focus-scan variant (LF_SCAN_*, metric, edges, occlusion-aware dispersion), built on first use.
    gpu::ComputePipeline& scanPipeline(int scan, DispersionMetric metric, EdgeSampling edges, bool occlusion);
    // The level the scan samples: the RGB views, or their YUV / coarse copy made on first use.
    gpu::Image& scanLevel(bool yuv, bool coarse);
    // The pyramid's coarse hypothesis indices for a focus map of the given size, kept between renders.
    gpu::Image& coarseIndices(int mapWidth, int mapHeight);
    // Records the scan of `settings` into maps[0] (both pyramid passes); the uniforms are written.
    void recordScan(VkCommandBuffer cmd, const FocusSettings& settings, gpu::Image& map);

    gpu::Context& context_;
    GridMetadata grid_;
    gpu::UploadRing ring_;
    gpu::Image views_;
    gpu::Sampler linear_;
    gpu::Buffer blockCostBlock_; // block_cost.comp's ViewSet (its four views) and BlockCostParams
    gpu::Buffer scanBlock_;      // FocusScanUniforms of focus_scan.comp
    gpu::Buffer synthesisBlock_; // synthesis.comp's ViewSet (the four nearest views) and SynthesisParams
    gpu::TimestampQueries timestamps_;
    gpu::DescriptorArena sets_; // every pass's sets for the submission being recorded; reset before each
    std::map<std::uint32_t, gpu::ComputePipeline> scanPipelines_; // by variant, see scanPipeline()
    gpu::ComputePipeline prepare_;                                // view_prepare.comp
    gpu::Image levels_[2][2];                                     // [yuv][coarse]; [0][0] is views_
    gpu::Image coarseIndices_;
    gpu::Image colour_;      // the novel view, native size, kept between renders
    gpu::Image scanMaps_[2]; // see scanMaps()
    gpu::Image guide_;       // the scan's consensus colours at the map's size (RGBA16F), for guided filters
    GpuMapFilters filters_;
    GpuDepthOfField depthOfField_;
    gpu::ComputePipeline synthesis_;
    gpu::ComputePipeline copy_; // copy_texture.comp, see singleTextureCopyMs()
    gpu::ComputePipeline blockCost_;
    std::optional<FocusRange> automaticRange_;
    double lastBlockCostMs_ = 0.0;   // GPU time of the latest blockCosts()
    double lastSynthesisMs_ = 0.0;   // GPU time of the latest synthesise()
    double lastPostEffectsMs_ = 0.0; // its depth of field
};

} // namespace lf
