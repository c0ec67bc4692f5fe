#include "Tools/BenchMaps.hpp"

#include "Asset/Lfa/LfaReader.hpp"
#include "Asset/Lfa/LfaSections.hpp"
#include "Asset/Lfa/LfaWriter.hpp"
#include "Cook/CellMaps.hpp"
#include "Cook/Cooker.hpp"
#include "Cook/LfaLightField.hpp"
#include "Core/Error.hpp"
#include "Core/Metrics.hpp"
#include "Render/CpuRenderer.hpp"
#include "Render/Evaluation.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>

namespace lf::tools {

namespace {

std::uint64_t codedBytes(const lfa::CodedFocusMaps& maps) {
    std::uint64_t bytes = maps.stream.codecPrivate.size();
    for (const codec::EncodedPacket& packet : maps.packets) {
        bytes += packet.bytes.size();
    }
    return bytes;
}

cook::CookSettings withMaps(int divisor) {
    cook::CookSettings settings; // the cook's defaults otherwise
    settings.focusMaps = true;
    settings.focusMapDivisor = divisor;
    return settings;
}

} // namespace

MapBenchRow benchFocusMaps(const std::string& dataset, const LoadOptions& load, int stride, int divisor) {
    const auto start = std::chrono::steady_clock::now();
    MapBenchRow row;
    row.dataset = dataset;
    row.divisor = divisor;
    const LightField full = loadLightField(dataset, load);

    // Bytes: the whole grid as the cooker writes it, and its maps as the 1.0 float32 section would hold them.
    const lfa::Contents cooked = cook::cookContents(full, withMaps(divisor));
    for (const codec::EncodedPacket& packet : cooked.packets) {
        row.viewPacketBytes += packet.bytes.size();
    }
    row.mapBytes = codedBytes(*cooked.codedMaps);
    row.cells = int(cooked.codedMaps->packets.size());
    row.mapWidth = cooked.codedMaps->stream.width;
    row.mapHeight = cooked.codedMaps->stream.height;
    const lfa::FocusMaps floats = cook::computeFocusMaps(full, divisor);
    const std::vector<std::uint8_t> float32 = lfa::encodeFocusMaps(floats, cooked.metadata.grid);
    row.float32Bytes = float32.size() - lfa::focusMapTableSize(cooked.metadata.grid);

    // Quality: the stride-k protocol in precomputed mode, the same uncompressed inputs, two kinds of maps.
    const LightField inputs = subGrid(full, stride);
    const lfa::FocusMaps stored = cook::decodeFocusMaps(
        lfa::Reader::fromBytes(lfa::serialize(cook::cookContents(inputs, withMaps(divisor)))));
    const lfa::FocusMaps reference = cook::computeFocusMaps(inputs, 1);
    CpuRenderer renderer(inputs);
    const ViewBlending blending = viewBlending(FocusSettings{}); // the default synthesis
    const int cellColumns = inputs.grid.columns - 1;
    for (std::size_t cell = 0; cell < stored.maps.size(); ++cell) {
        const int column = int(cell) % cellColumns;
        const int r = int(cell) / cellColumns;
        const NovelView at{float(column) + 0.5f, float(r) + 0.5f};
        const ImageF truth = toFloat(full.views.at(
            std::size_t((r * stride + stride / 2) * full.grid.columns + column * stride + stride / 2)));
        row.psnrFloatMaps += psnr(renderer.synthesise(at, reference.maps[cell], blending), truth);
        row.psnrStoredMaps += psnr(renderer.synthesise(at, stored.maps[cell], blending), truth);
        ++row.targets;
    }
    row.psnrFloatMaps /= row.targets;
    row.psnrStoredMaps /= row.targets;
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return row;
}

std::string mapBenchTable(const std::vector<MapBenchRow>& rows) {
    std::string out =
        "| dataset | maps | views' packets | stored maps | as float32 (1.0) | stride-k targets | "
        "PSNR, float maps 1/1 | PSNR, stored maps | difference |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const MapBenchRow& r : rows) {
        char line[512];
        std::snprintf(
            line, sizeof line,
            "| %s | %d of %d x %d (1/%d) | %llu B | %llu B (%.0f%%) | %llu B | %d | %.3f dB | %.3f dB | "
            "%+.3f dB |\n",
            r.dataset.c_str(), r.cells, r.mapWidth, r.mapHeight, r.divisor,
            (unsigned long long)r.viewPacketBytes, (unsigned long long)r.mapBytes,
            100.0 * double(r.mapBytes) / double(std::max<std::uint64_t>(r.viewPacketBytes, 1)),
            (unsigned long long)r.float32Bytes, r.targets, r.psnrFloatMaps, r.psnrStoredMaps,
            r.psnrStoredMaps - r.psnrFloatMaps);
        out += line;
    }
    return out;
}

std::string mapBenchJson(const std::vector<MapBenchRow>& rows) {
    nlohmann::json array = nlohmann::json::array();
    for (const MapBenchRow& r : rows) {
        array.push_back({{"dataset", r.dataset},
                         {"divisor", r.divisor},
                         {"cells", r.cells},
                         {"map_width", r.mapWidth},
                         {"map_height", r.mapHeight},
                         {"view_packet_bytes", r.viewPacketBytes},
                         {"map_bytes", r.mapBytes},
                         {"float32_bytes", r.float32Bytes},
                         {"targets", r.targets},
                         {"psnr_float_maps", r.psnrFloatMaps},
                         {"psnr_stored_maps", r.psnrStoredMaps},
                         {"seconds", r.seconds}});
    }
    return array.dump(2) + "\n";
}

} // namespace lf::tools
