#include "Asset/FolderViewDepth.hpp"

#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"

#include <cmath>
#include <regex>
#include <string>

namespace lf {

namespace fs = std::filesystem;

namespace {

const std::regex& depthName() {
    static const std::regex name(R"((\d{1,6})_(\d{1,6})\.pfm)");
    return name;
}

// A depth map the reader accepts: W x H x 1, every value finite and >= 0. `what` names it in the message.
void requireDepth(const ImageF& depth, const GridMetadata& grid, const std::string& what) {
    if (depth.width != grid.width || depth.height != grid.height || depth.channels != 1)
        fail(Errc::BadAsset, what, " is ", depth.width, " x ", depth.height, " x ", depth.channels,
             ", expected the views' ", grid.width, " x ", grid.height, " x 1 (depth in metres)");
    for (std::size_t i = 0; i < depth.data.size(); ++i) {
        const float z = depth.data[i];
        if (!std::isfinite(z) || z < 0.0f)
            fail(Errc::BadAsset, what, " holds depth ", z, " at pixel (", int(i) % depth.width, ", ",
                 int(i) / depth.width, "): depth must be finite and >= 0 (0 = no geometry)");
    }
}

} // namespace

fs::path viewDepthFile(const fs::path& folder, int column, int row) {
    return folder / kViewDepthFolderName / (std::to_string(row) + "_" + std::to_string(column) + ".pfm");
}

void writeFolderViewDepth(const fs::path& folder, const GridMetadata& grid, std::span<const ImageF> depths) {
    if (depths.size() != std::size_t(grid.viewCount()))
        fail(Errc::InvalidArgument, "cannot write the view depth of ", folder.string(), ": ", depths.size(),
             " maps for a ", grid.columns, " x ", grid.rows, " grid");
    for (int r = 0; r < grid.rows; ++r)
        for (int c = 0; c < grid.columns; ++c)
            requireDepth(depths[std::size_t(r * grid.columns + c)], grid,
                         "cannot write " + viewDepthFile(folder, c, r).string() + ": the map");
    const fs::path dir = folder / kViewDepthFolderName;
    std::error_code error;
    fs::create_directories(dir, error);
    if (error)
        fail(Errc::BadAsset, "cannot create folder ", dir.string(), ": ", error.message());
    // An earlier, larger grid's maps would make the reader refuse the folder.
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        std::smatch match;
        if (entry.is_regular_file() && std::regex_match(name, match, depthName()) &&
            (std::stoi(match[1].str()) >= grid.rows || std::stoi(match[2].str()) >= grid.columns)) {
            fs::remove(entry.path(), error);
            if (error)
                fail(Errc::BadAsset, "cannot remove stale depth map ", entry.path().string(), ": ",
                     error.message());
        }
    }
    for (int r = 0; r < grid.rows; ++r)
        for (int c = 0; c < grid.columns; ++c)
            writePfm(viewDepthFile(folder, c, r), depths[std::size_t(r * grid.columns + c)]);
}

std::optional<ViewDisparityMaps> readFolderViewDisparity(const fs::path& folder, const GridMetadata& grid,
                                                         std::vector<fs::path>* filesRead) {
    const fs::path dir = folder / kViewDepthFolderName;
    std::error_code error;
    if (!fs::is_directory(dir, error))
        return std::nullopt;
    bool any = false;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        std::smatch match;
        if (!std::regex_match(name, match, depthName()))
            continue;
        any = true;
        if (std::stoi(match[1].str()) >= grid.rows || std::stoi(match[2].str()) >= grid.columns)
            fail(Errc::BadAsset, "depth map ", entry.path().string(), " is outside the ", grid.columns, " x ",
                 grid.rows, " grid of ", folder.string(), " (named {row}_{col}.pfm)");
    }
    if (!any)
        return std::nullopt;
    if (grid.focalLengthX() <= 0.0)
        fail(Errc::BadAsset, "light field ", folder.string(),
             " has per-view depth but no field of view (fovX) to turn it into disparity");
    ViewDisparityMaps result;
    result.width = grid.width;
    result.height = grid.height;
    result.divisor = 1;
    result.maps.reserve(std::size_t(grid.viewCount()));
    for (int r = 0; r < grid.rows; ++r)
        for (int c = 0; c < grid.columns; ++c) {
            const fs::path file = viewDepthFile(folder, c, r);
            if (!fs::is_regular_file(file, error))
                fail(Errc::BadAsset, "depth map ", file.string(), " is missing (", folder.string(),
                     " holds depth for some views: every view of the ", grid.columns, " x ", grid.rows,
                     " grid needs one)");
            ImageF map = readPfm(file);
            requireDepth(map, grid, "depth map " + file.string());
            for (float& value : map.data)
                value = float(grid.disparityFromDepth(double(value)));
            result.maps.push_back(std::move(map));
            if (filesRead)
                filesRead->push_back(file);
        }
    return result;
}

} // namespace lf
