#include "Asset/LightFieldLoader.hpp"

#include "Asset/HciParameters.hpp"
#include "Asset/Sidecar.hpp"
#include "Asset/ViewNaming.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

namespace lf {

namespace fs = std::filesystem;

namespace {

void requireFolder(const fs::path& folder) {
    std::error_code error;
    if (!fs::exists(folder, error)) {
        fail(Errc::BadAsset, "light field folder ", folder.string(), " does not exist");
    }
    if (!fs::is_directory(folder, error)) {
        fail(Errc::BadAsset, "light field path ", folder.string(), " is not a folder");
    }
    if (fs::is_empty(folder, error)) {
        fail(Errc::BadAsset, "light field folder ", folder.string(), " is empty");
    }
}

void requireSaneGrid(const fs::path& folder, GridSize size) {
    if (size.columns > kMaxGridSide || size.rows > kMaxGridSide) {
        fail(Errc::BadAsset, "light field ", folder.string(), " has a ", size.columns, " x ", size.rows,
             " grid, more than the ", kMaxGridSide, " x ", kMaxGridSide, " views this loader accepts");
    }
    if (size.columns < kMinGridSide || size.rows < kMinGridSide) {
        fail(Errc::BadAsset, "light field ", folder.string(), " has a ", size.columns, " x ", size.rows,
             " grid, fewer than the ", kMinGridSide, " x ", kMinGridSide, " views a light field needs");
    }
}

bool isJpegName(const fs::path& path) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return extension == ".jpg" || extension == ".jpeg";
}

const char* formatName(ImageFileFormat format) {
    return format == ImageFileFormat::Png ? "PNG" : "JPEG";
}

// Every view is checked (names, then headers) before any is decoded, so a bad folder fails fast
// and a wrong size in view 80 does not cost decoding 79 views first.
ImageFileInfo checkViewFiles(const fs::path& folder, const std::vector<fs::path>& files) {
    for (const fs::path& file : files) {
        if (isJpegName(file) != isJpegName(files.front())) {
            fail(Errc::BadAsset, "mixed image formats in ", folder.string(), ": ",
                 files.front().filename().string(), " and ", file.filename().string(),
                 " (a grid must be all PNG or all JPEG)");
        }
    }
    const ImageFileInfo first = probeImage(files.front());
    for (const fs::path& file : files) {
        const ImageFileInfo info = probeImage(file);
        if (info.format != first.format) {
            fail(Errc::BadAsset, "mixed image formats in ", folder.string(), ": ",
                 files.front().filename().string(), " holds ", formatName(first.format), " but ",
                 file.filename().string(), " holds ", formatName(info.format));
        }
        if (info.width != first.width || info.height != first.height) {
            fail(Errc::BadAsset, "mixed image sizes in ", folder.string(), ": ",
                 files.front().filename().string(), " is ", first.width, " x ", first.height, " but ",
                 file.filename().string(), " is ", info.width, " x ", info.height);
        }
    }
    return first;
}

// Metadata precedence, lowest first: defaults, parameters.cfg, lightfield.json, LoadOptions.
void applySidecar(const Sidecar& sidecar, GridMetadata& grid) {
    if (sidecar.spacingX) {
        grid.spacingX = *sidecar.spacingX;
    }
    if (sidecar.spacingY) {
        grid.spacingY = *sidecar.spacingY;
    }
    if (sidecar.fovX) {
        grid.fovX = *sidecar.fovX;
    }
    if (sidecar.d0) {
        grid.d0 = *sidecar.d0;
    }
    if (sidecar.focusRange) {
        grid.focusRange = sidecar.focusRange;
    }
}

void applyOptions(const LoadOptions& options, GridMetadata& grid) {
    if (options.spacingX) {
        grid.spacingX = *options.spacingX;
    }
    if (options.spacingY) {
        grid.spacingY = *options.spacingY;
    }
    if (options.fovX) {
        grid.fovX = *options.fovX;
    }
    if (options.d0) {
        grid.d0 = *options.d0;
    }
    if (options.focusRange) {
        grid.focusRange = options.focusRange;
    }
}

} // namespace

LightField loadLightField(const fs::path& folder, const LoadOptions& options) {
    requireFolder(folder);
    const DetectedViews detected = detectViews(folder);

    std::optional<Sidecar> sidecar;
    if (fs::exists(folder / kSidecarFileName)) {
        sidecar = readSidecar(folder / kSidecarFileName);
    }
    std::optional<HciParameters> hci;
    if (fs::exists(folder / kHciParametersFileName)) {
        hci = readHciParameters(folder / kHciParametersFileName);
    }

    // The grid size: the sidecar, else parameters.cfg, else what the names imply (only then, because
    // HCI names alone cannot give a non-square grid).
    std::optional<int> columns = sidecar ? sidecar->columns : std::nullopt;
    std::optional<int> rows = sidecar ? sidecar->rows : std::nullopt;
    if (hci) {
        columns = columns ? columns : hci->columns;
        rows = rows ? rows : hci->rows;
    }
    GridSize size;
    if (columns && rows) {
        size = {*columns, *rows};
    } else {
        const GridSize inferred = inferGridSize(detected, folder);
        size = {columns.value_or(inferred.columns), rows.value_or(inferred.rows)};
    }
    requireSaneGrid(folder, size);
    const std::vector<fs::path> files = arrangeViews(detected, size, folder);
    const ImageFileInfo info = checkViewFiles(folder, files);

    const unsigned long long decodedBytes =
        (unsigned long long)(size.columns) * (unsigned long long)(size.rows) *
        (unsigned long long)(info.width) * (unsigned long long)(info.height) * 4;
    if (decodedBytes > kMaxDecodedBytes) {
        fail(Errc::BadAsset, "light field ", folder.string(), " would decode to ", decodedBytes >> 20,
             " MiB (", size.columns, " x ", size.rows, " views of ", info.width, " x ", info.height,
             "), more than the 8 GiB this loader accepts");
    }

    LightField result;
    GridMetadata& grid = result.grid;
    grid.columns = size.columns;
    grid.rows = size.rows;
    grid.width = info.width;
    grid.height = info.height;
    if (hci) {
        applyHciParameters(*hci, grid);
    }
    if (sidecar) {
        applySidecar(*sidecar, grid);
    }
    applyOptions(options, grid);
    const NamingDefaults defaults = namingDefaults(detected.scheme);
    grid.flipColumns = options.flipColumns.value_or(sidecar && sidecar->flipColumns ? *sidecar->flipColumns
                                                                                    : defaults.flipColumns);
    grid.flipRows =
        options.flipRows.value_or(sidecar && sidecar->flipRows ? *sidecar->flipRows : defaults.flipRows);

    // Decode in storage order and place each view where the DESIGN convention puts it.
    const int total = grid.viewCount();
    result.views.resize(std::size_t(total));
    reportProgress(options.progress, 0, total);
    for (int storedRow = 0; storedRow < grid.rows; ++storedRow) {
        for (int storedColumn = 0; storedColumn < grid.columns; ++storedColumn) {
            const fs::path& file =
                files[std::size_t(storedRow) * std::size_t(grid.columns) + std::size_t(storedColumn)];
            ImageRGBA8 image = loadImage(file);
            if (image.width != grid.width || image.height != grid.height) {
                fail(Errc::BadAsset, "view ", file.string(), " decoded to ", image.width, " x ", image.height,
                     " but its header said ", grid.width, " x ", grid.height);
            }
            const int column = grid.flipColumns ? grid.columns - 1 - storedColumn : storedColumn;
            const int row = grid.flipRows ? grid.rows - 1 - storedRow : storedRow;
            result.views[std::size_t(row) * std::size_t(grid.columns) + std::size_t(column)] =
                std::move(image);
            reportProgress(options.progress, storedRow * grid.columns + storedColumn + 1, total);
        }
    }
    return result;
}

} // namespace lf
