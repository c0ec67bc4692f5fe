#pragma once
// What `lightfield quilt` and `lightfield lenticular` share: the quilt layout from --preset or --layout, the
// quilt file name, a quilt image's layout read back from its name, and the interleave's device.
#include "CommandLine/Command.hpp"
#include "Display/DisplayPresets.hpp"
#include "Display/GpuInterleave.hpp"
#include "Display/QuiltLayout.hpp"
#include "Gpu/Context.hpp"
#include "Tools/RendererBackend.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>

namespace lf::tools {

// The quilt options as given: at most one of a preset and a custom layout.
struct LayoutOptions {
    std::optional<std::string> preset;
    std::optional<std::pair<int, int>> layout; // C x R
    int tileWidth = 0;                         // --tile W x H px; 0: not given
    int tileHeight = 0;
    std::optional<double> aspect;
};

// --preset, --layout CxR, --tile WxH, --aspect A.
void addLayoutOptions(cli::Command& command, LayoutOptions& options);
// --layout CxR and --aspect A: a quilt image's layout when its name does not carry it.
void addQuiltFileLayoutOptions(cli::Command& command, LayoutOptions& options);

struct LayoutChoice {
    display::QuiltLayout layout;
    double viewConeDegrees = 40.0;
    std::string preset; // empty for a custom layout
};

// The preset, or the custom layout with tiles of `tileWidth` x `tileHeight` unless --tile says otherwise.
LayoutChoice chooseLayout(const LayoutOptions& options, int tileWidth, int tileHeight);

// `out` with the layout's _qs{C}x{R}a{aspect} suffix before its extension (".png" when it has none); a name
// that already ends in the right suffix is kept, one with another layout's suffix is refused.
std::filesystem::path quiltOutputPath(const std::filesystem::path& out, const display::QuiltLayout& layout);

// The layout of a quilt image of width x height px: --layout and --aspect when given, else its file name's
// _qs suffix; UsageError when neither says.
display::QuiltLayout quiltLayoutOf(const std::filesystem::path& file, int width, int height,
                                   const LayoutOptions& options);

// The interleave on a Vulkan device of `device`'s choice, with its context; or the CPU reference.
class Interleaver {
public:
    // `reference`: the CPU reference, no Vulkan device. Otherwise lf::Error when there is no device.
    Interleaver(bool reference, DeviceChoice device);
    ~Interleaver();
    // Null for the CPU reference.
    display::GpuInterleave* gpu() { return pass_.get(); }
    // The panel image of `quilt`, and the time of the interleave alone (the GPU pass, or the CPU's).
    ImageRGBA8 interleave(const ImageRGBA8& quilt, const display::QuiltLayout& layout,
                          const display::Calibration& calibration, double& milliseconds);
    // "CPU reference" or the device's name.
    std::string description() const;

private:
    std::unique_ptr<gpu::Context> context_;
    std::unique_ptr<display::GpuInterleave> pass_;
};

} // namespace lf::tools
