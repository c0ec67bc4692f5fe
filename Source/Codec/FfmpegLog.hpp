#pragma once
// FFmpeg logs through one process-wide callback and level (av_log). A library must not change
// process-wide state behind its host's back, so the codec module leaves it alone; tools and tests that
// own the process call this to keep FFmpeg's banners ("libvpx-vp9 v1.12.0") off their output.
namespace lf::codec {

// FFmpeg prints errors only from now on.
void limitFfmpegLogToErrors();

} // namespace lf::codec
