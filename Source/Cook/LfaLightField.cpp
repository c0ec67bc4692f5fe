#include "Cook/LfaLightField.hpp"

#include "Codec/YuvConversion.hpp"
#include "Core/Error.hpp"

namespace lf::cook {

LfaViews::LfaViews(lfa::Reader reader, const codec::DecoderOptions& options)
    : reader_(std::move(reader)), packets_(reader_.packetInfos()),
      decoder_(reader_.metadata().stream, packets_, reader_.fetcher(), options) {}

std::uint32_t LfaViews::viewIndex(int column, int row) const {
    const GridMetadata& g = grid();
    if (column < 0 || row < 0 || column >= g.columns || row >= g.rows) {
        fail(Errc::InvalidArgument, reader_.name(), ": view ", column, ",", row, " is outside the ",
             g.columns, " x ", g.rows, " grid (columns 0..", g.columns - 1, ", rows 0..", g.rows - 1, ")");
    }
    return std::uint32_t(row * g.columns + column);
}

codec::YuvFrame LfaViews::decodeYuv(int column, int row) {
    return decoder_.decode(viewIndex(column, row));
}

ImageRGBA8 LfaViews::decodeRgba(int column, int row) {
    const codec::StreamDescription& stream = reader_.metadata().stream;
    ImageRGBA8 view = codec::yuvToRgb(decodeYuv(column, row), stream.matrix, stream.range);
    if (view.width != grid().width || view.height != grid().height) {
        fail(Errc::BadAsset, reader_.name(), ": view ", column, ",", row, " decoded to ", view.width, " x ",
             view.height, " px, the metadata says ", grid().width, " x ", grid().height);
    }
    return view;
}

ImageF LfaViews::focusMap(int cellColumn, int cellRow) {
    if (!reader_.hasCodedFocusMaps()) {
        return reader_.focusMap(cellColumn, cellRow); // float32 maps, or the reader's error
    }
    const GridMetadata& g = grid();
    if (cellColumn < 0 || cellRow < 0 || cellColumn >= g.columns - 1 || cellRow >= g.rows - 1) {
        fail(Errc::InvalidArgument, reader_.name(), ": focus-map cell ", cellColumn, ",", cellRow,
             " is outside the ", g.columns - 1, " x ", g.rows - 1, " cells");
    }
    const lfa::CodedFocusMaps& maps = reader_.codedFocusMaps();
    if (!mapDecoder_) {
        for (const codec::EncodedPacket& packet : maps.packets) {
            mapPackets_.push_back(packet.info);
        }
        mapDecoder_ =
            std::make_unique<codec::ViewDecoder>(maps.stream, mapPackets_, reader_.codedMapFetcher());
    }
    const auto cell = std::uint32_t(cellRow * (g.columns - 1) + cellColumn);
    return lfa::dequantiseMap(mapDecoder_->decode(cell), maps,
                              concat(reader_.name(), ": focus map of cell ", cellColumn, ",", cellRow));
}

lfa::FocusMaps decodeFocusMaps(const lfa::Reader& reader) {
    LfaViews views(reader);
    lfa::FocusMaps maps;
    maps.width = reader.focusMapWidth();
    maps.height = reader.focusMapHeight();
    for (int row = 0; row + 1 < views.grid().rows; ++row) {
        for (int column = 0; column + 1 < views.grid().columns; ++column) {
            maps.maps.push_back(views.focusMap(column, row));
        }
    }
    return maps;
}

LightField decodeLightField(const lfa::Reader& reader, const ProgressCallback& progress) {
    LfaViews views(reader);
    LightField lightField;
    lightField.grid = views.grid();
    const int count = lightField.grid.viewCount();
    reportProgress(progress, 0, count);
    for (int row = 0; row < lightField.grid.rows; ++row) {
        for (int column = 0; column < lightField.grid.columns; ++column) {
            lightField.views.push_back(views.decodeRgba(column, row));
            reportProgress(progress, int(lightField.views.size()), count);
        }
    }
    return lightField;
}

} // namespace lf::cook
