#include "Core/ImageIO.hpp"

#include "Core/Error.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#ifdef _WIN32
#include <process.h>
#define LF_GETPID _getpid
#else
#include <unistd.h>
#define LF_GETPID getpid
#endif

namespace lf {

namespace fs = std::filesystem;

namespace {

// Closes a C stream on every path out of a function.
struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
};
using FileHandle = std::unique_ptr<std::FILE, FileCloser>;

// Distinguishes "missing" and "a folder" from other open failures, which carry the system's reason.
FileHandle openForReading(const fs::path& path) {
    std::error_code error;
    if (!fs::exists(path, error)) {
        fail(Errc::BadAsset, "cannot read ", path.string(), ": the file does not exist");
    }
    if (fs::is_directory(path, error)) {
        fail(Errc::BadAsset, "cannot read ", path.string(), ": it is a folder, not a file");
    }
    FileHandle file(std::fopen(path.string().c_str(), "rb"));
    if (!file) {
        fail(Errc::BadAsset, "cannot read ", path.string(), ": ", std::strerror(errno));
    }
    return file;
}

std::vector<std::uint8_t> readWholeFile(const fs::path& path) {
    FileHandle file = openForReading(path);
    std::vector<std::uint8_t> bytes;
    std::array<std::uint8_t, 1 << 16> chunk{};
    for (;;) {
        const std::size_t count = std::fread(chunk.data(), 1, chunk.size(), file.get());
        bytes.insert(bytes.end(), chunk.begin(), chunk.begin() + std::ptrdiff_t(count));
        if (count < chunk.size()) {
            break;
        }
    }
    if (std::ferror(file.get())) {
        fail(Errc::BadAsset, "cannot read ", path.string(), ": ", std::strerror(errno));
    }
    return bytes;
}

// The format from the first bytes: extensions lie (a renamed file), signatures do not.
std::optional<ImageFileFormat> detectFormat(std::span<const std::uint8_t> head) {
    static constexpr std::array<std::uint8_t, 8> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (head.size() >= png.size() && std::equal(png.begin(), png.end(), head.begin())) {
        return ImageFileFormat::Png;
    }
    if (head.size() >= 3 && head[0] == 0xff && head[1] == 0xd8 && head[2] == 0xff) {
        return ImageFileFormat::Jpeg;
    }
    return std::nullopt;
}

ImageFileFormat requireFormat(const fs::path& path, std::span<const std::uint8_t> head) {
    const auto format = detectFormat(head);
    if (!format) {
        fail(Errc::BadAsset, "cannot read ", path.string(),
             ": unsupported image format (expected PNG or JPEG)");
    }
    return *format;
}

void requireSaneSize(const fs::path& path, int width, int height) {
    if (width <= 0 || height <= 0) {
        fail(Errc::BadAsset, "cannot read ", path.string(), ": the image has no pixels (", width, " x ",
             height, ")");
    }
    if (width > kMaxImageSide || height > kMaxImageSide) {
        fail(Errc::BadAsset, "cannot read ", path.string(), ": the image is ", width, " x ", height,
             " px, larger than the ", kMaxImageSide, " px a side this loader accepts");
    }
}

} // namespace

void writeFileAtomically(const fs::path& path, std::span<const std::uint8_t> bytes) {
    fs::path temporary = path;
    temporary += ".tmp-" + std::to_string(LF_GETPID());
    // Remove the temporary on every failure, so nothing half-written stays behind.
    auto abandon = [&](const std::string& reason) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        fail(Errc::BadAsset, "cannot write ", path.string(), ": ", reason);
    };
    {
        FileHandle file(std::fopen(temporary.string().c_str(), "wb"));
        if (!file) {
            abandon(concat("cannot create ", temporary.string(), ": ", std::strerror(errno)));
        }
        if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), file.get()) != bytes.size()) {
            abandon(std::strerror(errno));
        }
        // Errors such as a full disk may only show when the buffers are flushed.
        if (std::fflush(file.get()) != 0) {
            abandon(std::strerror(errno));
        }
        if (std::fclose(file.release()) != 0) {
            abandon(std::strerror(errno));
        }
    }
    std::error_code error;
    fs::rename(temporary, path, error);
    if (error) {
        abandon(concat("cannot rename ", temporary.string(), " into place: ", error.message()));
    }
}

void writeTextFileAtomically(const fs::path& path, std::string_view text) {
    writeFileAtomically(path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

ImageFileInfo probeImage(const fs::path& path) {
    FileHandle file = openForReading(path);
    std::array<std::uint8_t, 8> head{};
    const std::size_t count = std::fread(head.data(), 1, head.size(), file.get());
    ImageFileInfo info;
    info.format = requireFormat(path, std::span(head.data(), count));
    std::rewind(file.get());
    int channels = 0;
    if (!stbi_info_from_file(file.get(), &info.width, &info.height, &channels)) {
        fail(Errc::BadAsset, "cannot read ", path.string(), ": corrupt ",
             info.format == ImageFileFormat::Png ? "PNG" : "JPEG", " header (", stbi_failure_reason(), ")");
    }
    requireSaneSize(path, info.width, info.height);
    return info;
}

ImageRGBA8 loadImage(const fs::path& path) {
    const std::vector<std::uint8_t> bytes = readWholeFile(path);
    const ImageFileFormat format = requireFormat(path, bytes);
    const char* formatName = format == ImageFileFormat::Png ? "PNG" : "JPEG";
    if (bytes.size() > std::size_t(std::numeric_limits<int>::max())) {
        fail(Errc::BadAsset, "cannot read ", path.string(), ": the file is larger than 2 GiB");
    }
    const int length = int(bytes.size());
    int width = 0, height = 0, channels = 0;
    // Check the size before decoding so a hostile header cannot make stb allocate gigabytes.
    if (!stbi_info_from_memory(bytes.data(), length, &width, &height, &channels)) {
        fail(Errc::BadAsset, "cannot read ", path.string(), ": corrupt ", formatName, " header (",
             stbi_failure_reason(), ")");
    }
    requireSaneSize(path, width, height);
    std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
        stbi_load_from_memory(bytes.data(), length, &width, &height, &channels, 4), stbi_image_free);
    if (!pixels) {
        fail(Errc::BadAsset, "cannot read ", path.string(), ": corrupt ", formatName, " data (",
             stbi_failure_reason(), ")");
    }
    ImageRGBA8 image(width, height);
    std::memcpy(image.rgba.data(), pixels.get(), image.rgba.size());
    return image;
}

void writePng(const fs::path& path, const ImageRGBA8& image) {
    if (image.empty() || image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4) {
        fail(Errc::InvalidArgument, "cannot write ", path.string(),
             ": the image is empty or its pixel buffer does not match ", image.width, " x ", image.height);
    }
    std::vector<std::uint8_t> encoded;
    auto append = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<std::uint8_t>*>(context);
        const auto* begin = static_cast<const std::uint8_t*>(data);
        out->insert(out->end(), begin, begin + size);
    };
    if (!stbi_write_png_to_func(append, &encoded, image.width, image.height, 4, image.rgba.data(),
                                image.width * 4)) {
        fail(Errc::BadAsset, "cannot write ", path.string(), ": PNG encoding failed");
    }
    writeFileAtomically(path, encoded);
}

void writePng(const fs::path& path, const ImageF& image) {
    if (image.channels != 1 && image.channels != 3 && image.channels != 4) {
        fail(Errc::InvalidArgument, "cannot write ", path.string(),
             ": PNG needs 1, 3 or 4 channels, the image has ", image.channels);
    }
    ImageRGBA8 quantised(image.width, image.height);
    // NaN fails every comparison, so test for it before clamping.
    auto quantise = [](float v) {
        return std::isnan(v) ? std::uint8_t(0)
                             : std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    };
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const float* in = image.pixel(x, y);
            std::uint8_t* out = quantised.pixel(x, y);
            for (int c = 0; c < 3; ++c) {
                out[c] = quantise(in[image.channels == 1 ? 0 : c]);
            }
            out[3] = image.channels == 4 ? quantise(in[3]) : 255;
        }
    }
    writePng(path, quantised);
}

// ---- PFM -------------------------------------------------------------------------------------------

namespace {

std::uint32_t byteSwap(std::uint32_t v) {
    return (v >> 24) | ((v >> 8) & 0xff00u) | ((v << 8) & 0xff0000u) | (v << 24);
}

bool isPfmSpace(std::uint8_t c) {
    return c == ' ' || c == '\n' || c == '\r' || c == '\t';
}

// A cursor over the PFM header that names the file and the field in every error.
struct PfmHeaderReader {
    const fs::path& path;
    std::span<const std::uint8_t> bytes;
    std::size_t position = 0;

    void skipSpace(const char* before) {
        if (position >= bytes.size() || !isPfmSpace(bytes[position])) {
            fail(Errc::BadAsset, "cannot read ", path.string(),
                 ": malformed PFM header (expected white space before the ", before, ")");
        }
        while (position < bytes.size() && isPfmSpace(bytes[position])) {
            ++position;
        }
    }

    std::string token() {
        const std::size_t start = position;
        while (position < bytes.size() && !isPfmSpace(bytes[position]) && position - start < 64) {
            ++position;
        }
        return std::string(bytes.begin() + std::ptrdiff_t(start), bytes.begin() + std::ptrdiff_t(position));
    }

    int size(const char* name) {
        const std::string text = token();
        int value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || error != std::errc() || end != text.data() + text.size() || value <= 0 ||
            value > kMaxImageSide) {
            fail(Errc::BadAsset, "cannot read ", path.string(), ": malformed PFM header (", name, " '", text,
                 "' is not a size from 1 to ", kMaxImageSide, ")");
        }
        return value;
    }
};

} // namespace

void writePfm(const fs::path& path, const ImageF& image) {
    if (image.channels != 1 && image.channels != 3) {
        fail(Errc::InvalidArgument, "cannot write ", path.string(),
             ": PFM stores 1 or 3 channels, the image has ", image.channels);
    }
    if (image.empty()) {
        fail(Errc::InvalidArgument, "cannot write ", path.string(), ": the image is empty");
    }
    const std::string header =
        concat(image.channels == 3 ? "PF" : "Pf", "\n", image.width, " ", image.height, "\n-1\n");
    const std::size_t rowFloats = std::size_t(image.width) * std::size_t(image.channels);
    std::vector<std::uint8_t> bytes(header.begin(), header.end());
    bytes.reserve(header.size() + rowFloats * std::size_t(image.height) * 4);
    // PFM stores the bottom row first.
    for (int y = image.height - 1; y >= 0; --y) {
        const float* row = image.pixel(0, y);
        for (std::size_t i = 0; i < rowFloats; ++i) {
            std::uint32_t bits = std::bit_cast<std::uint32_t>(row[i]);
            if constexpr (std::endian::native == std::endian::big) {
                bits = byteSwap(bits);
            }
            for (int b = 0; b < 4; ++b) {
                bytes.push_back(std::uint8_t(bits >> (8 * b)));
            }
        }
    }
    writeFileAtomically(path, bytes);
}

ImageF readPfm(const fs::path& path) {
    const std::vector<std::uint8_t> bytes = readWholeFile(path);
    PfmHeaderReader reader{path, bytes};
    if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != 'f' && bytes[1] != 'F')) {
        fail(Errc::BadAsset, "cannot read ", path.string(),
             ": not a PFM file (expected 'PF' or 'Pf' at the start)");
    }
    const int channels = bytes[1] == 'F' ? 3 : 1;
    reader.position = 2;
    reader.skipSpace("width");
    const int width = reader.size("width");
    reader.skipSpace("height");
    const int height = reader.size("height");
    reader.skipSpace("scale");
    const std::string scaleText = reader.token();
    double scale = 0.0;
    const auto [end, error] = std::from_chars(scaleText.data(), scaleText.data() + scaleText.size(), scale);
    if (scaleText.empty() || error != std::errc() || end != scaleText.data() + scaleText.size() ||
        !std::isfinite(scale) || scale == 0.0) {
        fail(Errc::BadAsset, "cannot read ", path.string(), ": malformed PFM header (scale '", scaleText,
             "' is not a non-zero number)");
    }
    // Exactly one white-space byte separates the header from the data (the data may start with one).
    if (reader.position >= bytes.size() || !isPfmSpace(bytes[reader.position])) {
        fail(Errc::BadAsset, "cannot read ", path.string(),
             ": malformed PFM header (expected a line break after the scale)");
    }
    ++reader.position;
    const std::size_t floatCount = std::size_t(width) * std::size_t(height) * std::size_t(channels);
    const std::size_t available = bytes.size() - reader.position;
    if (available != floatCount * 4) {
        fail(Errc::BadAsset, "cannot read ", path.string(), ": ", width, " x ", height, " x ", channels,
             " PFM needs ", floatCount * 4, " data bytes, the file has ", available);
    }
    const bool fileLittle = scale < 0.0;
    const bool swap = fileLittle != (std::endian::native == std::endian::little);
    ImageF image(width, height, channels);
    const std::uint8_t* data = bytes.data() + reader.position;
    const std::size_t rowFloats = std::size_t(width) * std::size_t(channels);
    for (int fileRow = 0; fileRow < height; ++fileRow) {
        float* out = image.pixel(0, height - 1 - fileRow);
        for (std::size_t i = 0; i < rowFloats; ++i) {
            std::uint32_t bits = 0;
            std::memcpy(&bits, data + (std::size_t(fileRow) * rowFloats + i) * 4, 4);
            out[i] = std::bit_cast<float>(swap ? byteSwap(bits) : bits);
        }
    }
    return image;
}

// ---- False colour ----------------------------------------------------------------------------------

namespace {

// Turbo (Mikhailov, Google 2019), polynomial approximation by Ruofei Du: perceptually ordered and far
// easier to read for disparity maps than a grey ramp, and needs no lookup table.
std::array<float, 3> turbo(float t) {
    const double x = std::isnan(t) ? 0.0 : std::clamp(double(t), 0.0, 1.0);
    const double x2 = x * x, x3 = x2 * x, x4 = x2 * x2, x5 = x4 * x;
    const double r = 0.13572138 + 4.61539260 * x - 42.66032258 * x2 + 132.13108234 * x3 - 152.94239396 * x4 +
                     59.28637943 * x5;
    const double g =
        0.09140261 + 2.19418839 * x + 4.84296658 * x2 - 14.18503333 * x3 + 4.27729857 * x4 + 2.82956604 * x5;
    const double b = 0.10667330 + 12.64194608 * x - 60.58204836 * x2 + 110.36276771 * x3 - 89.90310912 * x4 +
                     27.34824973 * x5;
    return {float(r), float(g), float(b)};
}

} // namespace

ImageRGBA8 falseColour(const ImageF& map, float min, float max) {
    if (map.channels != 1) {
        fail(Errc::InvalidArgument, "falseColour needs a 1-channel map, this one has ", map.channels,
             " channels");
    }
    ImageRGBA8 result(map.width, map.height);
    const bool degenerate = !(max > min);
    for (int y = 0; y < map.height; ++y) {
        for (int x = 0; x < map.width; ++x) {
            const float v = map.at(x, y);
            std::uint8_t* out = result.pixel(x, y);
            if (std::isnan(v)) {
                out[0] = out[1] = out[2] = 0;
                continue;
            }
            const float t = degenerate ? 0.5f : (v - min) / (max - min);
            const auto colour = turbo(t);
            for (int c = 0; c < 3; ++c) {
                out[c] = std::uint8_t(std::lround(std::clamp(colour[std::size_t(c)], 0.0f, 1.0f) * 255.0f));
            }
        }
    }
    return result;
}

} // namespace lf
