#include "Cook/Cooker.hpp"

#include "Asset/FolderViewDepth.hpp"
#include "Asset/Lfa/LfaWriter.hpp"
#include "Codec/Encoder.hpp"
#include "Codec/SingleIEncoder.hpp"
#include "Cook/CellMaps.hpp"
#include "Cook/QualitySearch.hpp"
#include "Cook/ViewDisparityCoding.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"

#include <algorithm>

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

std::uint32_t referenceOf(const GridMetadata& grid, const CookSettings& settings) {
    if (!settings.reference) {
        return codec::defaultReferenceView(grid.columns, grid.rows);
    }
    const auto [column, row] = *settings.reference;
    if (column < 0 || row < 0 || column >= grid.columns || row >= grid.rows) {
        fail(Errc::InvalidArgument, "reference view ", column, ",", row, " is outside the ", grid.columns,
             " x ", grid.rows, " grid");
    }
    return std::uint32_t(row * grid.columns + column);
}

lfa::Metadata metadataFor(const GridMetadata& grid, const CookSettings& settings) {
    lfa::Metadata metadata;
    metadata.grid = grid;
    // The loader has already reordered flipped sources: the file records the DESIGN order only.
    metadata.grid.flipColumns = false;
    metadata.grid.flipRows = false;
    metadata.cookerVersion = cookerVersion();
    metadata.cookerParameters = parametersText(settings);
    return metadata;
}

// The maps of `cells` (and of the reference cell, the stream's intra frame), coded as a grey single-I stream.
lfa::CodedFocusMaps codeFocusMaps(const LightField& lightField, std::uint32_t referenceView,
                                  std::span<const std::uint32_t> cells, int divisor,
                                  const CookProgress& progress) {
    const GridMetadata& grid = lightField.grid;
    const FocusRange range = cellMapRange(lightField);
    const std::uint32_t reference = referenceCell(grid, referenceView);
    const int total =
        int(cells.size()) + (std::find(cells.begin(), cells.end(), reference) == cells.end() ? 1 : 0);
    const ProgressCallback report = stage(progress, "focus maps");
    int done = 0;
    reportProgress(report, done, total);

    lfa::CodedFocusMaps coded;
    coded.codeMin = range.min;
    coded.codeMax = range.max;
    const ImageF referenceMap = cellFocusMap(lightField, reference, range, divisor);
    reportProgress(report, ++done, total);
    const codec::EncodeSettings settings = focusMapEncodeSettings(referenceMap.width, referenceMap.height);
    coded.stream.width = referenceMap.width;
    coded.stream.height = referenceMap.height;
    coded.stream.chroma = settings.chroma;
    codec::SingleIEncoder encoder(lfa::quantiseMap(referenceMap, coded), reference, settings);
    coded.stream = encoder.description();
    coded.packets.push_back(encoder.referencePacket());
    for (const std::uint32_t cell : cells) {
        if (cell != reference) {
            const ImageF map = cellFocusMap(lightField, cell, range, divisor);
            coded.packets.push_back(encoder.encode(cell, lfa::quantiseMap(map, coded)));
            reportProgress(report, ++done, total);
        }
    }
    return coded;
}

// The packets of the reference and of `views`, each a function of the reference, that view and the settings.
std::vector<codec::EncodedPacket> encodeSingleI(const LightField& lightField, std::uint32_t reference,
                                                std::span<const std::uint32_t> views,
                                                const codec::EncodeSettings& settings,
                                                codec::StreamDescription& stream,
                                                const CookProgress& progress) {
    const ProgressCallback report = stage(progress, "encoding");
    const int total = int(views.size()) + 1;
    codec::SingleIEncoder encoder(lightField.views.at(reference), reference, settings);
    stream = encoder.description();
    std::vector<codec::EncodedPacket> packets{encoder.referencePacket()};
    reportProgress(report, 1, total);
    for (const std::uint32_t view : views) {
        packets.push_back(encoder.encode(view, lightField.views.at(view)));
        reportProgress(report, int(packets.size()), total);
    }
    return packets;
}

// This cook's side of a quality record: what a record must have been made for to be used here.
QualityRecord qualityIdentity(const LightField& lightField, std::uint32_t reference,
                              const CookSettings& settings, std::span<const std::uint32_t> sampleViews) {
    const GridMetadata& grid = lightField.grid;
    QualityRecord identity;
    identity.cooker = cookerVersion();
    identity.request = qualityRequestText(settings);
    identity.grid = qualityGridText(grid, reference);
    for (const std::uint32_t view : sampleViews) {
        identity.sample.push_back({view % std::uint32_t(grid.columns), view / std::uint32_t(grid.columns),
                                   viewHash(lightField.views.at(view))});
    }
    return identity;
}

QualityChoice searchQuality(const LightField& lightField, std::uint32_t reference,
                            const CookSettings& settings, const CookProgress& progress) {
    const int given[] = {settings.encode.bitDepth};
    return chooseQuality(lightField, reference, settings.encode, *settings.maxLossDb,
                         stage(progress, "choosing quality"),
                         settings.chooseBitDepth ? std::span<const int>() : std::span<const int>(given));
}

// The settings the cook encodes with: `settings` with the measured CRF, bit depth and sample loss when it
// chooses its quality (searched now, or read from settings.qualityFrom), else as given (without a target:
// the parameters say the fixed quality).
CookSettings resolveQuality(const LightField& lightField, std::uint32_t reference,
                            const CookSettings& settings, const CookProgress& progress) {
    CookSettings resolved = settings;
    resolved.qualityFrom.reset();
    const std::vector<std::uint32_t> sample = qualityViewsRead(settings, lightField.grid);
    std::optional<ChosenQuality> chosen;
    if (settings.qualityFrom) {
        requireQualityRecordFits(*settings.qualityFrom,
                                 qualityIdentity(lightField, reference, settings, sample));
        chosen = settings.qualityFrom->chosen; // set exactly when the sample is not empty
    } else if (!sample.empty()) {
        const QualityChoice choice = searchQuality(lightField, reference, settings, progress);
        chosen = ChosenQuality{choice.encode.crf, choice.encode.bitDepth, choice.lossDb, choice.met};
    }
    if (!chosen) {
        resolved.maxLossDb.reset();
        resolved.sampleLossDb.reset();
        return resolved;
    }
    resolved.encode.crf = chosen->crf;
    resolved.encode.bitDepth = chosen->bitDepth;
    resolved.sampleLossDb = chosen->lossDb;
    return resolved;
}

// The loader's filter for the views marked in `read` (view order); `read` must outlive the load.
std::function<bool(int, int)> onlyViewsIn(const std::vector<bool>& read, int columns) {
    return [&read, columns](int column, int row) {
        return bool(read[std::size_t(row * columns + column)]);
    };
}

std::vector<std::uint32_t> allCells(const GridMetadata& grid) {
    std::vector<std::uint32_t> cells(std::size_t((grid.columns - 1) * (grid.rows - 1)));
    for (std::size_t i = 0; i < cells.size(); ++i) {
        cells[i] = std::uint32_t(i);
    }
    return cells;
}

// The views' own disparity of `views` (and of the reference), when the settings want it and the source has
// it; the stored parameters then say how it was coded. The code range comes from the grid's focus range (or
// the automatic one, from the central cell's views), so every shard codes with the same range.
void addViewDisparity(lfa::Contents& contents, const LightField& lightField, const CookSettings& settings,
                      const ViewDisparityMaps* disparity, std::uint32_t reference,
                      std::span<const std::uint32_t> views, const CookProgress& progress) {
    if (!settings.viewDisparity || disparity == nullptr) {
        return;
    }
    const int total = int(views.size()) + 1; // and the reference
    if (progress) {
        progress("view depth", 0, total);
    }
    contents.viewDisparity = codeViewDisparity(*disparity, lightField.grid, cellMapRange(lightField),
                                               reference, views, settings.viewDisparityCoding);
    contents.metadata.cookerParameters += viewDisparityText(settings.viewDisparityCoding);
    if (progress) {
        progress("view depth", total, total);
    }
}

} // namespace

std::string cookerVersion() {
    return "lightfield " LF_COOK_VERSION;
}

std::uint64_t viewHash(const ImageRGBA8& view) {
    std::uint64_t hash = 0xcbf29ce484222325ull; // FNV-1a 64 offset basis
    const auto mix = [&hash](std::uint8_t byte) {
        hash = (hash ^ byte) * 0x100000001b3ull;
    };
    for (const int side : {view.width, view.height}) {
        for (int i = 0; i < 4; ++i) {
            mix(std::uint8_t(std::uint32_t(side) >> (8 * i)));
        }
    }
    for (const std::uint8_t byte : view.rgba) {
        mix(byte);
    }
    return hash;
}

lfa::FocusMaps computeFocusMaps(const LightField& lightField, int divisor, const ProgressCallback& progress) {
    lfa::FocusMaps maps;
    maps.maps = cellFocusMaps(lightField, allCells(lightField.grid), divisor, progress);
    maps.width = maps.maps.front().width;
    maps.height = maps.maps.front().height;
    return maps;
}

bool choosesQuality(const CookSettings& settings, const GridMetadata& grid) {
    return settings.maxLossDb && settings.encode.scheme == codec::Scheme::SingleI &&
           !qualitySampleViews(grid, referenceOf(grid, settings)).empty();
}

std::vector<std::uint32_t> qualityViewsRead(const CookSettings& settings, const GridMetadata& grid) {
    if (!choosesQuality(settings, grid)) {
        return {};
    }
    return qualitySampleViews(grid, referenceOf(grid, settings));
}

QualityRecord chooseQualityRecord(const LightField& lightField, const CookSettings& settings,
                                  const CookProgress& progress) {
    const std::uint32_t reference = referenceOf(lightField.grid, settings);
    const std::vector<std::uint32_t> sample = qualityViewsRead(settings, lightField.grid);
    QualityRecord record = qualityIdentity(lightField, reference, settings, sample);
    if (!sample.empty()) {
        QualityChoice choice = searchQuality(lightField, reference, settings, progress);
        record.chosen = ChosenQuality{choice.encode.crf, choice.encode.bitDepth, choice.lossDb, choice.met};
        record.tried = std::move(choice.tried);
    }
    return record;
}

QualityChoiceResult chooseQualityFile(const std::filesystem::path& input, const std::filesystem::path& output,
                                      const CookSettings& settings, LoadOptions load,
                                      const CookProgress& progress) {
    QualityChoiceResult result;
    load.progress = stage(progress, "loading");
    LoadOptions metadataOnly = load;
    metadataOnly.filesRead = &result.inputs;
    LightField lightField;
    lightField.grid = loadGridMetadata(input, metadataOnly);
    const std::vector<std::uint32_t> sample = qualityViewsRead(settings, lightField.grid);
    if (!sample.empty()) { // else a fixed quality: the record needs the grid alone
        std::vector<bool> read(std::size_t(lightField.grid.viewCount()), false);
        for (const std::uint32_t view : sample) {
            read[view] = true;
        }
        load.onlyViews = onlyViewsIn(read, lightField.grid.columns); // only the sample's views
        result.inputs.clear();
        load.filesRead = &result.inputs;
        lightField = loadLightField(input, load);
    }
    result.record = chooseQualityRecord(lightField, settings, progress);
    if (progress) {
        progress("writing", 0, 1);
    }
    writeTextFileAtomically(output, formatQualityRecord(result.record));
    if (progress) {
        progress("writing", 1, 1);
    }
    return result;
}

lfa::Contents cookContents(const LightField& lightField, const CookSettings& requested,
                           const CookProgress& progress, CookSettings* chosen,
                           const ViewDisparityMaps* disparity) {
    const GridMetadata& grid = lightField.grid;
    const std::uint32_t reference = referenceOf(grid, requested);
    const CookSettings settings = resolveQuality(lightField, reference, requested, progress);
    if (chosen) {
        *chosen = settings;
    }
    lfa::Contents contents;
    contents.metadata = metadataFor(grid, settings);
    if (settings.encode.scheme == codec::Scheme::SingleI) {
        // Exactly what the shards of a sharded cook encode, so their merge gives these bytes.
        const ShardWork work = shardWork(grid, reference, false, Shard{});
        contents.packets = encodeSingleI(lightField, reference, work.views, settings.encode,
                                         contents.metadata.stream, progress);
    } else {
        codec::EncodeSettings encode = settings.encode;
        encode.referenceView = int(reference);
        codec::EncodedStream stream = codec::encodeViews(lightField.views, grid.columns, grid.rows, encode,
                                                         stage(progress, "encoding"));
        contents.metadata.stream = std::move(stream.description);
        contents.packets = std::move(stream.packets);
    }
    if (settings.focusMaps) {
        contents.codedMaps =
            codeFocusMaps(lightField, reference, allCells(grid), settings.focusMapDivisor, progress);
    }
    const ShardWork every = shardWork(grid, reference, false, Shard{});
    addViewDisparity(contents, lightField, settings, disparity, reference, every.views, progress);
    return contents;
}

lfa::Contents cookShardContents(const LightField& lightField, const CookSettings& requested, Shard shard,
                                const CookProgress& progress, CookSettings* chosen,
                                const ViewDisparityMaps* disparity) {
    if (requested.encode.scheme != codec::Scheme::SingleI) {
        fail(Errc::InvalidArgument,
             "a sharded cook needs the single-i scheme (only there does every view depend on the reference "
             "alone)");
    }
    const GridMetadata& grid = lightField.grid;
    const std::uint32_t reference = referenceOf(grid, requested);
    // Every shard measures the same sample and so chooses the same settings (the merge checks they do).
    const CookSettings settings = resolveQuality(lightField, reference, requested, progress);
    if (chosen) {
        *chosen = settings;
    }
    const ShardWork work = shardWork(grid, reference, settings.focusMaps, shard);
    lfa::Contents contents;
    contents.metadata = metadataFor(grid, settings);
    contents.packets =
        encodeSingleI(lightField, reference, work.views, settings.encode, contents.metadata.stream, progress);
    if (settings.focusMaps) {
        contents.codedMaps =
            codeFocusMaps(lightField, reference, work.cells, settings.focusMapDivisor, progress);
    }
    addViewDisparity(contents, lightField, settings, disparity, reference, work.views, progress);
    lfa::ShardInfo info;
    info.index = std::uint32_t(shard.index);
    info.count = std::uint32_t(shard.count);
    info.referenceHash = viewHash(lightField.views.at(reference));
    for (const std::uint32_t view : work.views) {
        info.views.push_back({view, viewHash(lightField.views[view])});
    }
    info.cells = work.cells;
    contents.shard = std::move(info);
    return contents;
}

CookResult cookFolder(const std::filesystem::path& input, const std::filesystem::path& output,
                      const CookSettings& settings, LoadOptions load, const CookProgress& progress,
                      std::optional<Shard> shard) {
    CookResult result;
    load.progress = stage(progress, "loading");
    load.filesRead = &result.inputs;
    std::vector<bool> read;
    std::optional<ViewDisparityMaps> disparity;
    if (shard) {
        // Only the views this shard needs: the grid (and so the split) comes from the folder's metadata.
        LoadOptions metadataOnly = load;
        metadataOnly.filesRead = nullptr;
        const GridMetadata grid = loadGridMetadata(input, metadataOnly);
        const std::uint32_t reference = referenceOf(grid, settings);
        read = viewsRead(grid, reference, settings.focusMaps,
                         shardWork(grid, reference, settings.focusMaps, *shard));
        for (const std::uint32_t view : qualityViewsRead(settings, grid)) {
            read[view] = true; // the quality search's sample, the same in every shard
        }
        if (settings.viewDisparity) {
            // Every view's depth, also in a shard (which codes its own views' alone): the folder's depth is
            // one input. Its code range comes from the central cell's views where the grid has no focus
            // range.
            disparity = readFolderViewDisparity(input, grid, &result.inputs);
            if (disparity && !grid.focusRange) {
                for (const std::uint32_t view : automaticRangeViews(grid)) {
                    read[view] = true;
                }
            }
        }
        load.onlyViews = onlyViewsIn(read, grid.columns);
    }
    const LightField lightField = loadLightField(input, load);
    if (settings.viewDisparity && !shard) {
        disparity = readFolderViewDisparity(input, lightField.grid, &result.inputs);
    }
    const ViewDisparityMaps* maps = disparity ? &*disparity : nullptr;
    const lfa::Contents contents =
        shard ? cookShardContents(lightField, settings, *shard, progress, &result.settings, maps)
              : cookContents(lightField, settings, progress, &result.settings, maps);
    if (progress) {
        progress("writing", 0, 1);
    }
    const std::vector<std::uint8_t> bytes = lfa::serialize(contents);
    writeFileAtomically(output, bytes);
    if (progress) {
        progress("writing", 1, 1);
    }
    result.fileBytes = bytes.size();
    for (const codec::EncodedPacket& packet : contents.packets) {
        result.packetBytes += packet.bytes.size();
    }
    if (contents.codedMaps) {
        for (const codec::EncodedPacket& packet : contents.codedMaps->packets) {
            result.focusMapBytes += packet.bytes.size();
        }
        result.cells = int(contents.codedMaps->packets.size());
    }
    if (contents.viewDisparity) {
        for (const codec::EncodedPacket& packet : contents.viewDisparity->packets) {
            result.viewDisparityBytes += packet.bytes.size();
        }
        result.viewDisparityBytes += contents.viewDisparity->stream.codecPrivate.size();
        if (!shard) { // what the coding costs: the decoded maps against the ones they were coded from
            result.viewDisparityError =
                disparityError(*disparity, decodeViewDisparity(*contents.viewDisparity, lightField.grid),
                               cellMapRange(lightField));
        }
    }
    result.views = int(contents.packets.size());
    result.decodedBytes = std::uint64_t(result.views) * std::uint64_t(lightField.grid.width) *
                          std::uint64_t(lightField.grid.height) * 4u;
    return result;
}

} // namespace lf::cook
