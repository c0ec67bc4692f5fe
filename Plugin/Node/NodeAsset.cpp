#include "Node/NodeAsset.hpp"

#include "Core/Error.hpp"
#include "Node/CellFocusMaps.hpp"
#include "Node/SampledArray.hpp"
#include "Node/ViewDisparityMaps.hpp"
#include "Node/ViewDisparityTexture.hpp"
#include "Render/GpuRenderer.hpp"

namespace lf::node {

namespace {

LightField gatherViews(AssetSource& source) {
    LightField lightField;
    lightField.grid = source.grid();
    for (int r = 0; r < lightField.grid.rows; ++r)
        for (int c = 0; c < lightField.grid.columns; ++c)
            lightField.views.push_back(source.view(c, r));
    return lightField;
}

void uploadFloatLayers(gpu::Context& context, gpu::Image& image, const std::vector<ImageF>& layers) {
    uploadLayers(context, image, layers.size(), sizeof(float),
                 [&](std::size_t i) { return std::span<const float>(layers[i].data); });
}

} // namespace

NodeAsset::NodeAsset(gpu::Context& context, std::shared_ptr<AssetSource> sourcePointer,
                     const AssetOptions& options) {
    if (!sourcePointer)
        fail(Errc::InvalidArgument, "NodeAsset: no asset source");
    AssetSource& source = *sourcePointer;
    name_ = source.name();
    grid_ = source.grid();
    validateNodeGrid(grid_, name_);
    if (options.residentViews < 0)
        fail(Errc::InvalidArgument, name_, ": residentViews must be >= 0 (0 = every view), got ",
             options.residentViews);
    const bool streamed = options.residentViews > 0 && options.residentViews < grid_.viewCount();
    // The whole grid is read up front only when it is needed: uploading every view, the automatic range,
    // or cell maps computed in memory.
    std::optional<CellFocusMaps> maps = source.cellFocusMaps();
    const bool needsAll =
        !streamed || (!options.range && !grid_.focusRange) || (options.computeCellMaps && !maps);
    const LightField lightField = needsAll ? gatherViews(source) : LightField{grid_, {}};
    if (std::uint32_t(grid_.viewCount()) > context.limits().maxImageArrayLayers)
        fail(Errc::Unsupported, name_, ": ", grid_.viewCount(), " views exceed the device's ",
             context.limits().maxImageArrayLayers, " array layers");

    std::optional<GpuRenderer> renderer; // only for what the source does not provide
    if (options.range) {
        range_ = *options.range;
    } else if (grid_.focusRange) {
        range_ = *grid_.focusRange;
    } else {
        renderer.emplace(context, lightField);
        range_ = renderer->automaticRange();
    }
    if (!(range_.max > range_.min))
        fail(Errc::BadAsset, name_, ": focus range [", range_.min, ", ", range_.max, "] is empty");
    if (range_.min + grid_.d0 <= 0.0)
        fail(Errc::BadAsset, name_, ": focus range minimum ", range_.min, " with d0 = ", grid_.d0,
             " is at or beyond infinity (the node needs d + d0 > 0 to place points at a depth)");

    residency_ = ViewResidency(
        context, grid_.width, grid_.height, grid_.viewCount(),
        streamed ? options.residentViews : grid_.viewCount(),
        [&](int v) { return lightField.views[std::size_t(v)]; }, name_, options.levelOfDetail);
    if (streamed)
        source_ = std::move(sourcePointer);

    if (!maps && options.computeCellMaps) {
        if (!renderer)
            renderer.emplace(context, lightField);
        FocusSettings settings = options.cellMapSettings;
        settings.range = range_;
        maps = computeCellFocusMaps(*renderer, grid_, settings);
    }
    if (maps) {
        validateCellFocusMaps(*maps, grid_, name_);
        cellMaps_ = makeSampledArray(context, maps->width, maps->height, int(maps->maps.size()),
                                     VK_FORMAT_R32_SFLOAT, name_ + " cell focus maps");
        uploadFloatLayers(context, cellMaps_, maps->maps);
        hasCellMaps_ = true;
    } else {
        cellMaps_ = makeSampledArray(context, 1, 1, 1, VK_FORMAT_R32_SFLOAT, name_ + " no cell focus maps");
        uploadFloatLayers(context, cellMaps_, {ImageF(1, 1, 1, 0.5f * (range_.min + range_.max))});
    }

    // Each view's own disparity (the composite's per-ray focus, docs/node.md "Per-view disparity"): every
    // view's map resident, layer = view index, so a streamed asset's slots need no second table. Not asked
    // for when the node will not use it (AssetOptions::viewDisparity): an .lfa source then never decodes it.
    std::optional<ViewDisparityMaps> disparity;
    if (options.viewDisparity)
        disparity = source.viewDisparityMaps();
    if (disparity) {
        validateViewDisparityMaps(*disparity, grid_, name_);
        viewDisparity_ = uploadViewDisparity(context, *disparity, range_, name_ + " per-view disparity");
        viewDisparityDivisor_ = disparity->divisor;
        hasViewDisparity_ = true;
    } else {
        viewDisparity_ = viewDisparityPlaceholder(context, name_ + " no per-view disparity");
    }
}

void NodeAsset::stage(std::span<const int> views) {
    residency_.stage(views, [this](int v) { return source_->view(v % grid_.columns, v / grid_.columns); });
}

void NodeAsset::prefetch(std::span<const int> views) {
    if (source_)
        source_->prefetch(views);
}

AssetMemory NodeAsset::memory() const {
    AssetMemory memory;
    memory.viewCount = grid_.viewCount();
    const gpu::Image& views = residency_.image();
    memory.viewsResident = residency_.stats().resident;
    memory.views = std::uint64_t(views.width()) * views.height() * views.layers() * 4;
    const gpu::Image& coarse = residency_.coarse();
    memory.coarseViews = std::uint64_t(coarse.width()) * coarse.height() * coarse.layers() * 8;
    memory.viewLevels = levelBytes(views);
    memory.cellMaps = std::uint64_t(cellMaps_.width()) * cellMaps_.height() * cellMaps_.layers() * 4;
    memory.viewDisparity = viewDisparityBytes(viewDisparity_);
    return memory;
}

} // namespace lf::node
