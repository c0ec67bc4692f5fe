#pragma once
// Playing an .lfa back on the CPU: any view decoded through the codec's ViewDecoder (packets fetched and
// CRC-checked by the reader) and converted to RGBA8, or the whole grid as a LightField for the tools
// that render or evaluate a cooked asset exactly like a folder.
#include "Asset/Lfa/LfaReader.hpp"
#include "Codec/ViewDecoder.hpp"
#include "Core/Grid.hpp"
#include "Core/Progress.hpp"

#include <memory>

namespace lf::cook {

// A reader and its decoder together. Decoding is not thread-safe (one ViewDecoder).
class LfaViews {
public:
    explicit LfaViews(lfa::Reader reader, const codec::DecoderOptions& options = {});
    const lfa::Reader& reader() const { return reader_; }
    const GridMetadata& grid() const { return reader_.metadata().grid; }
    codec::YuvFrame decodeYuv(int column, int row);
    ImageRGBA8 decodeRgba(int column, int row);
    // The stored focus map of cell (c, r), whichever kind the file holds (coded maps through their own
    // decoder, made on first use). lf::Error without maps or for a cell outside the grid.
    ImageF focusMap(int cellColumn, int cellRow);

private:
    std::uint32_t viewIndex(int column, int row) const;
    lfa::Reader reader_;
    std::vector<codec::PacketInfo> packets_;
    codec::ViewDecoder decoder_;
    std::vector<codec::PacketInfo> mapPackets_;
    std::unique_ptr<codec::ViewDecoder> mapDecoder_;
};

// Every cell's stored map, row-major; lf::Error when the file holds none.
lfa::FocusMaps decodeFocusMaps(const lfa::Reader& reader);

// Every view decoded, in the DESIGN order; progress after each view.
LightField decodeLightField(const lfa::Reader& reader, const ProgressCallback& progress = {});

} // namespace lf::cook
