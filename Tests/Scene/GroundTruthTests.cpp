// The in-scene ground truth (Scene/PlacedSource, Scene/CaptureVisibility, Scene/SceneClipping): a captured
// scene drawn in place through any similarity reproduces the capture's own views from the grid positions, the
// views' depth maps say which points some view saw, and clipping keeps exactly the proxy's volume.
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/Metrics.hpp"
#include "Core/TestFiles.hpp"
#include "Gpu/GpuTestSupport.hpp"
#include "Scene/Capture.hpp"
#include "Scene/CaptureVisibility.hpp"
#include "Scene/GltfLoader.hpp"
#include "Scene/PlacedSource.hpp"
#include "Scene/SceneAnimation.hpp"
#include "Scene/SceneClipping.hpp"
#include "SceneFixtures.hpp"

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace lf;
using namespace lf::scene;
using Catch::Matchers::Contains;

namespace {

ImageRGBA8 boxFilter(const ImageRGBA8& image, int factor) {
    ImageRGBA8 out(image.width / factor, image.height / factor);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int c = 0; c < 4; ++c) {
                int sum = 0;
                for (int sy = 0; sy < factor; ++sy)
                    for (int sx = 0; sx < factor; ++sx)
                        sum += image.pixel(x * factor + sx, y * factor + sy)[c];
                out.pixel(x, y)[c] = std::uint8_t((sum + factor * factor / 2) / (factor * factor));
            }
    return out;
}

// A capture's span map (nearest, farthest sample depth, covered fraction) of a wall at `depth` metres with a
// square at `nearDepth` in its middle third.
ImageF spanMap(int width, int height, float depth, float nearDepth) {
    ImageF map(width, height, 3, 1.0f);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const bool square = x >= width / 3 && x < 2 * width / 3 && y >= height / 3 && y < 2 * height / 3;
            map.pixel(x, y)[0] = map.pixel(x, y)[1] = square ? nearDepth : depth;
        }
    return map;
}

std::filesystem::path spanFile(const std::filesystem::path& folder, int row, int column) {
    return folder / "depth" / (std::to_string(row) + "_" + std::to_string(column) + "_span.pfm");
}

void writeCaptureJson(const std::filesystem::path& folder, const std::string& overrides = "") {
    test::writeText(folder / "capture.json", R"({"grid": [2, 2], "size": [30, 30], "spacing": [0.1, 0.1],
        "fov_x_degrees": 90, "fov_y_degrees": 90, "d0": 0, "distance": 2, "supersample": 1, "animation": -1,
        "time": 0, "asset_to_world": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1])" +
                                                 overrides + "}");
}

} // namespace

TEST_CASE("a captured scene drawn in place reproduces its views from the grid positions",
          "[scene][truth][gpu]") {
    const auto folder = test::freshFolder("truth-in-place");
    gpu::Context context(test::testContextOptions());
    const CaptureReport report = test::captureTestScene(context, folder);
    const CaptureVisibility capture(folder / "capture");
    CapturedSource source{folder / "captured.glb", capture.assetToWorld(), folder / "capture"};
    PlacedSource placed(context, source, ProxyVolume{});

    // The placement: rotated, moved and scaled by 2.5 in the host's world; the camera stands where grid view
    // (2, 0) stood, with the capture's orientation and field of view.
    const float scale = 2.5f;
    const glm::mat4 assetToHost =
        glm::translate(glm::mat4(1.0f), glm::vec3(5.0f, 1.0f, -3.0f)) *
        glm::rotate(glm::mat4(1.0f), 0.6f, glm::normalize(glm::vec3(0.2f, 1.0f, 0.1f))) *
        glm::scale(glm::mat4(1.0f), glm::vec3(scale));
    const glm::vec3 view = gridPosition(report.grid, 2.0f, 0.0f);
    Camera camera;
    camera.cameraToWorld = assetToHost * glm::translate(glm::mat4(1.0f), view) *
                           glm::scale(glm::mat4(1.0f), glm::vec3(1.0f / scale));
    camera.yfov = verticalFov(float(report.grid.fovX), 48.0f, 48.0f);
    camera.znear = 0.1f * scale;
    camera.zfar = 100.0f * scale;
    const SourceFrame frame = placed.render(camera, assetToHost, 96, 96);
    const ImageRGBA8 captured = loadImage(folder / "capture" / "lightfield" / "0_2.png");
    const double db = psnr(toFloat(boxFilter(frame.colour, 2)), toFloat(captured));
    INFO("drawn in place against the captured view 0_2: " << db << " dB");
    REQUIRE(db >= 45.0);

    // Depth comes back in host units (the scale): over each pixel's 2 x 2 samples it averages to the view's
    // depth map. The surface points lie in the asset frame where the view saw them.
    const ImageF depth = readPfm(folder / "capture" / "depth" / "0_2.pfm");
    int compared = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
            double sum = 0.0;
            bool covered = true;
            for (int s = 0; s < 4; ++s) {
                const std::size_t i = std::size_t(2 * y + s / 2) * 96 + std::size_t(2 * x + s % 2);
                covered = covered && frame.hostDepth[i] > 0.0f;
                sum += frame.hostDepth[i];
                if (frame.hostDepth[i] > 0.0f) {
                    REQUIRE(-frame.assetPoints[i].z == Approx(frame.hostDepth[i] / scale).epsilon(1e-3));
                    INFO("pixel " << x << ", " << y << " sample " << s << " depth "
                                  << frame.hostDepth[i] / scale << " map " << depth.at(x, y));
                    REQUIRE(capture.surfaceSeen(glm::dvec3(frame.assetPoints[i])));
                }
            }
            if (!covered)
                continue;
            REQUIRE(sum / 4.0 / scale == Approx(depth.at(x, y)).epsilon(1e-3));
            ++compared;
        }
    REQUIRE(compared > 1000);
    test::requireNoValidationErrors(context);
}

TEST_CASE("a placement that is not a similarity is refused", "[scene][truth][gpu]") {
    const auto folder = test::freshFolder("truth-not-similar");
    gpu::Context context(test::testContextOptions());
    test::captureTestScene(context, folder);
    const CaptureVisibility capture(folder / "capture");
    PlacedSource placed(context, CapturedSource{folder / "captured.glb", capture.assetToWorld(), {}},
                        ProxyVolume{});
    const glm::mat4 stretched = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 2.0f, 1.0f));
    REQUIRE_THROWS_WITH(placed.render(lookAt(glm::vec3(0, 0, 5), glm::vec3(0), 0.8f), stretched, 32, 32),
                        Contains("not a similarity"));
}

TEST_CASE("clipping keeps exactly the proxy's volume", "[scene][truth]") {
    // A 2 x 2 quad in the xy plane at z = -1, clipped to the box |x|, |y| <= 0.5, -2 <= z <= 0.
    Scene scene;
    scene.vertices = {{{-1, -1, -1}, {0, 0, 1}, {0, 0}},
                      {{1, -1, -1}, {0, 0, 1}, {1, 0}},
                      {{1, 1, -1}, {0, 0, 1}, {1, 1}},
                      {{-1, 1, -1}, {0, 0, 1}, {0, 1}}};
    scene.indices = {0, 1, 2, 0, 2, 3};
    scene.meshes.push_back({"quad", {{0, 6, 0, -1}}});
    Node node;
    node.mesh = 0;
    scene.nodes.push_back(node);
    scene.rootNodes.push_back(0);
    const std::vector<ClipPlane> planes = proxyPlanes({true, glm::vec2(0.5f), 2.0f});
    const Scene clipped = clipScene(scene, {glm::mat4(1.0f)}, planes);
    REQUIRE(clipped.meshes.size() == 1);
    double area = 0.0;
    for (std::size_t i = 0; i + 2 < clipped.indices.size(); i += 3) {
        const glm::vec3 a = clipped.vertices[clipped.indices[i]].position;
        const glm::vec3 b = clipped.vertices[clipped.indices[i + 1]].position;
        const glm::vec3 c = clipped.vertices[clipped.indices[i + 2]].position;
        area += 0.5 * double(glm::cross(b - a, c - a).z); // counter-clockwise: positive
    }
    for (const Vertex& v : clipped.vertices) {
        REQUIRE(std::abs(v.position.x) <= 0.5f + 1e-6f);
        REQUIRE(std::abs(v.position.y) <= 0.5f + 1e-6f);
        REQUIRE(v.uv.x == Approx((v.position.x + 1.0f) / 2.0f)); // attributes interpolated with the position
    }
    REQUIRE(area == Approx(1.0)); // the quad's winding kept, its inner 1 x 1 m left

    // Moved into a frame: the planes move with it. The same quad 3 m along +X is outside the moved-away box.
    const glm::mat4 frame = glm::translate(glm::mat4(1.0f), glm::vec3(10.0f, 0.0f, 0.0f));
    std::vector<ClipPlane> moved;
    for (const ClipPlane& plane : planes)
        moved.push_back(transformPlane(plane, frame));
    REQUIRE(clipScene(scene, {glm::mat4(1.0f)}, moved).meshes.empty());
    REQUIRE(clipScene(scene, {frame}, moved).meshes.size() == 1);
    // A window keeps everything behind its plane only.
    REQUIRE(clipScene(scene, {glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 2))},
                      proxyPlanes({false, glm::vec2(0.0f), 0.0f}))
                .meshes.empty());
}

TEST_CASE("the capture's depth maps say which points some grid view saw", "[scene][truth]") {
    // 2 x 2 views of 30 x 30 px, 90 degrees, 0.1 m apart: a wall at 2 m with a square at 1 m in front of it
    // in the middle third of every view, and the top row of the top-left view seeing no geometry.
    const auto folder = test::freshFolder("truth-visibility");
    std::filesystem::create_directories(folder / "depth");
    writeCaptureJson(folder);
    for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) {
            ImageF map = spanMap(30, 30, 2.0f, 1.0f);
            if (r == 0 && c == 0)
                for (int x = 0; x < 30; ++x)
                    map.pixel(x, 0)[0] = map.pixel(x, 0)[1] = map.pixel(x, 0)[2] = 0.0f;
            writePfm(spanFile(folder, r, c), map);
        }
    const CaptureVisibility visibility(folder);
    REQUIRE(visibility.grid().columns == 2);
    REQUIRE(visibility.distance() == 2.0);

    // On the square: seen. On the wall beside it: seen. On the wall straight behind the square's centre:
    // every view sees the square there (it spans a third of each view), so not seen. In the air between
    // square and wall: no surface there.
    REQUIRE(visibility.surfaceSeen({0.0, 0.0, -1.0}));
    REQUIRE(visibility.surfaceSeen({1.5, 1.5, -2.0}));
    REQUIRE_FALSE(visibility.surfaceSeen({0.0, 0.0, -2.0}));
    REQUIRE_FALSE(visibility.surfaceSeen({0.0, 0.0, -1.5}));
    // Outside every view (90 degrees: |x| <= |z| + 0.05) or behind the plane: not seen.
    REQUIRE_FALSE(visibility.surfaceSeen({3.0, 0.0, -2.0}));
    REQUIRE_FALSE(visibility.surfaceSeen({0.0, 0.0, 1.0}));
    // In front of the square, the views saw past the point; behind it, not.
    REQUIRE(visibility.seenPast({0.0, 0.0, -0.5}));
    REQUIRE_FALSE(visibility.seenPast({0.0, 0.0, -1.5}));
    // The background: straight up the top row of view (0, 0) saw none; straight ahead every view saw
    // geometry.
    REQUIRE(visibility.backgroundSeen({0.0, 0.99, -1.0}));
    REQUIRE_FALSE(visibility.backgroundSeen({0.0, 0.0, -1.0}));
}

TEST_CASE("a malformed capture names the file and the field", "[scene][truth][errors]") {
    const auto folder = test::freshFolder("truth-bad-capture");
    std::filesystem::create_directories(folder / "depth");
    REQUIRE_THROWS_WITH(CaptureVisibility(folder), Contains("capture.json") && Contains("cannot open"));
    test::writeText(folder / "capture.json", "{\"grid\": [2, ");
    REQUIRE_THROWS_WITH(CaptureVisibility(folder), Contains("capture.json") && Contains("not valid JSON"));
    const std::pair<std::string, std::string> cases[] = {
        {R"(, "grid": [2, 1e9])", "grid"},
        {R"(, "size": [30, -1])", "size"},
        {R"(, "spacing": [0.1])", "spacing"},
        {R"(, "fov_x_degrees": 400)", "fov_x_degrees"},
        {R"(, "d0": 1.5)", "d0"},
        {R"(, "supersample": 0.5)", "supersample"},
        {R"(, "asset_to_world": [1, 2])", "asset_to_world"},
        {R"(, "depth_warp": {"factor": 0.5, "focus_distance": 2})", "depth-warped"},
    };
    for (const auto& [override, field] : cases) {
        INFO(override);
        writeCaptureJson(folder, override); // a repeated key: nlohmann keeps the last
        REQUIRE_THROWS_WITH(CaptureVisibility(folder), Contains("capture.json") && Contains(field));
    }
    // Depth maps missing or of the wrong size.
    writeCaptureJson(folder);
    REQUIRE_THROWS_WITH(CaptureVisibility(folder), Contains("0_0_span.pfm") && Contains("missing"));
    for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c)
            writePfm(spanFile(folder, r, c), ImageF(r == 1 && c == 1 ? 20 : 30, 30, 3, 1.0f));
    REQUIRE_THROWS_WITH(CaptureVisibility(folder), Contains("1_1_span.pfm") && Contains("expected 30x30x3"));
}
