// The light field pass of a build without the render-graph node: it loads and validates every placed asset
// (so bad assets fail early with a clear error) but draws nothing, and says so.
#include "Core/Error.hpp"
#include "LightFieldPass.hpp"
#include "PlacedAssets.hpp"

namespace lf::host {
namespace {

class PlacementOnlyPass final : public LightFieldPass {
public:
    explicit PlacementOnlyPass(std::size_t count) : count_(count) {}
    void record(VkCommandBuffer, scene::RenderTarget&, const scene::Camera&, const std::vector<glm::mat4>&,
                const FrameInfo&) override {}
    std::size_t instanceCount() const override { return 0; }
    std::string description() const override {
        return std::to_string(count_) + " placements loaded, not drawn: this build has no render-graph node";
    }

private:
    std::size_t count_;
};

} // namespace

std::unique_ptr<LightFieldPass> createLightFieldPass(gpu::Context&, const scene::Scene& scene,
                                                     const PassOptions&) {
    for (const scene::LightFieldPlacement& placement : scene.lightFields)
        loadPlacedLightField(scene, placement);
    return std::make_unique<PlacementOnlyPass>(scene.lightFields.size());
}

} // namespace lf::host
