#include "Asset/LightFieldWriter.hpp"

#include "Asset/Sidecar.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"

#include <regex>
#include <string>

namespace lf {

namespace fs = std::filesystem;

namespace {

void requireConsistent(const fs::path& folder, const LightField& lightField) {
    const GridMetadata& grid = lightField.grid;
    if (grid.columns < 1 || grid.rows < 1 || lightField.views.size() != std::size_t(grid.viewCount())) {
        fail(Errc::InvalidArgument, "cannot write ", folder.string(), ": the light field has ",
             lightField.views.size(), " views for a ", grid.columns, " x ", grid.rows, " grid");
    }
    for (const ImageRGBA8& view : lightField.views) {
        if (view.width != grid.width || view.height != grid.height) {
            fail(Errc::InvalidArgument, "cannot write ", folder.string(), ": a view is ", view.width, " x ",
                 view.height, " but the grid says ", grid.width, " x ", grid.height);
        }
    }
}

// Only a folder we (or someone using our format) wrote may be written into; anything else could be
// a user's photos.
void prepareFolder(const fs::path& folder, const GridMetadata& grid) {
    std::error_code error;
    if (fs::exists(folder, error)) {
        if (!fs::is_directory(folder, error)) {
            fail(Errc::InvalidArgument, "cannot write a light field to ", folder.string(),
                 ": it exists and is not a folder");
        }
        if (!fs::is_empty(folder, error) && !fs::exists(folder / kSidecarFileName, error)) {
            fail(Errc::InvalidArgument, "refusing to write a light field into ", folder.string(),
                 ": the folder is not empty and holds no ", kSidecarFileName);
        }
    }
    fs::create_directories(folder, error);
    if (error) {
        fail(Errc::BadAsset, "cannot create folder ", folder.string(), ": ", error.message());
    }
    // Views of an earlier, larger grid would make the folder inconsistent with the new sidecar.
    static const std::regex viewName(R"((\d{1,6})_(\d{1,6})\.png)");
    for (const auto& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        std::smatch match;
        if (entry.is_regular_file() && std::regex_match(name, match, viewName) &&
            (std::stoi(match[1].str()) >= grid.rows || std::stoi(match[2].str()) >= grid.columns)) {
            fs::remove(entry.path(), error);
            if (error) {
                fail(Errc::BadAsset, "cannot remove stale view ", entry.path().string(), ": ",
                     error.message());
            }
        }
    }
}

} // namespace

void writeLightFieldFolder(const fs::path& folder, const LightField& lightField) {
    requireConsistent(folder, lightField);
    const GridMetadata& grid = lightField.grid;
    prepareFolder(folder, grid);
    for (int row = 0; row < grid.rows; ++row) {
        for (int column = 0; column < grid.columns; ++column) {
            writePng(folder / (std::to_string(row) + "_" + std::to_string(column) + ".png"),
                     lightField.view(column, row));
        }
    }
    const std::string json = sidecarJson(grid);
    writeFileAtomically(folder / kSidecarFileName,
                        std::span(reinterpret_cast<const std::uint8_t*>(json.data()), json.size()));
}

} // namespace lf
