#pragma once
// Finding the views of a light field folder by their file names. Each naming scheme maps a file name to
// its place in the grid *as stored*; the loader then applies flips to reach the DESIGN convention.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace lf {

enum class NamingScheme {
    Hci,               // input_CamNNN.png, NNN = row * columns + column (HCI 4D benchmark)
    Stanford,          // out_RR_CC_*.jpg (Stanford light field archive)
    RowColumn,         // {row}_{col}.png (what writeLightFieldFolder writes)
    PrefixedRowColumn, // r{row}_c{col}.png
    ViewRowColumn,     // view_{row}_{col}.png
};

const char* namingName(NamingScheme scheme);

// How a scheme's sources are usually stored relative to the DESIGN convention (column +1 = camera
// moves right, row +1 = camera moves down). The sidecar and LoadOptions override these.
struct NamingDefaults {
    bool flipColumns = false;
    bool flipRows = false;
};
NamingDefaults namingDefaults(NamingScheme scheme);

struct ViewFile {
    std::filesystem::path path;
    int index = -1;  // HCI: the camera number; -1 for schemes that name row and column
    int column = -1; // as stored, before flips
    int row = -1;
};

struct DetectedViews {
    NamingScheme scheme = NamingScheme::RowColumn;
    std::vector<ViewFile> files; // sorted by name, so errors and order are reproducible
    int digits = 1;              // zero padding of the first file, to name a missing file exactly
    std::string extension;       // of the first file, lower case, with the dot
};

// Classifies the image files (png, jpg, jpeg; case-insensitive) directly in `folder`. Files that fit
// no scheme (ground truth, masks, sidecars) are ignored. Throws lf::Error when no file fits a scheme
// or when files of two schemes are mixed.
DetectedViews detectViews(const std::filesystem::path& folder);

struct GridSize {
    int columns = 0;
    int rows = 0;
};

// The grid the file names imply: HCI needs a square count; the others use the largest row and
// column (indices start at 0).
GridSize inferGridSize(const DetectedViews& views, const std::filesystem::path& folder);

// The file of each view in storage order (index = row * columns + column). Throws lf::Error for
// a missing view (naming the file it expected), a duplicate, or a file outside the grid. With `required`,
// only the views (as stored) it accepts must be present; the others' slots may be empty.
std::vector<std::filesystem::path>
arrangeViews(const DetectedViews& views, GridSize size, const std::filesystem::path& folder,
             const std::function<bool(int storedColumn, int storedRow)>& required = {});

} // namespace lf
