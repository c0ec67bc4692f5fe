#pragma once
// Image files: PNG/JPEG views in, PNG/PFM results out, false colour for maps.
// Every reader validates what it reads and throws lf::Error naming the file; every writer is atomic
// (a temporary beside the target, then rename), so a crash or full disk never leaves half a file.
#include "Core/Image.hpp"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

namespace lf {

// Larger sides than this are rejected before decoding: no real view is that big, and a hostile
// header must not make us allocate gigabytes.
inline constexpr int kMaxImageSide = 16384;

enum class ImageFileFormat { Png, Jpeg };

struct ImageFileInfo {
    ImageFileFormat format = ImageFileFormat::Png;
    int width = 0;
    int height = 0;
};

// Reads only the header of a PNG or JPEG file (format from its content, not its extension).
ImageFileInfo probeImage(const std::filesystem::path& path);

// Decodes a PNG or JPEG file to 8-bit RGBA (grey and RGB are expanded; alpha 255 when absent).
ImageRGBA8 loadImage(const std::filesystem::path& path);

// 8-bit RGBA PNG.
void writePng(const std::filesystem::path& path, const ImageRGBA8& image);
// Float image (1, 3 or 4 channels) quantised to 8 bits, clamped to [0, 1]; NaN becomes 0.
void writePng(const std::filesystem::path& path, const ImageF& image);

// Portable float map: 1 channel ("Pf") or 3 channels ("PF"), little-endian (scale -1), rows stored
// bottom to top as the format requires. In memory rows stay top to bottom.
void writePfm(const std::filesystem::path& path, const ImageF& image);
// Reads either endianness; the header, sizes and data length are validated.
ImageF readPfm(const std::filesystem::path& path);

// Maps channel 0 of a 1-channel map through the turbo colormap: `min` is dark blue, `max` dark
// red, values outside are clamped, NaN is black. When max <= min every finite value is the middle
// colour (a constant map is not an error).
ImageRGBA8 falseColour(const ImageF& map, float min, float max);

// Writes `bytes` to `path` atomically: `<path>.tmp-<pid>` first, then rename over the target. On any
// failure the temporary is removed and lf::Error names the file.
void writeFileAtomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);
// The same for text (reports, JSON, CSV).
void writeTextFileAtomically(const std::filesystem::path& path, std::string_view text);

} // namespace lf
