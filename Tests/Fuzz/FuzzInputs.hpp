#pragma once
// What the .lfa fuzz target feeds the reader and the decoder, shared with the seed generator so the seeds
// are inputs of the same shape. The first byte picks the mode:
//   even: the rest is a whole .lfa file (header, metadata, index, packets, focus maps);
//   odd:  the second byte picks a real stream cooked at start-up (bit 7: HEVC, else VP9) and one of its
//         packets (the low bits); the rest replaces that packet's bytes, so the decoder front end gets
//         mutated packets of a stream it otherwise accepts.
// The fuzz build accepts every checksum (FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION), so in file mode too
// the mutations reach the metadata and index checks and the decoder.
#include "Asset/Lfa/LfaFormat.hpp"
#include "Codec/Encoder.hpp"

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

} // namespace lf::fuzz
