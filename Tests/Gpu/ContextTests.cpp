#include "GpuTestSupport.hpp"

#include "Core/Error.hpp"
#include "Gpu/Barriers.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Image.hpp"

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

using namespace lf;
using namespace lf::gpu;

TEST_CASE("Context: own CPU device with validation", "[gpu][context]") {
    Context context(test::testContextOptions());
    INFO("device: " << context.deviceName());
    CHECK_FALSE(context.deviceName().empty());
    CHECK_FALSE(context.adopted());
    CHECK(context.apiVersion() >= VK_API_VERSION_1_1);
    CHECK(context.device() != VK_NULL_HANDLE);
    CHECK(context.queue() != VK_NULL_HANDLE);
    CHECK(context.limits().maxComputeWorkGroupInvocations >= 128);
    CHECK(context.subgroup().size >= 1);
    CHECK(context.debugUtilsEnabled());
    const char* device = std::getenv("LF_DEVICE");
    if (!device || parseDevicePreference(device) == DevicePreference::Cpu)
        CHECK(context.isCpuDevice());
    test::requireNoValidationErrors(context);
}

TEST_CASE("Context: two contexts coexist", "[gpu][context]") {
    Context first(test::testContextOptions());
    Context second(test::testContextOptions());
    CHECK(first.device() != second.device());
    first.submitAndWait([](VkCommandBuffer) {});
    second.submitAndWait([](VkCommandBuffer) {});
    CHECK(first.completedSubmissions() == 1);
    test::requireNoValidationErrors(first);
    test::requireNoValidationErrors(second);
}

TEST_CASE("Context: submitAndWait propagates exceptions and stays usable", "[gpu][context]") {
    Context context(test::testContextOptions());
    CHECK_THROWS_WITH(context.submitAndWait(
                          [](VkCommandBuffer) { throw Error(Errc::InvalidArgument, "recording failed"); }),
                      "recording failed");
    CHECK(context.submitAndWait([](VkCommandBuffer) {}) == 1);
    test::requireNoValidationErrors(context);
}

TEST_CASE("Context: validation counts a deliberate misuse", "[gpu][context][validation]") {
    // Proves the messenger works: if it didn't, requireNoValidationErrors would pass vacuously everywhere.
    std::vector<std::string> messages;
    ContextOptions options = test::testContextOptions();
    options.log = [&](LogLevel level, std::string_view message) {
        if (level == LogLevel::Error)
            messages.emplace_back(message);
    };
    Context context(options);
    Image image(context, {16, 16, 1, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_SAMPLED_BIT, false, "misused"});
    REQUIRE(context.validationErrorCount() == 0);
    context.submitAndWait([&](VkCommandBuffer cmd) {
        ImageBarrier barrier;
        barrier.image = image.handle();
        barrier.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        barrier.newLayout = VK_IMAGE_LAYOUT_UNDEFINED; // invalid: a barrier may not transition to UNDEFINED
        imageBarrier(context.vk(), cmd, barrier);
    });
    CHECK(context.validationErrorCount() > 0);
    REQUIRE_FALSE(messages.empty());
    CHECK_THAT(messages.front(), Catch::Contains("Vulkan validation") && Catch::Contains("newLayout"));
}

namespace {

// Sets an environment variable for one scope and restores the previous value.
class ScopedEnvironment {
public:
    ScopedEnvironment(const char* name, const std::string& value) : name_(name) {
        if (const char* old = std::getenv(name))
            previous_ = old;
        ::setenv(name, value.c_str(), 1);
    }
    ~ScopedEnvironment() {
        if (previous_)
            ::setenv(name_, previous_->c_str(), 1);
        else
            ::unsetenv(name_);
    }
    ScopedEnvironment(const ScopedEnvironment&) = delete;
    ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

private:
    const char* name_;
    std::optional<std::string> previous_;
};

} // namespace

TEST_CASE("Context: explicit validation without the layer fails clearly", "[gpu][context][validation]") {
    // VK_LAYER_PATH replaces the loader's explicit-layer search path: pointing it at an empty folder makes
    // the validation layer "not installed" for this process.
    const std::filesystem::path empty = std::filesystem::path(LF_TEST_TMP) / "no-vulkan-layers";
    std::filesystem::create_directories(empty);
    const ScopedEnvironment layerPath("VK_LAYER_PATH", empty.string());
    CHECK_THROWS_WITH(Context(test::testContextOptions()),
                      Catch::Contains("VK_LAYER_KHRONOS_validation is not installed") &&
                          Catch::Contains("vulkan-validationlayers"));

    ContextOptions withoutValidation = test::testContextOptions();
    withoutValidation.validation = false;
    withoutValidation.useEnvironment = false;
    Context context(withoutValidation);
    CHECK_FALSE(context.validationEnabled());
}

TEST_CASE("Context: a bad LF_DEVICE value is an error, not a silent choice", "[gpu][context]") {
    const ScopedEnvironment device("LF_DEVICE", "quantum");
    CHECK_THROWS_WITH(Context(test::testContextOptions()), Catch::Contains("LF_DEVICE='quantum'"));
}

TEST_CASE("Vulkan results become error categories in one place (Gpu/Check)", "[gpu][error]") {
    CHECK(categoryOf(VK_ERROR_OUT_OF_HOST_MEMORY) == Errc::OutOfMemory);
    CHECK(categoryOf(VK_ERROR_OUT_OF_DEVICE_MEMORY) == Errc::OutOfMemory);
    CHECK(categoryOf(VK_ERROR_OUT_OF_POOL_MEMORY) == Errc::OutOfMemory);
    CHECK(categoryOf(VK_ERROR_DEVICE_LOST) == Errc::DeviceLost);
    CHECK(categoryOf(VK_ERROR_INITIALIZATION_FAILED) == Errc::DeviceLost);
    CHECK(categoryOf(VK_ERROR_UNKNOWN) == Errc::DeviceLost);
    CHECK(categoryOf(VK_ERROR_FORMAT_NOT_SUPPORTED) == Errc::Unsupported);
    CHECK(categoryOf(VK_ERROR_EXTENSION_NOT_PRESENT) == Errc::Unsupported);
    CHECK(categoryOf(VK_ERROR_INCOMPATIBLE_DRIVER) == Errc::Unsupported);
    CHECK(categoryOf(VK_ERROR_VALIDATION_FAILED_EXT) == Errc::Internal);
    CHECK(categoryOf(VK_TIMEOUT) == Errc::Internal); // a status where the library waits without a timeout
    try {
        check(VK_ERROR_DEVICE_LOST, "vkQueueSubmit");
        FAIL("check accepted VK_ERROR_DEVICE_LOST");
    } catch (const Error& error) {
        CHECK(error.category() == Errc::DeviceLost);
        CHECK_THAT(error.what(), Catch::Contains("vkQueueSubmit failed: VK_ERROR_DEVICE_LOST"));
    }
    CHECK_NOTHROW(check(VK_SUCCESS, "vkQueueSubmit"));
}
