#pragma once
// Every frame of a video file as RGBA8, through FFmpeg (libavformat/libavcodec/libswscale): what the
// tests use to check the MP4s that VideoFileWriter wrote (frame count, size, content). Small files only: all
// frames are held in memory. Throws lf::Error naming the file when it cannot be read.
#include "Core/Image.hpp"

#include <filesystem>
#include <vector>

namespace lf::codec {

std::vector<ImageRGBA8> readVideoFrames(const std::filesystem::path& file);

} // namespace lf::codec
