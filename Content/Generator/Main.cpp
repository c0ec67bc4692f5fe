// lf-scene-content: writes the project's own glTF scenes at build time (Content/README.md).
//   lf-scene-content OUT --capture-grid S --capture-size W --capture-distance D --capture-overlap F
//                        --yfov A --window-asset PATH --box-asset PATH --box-distance D --box-overlap F
//                        --box-depth Z --window-capture DIR --box-capture DIR
// The capture parameters are the ones the build passes to `lightfield capture`, so the gallery's window is
// exactly as large as the captured grid (thesis §3.7 spacing, Scene/CaptureGrid.hpp).
#include "Core/Error.hpp"
#include "Scene/Camera.hpp"
#include "Scene/CaptureGrid.hpp"
#include "Scenes.hpp"

#include <cstdio>
#include <map>
#include <string>

namespace {

std::map<std::string, std::string> parseOptions(int argc, char** argv) {
    std::map<std::string, std::string> options;
    for (int i = 2; i + 1 < argc; i += 2) {
        const std::string name = argv[i];
        if (name.rfind("--", 0) != 0)
            lf::fail(lf::Errc::InvalidArgument, "lf-scene-content: expected an option, got '", name, "'");
        options[name.substr(2)] = argv[i + 1];
    }
    return options;
}

const std::string& require(const std::map<std::string, std::string>& options, const std::string& name) {
    const auto it = options.find(name);
    if (it == options.end())
        lf::fail(lf::Errc::InvalidArgument, "lf-scene-content: --", name, " is required");
    return it->second;
}

} // namespace

int main(int argc, char** argv) {
    try {
        if (argc < 2)
            lf::fail(lf::Errc::InvalidArgument,
                     "usage: lf-scene-content OUT --capture-grid S --capture-size W --capture-distance D "
                     "--capture-overlap F --yfov A --window-asset PATH --box-asset PATH --box-distance D "
                     "--box-overlap F --box-depth Z --window-capture DIR --box-capture DIR");
        const std::filesystem::path out = argv[1];
        const auto options = parseOptions(argc, argv);
        const int grid = std::stoi(require(options, "capture-grid"));
        const int size = std::stoi(require(options, "capture-size"));
        const double distance = std::stod(require(options, "capture-distance"));
        const double overlapFraction = std::stod(require(options, "capture-overlap"));
        const float yfov = std::stof(require(options, "yfov"));

        const double fovX = lf::scene::horizontalFov(yfov, float(size), float(size));
        const double overlap = lf::scene::overlapFromFraction(overlapFraction, fovX, size, size, distance);
        const lf::scene::GridSpacing spacing =
            lf::scene::optimalGridSpacing(fovX, size, size, distance, overlap);
        const glm::vec2 extent(float(spacing.horizontal * (grid - 1)), float(spacing.vertical * (grid - 1)));

        lf::content::depthStudyScene().write(out / "depth_study.glb", lf::scene::GltfLayout::Binary);
        lf::content::stillLifeScene().write(out / "still_life.glb", lf::scene::GltfLayout::Binary);
        lf::content::GalleryAssets assets;
        assets.window = {require(options, "window-asset"), "depth_study.glb",
                         require(options, "window-capture"), lf::content::depthStudyCaptureCamera(), extent};
        assets.windowScale = 1.4f / extent.x;
        assets.box = {require(options, "box-asset"), "still_life.glb", require(options, "box-capture"),
                      lf::content::stillLifeCaptureCamera(), glm::vec2(0.0f)};
        // The still life is captured with the same grid size at box-distance with box-overlap: a wider
        // baseline, so the box's face is about as large as the objects behind it.
        const double boxDistance = std::stod(require(options, "box-distance"));
        const double boxOverlapFraction = std::stod(require(options, "box-overlap"));
        const double boxOverlap =
            lf::scene::overlapFromFraction(boxOverlapFraction, fovX, size, size, boxDistance);
        const lf::scene::GridSpacing boxSpacing =
            lf::scene::optimalGridSpacing(fovX, size, size, boxDistance, boxOverlap);
        assets.box.size =
            glm::vec2(float(boxSpacing.horizontal * (grid - 1)), float(boxSpacing.vertical * (grid - 1)));
        assets.boxDepth = float(std::stod(require(options, "box-depth")));
        assets.boxScale = 0.5f / assets.box.size.x;
        assets.boxPitch = lf::content::kStillLifePitch;
        lf::content::galleryScene(assets).write(out / "gallery.gltf", lf::scene::GltfLayout::External);
        lf::content::placementScene(assets.window, false, 0.0f)
            .write(out / "window_eval.gltf", lf::scene::GltfLayout::Embedded);
        // The orbit sees the box from 3 box widths: its views are drawn minified 2-3x, where sampling them
        // at one level aliases the printed book and the tiles (-4 dB at +-12 degrees, docs/benchmarks.md),
        // and from its sides, where the bowl's and the table's silhouettes need more than four rays a pixel
        // (1.28 -> 0.70 % of the seen pixels off, docs/benchmarks.md "Issue 11, session 10").
        lf::content::placementScene(assets.box, true, assets.boxDepth,
                                    {{"level_of_detail", true}, {"footprint_samples", 16}})
            .write(out / "box_eval.gltf", lf::scene::GltfLayout::Embedded);
        std::printf(
            "lf-scene-content: wrote %s/depth_study.glb, still_life.glb, gallery.gltf, window_eval.gltf and "
            "box_eval.gltf (window %.3g x %.3g m)\n",
            out.string().c_str(), double(extent.x * assets.windowScale),
            double(extent.y * assets.windowScale));
        return 0;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "lf-scene-content: error: %s\n", error.what());
        return 1;
    }
}
