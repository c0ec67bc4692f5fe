#include "Tools/RendererBackend.hpp"

#include "Core/Error.hpp"
#include "Render/CpuRenderer.hpp"

#include <algorithm>
#include <thread>

// LF_TOOLS_GPU_BACKEND is set by CMake once the GPU renderer exists (Source/Render/GpuRenderer.hpp and
// the lf_gpu library); until then the tool still builds and runs with --backend cpu.
#if LF_TOOLS_GPU_BACKEND
#include "Gpu/Context.hpp"
#include "Render/GpuRenderer.hpp"
#endif

namespace lf::tools {

const char* backendName(Backend backend) {
    return backend == Backend::Gpu ? "gpu" : "cpu";
}

const char* deviceChoiceName(DeviceChoice device) {
    switch (device) {
    case DeviceChoice::Auto:
        return "auto";
    case DeviceChoice::Gpu:
        return "gpu";
    case DeviceChoice::Cpu:
        return "cpu";
    }
    return "auto";
}

#if LF_TOOLS_GPU_BACKEND
struct RendererBackend::GpuState {
    explicit GpuState(const gpu::ContextOptions& options) : context(options) {}
    gpu::Context context;
};

namespace {
gpu::DevicePreference toPreference(DeviceChoice device) {
    switch (device) {
    case DeviceChoice::Gpu:
        return gpu::DevicePreference::Gpu;
    case DeviceChoice::Cpu:
        return gpu::DevicePreference::Cpu;
    case DeviceChoice::Auto:
        break;
    }
    return gpu::DevicePreference::Auto;
}
} // namespace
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
    options.device = toPreference(device);
    gpu_ = std::make_unique<GpuState>(options);
    deviceName_ = gpu_->context.deviceName();
#else
    fail(Errc::Unsupported, "this build of lightfield has no GPU renderer (device '",
         deviceChoiceName(device), "' requested); use --backend cpu");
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
