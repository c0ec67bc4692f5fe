#pragma once
// Light field folders built on the fly for loader tests: every view is a flat colour that encodes its
// stored (column, row), so a test can tell where the loader put each file.
#include "Core/Error.hpp"
#include "Core/Image.hpp"
#include "Core/ImageIO.hpp"
#include "Core/TestFiles.hpp"

#include <stb_image_write.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>

namespace lf::test {

inline ImageRGBA8 taggedView(int width, int height, int column, int row) {
    ImageRGBA8 image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = image.pixel(x, y);
            p[0] = std::uint8_t(40 + column * 20);
            p[1] = std::uint8_t(40 + row * 20);
            p[2] = 100;
        }
    }
    return image;
}

// The (column, row) a tagged view was written for; JPEG's small errors round away.
inline std::pair<int, int> viewTag(const ImageRGBA8& image) {
    const std::uint8_t* p = image.pixel(0, 0);
    return {int(std::lround((p[0] - 40) / 20.0)), int(std::lround((p[1] - 40) / 20.0))};
}

inline void writeView(const std::filesystem::path& path, const ImageRGBA8& image) {
    const std::string extension = path.extension().string();
    if (extension == ".jpg" || extension == ".jpeg" || extension == ".JPG") {
        if (!stbi_write_jpg(path.string().c_str(), image.width, image.height, 4, image.rgba.data(), 95)) {
            throw std::runtime_error("fixture: cannot write " + path.string());
        }
    } else {
        writePng(path, image);
    }
}

using NameFunction = std::function<std::string(int column, int row)>;

// Writes columns x rows tagged views named by `name`, each width x height.
inline void writeTaggedGrid(const std::filesystem::path& folder, int columns, int rows,
                            const NameFunction& name, int width = 8, int height = 8) {
    for (int row = 0; row < rows; ++row) {
        for (int column = 0; column < columns; ++column) {
            writeView(folder / name(column, row), taggedView(width, height, column, row));
        }
    }
}

inline std::string rowColumnName(int column, int row) {
    return concat(row, "_", column, ".png");
}

} // namespace lf::test
