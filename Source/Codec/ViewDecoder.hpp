#pragma once
// Random-access decoding of any view of an encoded stream (DESIGN §4). Packets arrive through a
// fetch callback so the .lfa reader can hand over verified bytes only; the decoder decodes the
// packets a view depends on (for SingleI: the reference once, then one packet per view).
#include "Codec/CodecTypes.hpp"

#include <functional>
#include <memory>
#include <span>

namespace lf::codec {

// Returns the bytes of packet `index` (decode order). Throws lf::Error when they cannot be read.
using PacketFetcher = std::function<std::vector<uint8_t>(uint32_t index)>;

struct DecoderOptions {
    bool hardware = false; // FFmpeg hardware decoding where offered; falls back to software
    int threads = 1;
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

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace lf::codec
