#pragma once
// `lightfield capture`: renders a glTF scene from the planar camera grid of thesis §3.7 and writes it ready
// to cook (docs/capture.md):
//   OUT/lightfield/{row}_{col}.png + lightfield.json   the views, grid, spacing, fov, focus range, d0
//   OUT/lightfield/depth/{row}_{col}.pfm                 the same depth maps inside the folder (its per-view
//                                                        depth, Asset/FolderViewDepth.hpp)
//   OUT/depth/{row}_{col}.pfm                            view depth in metres (0: no geometry)
//   OUT/depth/{row}_{col}_span.pfm                       per texel: nearest, farthest sample depth, covered
//                                                        fraction
//   OUT/ground_truth/<name>.png, <name>_depth.pfm        off-grid poses on the plane and off it
//   OUT/capture.json                                     distance, overlap, spacing, poses, asset frame
// The grid's asset frame is the reference camera: views at ((c - (S-1)/2) sx, -(r - (T-1)/2) sy, 0) in it.
#include "Core/Grid.hpp"
#include "Core/Progress.hpp"
#include "Gpu/Context.hpp"
#include "Scene/Camera.hpp"
#include "Scene/CaptureGrid.hpp"
#include "Scene/SceneModel.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lf::scene {

// A ground-truth camera off the grid: on the plane at a continuous grid position, or anywhere in the asset
// frame with a yaw (about +Y) and pitch (about +X), degrees.
struct GroundTruthPose {
    std::string name;
    bool onPlane = true;
    glm::vec2 gridPosition{0.0f}; // (c*, r*) for on-plane poses
    glm::vec3 position{0.0f};     // asset frame, for off-plane poses
    float yawDegrees = 0.0f;
    float pitchDegrees = 0.0f;
};

struct CaptureSettings {
    int columns = 7;
    int rows = 7;
    int width = 256;
    int height = 256;
    int supersample = 2;                 // rendered at this multiple and box-filtered (anti-aliasing)
    Camera reference;                    // centre of the grid; its yfov with width/height gives fh
    std::optional<double> distance;      // d, metres; estimated from a position render when absent
    double overlapFraction = 0.9;        // of the short side of the view at d (capture.md)
    std::optional<double> overlapMetres; // overrides overlapFraction
    int animation = -1;                  // the scene is captured at this animation and time
    float time = 0.0f;
    // Thesis Eq. 4.17-4.19 (Scene/DepthWarp.hpp): the factor k the scene's depth range is compressed by
    // about the distance d, as seen from the reference camera, before the grid is rendered. Empty: none.
    std::optional<double> depthWarp;
    std::vector<GroundTruthPose> groundTruth;
};

struct CaptureReport {
    GridMetadata grid;
    double distance = 0.0;
    bool distanceEstimated = false;
    double overlap = 0.0; // metres
    GridSpacing spacing;
    double nearestDepth = 0.0; // over every view, metres
    double farthestDepth = 0.0;
    bool backgroundVisible = false; // some pixel saw no geometry (infinitely far: disparity 0)
    std::filesystem::path lightFieldFolder;
    std::filesystem::path scene; // the captured glTF file
};

// The world pose of a camera at `assetPosition` with `assetRotation` in the reference camera's frame.
Camera cameraInAssetFrame(const Camera& reference, const glm::vec3& assetPosition,
                          const glm::quat& assetRotation = glm::quat(1, 0, 0, 0));
// Asset-frame position of view (c, r) (continuous coordinates allowed).
glm::vec3 gridPosition(const GridMetadata& grid, float column, float row);
// A pose's rotation in the asset frame.
glm::quat poseRotation(const GroundTruthPose& pose);

CaptureReport captureLightField(gpu::Context& context, const Scene& scene, const CaptureSettings& settings,
                                const std::filesystem::path& out, const ProgressCallback& progress = {});

} // namespace lf::scene
