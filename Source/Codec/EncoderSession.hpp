#pragma once
// One FFmpeg encoder (libvpx-vp9 or libx265) configured the way every scheme needs it: constant
// quality, no B-frames, no look-ahead reordering, one thread (so the bytes are the same run to run).
// Private to Source/Codec; Encoder.cpp arranges the frames of each scheme (VP9 single-I uses LibvpxSession).
#include "Codec/CodecTypes.hpp"
#include "Codec/YuvConversion.hpp"

#include <memory>
#include <vector>

namespace lf::codec {

struct EncoderConfig {
    VideoCodec codec = VideoCodec::Vp9;
    int width = 0;
    int height = 0;
    YuvFormat format;
    int crf = 0;         // already resolved (never 0 = default here)
    int keyInterval = 1; // frames between automatic intra frames
};

enum class FrameRole {
    Intra,    // forced key frame (IDR for HEVC)
    Predicted // whatever the encoder chooses inside the key interval (P, no B)
};

struct EncoderOutput {
    std::vector<uint8_t> bytes;
    bool key = false;
};

class EncoderSession {
public:
    explicit EncoderSession(const EncoderConfig& config);
    ~EncoderSession();
    EncoderSession(const EncoderSession&) = delete;
    EncoderSession& operator=(const EncoderSession&) = delete;

    // Sends one frame; returns the packets the encoder gave back so far (maybe none).
    std::vector<EncoderOutput> encode(const YuvFrame& frame, FrameRole role);
    // Ends the stream and returns the remaining packets.
    std::vector<EncoderOutput> finish();
    // HEVC: the Annex B VPS/SPS/PPS (global headers); VP9: empty.
    std::vector<uint8_t> extradata() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Whether this FFmpeg build's encoder for `codec` accepts the chroma format and bit depth.
bool encoderSupports(VideoCodec codec, ChromaFormat chroma, int bitDepth);
// The FFmpeg encoder name: "libvpx-vp9" or "libx265".
const char* encoderName(VideoCodec codec);

} // namespace lf::codec
