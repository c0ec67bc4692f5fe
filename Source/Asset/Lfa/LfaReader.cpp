#include "Asset/Lfa/LfaReader.hpp"

#include "Asset/Lfa/LfaCompression.hpp"
#include "Asset/Lfa/LfaSections.hpp"
#include "Asset/Lfa/LfaSource.hpp"
#include "Core/Error.hpp"

#include <algorithm>
#include <fstream>

namespace lf::lfa {

struct Reader::State {
    std::unique_ptr<ByteSource> source;
    std::string name;
    Header header;
    Metadata metadata;
    std::vector<PacketEntry> entries;
    std::optional<FocusMapTable> focusMaps;     // float32 (1.0)
    std::optional<CodedMapTable> codedMaps;     // 1.1
    std::optional<CodedMapTable> viewDisparity; // 1.2
    std::optional<ShardInfo> shard;             // a partial cook
};

namespace {

// Reads a block and checks its CRC before anything parses it.
std::vector<std::uint8_t> verifiedBlock(const ByteSource& source, const std::string& name, const char* what,
                                        std::uint64_t offset, std::uint32_t size, std::uint32_t crc) {
    std::vector<std::uint8_t> bytes = source.read(offset, size, what);
    if (!checksumMatches(bytes, crc)) {
        fail(Errc::BadAsset, name, ": ", what, " checksum mismatch (the ", what, " is corrupt)");
    }
    return bytes;
}

// The most a shard section can take (every view and cell of the largest grid), checked before reading it.
constexpr std::uint64_t kMaxShardSectionSize = 32 + 64 * 64 * 16 + 64 * 64 * 4;

std::shared_ptr<const Reader::State> parse(std::unique_ptr<ByteSource> source, std::string name,
                                           FileKind kind) {
    auto state = std::make_shared<Reader::State>();
    const std::uint64_t fileSize = source->size();
    const auto first =
        source->read(0, std::size_t(std::min<std::uint64_t>(fileSize, kMaxHeaderSize)), "header");
    state->header = decodeHeader(first, fileSize, name, kind);
    const Header& h = state->header;

    const auto metadata =
        verifiedBlock(*source, name, "metadata", h.metadataOffset, h.metadataSize, h.metadataCrc);
    state->metadata = decodeMetadata(metadata, h.minor, name);
    const GridMetadata& grid = state->metadata.grid;

    // A partial cook: which views and cells it holds, before the index is checked against them.
    std::vector<bool> partViews;
    if (h.shardSize != 0) {
        if (h.shardSize > kMaxShardSectionSize) {
            fail(Errc::BadAsset, name, ": shard section of ", h.shardSize,
                 " bytes is more than the limit of ", kMaxShardSectionSize);
        }
        const auto shard = source->read(h.shardOffset, std::size_t(h.shardSize), "shard section");
        state->shard = decodeShardSection(shard, grid, state->metadata.stream.referenceView, name);
        partViews.assign(std::size_t(grid.viewCount()), false);
        partViews[state->metadata.stream.referenceView] = true;
        for (const ShardInfo::View& view : state->shard->views) {
            partViews[view.view] = true;
        }
    }

    const auto compressed =
        verifiedBlock(*source, name, "index", h.indexOffset, h.indexCompressedSize, h.indexCrc);
    const auto index = inflate(compressed, h.indexUncompressedSize, name + ": index");
    state->entries = decodeIndex(index, h, state->metadata, name, state->shard ? &partViews : nullptr);

    if (h.focusMapsSize != 0) {
        if (state->shard) {
            fail(Errc::BadAsset, name, ": a partial cook holds coded focus maps only, not a float32 section");
        }
        const std::size_t tableSize = focusMapTableSize(grid);
        if (tableSize > h.focusMapsSize) {
            fail(Errc::BadAsset, name, ": focus-map section of ", h.focusMapsSize,
                 " bytes is too short for its table of ", tableSize, " bytes");
        }
        const auto table = source->read(h.focusMapsOffset, tableSize, "focus-map table");
        state->focusMaps = decodeFocusMapTable(table, h.focusMapsSize, grid, name);
    }
    if (h.codedMapsSize != 0) {
        if (state->focusMaps) {
            fail(Errc::BadAsset, name,
                 ": holds both a float32 and a coded focus-map section (a file has one kind)");
        }
        const auto table =
            source->read(h.codedMapsOffset,
                         std::size_t(std::min<std::uint64_t>(h.codedMapsSize, codedMapTableBound(grid))),
                         "coded focus-map table");
        state->codedMaps = decodeCodedMaps(table, h.codedMapsSize, grid,
                                           state->shard ? &state->shard->cells : nullptr, name);
    } else if (state->shard && !state->shard->cells.empty()) {
        fail(Errc::BadAsset, name, ": the shard section lists ", state->shard->cells.size(),
             " focus-map cells, the part holds no maps");
    }
    if (h.viewDisparitySize != 0) {
        // A partial holds the maps of the views its shard section lists (and the reference's), as its
        // packets.
        std::vector<std::uint32_t> shardViews;
        if (state->shard) {
            for (const ShardInfo::View& view : state->shard->views) {
                shardViews.push_back(view.view);
            }
        }
        const auto section = CodedMapSection::ViewDisparity;
        const auto table = source->read(
            h.viewDisparityOffset,
            std::size_t(std::min<std::uint64_t>(h.viewDisparitySize, codedMapTableBound(grid, section))),
            "view-disparity table");
        state->viewDisparity = decodeCodedMaps(table, h.viewDisparitySize, grid,
                                               state->shard ? &shardViews : nullptr, name, section);
    }
    state->source = std::move(source);
    state->name = std::move(name);
    return state;
}

std::vector<std::uint8_t> readPacket(const Reader::State& state, std::uint32_t index) {
    if (index >= state.entries.size()) {
        fail(Errc::InvalidArgument, state.name, ": packet ", index, " does not exist (the file has ",
             state.entries.size(), ")");
    }
    const PacketEntry& e = state.entries[index];
    const std::string what = concat("packet ", index, " (view ", e.info.view, ")");
    std::vector<std::uint8_t> bytes = state.source->read(state.header.packetsOffset + e.offset, e.size, what);
    if (!checksumMatches(bytes, e.crc32)) {
        fail(Errc::BadAsset, state.name, ": ", what,
             " checksum mismatch: the packet is corrupt and is not decoded");
    }
    return bytes;
}

// A packet of one of the coded-map sections (`table`, at `sectionOffset`), verified against its CRC.
std::vector<std::uint8_t> readMapPacket(const Reader::State& state, const std::optional<CodedMapTable>& table,
                                        std::uint64_t sectionOffset, const char* kind, const char* noun,
                                        std::uint32_t index) {
    if (!table || index >= table->entries.size()) {
        fail(Errc::InvalidArgument, state.name, ": ", kind, " packet ", index, " does not exist");
    }
    const CodedMapTable::Entry& e = table->entries[index];
    const std::string what =
        concat(kind, " packet ", index, " (", noun, " ", table->maps.packets[index].info.view, ")");
    std::vector<std::uint8_t> bytes = state.source->read(sectionOffset + e.offset, e.size, what);
    if (!checksumMatches(bytes, e.crc32)) {
        fail(Errc::BadAsset, state.name, ": ", what,
             " checksum mismatch: the map is corrupt and is not decoded");
    }
    return bytes;
}

std::vector<std::uint8_t> readCodedMapPacket(const Reader::State& state, std::uint32_t index) {
    return readMapPacket(state, state.codedMaps, state.header.codedMapsOffset, "focus-map", "cell", index);
}

std::vector<std::uint8_t> readViewDisparityPacket(const Reader::State& state, std::uint32_t index) {
    return readMapPacket(state, state.viewDisparity, state.header.viewDisparityOffset, "view-disparity",
                         "view", index);
}

} // namespace

Reader::Reader(std::shared_ptr<const State> state) : state_(std::move(state)) {}

Reader Reader::open(const std::filesystem::path& path) {
    return Reader(parse(openFileSource(path), path.string(), FileKind::Asset));
}

Reader Reader::fromBytes(std::vector<std::uint8_t> bytes, std::string name) {
    return Reader(parse(memorySource(std::move(bytes)), std::move(name), FileKind::Asset));
}

Reader Reader::openPartial(const std::filesystem::path& path) {
    return Reader(parse(openFileSource(path), path.string(), FileKind::Partial));
}

Reader Reader::partialFromBytes(std::vector<std::uint8_t> bytes, std::string name) {
    return Reader(parse(memorySource(std::move(bytes)), std::move(name), FileKind::Partial));
}

const Metadata& Reader::metadata() const {
    return state_->metadata;
}
std::uint16_t Reader::majorVersion() const {
    return state_->header.major;
}
std::uint16_t Reader::minorVersion() const {
    return state_->header.minor;
}
std::uint64_t Reader::fileSize() const {
    return state_->header.fileSize;
}
const std::string& Reader::name() const {
    return state_->name;
}
std::uint32_t Reader::packetCount() const {
    return std::uint32_t(state_->entries.size());
}
std::span<const PacketEntry> Reader::entries() const {
    return state_->entries;
}

std::vector<codec::PacketInfo> Reader::packetInfos() const {
    std::vector<codec::PacketInfo> infos;
    infos.reserve(state_->entries.size());
    for (const PacketEntry& e : state_->entries) {
        infos.push_back(e.info);
    }
    return infos;
}

std::vector<std::uint8_t> Reader::packet(std::uint32_t index) const {
    return readPacket(*state_, index);
}

codec::PacketFetcher Reader::fetcher() const {
    return [state = state_](std::uint32_t index) {
        return readPacket(*state, index);
    };
}

bool Reader::isPartial() const {
    return state_->shard.has_value();
}
const ShardInfo& Reader::shard() const {
    if (!state_->shard) {
        fail(Errc::InvalidArgument, state_->name, ": is an asset, not a partial cook");
    }
    return *state_->shard;
}

bool Reader::hasFocusMaps() const {
    return state_->focusMaps.has_value() || state_->codedMaps.has_value();
}
bool Reader::hasCodedFocusMaps() const {
    return state_->codedMaps.has_value();
}
int Reader::focusMapWidth() const {
    return state_->focusMaps   ? state_->focusMaps->width
           : state_->codedMaps ? state_->codedMaps->maps.stream.width
                               : 0;
}
int Reader::focusMapHeight() const {
    return state_->focusMaps   ? state_->focusMaps->height
           : state_->codedMaps ? state_->codedMaps->maps.stream.height
                               : 0;
}

const CodedFocusMaps& Reader::codedFocusMaps() const {
    if (!state_->codedMaps) {
        fail(Errc::InvalidArgument, state_->name, ": holds no coded focus maps");
    }
    return state_->codedMaps->maps;
}

std::int32_t Reader::codedMapPacketOfCell(std::uint32_t cell) const {
    const CodedMapTable& table = state_->codedMaps.value();
    return cell < table.packetOfItem.size() ? table.packetOfItem[cell] : -1;
}

bool Reader::hasViewDisparity() const {
    return state_->viewDisparity.has_value();
}

const CodedMaps& Reader::viewDisparity() const {
    if (!state_->viewDisparity) {
        fail(Errc::InvalidArgument, state_->name, ": holds no per-view disparity");
    }
    return state_->viewDisparity->maps;
}

std::vector<std::uint8_t> Reader::viewDisparityPacket(std::uint32_t index) const {
    return readViewDisparityPacket(*state_, index);
}

codec::PacketFetcher Reader::viewDisparityFetcher() const {
    return [state = state_](std::uint32_t index) {
        return readViewDisparityPacket(*state, index);
    };
}

std::vector<std::uint8_t> Reader::codedMapPacket(std::uint32_t index) const {
    return readCodedMapPacket(*state_, index);
}

codec::PacketFetcher Reader::codedMapFetcher() const {
    return [state = state_](std::uint32_t index) {
        return readCodedMapPacket(*state, index);
    };
}

ImageF Reader::focusMap(int cellColumn, int cellRow) const {
    if (state_->codedMaps) {
        fail(Errc::InvalidArgument, state_->name,
             ": its focus maps are coded as video: decode them with cook::LfaViews::focusMap");
    }
    if (!state_->focusMaps) {
        fail(Errc::InvalidArgument, state_->name,
             ": the asset holds no focus maps (cook it with --focus-maps)");
    }
    const FocusMapTable& table = *state_->focusMaps;
    if (cellColumn < 0 || cellRow < 0 || cellColumn >= table.cellColumns || cellRow >= table.cellRows) {
        fail(Errc::InvalidArgument, state_->name, ": focus-map cell ", cellColumn, ",", cellRow,
             " is outside the ", table.cellColumns, " x ", table.cellRows, " cells");
    }
    const FocusMapTable::Entry& e = table.entries[std::size_t(cellRow) * table.cellColumns + cellColumn];
    const std::string what = concat(state_->name, ": focus map of cell ", cellColumn, ",", cellRow);
    const auto bytes = state_->source->read(state_->header.focusMapsOffset + e.offset, e.size, what);
    if (!checksumMatches(bytes, e.crc32)) {
        fail(Errc::BadAsset, what, ": checksum mismatch (the map is corrupt)");
    }
    return decodeFocusMap(bytes, table, what);
}

namespace {

bool startsWith(const std::filesystem::path& path, const std::array<std::uint8_t, 8>& magic) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) {
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    std::array<char, 8> start{};
    in.read(start.data(), std::streamsize(start.size()));
    return in.gcount() == std::streamsize(start.size()) &&
           std::equal(magic.begin(), magic.end(), start.begin(),
                      [](std::uint8_t a, char b) { return a == std::uint8_t(b); });
}

} // namespace

bool looksLikeLfa(const std::filesystem::path& path) {
    return startsWith(path, kMagic);
}

bool looksLikePartial(const std::filesystem::path& path) {
    return startsWith(path, kPartialMagic);
}

} // namespace lf::lfa
