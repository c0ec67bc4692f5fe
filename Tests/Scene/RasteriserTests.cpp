// The rasteriser on lavapipe: golden images with a stated tolerance, culling, alpha mask, and the position
// render the capture reads. Validation on: any message fails.
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/Metrics.hpp"
#include "Core/TestFiles.hpp"
#include "Gpu/CountedDevice.hpp"
#include "Gpu/GpuTestSupport.hpp"
#include "Scene/GltfLoader.hpp"
#include "Scene/SceneAnimation.hpp"
#include "Scene/SceneRasteriser.hpp"
#include "SceneFixtures.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <optional>

using namespace lf;
using namespace lf::scene;

namespace {

const std::filesystem::path kGoldenFolder = std::filesystem::path(LF_TEST_DATA) / "golden" / "scene";

// Golden comparison: PSNR >= 40 dB and at most 1 % of pixels off by more than 8 levels in any channel
// (rasterisers differ in the last bit of coverage and filtering). LF_UPDATE_GOLDEN=1 rewrites the file.
void requireMatchesGolden(const ImageRGBA8& image, const std::string& name) {
    const auto golden = kGoldenFolder / (name + ".png");
    if (const char* update = std::getenv("LF_UPDATE_GOLDEN"); update && std::string(update) == "1") {
        std::filesystem::create_directories(kGoldenFolder);
        writePng(golden, image);
    }
    REQUIRE(std::filesystem::exists(golden));
    const ImageRGBA8 expected = loadImage(golden);
    REQUIRE(expected.width == image.width);
    REQUIRE(expected.height == image.height);
    int off = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c)
                if (std::abs(int(image.pixel(x, y)[c]) - int(expected.pixel(x, y)[c])) > 8) {
                    ++off;
                    break;
                }
    const double db = psnr(toFloat(image), toFloat(expected));
    INFO(name << ": PSNR " << db << " dB, " << off << " pixels off by more than 8 levels");
    if (db < 40.0 || off > image.width * image.height / 100)
        writePng(std::filesystem::path(LF_TEST_TMP) / (name + "-actual.png"), image);
    REQUIRE(db >= 40.0);
    REQUIRE(off <= image.width * image.height / 100);
}

struct Rendered {
    RenderedFrame frame;
    Camera camera;
};

Rendered renderTestScene(gpu::Context& context, const Scene& scene, std::uint32_t width,
                         std::uint32_t height) {
    SceneRasteriser rasteriser(context, scene);
    auto target = rasteriser.createTarget(width, height);
    const auto world = worldTransformsAt(scene, -1, 0.0f);
    const Camera camera = cameraOfNode(scene, scene.firstCameraNode(), world);
    return {rasteriser.render(*target, camera, world, Lighting{}, true), camera};
}

} // namespace

TEST_CASE("rasteriser golden image of the test scene", "[scene][gpu][golden]") {
    const auto folder = test::freshFolder("scene-golden");
    test::testScene().write(folder / "test.glb", GltfLayout::Binary);
    const Scene scene = loadGltf(folder / "test.glb");
    gpu::Context context(test::testContextOptions());
    const Rendered rendered = renderTestScene(context, scene, 96, 64);
    requireMatchesGolden(rendered.frame.colour, "test_scene");

    // Independent of the golden file: the back-facing green quad is culled, so no pure green appears.
    int green = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 96; ++x) {
            const std::uint8_t* p = rendered.frame.colour.pixel(x, y);
            green += (p[1] > 150 && p[0] < 60 && p[2] < 60) ? 1 : 0;
        }
    REQUIRE(green == 0);
    test::requireNoValidationErrors(context);
}

TEST_CASE("the position render holds world positions and view depth", "[scene][gpu]") {
    const auto folder = test::freshFolder("scene-positions");
    test::testScene().write(folder / "test.gltf", GltfLayout::Embedded);
    const Scene scene = loadGltf(folder / "test.gltf");
    gpu::Context context(test::testContextOptions());
    const Rendered rendered = renderTestScene(context, scene, 48, 32);
    const ImageF& position = rendered.frame.position;
    REQUIRE(position.channels == 4);
    const glm::mat4 view = rendered.camera.view();
    int checked = 0;
    for (int y = 0; y < position.height; ++y)
        for (int x = 0; x < position.width; ++x) {
            const float* p = position.pixel(x, y);
            if (p[3] <= 0.0f)
                continue; // sky
            // The stored depth is the world point's distance along the camera's -Z axis.
            const glm::vec4 inView = view * glm::vec4(p[0], p[1], p[2], 1.0f);
            REQUIRE(-inView.z == Approx(p[3]).margin(1e-3));
            ++checked;
        }
    REQUIRE(checked > position.width * position.height / 2);
    // The bottom row sees the floor (y = 0 plane); the top-left corner sees the sky.
    REQUIRE(position.pixel(2, position.height - 1)[1] == Approx(0.0f).margin(1e-3));
    REQUIRE(position.pixel(0, 0)[3] == 0.0f);
    test::requireNoValidationErrors(context);
}

// Issue 16 must-show 1: the rasteriser is built from the Gpu module's RAII objects, so a failure at any of
// its creation calls (render pass, set layouts, pipeline layouts, shader modules, both pipelines, buffers,
// images, memory, samplers, descriptor pools) throws and leaves nothing behind, with the validation layer
// quiet. The failures are injected in the device's function table (CountedDevice), before the driver.
TEST_CASE("a creation failing at any step of the rasteriser releases everything created before it",
          "[scene][gpu]") {
    const auto folder = test::freshFolder("scene-failures");
    test::testScene().write(folder / "test.glb", GltfLayout::Binary);
    const Scene scene = loadGltf(folder / "test.glb");
    gpu::Context context(test::testContextOptions());
    {
        test::CountedDevice device(context, test::testContextOptions().log);
        const int idle = device.liveObjects(); // the adopted context's own command pool and fence
        device.failCreation(0);
        std::optional<SceneRasteriser> built(std::in_place, device.context(), scene);
        const int calls = device.creations();
        REQUIRE(device.liveObjects() > idle);
        built.reset();
        REQUIRE(device.liveObjects() == idle);
        INFO("a successful construction makes " << calls << " creation calls");
        REQUIRE(calls > 20);

        int pipelineFailures = 0;
        for (int n = 1; n <= calls; ++n) {
            device.failCreation(n);
            try {
                SceneRasteriser rasteriser(device.context(), scene);
                FAIL("creation call " << n << " was made to fail, yet the rasteriser was built");
            } catch (const Error& error) { // the failed call's result decides the category (Gpu/Check)
                CHECK(error.category() == Errc::OutOfMemory);
                CHECK_THAT(error.what(), Catch::Contains("VK_ERROR_OUT_OF_DEVICE_MEMORY"));
            }
            INFO("creation call " << n << " (" << device.failedCall()
                                  << ") failed; still alive: " << device.liveByKind());
            REQUIRE(device.liveObjects() == idle);
            pipelineFailures += device.failedCall() == "vkCreateGraphicsPipelines" ? 1 : 0;
        }
        REQUIRE(pipelineFailures == 2); // the culled pipeline, then the double-sided one after it
        test::requireNoValidationErrors(device.context());
    }
    test::requireNoValidationErrors(context);
}
