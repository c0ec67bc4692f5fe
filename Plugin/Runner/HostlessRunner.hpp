#pragma once
// The built-in host for the CLI, the samples and the tests (DESIGN §3): its own Vulkan device, colour and
// depth targets, command buffer and transitions, driving the same LightFieldNode an engine would (the node
// adopts the runner's device through gpu::HostVulkan exactly as it adopts an engine's).
#include "Core/Image.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/RenderPass.hpp"
#include "Gpu/TimestampQueries.hpp"
#include "Node/LightFieldNode.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <span>

namespace lf::node {

struct RunnerOptions {
    gpu::ContextOptions context;
    std::uint32_t width = 128;
    std::uint32_t height = 128;
    VkFormat colourFormat = VK_FORMAT_R8G8B8A8_UNORM; // R8G8B8A8_UNORM or R32G32B32A32_SFLOAT
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    DepthConvention depth = DepthConvention::Standard;
    glm::vec4 clearColour{0.0f, 0.0f, 0.0f, 1.0f};
};

// An opaque host object: a screen rectangle at a fixed depth-buffer value, drawn before the node (what a
// host's own geometry leaves in its targets).
struct Occluder {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;
    float depth = 0.5f; // depth-buffer value
    glm::vec4 colour{1.0f, 0.0f, 1.0f, 1.0f};
};

// One camera of a frame and where it lands in the runner's targets (zero size: the whole target).
struct RunnerView {
    Camera camera;
    VkRect2D viewport{{0, 0}, {0, 0}};
};

struct RunnerFrame {
    ImageF colour;       // RGBA
    ImageF depth;        // 1 channel, depth-buffer values
    double nodeMs = 0.0; // GPU time of the node's commands (timestamps), 0 where unsupported
};

class HostlessRunner {
public:
    explicit HostlessRunner(const RunnerOptions& options);
    ~HostlessRunner();

    gpu::Context& context() { return context_; }
    // The runner's device as a host hands it to a node.
    gpu::HostVulkan hostVulkan() const;
    // What the node must be compiled for to draw into the runner's targets.
    CompileDesc compileDesc() const;
    const RunnerOptions& options() const { return options_; }
    std::uint64_t frame() const { return frame_; }

    // Clears the targets, draws the occluders, records node.execute for the cameras, submits, waits and reads
    // both targets back. `cameraCut` is passed to the node (ExecuteContext::cameraCut).
    RunnerFrame render(LightFieldNode& node, std::span<const RunnerView> views,
                       std::span<const Occluder> occluders = {}, bool cameraCut = false);

private:
    // Clears, draws the occluders and records node.execute into one submission, and waits for it.
    void record(LightFieldNode& node, std::span<const ViewTarget> targets,
                std::span<const Occluder> occluders, std::uint64_t frame, bool cameraCut);

    RunnerOptions options_;
    gpu::Context context_;
    gpu::Image colour_;
    gpu::Image depth_;
    gpu::RenderPass occluderPass_;
    gpu::Framebuffer occluderFramebuffer_;
    gpu::TimestampQueries timestamps_;
    std::uint64_t frame_ = 0;
};

// Reads a D32_SFLOAT (depth aspect) image back as one float channel (hostless).
ImageF readbackDepth(gpu::Context& context, gpu::Image& depth);

} // namespace lf::node
