// Device choice policy, tested without a GPU.
#include "Core/Error.hpp"
#include "Gpu/DeviceSelection.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace lf::gpu;

namespace {

DeviceCandidate candidate(const char* name, VkPhysicalDeviceType type,
                          std::uint32_t version = VK_API_VERSION_1_3, bool compute = true) {
    return {name, type, version, compute};
}

} // namespace

TEST_CASE("DeviceSelection: Auto prefers discrete, then integrated, then CPU", "[gpu][selection]") {
    const std::vector<DeviceCandidate> all = {candidate("llvmpipe", VK_PHYSICAL_DEVICE_TYPE_CPU),
                                              candidate("igpu", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU),
                                              candidate("dgpu", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU)};
    CHECK(chooseDevice(all, DevicePreference::Auto) == 2);
    CHECK(chooseDevice(std::vector(all.begin(), all.begin() + 2), DevicePreference::Auto) == 1);
    CHECK(chooseDevice(std::vector(all.begin(), all.begin() + 1), DevicePreference::Auto) == 0);
    CHECK(chooseDevice(all, DevicePreference::Cpu) == 0);
    CHECK(chooseDevice(all, DevicePreference::Gpu) == 2);
}

TEST_CASE("DeviceSelection: unusable devices are skipped and failures are explained", "[gpu][selection]") {
    const std::vector<DeviceCandidate> old = {
        candidate("old", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, VK_API_VERSION_1_0),
        candidate("nocompute", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, VK_API_VERSION_1_3, false),
        candidate("llvmpipe", VK_PHYSICAL_DEVICE_TYPE_CPU)};
    CHECK(chooseDevice(old, DevicePreference::Auto) == 2);
    CHECK_THROWS_WITH(chooseDevice(old, DevicePreference::Gpu),
                      Catch::Contains("device preference 'gpu'") &&
                          Catch::Contains("old (discrete GPU, Vulkan 1.0)") &&
                          Catch::Contains("no compute queue"));
    CHECK_THROWS_WITH(chooseDevice({}, DevicePreference::Auto),
                      "no Vulkan device found; install mesa-vulkan-drivers for the CPU device (lavapipe)");
}

TEST_CASE("DeviceSelection: LF_DEVICE overrides the requested preference", "[gpu][selection]") {
    CHECK(resolveDevicePreference(DevicePreference::Auto, nullptr) == DevicePreference::Auto);
    CHECK(resolveDevicePreference(DevicePreference::Gpu, "") == DevicePreference::Gpu);
    CHECK(resolveDevicePreference(DevicePreference::Auto, "CPU") == DevicePreference::Cpu);
    CHECK(resolveDevicePreference(DevicePreference::Cpu, "gpu") == DevicePreference::Gpu);
    CHECK(resolveDevicePreference(DevicePreference::Cpu, "auto") == DevicePreference::Auto);
    CHECK_THROWS_AS(resolveDevicePreference(DevicePreference::Cpu, "fast"), lf::Error);
}
