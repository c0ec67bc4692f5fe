#pragma once
// Random-access decoding of any view of an encoded stream (DESIGN §4). Packets arrive through a
// fetch callback so the .lfa reader can hand over verified bytes only; the decoder decodes the
// packets a view depends on (for SingleI: the reference once, then one packet per view).
#include "Codec/CodecTypes.hpp"

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace lf::codec {

// Returns the bytes of packet `index` (decode order). Throws lf::Error when they cannot be read.
using PacketFetcher = std::function<std::vector<uint8_t>(uint32_t index)>;

// One line of news from the decoder (e.g. "hardware decoding unavailable, using software").
using DecoderLog = std::function<void(const std::string& message)>;

struct DecoderOptions {
    bool hardware = false; // FFmpeg hardware decoding where offered; falls back to software
    int threads = 1;       // FFmpeg slice threads (frame threads would delay every picture)
    DecoderLog log;        // empty: lines go to stderr
};

class ViewDecoder {
public:
    ViewDecoder(const StreamDescription& description, std::span<const PacketInfo> packets,
                PacketFetcher fetch, const DecoderOptions& options = {});
    ~ViewDecoder();
    ViewDecoder(const ViewDecoder&) = delete;
    ViewDecoder& operator=(const ViewDecoder&) = delete;

    // Decodes view `view` (grid view order). Throws lf::Error on corrupt data.
    YuvFrame decode(uint32_t view);

    bool usingHardware() const;

    // The decoded reference of a single-I stream while it is kept (0 before the first decode and for
    // other schemes): what playback holds besides the views in flight and the cache.
    size_t referenceBytes() const;
    // Packets sent to FFmpeg so far (the reference counted once): how much random access costs.
    uint64_t packetsDecoded() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace lf::codec
