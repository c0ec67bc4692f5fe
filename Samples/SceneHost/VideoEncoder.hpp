#pragma once
// Frames to an MP4 file through FFmpeg's libavformat/libavcodec: H.264 (libx264) when this FFmpeg has it,
// MPEG-4 part 2 otherwise (both ship with Debian 12's libavcodec59). The file is written beside the target
// and renamed when finish() succeeds, so a failed run leaves no half video.
#include "Core/Image.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace lf::host {

class VideoEncoder {
public:
    // Width and height must be even (4:2:0 chroma). `codec`: "auto", "h264" or "mpeg4".
    VideoEncoder(const std::filesystem::path& file, int width, int height, int fps,
                 const std::string& codec = "auto");
    ~VideoEncoder();
    VideoEncoder(const VideoEncoder&) = delete;
    VideoEncoder& operator=(const VideoEncoder&) = delete;

    void add(const ImageRGBA8& frame);
    void finish();
    const std::string& codecName() const;
    int frameCount() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace lf::host
