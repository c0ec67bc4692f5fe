#pragma once
// The sample host's frame loop: evaluate the animation, rasterise the opaque scene, let the light field
// pass draw after it, read the frame back, write stills and the MP4, time every stage.
#include "CameraPath.hpp"
#include "Gpu/Context.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lf::host {

struct HostSettings {
    std::filesystem::path scene;
    std::filesystem::path out;
    int width = 320;
    int height = 180;
    int frames = 48;
    int fps = 24;
    std::optional<std::string> cameraNode; // default: the first camera node
    std::optional<int> animation;          // default: the first animation that moves the camera, else 0
    std::optional<std::filesystem::path> cameraPath;
    std::vector<int> stills;                    // frame indices written as PNG
    bool allFrames = false;                     // every frame as PNG
    std::optional<std::filesystem::path> video; // default OUT/<scene stem>.mp4; empty path: no video
    bool noVideo = false;
    std::string videoCodec = "auto";
    bool lightFields = true;
    std::optional<std::filesystem::path> timingsJson;
    gpu::ContextOptions device; // LF_DEVICE / LF_VALIDATION apply

    // A multi-view display's quilt per frame instead of one view (docs/scene-host.md "Quilts"): a device
    // preset (its quilt size, layout, aspect and cone) or CxR tiles of --size.
    std::optional<std::string> quilt;
    std::optional<float>
        quiltFocus; // the zero-parallax plane's distance, metres (default: nearest light field)
    std::optional<double> quiltCone; // degrees (default: the preset's, else 40)
    bool quiltCheck = false;         // draw every camera alone too and compare its tile (PSNR)
    std::optional<std::filesystem::path> lenticular; // a calibration: the stills are also interleaved
};

// What a quilt run measured (medians over the frames).
struct QuiltSummary {
    std::string layout; // "5x9 = 45 views of 819 x 455 px (preset 16)"
    int views = 0;
    double lightFieldMsPerView = 0; // the one N-camera execute's GPU time / N
    double aloneMsPerView = 0; // with quiltCheck: the centre camera's execute alone in a tile-sized target
    double minPsnr = 0;        // with quiltCheck: the worst tile against its camera drawn alone
    int worstTile = -1;
    float focusDistance = 0; // the zero-parallax plane of the first frame, metres
    // Device memory after the last frame, bytes: the quilt node's assets (shared by its cameras) and its
    // focus maps (one set per camera), and, with quiltCheck, the alone node's focus maps (one camera).
    std::uint64_t assetBytes = 0;
    std::uint64_t focusMapBytes = 0;
    std::uint64_t aloneFocusMapBytes = 0;
    std::uint64_t targetBytes = 0; // the host's quilt colour and depth targets (one tile's share each view)
};

struct HostResult {
    int frames = 0;
    std::filesystem::path video;
    std::string videoCodec;
    std::vector<std::filesystem::path> stills;
    std::string timingTable;
    std::string deviceName;
    std::string lightFields;              // what the light field pass drew
    std::uint32_t validationMessages = 0; // errors + warnings, when validation was on
    std::optional<QuiltSummary> quilt;
    std::vector<std::filesystem::path> panels; // with lenticular: the interleaved stills
};

HostResult runHost(const HostSettings& settings);

} // namespace lf::host
