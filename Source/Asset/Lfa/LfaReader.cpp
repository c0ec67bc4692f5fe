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
    std::optional<FocusMapTable> focusMaps;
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

std::shared_ptr<const Reader::State> parse(std::unique_ptr<ByteSource> source, std::string name) {
    auto state = std::make_shared<Reader::State>();
    const std::uint64_t fileSize = source->size();
    const auto first =
        source->read(0, std::size_t(std::min<std::uint64_t>(fileSize, kMaxHeaderSize)), "header");
    state->header = decodeHeader(first, fileSize, name);
    const Header& h = state->header;

    const auto metadata =
        verifiedBlock(*source, name, "metadata", h.metadataOffset, h.metadataSize, h.metadataCrc);
    state->metadata = decodeMetadata(metadata, h.minor, name);

    const auto compressed =
        verifiedBlock(*source, name, "index", h.indexOffset, h.indexCompressedSize, h.indexCrc);
    const auto index = inflate(compressed, h.indexUncompressedSize, name + ": index");
    state->entries = decodeIndex(index, h, state->metadata, name);

    if (h.focusMapsSize != 0) {
        const GridMetadata& grid = state->metadata.grid;
        const std::size_t tableSize = focusMapTableSize(grid);
        if (tableSize > h.focusMapsSize) {
            fail(Errc::BadAsset, name, ": focus-map section of ", h.focusMapsSize,
                 " bytes is too short for its table of ", tableSize, " bytes");
        }
        const auto table = source->read(h.focusMapsOffset, tableSize, "focus-map table");
        state->focusMaps = decodeFocusMapTable(table, h.focusMapsSize, grid, name);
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

} // namespace

Reader::Reader(std::shared_ptr<const State> state) : state_(std::move(state)) {}

Reader Reader::open(const std::filesystem::path& path) {
    return Reader(parse(openFileSource(path), path.string()));
}

Reader Reader::fromBytes(std::vector<std::uint8_t> bytes, std::string name) {
    return Reader(parse(memorySource(std::move(bytes)), std::move(name)));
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

bool Reader::hasFocusMaps() const {
    return state_->focusMaps.has_value();
}
int Reader::focusMapWidth() const {
    return state_->focusMaps ? state_->focusMaps->width : 0;
}
int Reader::focusMapHeight() const {
    return state_->focusMaps ? state_->focusMaps->height : 0;
}

ImageF Reader::focusMap(int cellColumn, int cellRow) const {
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

bool looksLikeLfa(const std::filesystem::path& path) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) {
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    std::array<char, kMagic.size()> start{};
    in.read(start.data(), std::streamsize(start.size()));
    return in.gcount() == std::streamsize(start.size()) &&
           std::equal(kMagic.begin(), kMagic.end(), start.begin(),
                      [](std::uint8_t a, char b) { return a == std::uint8_t(b); });
}

} // namespace lf::lfa
