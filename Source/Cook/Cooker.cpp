#include "Cook/Cooker.hpp"

#include "Asset/Lfa/LfaWriter.hpp"
#include "Codec/Encoder.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Render/CpuRenderer.hpp"

namespace lf::cook {

namespace {

ProgressCallback stage(const CookProgress& progress, const char* name) {
    if (!progress) {
        return {};
    }
    return [progress, name](int done, int total) {
        progress(name, done, total);
    };
}

codec::EncodeSettings encodeSettingsFor(const GridMetadata& grid, const CookSettings& settings) {
    codec::EncodeSettings encode = settings.encode;
    if (settings.reference) {
        const auto [column, row] = *settings.reference;
        if (column < 0 || row < 0 || column >= grid.columns || row >= grid.rows) {
            fail(Errc::InvalidArgument, "reference view ", column, ",", row, " is outside the ", grid.columns,
                 " x ", grid.rows, " grid");
        }
        encode.referenceView = row * grid.columns + column;
    }
    return encode;
}

} // namespace

std::string cookerVersion() {
    return "lightfield " LF_COOK_VERSION;
}

lfa::FocusMaps computeFocusMaps(const LightField& lightField, int divisor, const ProgressCallback& progress) {
    const GridMetadata& grid = lightField.grid;
    CpuRenderer renderer(lightField);
    FocusSettings settings; // the defaults: what the node's live mode computes unless told otherwise
    settings.mapDivisor = divisor;
    validate(settings);
    lfa::FocusMaps maps;
    const int cells = (grid.columns - 1) * (grid.rows - 1);
    reportProgress(progress, 0, cells);
    for (int row = 0; row + 1 < grid.rows; ++row) {
        for (int column = 0; column + 1 < grid.columns; ++column) {
            const NovelView centre{float(column) + 0.5f, float(row) + 0.5f};
            ImageF map = renderer.render(centre, settings).focusMap;
            if (map.width == 1 && map.height == 1) { // a method with one focus for the whole view
                map = ImageF((grid.width + divisor - 1) / divisor, (grid.height + divisor - 1) / divisor, 1,
                             map.data[0]);
            }
            maps.width = map.width;
            maps.height = map.height;
            maps.maps.push_back(std::move(map));
            reportProgress(progress, int(maps.maps.size()), cells);
        }
    }
    return maps;
}

lfa::Contents cookContents(const LightField& lightField, const CookSettings& settings,
                           const CookProgress& progress) {
    const GridMetadata& grid = lightField.grid;
    codec::EncodedStream stream =
        codec::encodeViews(lightField.views, grid.columns, grid.rows, encodeSettingsFor(grid, settings),
                           stage(progress, "encoding"));
    lfa::Contents contents;
    contents.metadata.grid = grid;
    // The loader has already reordered flipped sources: the file records the DESIGN order only.
    contents.metadata.grid.flipColumns = false;
    contents.metadata.grid.flipRows = false;
    contents.metadata.stream = std::move(stream.description);
    contents.metadata.cookerVersion = cookerVersion();
    contents.metadata.cookerParameters = parametersText(settings);
    contents.packets = std::move(stream.packets);
    if (settings.focusMaps) {
        contents.focusMaps =
            computeFocusMaps(lightField, settings.focusMapDivisor, stage(progress, "focus maps"));
    }
    return contents;
}

CookResult cookFolder(const std::filesystem::path& input, const std::filesystem::path& output,
                      const CookSettings& settings, LoadOptions load, const CookProgress& progress) {
    load.progress = stage(progress, "loading");
    const LightField lightField = loadLightField(input, load);
    const lfa::Contents contents = cookContents(lightField, settings, progress);
    if (progress) {
        progress("writing", 0, 1);
    }
    const std::vector<std::uint8_t> bytes = lfa::serialize(contents);
    writeFileAtomically(output, bytes);
    if (progress) {
        progress("writing", 1, 1);
    }
    CookResult result;
    result.fileBytes = bytes.size();
    for (const codec::EncodedPacket& packet : contents.packets) {
        result.packetBytes += packet.bytes.size();
    }
    result.decodedBytes = std::uint64_t(lightField.grid.viewCount()) * std::uint64_t(lightField.grid.width) *
                          std::uint64_t(lightField.grid.height) * 4u;
    return result;
}

} // namespace lf::cook
