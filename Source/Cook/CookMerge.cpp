#include "Cook/CookMerge.hpp"

#include "Asset/Lfa/LfaSections.hpp"
#include "Asset/Lfa/LfaWriter.hpp"
#include "Cook/CookShard.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"

#include <algorithm>
#include <map>

namespace lf::cook {

namespace {

std::string gridText(const GridMetadata& g) {
    return concat(g.columns, " x ", g.rows, " views of ", g.width, " x ", g.height);
}

// Why part `b`'s metadata differs from part `a`'s, most telling field first.
void requireSameMetadata(const lfa::Reader& a, const lfa::Reader& b) {
    const lfa::Metadata& x = a.metadata();
    const lfa::Metadata& y = b.metadata();
    if (x.grid.columns != y.grid.columns || x.grid.rows != y.grid.rows || x.grid.width != y.grid.width ||
        x.grid.height != y.grid.height) {
        fail(Errc::BadAsset, b.name(), ": its grid (", gridText(y.grid), ") differs from ", a.name(), "'s (",
             gridText(x.grid), "): the parts are of different light fields");
    }
    if (x.cookerParameters != y.cookerParameters) {
        fail(Errc::BadAsset, b.name(), ": cooked with other settings than ", a.name(), " (",
             y.cookerParameters, " against ", x.cookerParameters, ")");
    }
    if (x.stream.referenceView != y.stream.referenceView) {
        fail(Errc::BadAsset, b.name(), ": its reference view ", y.stream.referenceView, " differs from ",
             a.name(), "'s ", x.stream.referenceView);
    }
    if (x.cookerVersion != y.cookerVersion) {
        fail(Errc::BadAsset, b.name(), ": cooked by ", y.cookerVersion, ", ", a.name(), " by ",
             x.cookerVersion, " (a merge needs one cooker: its bytes may differ between versions)");
    }
    if (lfa::encodeMetadata(x) != lfa::encodeMetadata(y)) {
        fail(Errc::BadAsset, b.name(),
             ": its metadata (camera, focus range, colour or codec parameters) differs from ", a.name(),
             "'s: the parts are of different inputs");
    }
}

// One coded-map stream (the focus maps or the views' disparity) as every part must hold it: present in all or
// none, with the same code range, size, coding and reference map (its intra packet).
void requireSameMapStream(const lfa::Reader& a, const lfa::Reader& b, const char* what,
                          bool (lfa::Reader::*has)() const,
                          const lfa::CodedMaps& (lfa::Reader::*maps)() const,
                          std::vector<std::uint8_t> (lfa::Reader::*packet)(std::uint32_t) const) {
    if ((a.*has)() != (b.*has)()) {
        fail(Errc::BadAsset, b.name(), (b.*has)() ? " holds " : " holds no ", what, ", ", a.name(),
             (a.*has)() ? " does" : " does not");
    }
    if (!(a.*has)()) {
        return;
    }
    const lfa::CodedMaps& x = (a.*maps)();
    const lfa::CodedMaps& y = (b.*maps)();
    if (x.codeMin != y.codeMin || x.codeMax != y.codeMax || x.divisor != y.divisor ||
        x.stream.width != y.stream.width || x.stream.height != y.stream.height ||
        x.stream.bitDepth != y.stream.bitDepth || x.stream.referenceView != y.stream.referenceView ||
        x.stream.codecPrivate != y.stream.codecPrivate || (a.*packet)(0) != (b.*packet)(0)) {
        fail(Errc::BadAsset, b.name(), ": its ", what,
             " stream (range, size, coding or reference map) differs from ", a.name(), "'s");
    }
}

void requireSameReference(const lfa::Reader& a, const lfa::Reader& b) {
    if (a.shard().referenceHash != b.shard().referenceHash || a.packet(0) != b.packet(0)) {
        fail(Errc::BadAsset, b.name(), ": its reference view differs from ", a.name(),
             "'s (other input pixels, or another encoder): the parts are of different inputs");
    }
    requireSameMapStream(a, b, "focus maps", &lfa::Reader::hasCodedFocusMaps, &lfa::Reader::codedFocusMaps,
                         &lfa::Reader::codedMapPacket);
    requireSameMapStream(a, b, "view disparity", &lfa::Reader::hasViewDisparity, &lfa::Reader::viewDisparity,
                         &lfa::Reader::viewDisparityPacket);
}

// The packets after the reference's of one coded-map stream of `part`, appended to `into`; `fetch` reads one.
template <typename Fetch>
void appendMapPackets(const lfa::CodedMaps& maps, lfa::CodedMaps& into, const Fetch& fetch) {
    for (std::uint32_t i = 1; i < maps.packets.size(); ++i) {
        into.packets.push_back({maps.packets[i].info, fetch(i)});
    }
}

// The reference map first (the intra frame), the others by cell or view: the writer's layout.
void sortMapPackets(lfa::CodedMaps& maps) {
    std::sort(maps.packets.begin() + 1, maps.packets.end(),
              [](const codec::EncodedPacket& a, const codec::EncodedPacket& b) {
                  return a.info.view < b.info.view;
              });
}

// The views and cells a part holds must be its shard's share of this grid's split.
void requireOwnShare(const lfa::Reader& part) {
    const lfa::ShardInfo& shard = part.shard();
    const GridMetadata& grid = part.metadata().grid;
    const ShardWork work = shardWork(grid, part.metadata().stream.referenceView, part.hasCodedFocusMaps(),
                                     Shard{int(shard.index), int(shard.count)});
    std::vector<std::uint32_t> views;
    for (const lfa::ShardInfo::View& view : shard.views) {
        views.push_back(view.view);
    }
    if (views != work.views || shard.cells != work.cells) {
        fail(Errc::BadAsset, part.name(), ": holds ", views.size(), " views and ", shard.cells.size(),
             " cells that are not shard ", shard.index, " of ", shard.count, "'s share (", work.views.size(),
             " views, ", work.cells.size(), " cells) of the ", grid.columns, " x ", grid.rows, " grid");
    }
}

} // namespace

lfa::Contents mergeParts(std::span<const lfa::Reader> parts, const ProgressCallback& progress) {
    if (parts.empty()) {
        fail(Errc::InvalidArgument, "merge: no partial cook given");
    }
    const lfa::Reader& first = parts.front();
    const std::uint32_t count = first.shard().count;
    std::map<std::uint32_t, const lfa::Reader*> byIndex;
    for (const lfa::Reader& part : parts) {
        const lfa::ShardInfo& shard = part.shard();
        if (shard.count != count) {
            fail(Errc::InvalidArgument, part.name(), ": is shard ", shard.index, " of ", shard.count, ", ",
                 first.name(), " is shard ", first.shard().index, " of ", count,
                 ": the parts are of different splits");
        }
        const auto [where, added] = byIndex.emplace(shard.index, &part);
        if (!added) {
            fail(Errc::InvalidArgument, part.name(), ": is shard ", shard.index, " of ", count, " again (",
                 where->second->name(), " is that shard too)");
        }
        requireSameMetadata(first, part);
        requireSameReference(first, part);
        requireOwnShare(part);
    }
    for (std::uint32_t index = 1; index <= count; ++index) {
        if (byIndex.find(index) == byIndex.end()) {
            std::string given;
            for (const auto& [k, part] : byIndex) {
                given += concat(given.empty() ? "" : ", ", part->name(), " (", k, "/", count, ")");
            }
            fail(Errc::InvalidArgument, "merge: shard ", index, " of ", count, " is missing (given: ", given,
                 ")");
        }
    }

    lfa::Contents contents;
    contents.metadata = first.metadata();
    const auto total = int(contents.metadata.grid.viewCount());
    reportProgress(progress, 0, total);
    contents.packets.push_back({first.entries()[0].info, first.packet(0)});
    if (first.hasCodedFocusMaps()) {
        lfa::CodedFocusMaps maps = first.codedFocusMaps();
        maps.packets.resize(1);
        maps.packets[0].bytes = first.codedMapPacket(0);
        contents.codedMaps = std::move(maps);
    }
    if (first.hasViewDisparity()) {
        lfa::CodedMaps maps = first.viewDisparity();
        maps.packets.resize(1);
        maps.packets[0].bytes = first.viewDisparityPacket(0);
        contents.viewDisparity = std::move(maps);
    }
    // Shards hold ascending runs of views and cells, so shard order is view order and cell order.
    for (const auto& [index, part] : byIndex) {
        for (std::uint32_t i = 1; i < part->packetCount(); ++i) {
            contents.packets.push_back({part->entries()[i].info, part->packet(i)});
            reportProgress(progress, int(contents.packets.size()), total);
        }
        if (part->hasCodedFocusMaps()) {
            appendMapPackets(part->codedFocusMaps(), *contents.codedMaps,
                             [part](std::uint32_t i) { return part->codedMapPacket(i); });
        }
        if (part->hasViewDisparity()) {
            appendMapPackets(part->viewDisparity(), *contents.viewDisparity,
                             [part](std::uint32_t i) { return part->viewDisparityPacket(i); });
        }
    }
    // The shard holding the reference cell listed it among its cells but stored it once, as the intra frame;
    // view-disparity packets follow the views' shards, already ascending (sorting keeps them so).
    if (contents.codedMaps) {
        sortMapPackets(*contents.codedMaps);
    }
    if (contents.viewDisparity) {
        sortMapPackets(*contents.viewDisparity);
    }
    return contents;
}

MergeResult mergeFiles(std::span<const std::filesystem::path> paths, const std::filesystem::path& output,
                       const ProgressCallback& progress) {
    std::vector<lfa::Reader> parts;
    for (const std::filesystem::path& path : paths) {
        parts.push_back(lfa::Reader::openPartial(path));
    }
    const lfa::Contents contents = mergeParts(parts, progress);
    const std::vector<std::uint8_t> bytes = lfa::serialize(contents);
    writeFileAtomically(output, bytes);
    MergeResult result;
    result.fileBytes = bytes.size();
    result.parts = int(parts.size());
    result.views = int(contents.packets.size());
    result.cells = contents.codedMaps ? int(contents.codedMaps->packets.size()) : 0;
    return result;
}

} // namespace lf::cook
