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

namespace {

// What a folder says about its grid before any view is decoded: the views' files, the grid size, flips
// and the sidecars' metadata.
struct Folder {
    DetectedViews detected;
    std::optional<Sidecar> sidecar;
    std::optional<HciParameters> hci;
    GridMetadata grid; // size and flips; the metadata needs the view size (describe())
    // The size came from the names of the files present: the folder's listing is then an input too.
    bool sizeFromNames = false;
};

Folder openFolder(const fs::path& folder, const LoadOptions& options) {
    requireFolder(folder);
    Folder f;
    f.detected = detectViews(folder);
    if (fs::exists(folder / kSidecarFileName)) {
        f.sidecar = readSidecar(folder / kSidecarFileName);
    }
    if (fs::exists(folder / kHciParametersFileName)) {
        f.hci = readHciParameters(folder / kHciParametersFileName);
    }

    // The grid size: the sidecar, else parameters.cfg, else what the names imply (only then, because
    // HCI names alone cannot give a non-square grid).
    std::optional<int> columns = f.sidecar ? f.sidecar->columns : std::nullopt;
    std::optional<int> rows = f.sidecar ? f.sidecar->rows : std::nullopt;
    if (f.hci) {
        columns = columns ? columns : f.hci->columns;
        rows = rows ? rows : f.hci->rows;
    }
    GridSize size;
    if (columns && rows) {
        size = {*columns, *rows};
    } else if (options.onlyViews && f.detected.scheme == NamingScheme::Hci) {
        // A camera number is row * columns + column: without the column count, a folder that holds only
        // some of the views (a cook shard's) cannot place them; the count of files present says nothing.
        fail(Errc::InvalidArgument, "light field ", folder.string(),
             ": reading only some views of input_CamNNN files needs the grid size from ", kSidecarFileName,
             " or ", kHciParametersFileName, " (camera numbers do not tell the number of columns)");
    } else {
        // Names that carry row and column (Stanford's out_RR_CC_*) tell the size by the largest of each, the
        // same with or without onlyViews, so a shard reads the grid an unsharded cook reads; it is the names
        // of the files present, so a folder holding only some views needs the sidecar (docs/asset-format.md,
        // "Partial cooks").
        const GridSize inferred = inferGridSize(f.detected, folder);
        size = {columns.value_or(inferred.columns), rows.value_or(inferred.rows)};
        f.sizeFromNames = true;
    }
    requireSaneGrid(folder, size);
    f.grid.columns = size.columns;
    f.grid.rows = size.rows;
    const NamingDefaults defaults = namingDefaults(f.detected.scheme);
    const auto& sidecar = f.sidecar;
    f.grid.flipColumns = options.flipColumns.value_or(sidecar && sidecar->flipColumns ? *sidecar->flipColumns
                                                                                      : defaults.flipColumns);
    f.grid.flipRows =
        options.flipRows.value_or(sidecar && sidecar->flipRows ? *sidecar->flipRows : defaults.flipRows);
    return f;
}

// The grid's metadata once the view size is known (HCI disparities and field of view depend on it).
void describe(const Folder& f, const LoadOptions& options, int width, int height, GridMetadata& grid) {
    grid = f.grid;
    grid.width = width;
    grid.height = height;
    if (f.hci) {
        applyHciParameters(*f.hci, grid);
    }
    if (f.sidecar) {
        applySidecar(*f.sidecar, grid);
    }
    applyOptions(options, grid);
}

// The metadata files read, for a build's dependency file; the folder itself when the grid size came from
// its listing (a view added or removed changes the folder's time, so a build re-reads it).
void listMetadataInputs(const Folder& f, const fs::path& folder, std::vector<fs::path>& files) {
    for (const char* name : {kSidecarFileName, kHciParametersFileName}) {
        if (fs::exists(folder / name)) {
            files.push_back(folder / name);
        }
    }
    if (f.sizeFromNames) {
        files.push_back(folder);
    }
}

} // namespace

GridMetadata loadGridMetadata(const fs::path& folder, const LoadOptions& options) {
    const Folder f = openFolder(folder, options);
    if (f.detected.files.empty()) {
        fail(Errc::BadAsset, "light field folder ", folder.string(), " holds no view");
    }
    const ImageFileInfo info = probeImage(f.detected.files.front().path);
    GridMetadata grid;
    describe(f, options, info.width, info.height, grid);
    if (options.filesRead) {
        listMetadataInputs(f, folder, *options.filesRead);
        options.filesRead->push_back(f.detected.files.front().path);
    }
    return grid;
}

LightField loadLightField(const fs::path& folder, const LoadOptions& options) {
    const Folder f = openFolder(folder, options);
    const GridSize size{f.grid.columns, f.grid.rows};
    // Storage position -> DESIGN position.
    const auto placed = [&f](int storedColumn, int storedRow) {
        return std::pair{f.grid.flipColumns ? f.grid.columns - 1 - storedColumn : storedColumn,
                         f.grid.flipRows ? f.grid.rows - 1 - storedRow : storedRow};
    };
    const auto wanted = [&](int storedColumn, int storedRow) {
        const auto [column, row] = placed(storedColumn, storedRow);
        return !options.onlyViews || options.onlyViews(column, row);
    };
    std::vector<fs::path> files = arrangeViews(f.detected, size, folder, wanted);
    std::vector<fs::path> read;
    for (int storedRow = 0; storedRow < size.rows; ++storedRow) {
        for (int storedColumn = 0; storedColumn < size.columns; ++storedColumn) {
            fs::path& file =
                files[std::size_t(storedRow) * std::size_t(size.columns) + std::size_t(storedColumn)];
            if (wanted(storedColumn, storedRow)) {
                read.push_back(file);
            } else {
                file.clear();
            }
        }
    }
    if (read.empty()) {
        fail(Errc::InvalidArgument, "light field ", folder.string(), ": no view was asked for");
    }
    const ImageFileInfo info = checkViewFiles(folder, read);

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
    describe(f, options, info.width, info.height, grid);

    // Decode in storage order and place each view where the DESIGN convention puts it.
    const int total = int(read.size());
    result.views.resize(std::size_t(grid.viewCount()));
    reportProgress(options.progress, 0, total);
    int decoded = 0;
    for (int storedRow = 0; storedRow < grid.rows; ++storedRow) {
        for (int storedColumn = 0; storedColumn < grid.columns; ++storedColumn) {
            const fs::path& file =
                files[std::size_t(storedRow) * std::size_t(grid.columns) + std::size_t(storedColumn)];
            if (file.empty()) {
                continue;
            }
            ImageRGBA8 image = loadImage(file);
            if (image.width != grid.width || image.height != grid.height) {
                fail(Errc::BadAsset, "view ", file.string(), " decoded to ", image.width, " x ", image.height,
                     " but its header said ", grid.width, " x ", grid.height);
            }
            const auto [column, row] = placed(storedColumn, storedRow);
            result.views[std::size_t(row) * std::size_t(grid.columns) + std::size_t(column)] =
                std::move(image);
            reportProgress(options.progress, ++decoded, total);
        }
    }
    if (options.filesRead) {
        listMetadataInputs(f, folder, *options.filesRead);
        options.filesRead->insert(options.filesRead->end(), read.begin(), read.end());
    }
    return result;
}

} // namespace lf
