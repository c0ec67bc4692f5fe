#pragma once
// Frames to an MP4 file through FFmpeg's libavformat/libavcodec: H.264 (libx264) when this FFmpeg has it,
// MPEG-4 part 2 otherwise (both ship with Debian 12's libavcodec59). The file is written beside the target
// and renamed when finish() succeeds, so a failed run leaves no half video. Shared by the scene host's videos
// and `lightfield quilt`'s animated quilts (lf_video_file, not part of the installed package).
#include "Core/Image.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace lf::codec {

class VideoFileWriter {
public:
    // Width and height must be even (4:2:0 chroma). `codec`: "auto" (H.264 when there, else MPEG-4), "h264"
    // or "mpeg4".
    VideoFileWriter(const std::filesystem::path& file, int width, int height, int fps,
                    const std::string& codec = "auto");
    ~VideoFileWriter();
    VideoFileWriter(const VideoFileWriter&) = delete;
    VideoFileWriter& operator=(const VideoFileWriter&) = delete;

    void add(const ImageRGBA8& frame);
    void finish();
    const std::string& codecName() const;
    int frameCount() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace lf::codec
