#include "QuiltFrames.hpp"

#include "Core/Error.hpp"
#include "Display/DisplayRig.hpp"
#include "Gpu/Transfer.hpp"

#include <algorithm>
#include <cmath>

namespace lf::host {
namespace {

constexpr float kDefaultFocusDistance = 2.0f; // metres, when no light field lies in front of the camera

// PSNR over RGB of `tile` against the quilt's tile at (x0, y0); +infinity when identical.
double tilePsnr(const ImageRGBA8& quilt, const display::TileRect& rect, const ImageRGBA8& tile) {
    double squared = 0.0;
    for (int y = 0; y < rect.height; ++y)
        for (int x = 0; x < rect.width; ++x) {
            const std::uint8_t* a = quilt.pixel(rect.x + x, rect.y + y);
            const std::uint8_t* b = tile.pixel(x, y);
            for (int c = 0; c < 3; ++c) {
                const double d = double(a[c]) - double(b[c]);
                squared += d * d;
            }
        }
    const double mse = squared / (3.0 * double(rect.width) * double(rect.height));
    return mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
}

} // namespace

QuiltFrames::QuiltFrames(gpu::Context& context, scene::SceneRasteriser& rasteriser, const scene::Scene& scene,
                         LightFieldPass* quiltPass, LightFieldPass* alonePass, const QuiltOptions& options)
    : context_(context), rasteriser_(rasteriser), scene_(scene), quiltPass_(quiltPass), alonePass_(alonePass),
      options_(options), timestamps_(context, 4) {
    display::validate(options_.layout);
    if (options_.check && !alonePass_ && quiltPass_)
        fail(Errc::InvalidArgument, "the quilt check needs a second light field pass");
    const display::QuiltLayout& layout = options_.layout;
    tile_ = rasteriser.createTarget(std::uint32_t(layout.tileWidth()), std::uint32_t(layout.tileHeight()));
    const auto width = std::uint32_t(layout.width), height = std::uint32_t(layout.height);
    colour_ = gpu::Image(context, {width, height, 1, scene::kColourFormat,
                                   VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                       VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                                   false, "lf::host quilt colour"});
    depth_ =
        gpu::Image(context, {width, height, 1, scene::kDepthFormat,
                             VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                             false, "lf::host quilt depth"});
}

QuiltFrames::~QuiltFrames() = default;

FrameInfo QuiltFrames::nextFrame() const {
    return {context_.completedSubmissions() + 1, context_.completedSubmissions()};
}

std::vector<scene::Camera> QuiltFrames::rigCameras(const scene::Camera& camera,
                                                   const std::vector<glm::mat4>& world,
                                                   float& focusDistance) const {
    focusDistance = kDefaultFocusDistance;
    if (options_.focusDistance) {
        focusDistance = *options_.focusDistance;
    } else {
        // The nearest light field in front of the camera sits on the display's screen.
        const glm::vec3 forward = -glm::vec3(camera.cameraToWorld[2]);
        float nearest = 0.0f;
        for (const scene::LightFieldPlacement& placement : scene_.lightFields) {
            const float depth =
                glm::dot(glm::vec3(world[std::size_t(placement.node)][3]) - camera.position(), forward);
            if (depth > camera.znear && (nearest == 0.0f || depth < nearest))
                nearest = depth;
        }
        if (nearest > 0.0f)
            focusDistance = nearest;
    }
    std::vector<scene::Camera> cameras;
    for (const display::RigCamera& rig : display::displayRig(
             camera.cameraToWorld, focusDistance, options_.viewConeDegrees, options_.layout.viewCount())) {
        scene::Camera view = camera;
        view.cameraToWorld = rig.cameraToWorld;
        view.frustumShift = rig.offset / focusDistance;
        cameras.push_back(view);
    }
    return cameras;
}

void QuiltFrames::clearQuilt(VkCommandBuffer cmd) {
    const gpu::DeviceFunctions& vk = context_.vk();
    colour_.transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_ACCESS_TRANSFER_WRITE_BIT);
    depth_.transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                      VK_ACCESS_TRANSFER_WRITE_BIT);
    const VkClearColorValue black{{0.0f, 0.0f, 0.0f, 1.0f}}; // the padding right and top
    const VkImageSubresourceRange colourRange{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vk.vkCmdClearColorImage(cmd, colour_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1,
                            &colourRange);
    const VkClearDepthStencilValue far{1.0f, 0};
    const VkImageSubresourceRange depthRange{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
    vk.vkCmdClearDepthStencilImage(cmd, depth_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &far, 1,
                                   &depthRange);
}

void QuiltFrames::copyTile(VkCommandBuffer cmd, int index) {
    const gpu::DeviceFunctions& vk = context_.vk();
    const display::TileRect rect = display::tileRect(options_.layout, index);
    tile_->colour().transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                               VK_ACCESS_TRANSFER_READ_BIT);
    tile_->depth().transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                              VK_ACCESS_TRANSFER_READ_BIT);
    colour_.transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_ACCESS_TRANSFER_WRITE_BIT);
    depth_.transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                      VK_ACCESS_TRANSFER_WRITE_BIT);
    VkImageCopy copy{};
    copy.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.dstSubresource = copy.srcSubresource;
    copy.dstOffset = {rect.x, rect.y, 0};
    copy.extent = {std::uint32_t(rect.width), std::uint32_t(rect.height), 1};
    vk.vkCmdCopyImage(cmd, tile_->colour().handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, colour_.handle(),
                      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
    copy.srcSubresource.aspectMask = copy.dstSubresource.aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT;
    vk.vkCmdCopyImage(cmd, tile_->depth().handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, depth_.handle(),
                      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
}

double QuiltFrames::singleViewMs(const scene::Camera& camera, const std::vector<glm::mat4>& world,
                                 const scene::Lighting& lighting) {
    // The centre camera drawn alone a few times, its opaque frame beneath; the median of the warm runs (the
    // first after the other cameras streams its views in).
    constexpr int kRuns = 3;
    std::vector<double> times;
    for (int run = 0; run < kRuns; ++run) {
        const FrameInfo frame = nextFrame();
        context_.submitAndWait([&](VkCommandBuffer cmd) {
            timestamps_.reset(cmd);
            rasteriser_.record(cmd, *tile_, camera, world, lighting);
            timestamps_.write(cmd, 2, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
            alonePass_->record(cmd, *tile_, camera, world, frame);
            timestamps_.write(cmd, 3, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
        });
        if (run > 0)
            times.push_back(timestamps_.elapsedMs(2, 3).value_or(0.0));
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

ImageRGBA8 QuiltFrames::render(const scene::Camera& camera, const std::vector<glm::mat4>& world,
                               const scene::Lighting& lighting, QuiltFrameStats& stats) {
    stats = {};
    const std::vector<scene::Camera> cameras = rigCameras(camera, world, stats.focusDistance);
    const display::QuiltLayout& layout = options_.layout;
    const float tileAspect = float(layout.tileWidth()) / float(layout.tileHeight());
    std::vector<ImageRGBA8> alone;

    // The rasteriser writes its camera's uniforms when it records, so each tile is its own submission.
    for (int i = 0; i < layout.viewCount(); ++i) {
        const scene::Camera& view = cameras[std::size_t(i)];
        context_.submitAndWait([&](VkCommandBuffer cmd) {
            timestamps_.reset(cmd);
            timestamps_.write(cmd, 0, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
            if (i == 0)
                clearQuilt(cmd);
            rasteriser_.record(cmd, *tile_, view, world, lighting);
            copyTile(cmd, i);
            timestamps_.write(cmd, 1, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
        });
        stats.opaqueMs += timestamps_.elapsedMs(0, 1).value_or(0.0);
        if (options_.check && alonePass_) {
            // The same camera drawn alone over its own opaque frame, for the comparison.
            const FrameInfo frame = nextFrame();
            context_.submitAndWait([&](VkCommandBuffer cmd) {
                timestamps_.reset(cmd);
                tile_->colour().transition(cmd, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                           VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                           VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                                               VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);
                tile_->depth().transition(cmd, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                                          VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                              VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
                                          VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                                              VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
                timestamps_.write(cmd, 2, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
                alonePass_->record(cmd, *tile_, view, world, frame);
                timestamps_.write(cmd, 3, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
            });
            alone.push_back(gpu::readbackRGBA8(context_, tile_->colour()));
        } else if (options_.check) {
            alone.push_back(gpu::readbackRGBA8(context_, tile_->colour()));
        }
    }

    // Every camera in one execute, each a viewport of the quilt.
    const FrameInfo frame = nextFrame();
    context_.submitAndWait([&](VkCommandBuffer cmd) {
        timestamps_.reset(cmd);
        colour_.transition(cmd, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                           VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);
        depth_.transition(
            cmd, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
            VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
            VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
        timestamps_.write(cmd, 0, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
        if (quiltPass_) {
            std::vector<PassCamera> views;
            for (int i = 0; i < layout.viewCount(); ++i) {
                const scene::Camera& view = cameras[std::size_t(i)];
                const display::TileRect rect = display::tileRect(layout, i);
                views.push_back(
                    {view.view(),
                     view.projection(tileAspect),
                     {{rect.x, rect.y}, {std::uint32_t(rect.width), std::uint32_t(rect.height)}}});
            }
            quiltPass_->recordViews(cmd, colour_.view(), depth_.view(),
                                    {std::uint32_t(layout.width), std::uint32_t(layout.height)}, views, world,
                                    frame);
        }
        timestamps_.write(cmd, 1, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
    });
    stats.lightFieldMs = timestamps_.elapsedMs(0, 1).value_or(0.0);
    ImageRGBA8 quilt = gpu::readbackRGBA8(context_, colour_);
    if (options_.check && alonePass_)
        stats.aloneMs = singleViewMs(cameras[cameras.size() / 2], world, lighting);
    for (std::size_t i = 0; i < alone.size(); ++i) {
        const double psnr = tilePsnr(quilt, display::tileRect(layout, int(i)), alone[i]);
        if (stats.worstTile < 0 || psnr < stats.minPsnr) { // the first tile, then any worse
            stats.minPsnr = psnr;
            stats.worstTile = int(i);
        }
    }
    return quilt;
}

} // namespace lf::host
