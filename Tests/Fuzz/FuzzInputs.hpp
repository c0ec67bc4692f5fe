#pragma once
// What the .lfa fuzz target feeds the reader and the decoder, shared with the seed generator so the seeds
// are inputs of the same shape. The first byte picks the mode:
//   even: the rest is a whole .lfa file (header, metadata, index, packets, focus maps) or partial cook;
//   odd:  the second byte picks a real stream cooked at start-up (bit 7: HEVC, else VP9) and one of its
//         packets (the low bits); the rest replaces that packet's bytes, so the decoder front end gets
//         mutated packets of a stream it otherwise accepts.
// The fuzz build accepts every checksum (FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION), so in file mode too
// the mutations reach the metadata and index checks and the decoder.
#include "Asset/Lfa/LfaFormat.hpp"
#include "Codec/Encoder.hpp"
#include "Codec/SingleIEncoder.hpp"

#include <cstdint>
#include <vector>

namespace lf::fuzz {

inline constexpr std::uint8_t kFileMode = 0;
inline constexpr std::uint8_t kPacketMode = 1;

// A small real stream: 3 x 2 views of 64 x 64 px (x265 needs at least one 64 px CTU) with a moving
// gradient, single-I.
inline lfa::Contents realContents(codec::VideoCodec videoCodec) {
    constexpr int columns = 3, rows = 2, width = 64, height = 64;
    std::vector<ImageRGBA8> views;
    for (int view = 0; view < columns * rows; ++view) {
        ImageRGBA8 image(width, height);
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                std::uint8_t* p = image.pixel(x, y);
                p[0] = std::uint8_t((x + view) * 4);
                p[1] = std::uint8_t(y * 4);
                p[2] = std::uint8_t(view * 40);
            }
        }
        views.push_back(image);
    }
    codec::EncodeSettings settings;
    settings.codec = videoCodec;
    codec::EncodedStream stream = codec::encodeViews(views, columns, rows, settings);
    lfa::Contents contents;
    GridMetadata& grid = contents.metadata.grid;
    grid.columns = columns;
    grid.rows = rows;
    grid.width = width;
    grid.height = height;
    contents.metadata.stream = stream.description;
    contents.packets = std::move(stream.packets);
    return contents;
}

// realContents with its two cells' focus maps coded as the cooker codes them (a grey VP9 single-I stream of
// 8-bit codes), so file mode reaches the coded-map decoder too.
inline lfa::Contents realContentsWithMaps() {
    lfa::Contents contents = realContents(codec::VideoCodec::Vp9);
    lfa::CodedFocusMaps maps;
    maps.codeMin = -1.0f;
    maps.codeMax = 2.0f;
    maps.stream.width = 16;
    maps.stream.height = 16;
    codec::EncodeSettings settings;
    settings.crf = 30;
    settings.range = codec::YuvRange::Full;
    std::vector<ImageF> cells;
    for (int cell = 0; cell < 2; ++cell) {
        ImageF map(16, 16, 1);
        for (std::size_t i = 0; i < map.data.size(); ++i) {
            map.data[i] = -1.0f + 3.0f * float((i + std::size_t(cell) * 5) % 16) / 16.0f;
        }
        cells.push_back(map);
    }
    codec::SingleIEncoder encoder(lfa::quantiseMap(cells[0], maps), 0, settings);
    maps.stream = encoder.description();
    maps.packets.push_back(encoder.referencePacket());
    maps.packets.push_back(encoder.encode(1, lfa::quantiseMap(cells[1], maps)));
    contents.codedMaps = std::move(maps);
    return contents;
}

// A partial cook of realContentsWithMaps: shard 2 of 2 (view 5 besides the reference 4, cell 1).
inline lfa::Contents realPartial() {
    lfa::Contents whole = realContentsWithMaps();
    lfa::Contents part;
    part.metadata = whole.metadata;
    const std::uint32_t reference = whole.metadata.stream.referenceView;
    lfa::ShardInfo shard;
    shard.index = 2;
    shard.count = 2;
    for (const codec::EncodedPacket& packet : whole.packets) {
        if (packet.info.view == reference || packet.info.view >= 4) {
            part.packets.push_back(packet);
            if (packet.info.view != reference) {
                shard.views.push_back({packet.info.view, packet.info.view * 977u});
            }
        }
    }
    shard.cells = {1};
    part.codedMaps = whole.codedMaps;
    part.shard = shard;
    return part;
}

} // namespace lf::fuzz
