#pragma once
// Reading .lfa files (docs/asset-format.md), safe on untrusted input: opening reads and validates the
// header, metadata and index (every field, every size bounded, every offset inside the file, the
// checksums of each block); a packet's bytes are returned only after their CRC-32 matched. Packets and
// focus maps are read on demand (pread), so opening a large asset costs only its index.
//
// A Reader is cheap to copy (shared, immutable state) and safe to use from several threads.
#include "Asset/Lfa/LfaFormat.hpp"
#include "Codec/ViewDecoder.hpp"

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace lf::lfa {

class Reader {
public:
    // Throws lf::Error naming the file and the field for any problem.
    static Reader open(const std::filesystem::path& path);
    // The same from bytes in memory (tests, fuzzing); `name` prefixes the messages.
    static Reader fromBytes(std::vector<std::uint8_t> bytes, std::string name = "<memory>");
    // A partial cook (docs/asset-format.md, "Partial cooks"): the same validation, with the index and the
    // coded maps checked against its shard section. open() refuses partials and openPartial() assets, by
    // name.
    static Reader openPartial(const std::filesystem::path& path);
    static Reader partialFromBytes(std::vector<std::uint8_t> bytes, std::string name = "<memory>");
    bool isPartial() const;
    const ShardInfo& shard() const; // lf::Error for an asset

    const Metadata& metadata() const;
    std::uint16_t majorVersion() const;
    std::uint16_t minorVersion() const;
    std::uint64_t fileSize() const;
    const std::string& name() const;

    std::uint32_t packetCount() const;
    std::span<const PacketEntry> entries() const;
    // The index as the decoder wants it (decode order).
    std::vector<codec::PacketInfo> packetInfos() const;
    // Packet `index`'s bytes, verified against the index CRC; lf::Error on a mismatch or a read error.
    std::vector<std::uint8_t> packet(std::uint32_t index) const;
    // packet() as a ViewDecoder fetcher; it keeps the file open as long as it lives.
    codec::PacketFetcher fetcher() const;

    bool hasFocusMaps() const; // either kind
    int focusMapWidth() const; // 0 without focus maps
    int focusMapHeight() const;
    // Float32 maps (the 1.0 section): the focus map of grid cell (c, r), the novel view at (c + 0.5, r +
    // 0.5), verified like a packet. Coded maps are video: cook::LfaViews::focusMap decodes them.
    ImageF focusMap(int cellColumn, int cellRow) const;

    // Coded maps (1.1): the stream (packet infos in decode order, bytes empty), each packet verified like a
    // view's, and the packet that holds a cell's map (-1 where a partial holds none).
    bool hasCodedFocusMaps() const;
    const CodedFocusMaps& codedFocusMaps() const;
    std::vector<std::uint8_t> codedMapPacket(std::uint32_t index) const;
    codec::PacketFetcher codedMapFetcher() const;
    std::int32_t codedMapPacketOfCell(std::uint32_t cell) const;

    // Per-view disparity (1.2): the stream of the views' own disparity maps (packet infos in decode order,
    // the map's view in `view`, bytes empty), each packet verified like a view's. cook::decodeViewDisparity
    // decodes them.
    bool hasViewDisparity() const;
    const CodedMaps& viewDisparity() const; // lf::Error without
    std::vector<std::uint8_t> viewDisparityPacket(std::uint32_t index) const;
    codec::PacketFetcher viewDisparityFetcher() const;

    struct State; // the parsed file, shared by copies and fetchers (defined in LfaReader.cpp)

private:
    explicit Reader(std::shared_ptr<const State> state);
    std::shared_ptr<const State> state_;
};

// True when `path` starts with the .lfa magic (used by the tools to accept a file or a folder), or with a
// partial cook's.
bool looksLikeLfa(const std::filesystem::path& path);
bool looksLikePartial(const std::filesystem::path& path);

} // namespace lf::lfa
