#pragma once
// The tool's choice of renderer: the Vulkan GpuRenderer (default) or the CPU reference. Holds the
// Vulkan context for as long as renderers made from it live, so commands stay backend-agnostic.
#include "Gpu/DeviceSelection.hpp"
#include "Render/Renderer.hpp"

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>

namespace lf::tools {

enum class Backend { Gpu, Cpu };
// Which Vulkan device the GPU backend uses.
using DeviceChoice = gpu::DevicePreference;

// The spellings of the options (--backend gpu|cpu, --device auto|gpu|cpu), reports and messages.
std::span<const std::pair<Backend, std::string_view>> backendNames();
std::span<const std::pair<DeviceChoice, std::string_view>> deviceChoiceNames();
const char* backendName(Backend backend);

class RendererBackend {
public:
    // Creates the Vulkan context for Backend::Gpu; throws lf::Error when there is none (no driver, no
    // matching device, or a build without the GPU renderer).
    RendererBackend(Backend backend, DeviceChoice device);
    ~RendererBackend();
    RendererBackend(const RendererBackend&) = delete;
    RendererBackend& operator=(const RendererBackend&) = delete;

    // A renderer for `lightField`, which must outlive it. Renderers must not outlive this object.
    std::unique_ptr<Renderer> create(const LightField& lightField);

    Backend backend() const { return backend_; }
    // The Vulkan device's name, or "CPU reference (N threads)".
    const std::string& deviceName() const { return deviceName_; }
    // Whether the renders run on this machine's CPU: the CPU reference, or a CPU Vulkan device (lavapipe).
    bool isCpuDevice() const { return cpuDevice_; }

private:
    struct GpuState;
    Backend backend_;
    std::string deviceName_;
    bool cpuDevice_ = true;
    std::unique_ptr<GpuState> gpu_;
};

} // namespace lf::tools
