// libFuzzer target for the .lfa reader and the decoder front end (docs/asset-format.md, "Reader
// guarantees"). Any lf::Error is an accepted outcome; a crash, a sanitizer report, a leak or a timeout
// is a finding. Modes: FuzzInputs.hpp.
#include "Asset/Lfa/LfaReader.hpp"
#include "Asset/Lfa/LfaWriter.hpp"
#include "Codec/ViewDecoder.hpp"
#include "Core/Error.hpp"
#include "FuzzInputs.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace {

using namespace lf;

// At most this many views decoded per input, so one input stays fast.
constexpr std::uint32_t kMaxDecodes = 4;

void decodeSome(const lfa::Reader& reader) {
    const std::vector<codec::PacketInfo> infos = reader.packetInfos();
    codec::ViewDecoder decoder(reader.metadata().stream, infos, reader.fetcher());
    const std::uint32_t views =
        std::min<std::uint32_t>(std::uint32_t(reader.metadata().grid.viewCount()), kMaxDecodes);
    for (std::uint32_t view = 0; view < views; ++view) {
        try {
            const codec::YuvFrame frame = decoder.decode(view);
            if (frame.width != reader.metadata().grid.width ||
                frame.height != reader.metadata().grid.height) {
                __builtin_trap(); // a decoder must not return a frame of another size than promised
            }
        } catch (const Error&) {
        }
    }
}

// Coded focus maps go through their own decoder (as cook::LfaViews::focusMap does it).
void decodeSomeMaps(const lfa::Reader& reader) {
    const lfa::CodedFocusMaps& maps = reader.codedFocusMaps();
    std::vector<codec::PacketInfo> infos;
    for (const codec::EncodedPacket& packet : maps.packets) {
        infos.push_back(packet.info);
    }
    codec::ViewDecoder decoder(maps.stream, infos, reader.codedMapFetcher());
    for (std::uint32_t i = 0; i < infos.size() && i < kMaxDecodes; ++i) {
        try {
            const ImageF map = lfa::dequantiseMap(decoder.decode(infos[i].view), maps, "map");
            if (map.width != maps.stream.width || map.height != maps.stream.height) {
                __builtin_trap();
            }
        } catch (const Error&) {
        }
    }
}

// View disparity: lossless maps decoded here (the Lfa module's own coding); video maps as focus maps are.
void decodeSomeViewDisparity(const lfa::Reader& reader) {
    const lfa::CodedMaps& maps = reader.viewDisparity();
    for (std::uint32_t i = 0; i < maps.packets.size() && i < kMaxDecodes; ++i) {
        try {
            const std::vector<std::uint8_t> packet = reader.viewDisparityPacket(i);
            if (!maps.lossless) {
                continue;
            }
            const ImageF map = lfa::decodeLosslessMap(packet, maps, "map");
            if (map.width != maps.stream.width || map.height != maps.stream.height) {
                __builtin_trap();
            }
        } catch (const Error&) {
        }
    }
}

void readEverything(const lfa::Reader& reader) {
    for (std::uint32_t i = 0; i < reader.packetCount(); ++i) {
        try {
            reader.packet(i);
        } catch (const Error&) {
        }
    }
    if (reader.hasCodedFocusMaps()) {
        try {
            decodeSomeMaps(reader);
        } catch (const Error&) {
        }
    } else if (reader.hasFocusMaps()) {
        const GridMetadata& grid = reader.metadata().grid;
        for (int r = 0; r + 1 < grid.rows && r < 2; ++r) {
            for (int c = 0; c + 1 < grid.columns && c < 2; ++c) {
                try {
                    reader.focusMap(c, r);
                } catch (const Error&) {
                }
            }
        }
    }
    if (reader.hasViewDisparity()) {
        decodeSomeViewDisparity(reader);
    }
    decodeSome(reader);
}

void fileMode(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint8_t> bytes(data, data + size);
    const bool partial = size >= lfa::kPartialMagic.size() &&
                         std::equal(lfa::kPartialMagic.begin(), lfa::kPartialMagic.end(), bytes.begin());
    const lfa::Reader reader = partial ? lfa::Reader::partialFromBytes(std::move(bytes), "fuzz.lfp")
                                       : lfa::Reader::fromBytes(std::move(bytes), "fuzz.lfa");
    readEverything(reader);
}

void packetMode(const std::uint8_t* data, std::size_t size) {
    static const lfa::Contents vp9 = fuzz::realContents(codec::VideoCodec::Vp9);
    static const lfa::Contents hevc = fuzz::realContents(codec::VideoCodec::Hevc);
    if (size < 1) {
        return;
    }
    lfa::Contents contents = (data[0] & 0x80) != 0 ? hevc : vp9;
    codec::EncodedPacket& packet = contents.packets[(data[0] & 0x7f) % contents.packets.size()];
    packet.bytes.assign(data + 1, data + size);
    packet.info.size = std::uint32_t(packet.bytes.size());
    if (packet.bytes.empty()) {
        return;
    }
    readEverything(lfa::Reader::fromBytes(lfa::serialize(contents), "fuzz.lfa"));
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) {
        return 0;
    }
    try {
        if (data[0] % 2 == lf::fuzz::kFileMode) {
            fileMode(data + 1, size - 1);
        } else {
            packetMode(data + 1, size - 1);
        }
    } catch (const lf::Error&) {
    }
    return 0;
}
