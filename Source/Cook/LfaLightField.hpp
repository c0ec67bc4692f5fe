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

private:
    std::uint32_t viewIndex(int column, int row) const;
    lfa::Reader reader_;
    std::vector<codec::PacketInfo> packets_;
    codec::ViewDecoder decoder_;
};

// Every view decoded, in the DESIGN order; progress after each view.
LightField decodeLightField(const lfa::Reader& reader, const ProgressCallback& progress = {});

} // namespace lf::cook
