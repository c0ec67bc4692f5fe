#pragma once
// One FFmpeg decoder (FFmpeg's own vp9 / hevc) that turns one packet into one picture immediately (no
// frame threads, no reordering), optionally with a hardware device. Private to Source/Codec;
// ViewDecoder decides which packets to send.
#include "Codec/CodecTypes.hpp"
#include "Codec/ViewDecoder.hpp"

#include <memory>
#include <span>

namespace lf::codec {

class DecoderSession {
public:
    // `extradata`: the HEVC parameter sets (possibly patched); empty for VP9.
    DecoderSession(const StreamDescription& description, std::span<const uint8_t> extradata,
                   const DecoderOptions& options);
    ~DecoderSession();
    DecoderSession(const DecoderSession&) = delete;
    DecoderSession& operator=(const DecoderSession&) = delete;

    // Decodes a packet holding one picture. Throws lf::Error for corrupt data or a picture that does not
    // match the description (size, chroma format, bit depth).
    YuvFrame decode(std::span<const uint8_t> packet);

    bool usingHardware() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace lf::codec
