#include "Tools/RendererBackend.hpp"

#include "Core/Error.hpp"
#include "Render/CpuRenderer.hpp"

#include <algorithm>
#include <array>
#include <thread>

// LF_TOOLS_GPU_BACKEND is set by CMake once the GPU renderer exists (Source/Render/GpuRenderer.hpp and
// the lf_gpu library); until then the tool still builds and runs with --backend cpu.
#if LF_TOOLS_GPU_BACKEND
#include "Gpu/Context.hpp"
#include "Render/GpuRenderer.hpp"
#endif

namespace lf::tools {

namespace {
using namespace std::string_view_literals;
constexpr std::array kBackendNames{std::pair{Backend::Gpu, "gpu"sv}, std::pair{Backend::Cpu, "cpu"sv}};
constexpr std::array kDeviceChoiceNames{std::pair{DeviceChoice::Auto, "auto"sv},
                                        std::pair{DeviceChoice::Gpu, "gpu"sv},
                                        std::pair{DeviceChoice::Cpu, "cpu"sv}};
} // namespace

std::span<const std::pair<Backend, std::string_view>> backendNames() {
    return kBackendNames;
}

std::span<const std::pair<DeviceChoice, std::string_view>> deviceChoiceNames() {
    return kDeviceChoiceNames;
}

const char* backendName(Backend backend) {
    return kBackendNames[std::size_t(backend)].second.data(); // the literals are terminated
}

#if LF_TOOLS_GPU_BACKEND
struct RendererBackend::GpuState {
    explicit GpuState(const gpu::ContextOptions& options) : context(options) {}
    gpu::Context context;
};

#else
struct RendererBackend::GpuState {};
#endif

RendererBackend::RendererBackend(Backend backend, DeviceChoice device) : backend_(backend) {
    if (backend == Backend::Cpu) {
        deviceName_ = "CPU reference (" + std::to_string(std::max(1u, std::thread::hardware_concurrency())) +
                      " threads)";
        return;
    }
#if LF_TOOLS_GPU_BACKEND
    gpu::ContextOptions options;
    options.device = device;
    gpu_ = std::make_unique<GpuState>(options);
    deviceName_ = gpu_->context.deviceName();
    cpuDevice_ = gpu_->context.isCpuDevice();
#else
    fail(Errc::Unsupported, "this build of lightfield has no GPU renderer (device '",
         kDeviceChoiceNames[std::size_t(device)].second, "' requested); use --backend cpu");
#endif
}

RendererBackend::~RendererBackend() = default;

std::unique_ptr<Renderer> RendererBackend::create(const LightField& lightField) {
#if LF_TOOLS_GPU_BACKEND
    if (gpu_) {
        return std::make_unique<GpuRenderer>(gpu_->context, lightField);
    }
#endif
    return std::make_unique<CpuRenderer>(lightField);
}

} // namespace lf::tools
