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
};

HostResult runHost(const HostSettings& settings);

} // namespace lf::host
