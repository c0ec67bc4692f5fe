// A host engine's Vulkan objects: the test plays the host. It creates the instance (with validation) and the
// device, hands them to a Context, records the node-style dispatch into its *own* command buffer and submits
// it itself, then destroys everything after the Context is gone (the Context must not have destroyed them).
#include "GpuTestSupport.hpp"

#include "Gpu/Barriers.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/Transfer.hpp"
#include "Gpu/VulkanLibrary.hpp"
#include "TestShared.h"
#include "lf_gpu_test_shaders/Shaders.hpp"

#include <cstring>
#include <vector>

using namespace lf;
using namespace lf::gpu;

namespace {

struct RawHost {
    VulkanLibrary library;
    InstanceFunctions vki;
    DeviceFunctions vkd;
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    std::uint32_t family = 0;
    VkQueue queue = VK_NULL_HANDLE;

    RawHost() {
        const GlobalFunctions global = loadGlobalFunctions(library.getInstanceProcAddr());
        const char* layers[] = {"VK_LAYER_KHRONOS_validation"};
        const char* extensions[] = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME};
        VkApplicationInfo application{};
        application.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
        application.pApplicationName = "host engine";
        application.apiVersion = VK_API_VERSION_1_1;
        VkInstanceCreateInfo instanceInfo{};
        instanceInfo.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
        instanceInfo.pApplicationInfo = &application;
        instanceInfo.enabledLayerCount = 1;
        instanceInfo.ppEnabledLayerNames = layers;
        instanceInfo.enabledExtensionCount = 1;
        instanceInfo.ppEnabledExtensionNames = extensions;
        check(global.vkCreateInstance(&instanceInfo, nullptr, &instance), "host vkCreateInstance");
        vki = loadInstanceFunctions(library.getInstanceProcAddr(), instance);

        std::uint32_t count = 0;
        check(vki.vkEnumeratePhysicalDevices(instance, &count, nullptr), "host vkEnumeratePhysicalDevices");
        std::vector<VkPhysicalDevice> devices(count);
        check(vki.vkEnumeratePhysicalDevices(instance, &count, devices.data()),
              "host vkEnumeratePhysicalDevices");
        for (VkPhysicalDevice candidate : devices) {
            VkPhysicalDeviceProperties properties{};
            vki.vkGetPhysicalDeviceProperties(candidate, &properties);
            if (properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU || physicalDevice == VK_NULL_HANDLE)
                physicalDevice = candidate;
        }
        REQUIRE(physicalDevice != VK_NULL_HANDLE);
        std::uint32_t familyCount = 0;
        vki.vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice, &familyCount, nullptr);
        std::vector<VkQueueFamilyProperties> families(familyCount);
        vki.vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice, &familyCount, families.data());
        while (family < familyCount && (families[family].queueFlags & VK_QUEUE_COMPUTE_BIT) == 0)
            ++family;
        REQUIRE(family < familyCount);

        const float priority = 1.0f;
        VkDeviceQueueCreateInfo queueInfo{};
        queueInfo.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
        queueInfo.queueFamilyIndex = family;
        queueInfo.queueCount = 1;
        queueInfo.pQueuePriorities = &priority;
        VkDeviceCreateInfo deviceInfo{};
        deviceInfo.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
        deviceInfo.queueCreateInfoCount = 1;
        deviceInfo.pQueueCreateInfos = &queueInfo;
        check(vki.vkCreateDevice(physicalDevice, &deviceInfo, nullptr, &device), "host vkCreateDevice");
        vkd = loadDeviceFunctions(vki, device);
        vkd.vkGetDeviceQueue(device, family, 0, &queue);
    }

    ~RawHost() {
        if (device != VK_NULL_HANDLE)
            vkd.vkDestroyDevice(device, nullptr);
        if (instance != VK_NULL_HANDLE)
            vki.vkDestroyInstance(instance, nullptr);
    }
    RawHost(const RawHost&) = delete;
    RawHost& operator=(const RawHost&) = delete;

    HostVulkan handles() const {
        HostVulkan host;
        host.instance = instance;
        host.physicalDevice = physicalDevice;
        host.device = device;
        host.queueFamily = family;
        host.queue = queue;
        host.getInstanceProcAddr = library.getInstanceProcAddr();
        host.apiVersion = VK_API_VERSION_1_1;
        host.debugUtils = true;
        return host;
    }
};

} // namespace

TEST_CASE("Context: adopts a host's objects, records into the host's command buffer, destroys nothing",
          "[gpu][context][adopt]") {
    RawHost host;
    {
        Context context(host.handles(), test::testContextOptions().log);
        REQUIRE(context.adopted());
        REQUIRE(context.device() == host.device);
        CHECK_FALSE(context.deviceName().empty());

        const std::uint32_t width = 16;
        const std::uint32_t height = 4;
        ComputePipeline pipeline(
            context, {lf::shaders::lf_gpu_test_shaders::spirv("fill_pattern"),
                      {SpecConstant::fromUint(0, 2)},
                      {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}, {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                      sizeof(test::PatternPush),
                      "adopted fill"});
        Image image(context, {width, height, 1, VK_FORMAT_R32G32B32A32_SFLOAT, VK_IMAGE_USAGE_STORAGE_BIT,
                              false, "adopted image"});
        Buffer values(context, {width * height * sizeof(std::uint32_t),
                                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                MemoryKind::DeviceLocal, "adopted values"});
        const DescriptorWrite writes[] = {DescriptorWrite::storageImage(0, image),
                                          DescriptorWrite::storageBuffer(1, values)};
        DescriptorArena sets(context, 1, "adopted sets");
        const VkDescriptorSet set = pipeline.allocateSet(sets, writes);

        // The host's frame: its own pool, command buffer, fence and submit.
        VkCommandPoolCreateInfo poolInfo{};
        poolInfo.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
        poolInfo.queueFamilyIndex = host.family;
        VkCommandPool pool = VK_NULL_HANDLE;
        check(host.vkd.vkCreateCommandPool(host.device, &poolInfo, nullptr, &pool),
              "host vkCreateCommandPool");
        VkCommandBufferAllocateInfo allocateInfo{};
        allocateInfo.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
        allocateInfo.commandPool = pool;
        allocateInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        allocateInfo.commandBufferCount = 1;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        check(host.vkd.vkAllocateCommandBuffers(host.device, &allocateInfo, &cmd),
              "host vkAllocateCommandBuffers");
        VkCommandBufferBeginInfo beginInfo{};
        beginInfo.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
        check(host.vkd.vkBeginCommandBuffer(cmd, &beginInfo), "host vkBeginCommandBuffer");
        image.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                         VK_ACCESS_SHADER_WRITE_BIT);
        pipeline.dispatch(cmd, set, test::PatternPush{width, height, 7, 0.0f},
                          groupCount(width, TEST_GROUP_SIZE), groupCount(height, TEST_GROUP_SIZE));
        bufferBarrier(context.vk(), cmd, values.handle(), VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                      VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                      VK_ACCESS_TRANSFER_READ_BIT);
        check(host.vkd.vkEndCommandBuffer(cmd), "host vkEndCommandBuffer");
        VkSubmitInfo submitInfo{};
        submitInfo.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
        submitInfo.commandBufferCount = 1;
        submitInfo.pCommandBuffers = &cmd;
        check(host.vkd.vkQueueSubmit(host.queue, 1, &submitInfo, VK_NULL_HANDLE), "host vkQueueSubmit");
        check(host.vkd.vkQueueWaitIdle(host.queue), "host vkQueueWaitIdle");
        host.vkd.vkDestroyCommandPool(host.device, pool, nullptr);

        const std::vector<std::byte> bytes = readbackBuffer(context, values);
        std::vector<std::uint32_t> words(width * height);
        std::memcpy(words.data(), bytes.data(), bytes.size());
        for (std::uint32_t i = 0; i < words.size(); ++i)
            REQUIRE(words[i] == i * 2 + 7);
        test::requireNoValidationErrors(context);
    }
    // The Context is gone; the host's device and instance must still work.
    CHECK(host.vkd.vkDeviceWaitIdle(host.device) == VK_SUCCESS);
}

TEST_CASE("Context: adopting incomplete host handles fails clearly", "[gpu][context][adopt]") {
    HostVulkan incomplete;
    CHECK_THROWS_WITH(Context(incomplete), Catch::Contains("must all be set"));
}
