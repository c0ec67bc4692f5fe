// The C ABI of assets and proxy instances (lightfield.h).
#include "Asset/LightFieldLoader.hpp"
#include "CApi/Handles.hpp"
#if LF_CAPI_LFA
#include "Asset/Lfa/LfaReader.hpp"
#include "Node/LfaAssetSource.hpp"
#endif

#include <cmath>
#include <cstddef>
#include <cstring>
#include <filesystem>

using namespace lf;
using namespace lf::capi;

namespace {

Log logOf(lf_node node) {
    return node && node->magic == kNodeMagic ? node->log : Log{};
}

bool allZero(const float values[16]) {
    for (int i = 0; i < 16; ++i)
        if (values[i] != 0.0f)
            return false;
    return true;
}

node::InstanceDesc instanceDesc(const lf_instance_create_info& info) {
    lf_asset_T& asset = requireAsset(info.asset);
    node::InstanceDesc desc;
    desc.asset = asset.asset;
    if (info.proxy != LF_PROXY_WINDOW && info.proxy != LF_PROXY_BOX)
        fail(Errc::InvalidArgument, "proxy " + std::to_string(int(info.proxy)) + " (window 0, box 1)");
    if (info.focus != LF_FOCUS_LIVE && info.focus != LF_FOCUS_PRECOMPUTED && info.focus != LF_FOCUS_HYBRID)
        fail(Errc::InvalidArgument,
             "focus mode " + std::to_string(int(info.focus)) + " (live 0, precomputed 1, hybrid 2)");
    desc.proxy = info.proxy == LF_PROXY_BOX ? node::ProxyKind::Box : node::ProxyKind::Window;
    desc.focus = info.focus == LF_FOCUS_LIVE          ? node::FocusMode::Live
                 : info.focus == LF_FOCUS_PRECOMPUTED ? node::FocusMode::Precomputed
                                                      : node::FocusMode::Hybrid;
    desc.model = allZero(info.model) ? glm::mat4(1.0f) : matrixFrom(info.model);
    desc.mapScale = info.map_scale > 0.0f ? info.map_scale : 1.0f;
    desc.edges.marginCells = info.margin_cells;
    desc.edges.fadeCells = info.fade_cells;
    desc.edges.viewFadePixels = info.view_fade_pixels;
    desc.boxDepth = info.box_depth;
    if (holdsMember(info.size, offsetof(lf_instance_create_info, depth_mode), sizeof(info.depth_mode))) {
        if (info.depth_mode > LF_DEPTH_NONE)
            fail(Errc::InvalidArgument, "depth_mode ", info.depth_mode, " (exact 0, proxy 1, none 2)");
        desc.depth = info.depth_mode == LF_DEPTH_PROXY  ? node::DepthMode::Proxy
                     : info.depth_mode == LF_DEPTH_NONE ? node::DepthMode::None
                                                        : node::DepthMode::Exact;
    }
    return desc;
}

} // namespace

extern "C" {

lf_result lf_asset_create(lf_node node, const lf_asset_create_info* info, lf_asset* out) {
    return guarded(logOf(node), "lf_asset_create", [&] {
        lf_node_T& n = requireNode(node);
        requireStruct(info, "lf_asset_create_info", offsetof(lf_asset_create_info, level_of_detail));
        if (!out)
            throw AbiError{LF_ERROR_NULL_ARGUMENT, "the output handle pointer is NULL"};
        *out = nullptr;
        if (!info->path || !*info->path)
            throw AbiError{LF_ERROR_NULL_ARGUMENT, "path is NULL or empty"};
        const std::filesystem::path path(info->path);
        LoadOptions load;
        if (info->fov_x > 0.0f)
            load.fovX = info->fov_x;
        if (info->spacing_x > 0.0f)
            load.spacingX = info->spacing_x;
        if (info->spacing_y > 0.0f)
            load.spacingY = info->spacing_y;
        if (info->has_d0)
            load.d0 = info->d0;
        std::shared_ptr<node::AssetSource> source;
        if (std::filesystem::is_directory(path)) {
            source = std::make_shared<node::LightFieldSource>(node::loadFolderSource(path, load));
        } else {
#if LF_CAPI_LFA
            if (!lfa::looksLikeLfa(path))
                fail(Errc::BadAsset,
                     "'" + path.string() + "' is neither a light field folder nor an .lfa file");
            source = std::make_shared<node::LfaAssetSource>(path, load);
#else
            fail(Errc::Unsupported, "'" + path.string() + "' is not a light field folder (this build reads no .lfa)");
#endif
        }
        node::AssetOptions options;
        options.computeCellMaps = info->compute_cell_maps != 0;
        options.cellMapSettings = n.node->settings().focus;
        options.residentViews = int(info->resident_views);
        if (holdsMember(info->size, offsetof(lf_asset_create_info, level_of_detail),
                        sizeof(info->level_of_detail)))
            options.levelOfDetail = info->level_of_detail != 0;
        auto handle = std::make_unique<lf_asset_T>();
        handle->owner = node;
        handle->asset = n.node->createAsset(source, options);
        n.assets.insert(handle.get());
        *out = handle.release();
        return LF_SUCCESS;
    });
}

void lf_asset_destroy(lf_asset asset) {
    if (!asset || asset->magic != kAssetMagic)
        return;
    if (asset->owner)
        asset->owner->assets.erase(asset);
    asset->magic = 0;
    delete asset;
}

lf_result lf_asset_get_info(lf_asset asset, lf_asset_info* info) {
    const Log log = asset && asset->magic == kAssetMagic ? logOf(asset->owner) : Log{};
    return guarded(log, "lf_asset_get_info", [&] {
        lf_asset_T& a = requireAsset(asset);
        requireStruct(info, "lf_asset_info", offsetof(lf_asset_info, view_disparity_bytes));
        const GridMetadata& grid = a.asset->grid();
        info->columns = std::uint32_t(grid.columns);
        info->rows = std::uint32_t(grid.rows);
        info->width = std::uint32_t(grid.width);
        info->height = std::uint32_t(grid.height);
        info->focus_min = a.asset->range().min;
        info->focus_max = a.asset->range().max;
        const node::AssetMemory memory = a.asset->memory();
        info->view_bytes = memory.views + memory.coarseViews + memory.viewLevels;
        info->cell_map_bytes = memory.cellMaps;
        if (holdsMember(info->size, offsetof(lf_asset_info, view_disparity_bytes),
                        sizeof(info->view_disparity_bytes)))
            info->view_disparity_bytes = memory.viewDisparity;
        return LF_SUCCESS;
    });
}

lf_result lf_asset_capture_camera(lf_asset asset, float column, float row, float near_plane, float far_plane,
                                  uint32_t reverse_z, float view[16], float projection[16]) {
    const Log log = asset && asset->magic == kAssetMagic ? logOf(asset->owner) : Log{};
    return guarded(log, "lf_asset_capture_camera", [&] {
        lf_asset_T& a = requireAsset(asset);
        if (!view || !projection)
            throw AbiError{LF_ERROR_NULL_ARGUMENT, "view or projection is NULL"};
        const node::Camera camera =
            node::captureCamera(a.asset->grid(), column, row, near_plane, far_plane,
                                reverse_z ? node::DepthConvention::Reverse : node::DepthConvention::Standard);
        std::memcpy(view, &camera.view[0][0], sizeof(float) * 16);
        std::memcpy(projection, &camera.projection[0][0], sizeof(float) * 16);
        return LF_SUCCESS;
    });
}

lf_result lf_instance_create(lf_node node, const lf_instance_create_info* info, lf_instance* out) {
    return guarded(logOf(node), "lf_instance_create", [&] {
        lf_node_T& n = requireNode(node);
        requireStruct(info, "lf_instance_create_info", offsetof(lf_instance_create_info, depth_mode));
        if (!out)
            throw AbiError{LF_ERROR_NULL_ARGUMENT, "the output instance pointer is NULL"};
        *out = 0;
        const lf_asset_T& asset = requireAsset(info->asset);
        if (asset.owner != node)
            throw AbiError{LF_ERROR_INVALID_HANDLE, "the asset belongs to another node"};
        *out = n.node->createInstance(instanceDesc(*info));
        return LF_SUCCESS;
    });
}

lf_result lf_instance_set_transform(lf_node node, lf_instance instance, const float model[16]) {
    return guarded(logOf(node), "lf_instance_set_transform", [&] {
        lf_node_T& n = requireNode(node);
        if (!model)
            throw AbiError{LF_ERROR_NULL_ARGUMENT, "model is NULL"};
        node::InstanceDesc desc = n.node->instanceDesc(instance);
        desc.model = matrixFrom(model);
        n.node->updateInstance(instance, desc);
        return LF_SUCCESS;
    });
}

lf_result lf_instance_set_temporal_prior(lf_node node, lf_instance instance, uint32_t enabled) {
    return guarded(logOf(node), "lf_instance_set_temporal_prior", [&] {
        lf_node_T& n = requireNode(node);
        if (enabled > 1)
            throw AbiError{LF_ERROR_INVALID_VALUE, "enabled " + std::to_string(enabled) + " (0 or 1)"};
        node::InstanceDesc desc = n.node->instanceDesc(instance);
        desc.temporalPrior = enabled != 0;
        n.node->updateInstance(instance, desc);
        return LF_SUCCESS;
    });
}

lf_result lf_instance_set_colour_history(lf_node node, lf_instance instance, uint32_t enabled) {
    return guarded(logOf(node), "lf_instance_set_colour_history", [&] {
        lf_node_T& n = requireNode(node);
        if (enabled > 1)
            throw AbiError{LF_ERROR_INVALID_VALUE, "enabled " + std::to_string(enabled) + " (0 or 1)"};
        node::InstanceDesc desc = n.node->instanceDesc(instance);
        desc.colourHistory = enabled != 0;
        n.node->updateInstance(instance, desc); // refuses it (unsupported) without fragment stores
        return LF_SUCCESS;
    });
}

lf_result lf_instance_destroy(lf_node node, lf_instance instance, uint64_t frame) {
    return guarded(logOf(node), "lf_instance_destroy", [&] {
        requireNode(node).node->destroyInstance(instance, frame);
        return LF_SUCCESS;
    });
}

lf_result lf_instance_memory(lf_node node, lf_instance instance, uint64_t* bytes) {
    return guarded(logOf(node), "lf_instance_memory", [&] {
        lf_node_T& n = requireNode(node);
        if (!bytes)
            throw AbiError{LF_ERROR_NULL_ARGUMENT, "bytes is NULL"};
        *bytes = n.node->instanceMemory(instance).total();
        return LF_SUCCESS;
    });
}

} // extern "C"
