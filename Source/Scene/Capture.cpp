#include "Scene/Capture.hpp"

#include "Asset/FolderViewDepth.hpp"
#include "Asset/LightFieldWriter.hpp"
#include "Asset/ViewNaming.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Scene/CaptureFiles.hpp"
#include "Scene/DepthWarp.hpp"
#include "Scene/SceneAnimation.hpp"
#include "Scene/SceneRasteriser.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lf::scene {
namespace {

// One capture render box-filtered down by the supersampling factor.
struct CapturedView {
    ImageRGBA8 colour;
    ImageF depth; // 1 channel, metres, 0 where no geometry
    ImageF span;  // 3 channels: the nearest and farthest sample's depth (0 when none), the covered fraction
};

CapturedView downsample(const RenderedFrame& frame, int factor) {
    const int width = frame.colour.width / factor;
    const int height = frame.colour.height / factor;
    CapturedView view{ImageRGBA8(width, height), ImageF(width, height, 1), ImageF(width, height, 3)};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            int sum[4] = {0, 0, 0, 0};
            double depth = 0.0;
            int covered = 0;
            float nearest = std::numeric_limits<float>::max(), farthest = 0.0f;
            for (int sy = 0; sy < factor; ++sy)
                for (int sx = 0; sx < factor; ++sx) {
                    const std::uint8_t* p = frame.colour.pixel(x * factor + sx, y * factor + sy);
                    for (int c = 0; c < 4; ++c)
                        sum[c] += p[c];
                    const float d = frame.position.pixel(x * factor + sx, y * factor + sy)[3];
                    if (d > 0.0f) {
                        depth += d;
                        ++covered;
                        nearest = std::min(nearest, d);
                        farthest = std::max(farthest, d);
                    }
                }
            const int n = factor * factor;
            for (int c = 0; c < 4; ++c)
                view.colour.pixel(x, y)[c] = std::uint8_t((sum[c] + n / 2) / n);
            view.depth.at(x, y) = covered ? float(depth / covered) : 0.0f;
            float* span = view.span.pixel(x, y);
            span[0] = covered ? nearest : 0.0f;
            span[1] = farthest;
            span[2] = float(covered) / float(n);
        }
    return view;
}

} // namespace

glm::vec3 gridPosition(const GridMetadata& grid, float column, float row) {
    return {(column - float(grid.columns - 1) / 2.0f) * float(grid.spacingX),
            -(row - float(grid.rows - 1) / 2.0f) * float(grid.spacingY), 0.0f};
}

glm::quat poseRotation(const GroundTruthPose& pose) {
    return glm::angleAxis(glm::radians(pose.yawDegrees), glm::vec3(0, 1, 0)) *
           glm::angleAxis(glm::radians(pose.pitchDegrees), glm::vec3(1, 0, 0));
}

Camera cameraInAssetFrame(const Camera& reference, const glm::vec3& assetPosition,
                          const glm::quat& assetRotation) {
    Camera camera = reference;
    camera.cameraToWorld = reference.cameraToWorld * glm::translate(glm::mat4(1.0f), assetPosition) *
                           glm::mat4_cast(assetRotation);
    return camera;
}

CaptureReport captureLightField(gpu::Context& context, const Scene& scene, const CaptureSettings& settings,
                                const std::filesystem::path& out, const ProgressCallback& progress) {
    if (settings.columns < 2 || settings.rows < 2)
        fail(Errc::InvalidArgument, "capture: the grid needs at least 2 x 2 views, got ", settings.columns,
             "x", settings.rows);
    if (settings.supersample < 1 || settings.supersample > 8)
        fail(Errc::InvalidArgument, "capture: supersampling ", settings.supersample, " is not in 1..8");
    const int factor = settings.supersample;
    const auto world = worldTransformsAt(scene, settings.animation, settings.time);
    SceneRasteriser rasteriser(context, scene);
    auto target = rasteriser.createTarget(std::uint32_t(settings.width * factor),
                                          std::uint32_t(settings.height * factor));
    const Lighting lighting;
    // What the grid sees: the scene, or its depth-warped copy (drawn by its own rasteriser).
    SceneRasteriser* drawn = &rasteriser;
    RenderTarget* drawnTarget = target.get();
    const std::vector<glm::mat4>* drawnWorld = &world;
    auto capture = [&](const Camera& camera) {
        return downsample(drawn->render(*drawnTarget, camera, *drawnWorld, lighting, true), factor);
    };

    CaptureReport report;
    report.scene = scene.source;
    const double fovX = horizontalFov(settings.reference.yfov, float(settings.width), float(settings.height));
    if (settings.distance) {
        report.distance = *settings.distance;
    } else {
        const RenderedFrame positions = rasteriser.render(*target, settings.reference, world, lighting, true);
        report.distance = estimateSceneDistance(positions.position, settings.reference);
        report.distanceEstimated = true;
    }
    std::optional<Scene> warped;
    std::optional<SceneRasteriser> warpedRasteriser;
    std::unique_ptr<RenderTarget> warpedTarget;
    std::vector<glm::mat4> warpedWorld;
    if (settings.depthWarp) {
        warped =
            warpSceneDepth(scene, world, settings.reference, DepthWarp{*settings.depthWarp, report.distance});
        warpedRasteriser.emplace(context, *warped);
        warpedTarget = warpedRasteriser->createTarget(std::uint32_t(settings.width * factor),
                                                      std::uint32_t(settings.height * factor));
        warpedWorld = identityWorld(*warped);
        drawn = &*warpedRasteriser;
        drawnTarget = warpedTarget.get();
        drawnWorld = &warpedWorld;
    }
    report.overlap = settings.overlapMetres.value_or(overlapFromFraction(
        settings.overlapFraction, fovX, settings.width, settings.height, report.distance));
    report.spacing =
        optimalGridSpacing(fovX, settings.width, settings.height, report.distance, report.overlap);

    GridMetadata& grid = report.grid;
    grid.columns = settings.columns;
    grid.rows = settings.rows;
    grid.width = settings.width;
    grid.height = settings.height;
    grid.spacingX = report.spacing.horizontal;
    grid.spacingY = report.spacing.vertical;
    grid.fovX = fovX;
    grid.d0 = 0.0; // parallel, unshifted cameras: the zero-disparity plane is at infinity

    const int total = grid.viewCount() + int(settings.groundTruth.size());
    reportProgress(progress, 0, total);
    LightField lightField;
    lightField.grid = grid;
    std::vector<ImageF> depths, spans;
    double nearest = std::numeric_limits<double>::infinity();
    double farthest = 0.0;
    for (int r = 0; r < grid.rows; ++r)
        for (int c = 0; c < grid.columns; ++c) {
            CapturedView view =
                capture(cameraInAssetFrame(settings.reference, gridPosition(grid, float(c), float(r))));
            for (float d : view.depth.data) {
                if (d > 0.0f) {
                    nearest = std::min(nearest, double(d));
                    farthest = std::max(farthest, double(d));
                } else {
                    report.backgroundVisible = true;
                }
            }
            lightField.views.push_back(std::move(view.colour));
            depths.push_back(std::move(view.depth));
            spans.push_back(std::move(view.span));
            reportProgress(progress, r * grid.columns + c + 1, total);
        }
    if (!std::isfinite(nearest))
        fail(Errc::InvalidArgument, "capture: no view of the grid sees any geometry");
    report.nearestDepth = nearest;
    report.farthestDepth = farthest;
    // d(z) = sx fx / z - d0 (DESIGN §2): the nearest surface has the largest disparity, the farthest the
    // smallest. Background seen past all geometry (sky) is uniform, so the farthest geometry's disparity
    // serves it too, and the range stays finite in depth (a renderer that turns d into depth needs d > 0).
    const double fx = grid.focalLengthX();
    FocusRange range;
    range.max = float(grid.spacingX * fx / nearest);
    range.min = float(grid.spacingX * fx / farthest);
    grid.focusRange = range;
    lightField.grid = grid;

    std::filesystem::create_directories(out);
    report.lightFieldFolder = out / "lightfield";
    writeLightFieldFolder(report.lightFieldFolder, lightField);
    // The folder carries each view's depth itself (depth/{row}_{col}.pfm, docs/datasets.md), so it is a
    // self-contained asset the node and the cook read without the capture around it.
    writeFolderViewDepth(report.lightFieldFolder, grid, depths);
    std::filesystem::create_directories(out / "depth");
    for (int r = 0; r < grid.rows; ++r)
        for (int c = 0; c < grid.columns; ++c) {
            const std::string name = std::to_string(r) + "_" + std::to_string(c);
            writePfm(out / "depth" / (name + ".pfm"), depths[std::size_t(r * grid.columns + c)]);
            writePfm(out / "depth" / (name + "_span.pfm"), spans[std::size_t(r * grid.columns + c)]);
        }

    std::filesystem::create_directories(out / "ground_truth");
    for (std::size_t i = 0; i < settings.groundTruth.size(); ++i) {
        const GroundTruthPose& pose = settings.groundTruth[i];
        const glm::vec3 position =
            pose.onPlane ? gridPosition(grid, pose.gridPosition.x, pose.gridPosition.y) : pose.position;
        const CapturedView view =
            capture(cameraInAssetFrame(settings.reference, position, poseRotation(pose)));
        writePng(out / "ground_truth" / (pose.name + ".png"), view.colour);
        writePfm(out / "ground_truth" / (pose.name + "_depth.pfm"), view.depth);
        reportProgress(progress, grid.viewCount() + int(i) + 1, total);
    }
    writeCaptureJson(out / "capture.json", settings, report);
    return report;
}

} // namespace lf::scene
