#include "Tools/LfaInfo.hpp"

#include "Asset/Lfa/LfaReader.hpp"
#include "Codec/CodecNames.hpp"
#include "Codec/ViewCache.hpp"
#include "Cook/CookQuality.hpp"
#include "Core/Error.hpp"
#include "Tools/GridReport.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lf::tools {

namespace {

double mib(std::uint64_t bytes) {
    return double(bytes) / (1024.0 * 1024.0);
}

// Packet bytes per view laid out as the grid, plus the smallest, largest and mean P-frame.
void printPacketTable(const lfa::Reader& reader) {
    const GridMetadata& g = reader.metadata().grid;
    std::vector<std::uint32_t> sizes(std::size_t(g.viewCount()), 0);
    std::uint64_t predictedBytes = 0;
    int predicted = 0;
    for (const lfa::PacketEntry& e : reader.entries()) {
        sizes[e.info.view] = e.size;
        if (e.info.type == codec::FrameType::Predicted) {
            predictedBytes += e.size;
            ++predicted;
        }
    }
    std::printf("packet bytes per view (rows top to bottom, * = intra):\n");
    for (int row = 0; row < g.rows; ++row) {
        std::printf("  ");
        for (int column = 0; column < g.columns; ++column) {
            const std::uint32_t view = std::uint32_t(row * g.columns + column);
            const bool intra =
                std::any_of(reader.entries().begin(), reader.entries().end(), [&](const auto& e) {
                    return e.info.view == view && e.info.type == codec::FrameType::Intra;
                });
            std::printf(" %8u%s", sizes[view], intra ? "*" : " ");
        }
        std::printf("\n");
    }
    if (predicted > 0) {
        std::printf("P packets    %d, mean %.0f bytes\n", predicted, double(predictedBytes) / predicted);
    }
}

// The view-disparity section (1.2): its maps, codes and bytes, and what the node's .lfa source holds once it
// has decoded them at load.
void printViewDisparity(const lfa::Reader& reader, std::uint64_t packetBytes) {
    if (!reader.hasViewDisparity()) {
        std::printf("view depth   none\n");
        return;
    }
    const lfa::CodedMaps& maps = reader.viewDisparity();
    std::uint64_t bytes = maps.stream.codecPrivate.size();
    for (const codec::EncodedPacket& packet : maps.packets) {
        bytes += packet.info.size;
    }
    const std::string coding =
        maps.lossless ? std::string("lossless") : concat(codec::codecName(maps.stream.codec), " single-I");
    std::printf(
        "view depth   %zu views' disparity, %d x %d (1/%d), %d-bit codes over %g..%g px, %s: %llu bytes "
        "(%.0f%% of the views' packets); decoded at load: %.1f MiB of float32 maps\n",
        maps.packets.size(), maps.stream.width, maps.stream.height, maps.divisor, maps.stream.bitDepth,
        double(maps.codeMin), double(maps.codeMax), coding.c_str(), (unsigned long long)bytes,
        100.0 * double(bytes) / double(std::max<std::uint64_t>(packetBytes, 1)),
        mib(std::uint64_t(maps.packets.size()) * std::uint64_t(maps.stream.width) *
            std::uint64_t(maps.stream.height) * 4u));
}

} // namespace

void printLfaInfo(const std::string& path, double cacheMiB) {
    const lfa::Reader reader = lfa::Reader::open(path);
    const lfa::Metadata& m = reader.metadata();
    const GridMetadata& g = m.grid;
    const codec::StreamDescription& s = m.stream;
    std::printf("asset        %s (.lfa %u.%u, %llu bytes)\n", path.c_str(), reader.majorVersion(),
                reader.minorVersion(), (unsigned long long)reader.fileSize());
    std::printf("grid         %d x %d views (%d), %u time frame(s)\n", g.columns, g.rows, g.viewCount(),
                m.timeFrames);
    printCameraMetadata(g);
    std::printf("codec        %s, %s, %s %d-bit, %s %s range, reference view %u (%u,%u)\n",
                codec::codecName(s.codec), codec::schemeLabel(s.scheme, int(s.gopLength)).c_str(),
                codec::chromaName(s.chroma), s.bitDepth, codec::matrixName(s.matrix),
                codec::rangeName(s.range), s.referenceView, s.referenceView % std::uint32_t(g.columns),
                s.referenceView / std::uint32_t(g.columns));
    std::printf("cooker       %s: %s\n", m.cookerVersion.c_str(), m.cookerParameters.c_str());
    std::printf("quality      %s\n", cook::expectedLossText(s, m.cookerParameters).c_str());
    std::uint64_t packetBytes = 0;
    for (const lfa::PacketEntry& e : reader.entries()) {
        packetBytes += e.size;
    }
    std::printf("packets      %u, %llu bytes (%.2f MiB)\n", reader.packetCount(),
                (unsigned long long)packetBytes, mib(packetBytes));
    if (reader.hasCodedFocusMaps()) {
        const lfa::CodedFocusMaps& maps = reader.codedFocusMaps();
        std::uint64_t mapBytes = maps.stream.codecPrivate.size();
        for (std::uint32_t i = 0; i < maps.packets.size(); ++i) {
            mapBytes += maps.packets[i].info.size;
        }
        std::printf(
            "focus maps   %d cells of %d x %d, 8-bit codes over %g..%g px, %s single-I from cell %u: %llu "
            "bytes (%.0f%% of the views' packets)\n",
            (g.columns - 1) * (g.rows - 1), reader.focusMapWidth(), reader.focusMapHeight(),
            double(maps.codeMin), double(maps.codeMax), codec::codecName(maps.stream.codec),
            maps.stream.referenceView, (unsigned long long)mapBytes,
            100.0 * double(mapBytes) / double(std::max<std::uint64_t>(packetBytes, 1)));
    } else if (reader.hasFocusMaps()) {
        std::printf("focus maps   %d cells of %d x %d float32\n", (g.columns - 1) * (g.rows - 1),
                    reader.focusMapWidth(), reader.focusMapHeight());
    } else {
        std::printf("focus maps   none\n");
    }
    printViewDisparity(reader, packetBytes);
    printPacketTable(reader);
    const auto budget = std::size_t(cacheMiB * 1024.0 * 1024.0);
    const codec::PlaybackMemory memory = codec::playbackMemory(s, std::uint32_t(g.viewCount()), budget);
    std::printf(
        "playback     %.1f MiB = reference %.1f + 5 views in flight %.1f + cache budget %.1f MiB; every "
        "view decoded: %.1f MiB (YUV)\n",
        mib(memory.total()), mib(memory.referenceBytes), mib(memory.inFlightBytes), mib(memory.cacheBudget),
        mib(memory.allDecodedBytes));
}

void printPartialInfo(const std::string& path) {
    const lfa::Reader reader = lfa::Reader::openPartial(path);
    const lfa::ShardInfo& shard = reader.shard();
    const lfa::Metadata& m = reader.metadata();
    const GridMetadata& g = m.grid;
    std::printf(
        "partial cook %s (.lfa %u.%u, %llu bytes): shard %u of %u, merge with 'lightfield cook --merge'\n",
        path.c_str(), reader.majorVersion(), reader.minorVersion(), (unsigned long long)reader.fileSize(),
        shard.index, shard.count);
    std::printf("grid         %d x %d views (%d), reference view %u\n", g.columns, g.rows, g.viewCount(),
                m.stream.referenceView);
    if (shard.views.empty()) {
        std::printf("views        none besides the reference\n");
    } else {
        std::printf("views        %zu besides the reference: %u .. %u\n", shard.views.size(),
                    shard.views.front().view, shard.views.back().view);
    }
    std::printf("focus maps   %zu cells%s\n", shard.cells.size(),
                reader.hasCodedFocusMaps() ? "" : " (none stored)");
    std::printf("view depth   %s\n",
                reader.hasViewDisparity()
                    ? concat(reader.viewDisparity().packets.size(), " views' maps").c_str()
                    : "none");
    std::printf("cooker       %s: %s\n", m.cookerVersion.c_str(), m.cookerParameters.c_str());
    std::printf("inputs       reference %016llx", (unsigned long long)shard.referenceHash);
    for (std::size_t i = 0; i < shard.views.size() && i < 3; ++i) {
        std::printf(", view %u %016llx", shard.views[i].view, (unsigned long long)shard.views[i].hash);
    }
    std::printf("%s (FNV-1a 64 of each view's pixels)\n", shard.views.size() > 3 ? ", ..." : "");
}

} // namespace lf::tools
