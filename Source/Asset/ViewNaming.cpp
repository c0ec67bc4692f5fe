#include "Asset/ViewNaming.hpp"

#include "Core/Error.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iomanip>
#include <optional>
#include <regex>
#include <sstream>

namespace lf {

namespace fs = std::filesystem;

namespace {

// Stanford captures are stored in gantry order, which runs against the DESIGN convention on both
// axes: column +1 moves the gantry camera left and row +1 moves it up (its file-name positions both
// decrease). Measured (docs/benchmarks.md): lego knights stride 4 gives 30.8 dB flipped, 30.6 dB
// unflipped (the same geometry mirrored in d), 23.4-23.6 dB with one axis flipped. A sidecar or
// LoadOptions still overrides these.
constexpr bool kStanfordFlipColumns = true;
constexpr bool kStanfordFlipRows = true;

struct Pattern {
    NamingScheme scheme;
    std::regex stem;
    bool indexOnly; // one camera number instead of row and column
};

// Numbers are limited to 6 digits so they always fit an int.
const std::vector<Pattern>& patterns() {
    static const std::vector<Pattern> all = {
        {NamingScheme::Hci, std::regex(R"(input_Cam(\d{1,6}))"), true},
        {NamingScheme::Stanford, std::regex(R"(out_(\d{1,6})_(\d{1,6})(_.*)?)"), false},
        {NamingScheme::RowColumn, std::regex(R"((\d{1,6})_(\d{1,6}))"), false},
        {NamingScheme::PrefixedRowColumn, std::regex(R"(r(\d{1,6})_c(\d{1,6}))"), false},
        {NamingScheme::ViewRowColumn, std::regex(R"(view_(\d{1,6})_(\d{1,6}))"), false},
    };
    return all;
}

std::string lowerCase(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return text;
}

bool isImageExtension(const std::string& extension) {
    return extension == ".png" || extension == ".jpg" || extension == ".jpeg";
}

std::string padded(int value, int digits) {
    std::ostringstream out;
    out << std::setw(digits) << std::setfill('0') << value;
    return out.str();
}

// The file name a view would have, in the folder's own spelling, for "view (c, r) is missing".
std::string expectedName(const DetectedViews& views, int column, int row, int columns) {
    const int d = views.digits;
    switch (views.scheme) {
    case NamingScheme::Hci:
        return "input_Cam" + padded(row * columns + column, d) + views.extension;
    case NamingScheme::Stanford:
        return "out_" + padded(row, d) + "_" + padded(column, d) + "_*" + views.extension;
    case NamingScheme::RowColumn:
        return padded(row, d) + "_" + padded(column, d) + views.extension;
    case NamingScheme::PrefixedRowColumn:
        return "r" + padded(row, d) + "_c" + padded(column, d) + views.extension;
    case NamingScheme::ViewRowColumn:
        return "view_" + padded(row, d) + "_" + padded(column, d) + views.extension;
    }
    return {};
}

} // namespace

const char* namingName(NamingScheme scheme) {
    switch (scheme) {
    case NamingScheme::Hci:
        return "HCI input_CamNNN";
    case NamingScheme::Stanford:
        return "Stanford out_RR_CC_*";
    case NamingScheme::RowColumn:
        return "{row}_{col}";
    case NamingScheme::PrefixedRowColumn:
        return "r{row}_c{col}";
    case NamingScheme::ViewRowColumn:
        return "view_{row}_{col}";
    }
    return "unknown";
}

NamingDefaults namingDefaults(NamingScheme scheme) {
    if (scheme == NamingScheme::Stanford) {
        return {kStanfordFlipColumns, kStanfordFlipRows};
    }
    return {};
}

DetectedViews detectViews(const fs::path& folder) {
    std::vector<fs::path> names;
    for (const auto& entry : fs::directory_iterator(folder)) {
        if (entry.is_regular_file() && isImageExtension(lowerCase(entry.path().extension().string()))) {
            names.push_back(entry.path());
        }
    }
    std::sort(names.begin(), names.end());

    std::optional<DetectedViews> detected;
    for (const fs::path& path : names) {
        const std::string stem = path.stem().string();
        for (const Pattern& pattern : patterns()) {
            std::smatch match;
            if (!std::regex_match(stem, match, pattern.stem)) {
                continue;
            }
            if (!detected) {
                detected = DetectedViews{
                    pattern.scheme, {}, int(match[1].length()), lowerCase(path.extension().string())};
            } else if (detected->scheme != pattern.scheme) {
                fail(Errc::BadAsset, "mixed view namings in ", folder.string(), ": ",
                     detected->files.front().path.filename().string(), " is ", namingName(detected->scheme),
                     " but ", path.filename().string(), " is ", namingName(pattern.scheme));
            }
            ViewFile file{path};
            if (pattern.indexOnly) {
                file.index = std::stoi(match[1].str());
            } else {
                file.row = std::stoi(match[1].str());
                file.column = std::stoi(match[2].str());
            }
            detected->files.push_back(std::move(file));
            break;
        }
    }
    if (!detected) {
        fail(Errc::BadAsset, "no light field views found in ", folder.string(),
             ": expected input_CamNNN.png, out_RR_CC_*.jpg or {row}_{col}.png");
    }
    return *detected;
}

GridSize inferGridSize(const DetectedViews& views, const fs::path& folder) {
    if (views.scheme == NamingScheme::Hci) {
        // Without parameters.cfg or a sidecar the only hint is the count: HCI grids are square.
        const int count = int(views.files.size());
        const int side = int(std::lround(std::sqrt(double(count))));
        if (side * side != count) {
            fail(Errc::BadAsset, "cannot infer the grid of ", folder.string(), ": ", count,
                 " input_CamNNN views are not a square number; add parameters.cfg (num_cams_x, num_cams_y) "
                 "or lightfield.json (columns, rows)");
        }
        return {side, side};
    }
    GridSize size;
    for (const ViewFile& file : views.files) {
        size.columns = std::max(size.columns, file.column + 1);
        size.rows = std::max(size.rows, file.row + 1);
    }
    return size;
}

std::vector<fs::path> arrangeViews(const DetectedViews& views, GridSize size, const fs::path& folder,
                                   const std::function<bool(int storedColumn, int storedRow)>& required) {
    std::vector<fs::path> arranged(std::size_t(size.columns) * std::size_t(size.rows));
    for (const ViewFile& file : views.files) {
        int column = file.column;
        int row = file.row;
        if (file.index >= 0) {
            column = file.index % size.columns;
            row = file.index / size.columns;
        }
        if (column >= size.columns || row >= size.rows) {
            fail(Errc::BadAsset, "view file ", file.path.string(), " is outside the ", size.columns, " x ",
                 size.rows, " grid (column ", column, ", row ", row, ")");
        }
        fs::path& slot = arranged[std::size_t(row) * std::size_t(size.columns) + std::size_t(column)];
        if (!slot.empty()) {
            fail(Errc::BadAsset, "duplicate view (", column, ", ", row, ") in ", folder.string(), ": ",
                 slot.filename().string(), " and ", file.path.filename().string());
        }
        slot = file.path;
    }
    for (int row = 0; row < size.rows; ++row) {
        for (int column = 0; column < size.columns; ++column) {
            if (arranged[std::size_t(row) * std::size_t(size.columns) + std::size_t(column)].empty() &&
                (!required || required(column, row))) {
                fail(Errc::BadAsset, "view (", column, ", ", row, ") is missing: expected file ",
                     (folder / expectedName(views, column, row, size.columns)).string());
            }
        }
    }
    return arranged;
}

} // namespace lf
