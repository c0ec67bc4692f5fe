#include "Asset/SyntheticScene.hpp"

#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace lf {

namespace {

// SplitMix64: tiny and fully specified, unlike std::uniform_real_distribution whose output differs
// between standard libraries.
struct SplitMix64 {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    double uniform(double low, double high) { return low + (high - low) * double(next() >> 11) * 0x1.0p-53; }
};

void requireRenderableGrid(const GridMetadata& grid) {
    if (grid.columns < 1 || grid.rows < 1 || grid.width < 1 || grid.height < 1 ||
        grid.width > kMaxImageSide || grid.height > kMaxImageSide) {
        fail(Errc::InvalidArgument, "cannot render a synthetic light field of ", grid.columns, " x ",
             grid.rows, " views of ", grid.width, " x ", grid.height, " px");
    }
    if (!(grid.spacingX > 0.0) || !(grid.spacingY > 0.0)) {
        fail(Errc::InvalidArgument, "cannot render a synthetic light field with spacing ", grid.spacingX,
             " x ", grid.spacingY);
    }
}

// Shared by colour and disparity rendering: for every pixel of the view at (column, row), the layer
// it shows (or none) and the centre-view point it shows.
template <typename Visit>
void forEachPixel(const SyntheticScene& scene, const GridMetadata& grid, float column, float row,
                  Visit visit) {
    requireRenderableGrid(grid);
    const double offsetX = double(column) - double(grid.columns - 1) / 2.0;
    const double offsetY = grid.rowRatio() * (double(row) - double(grid.rows - 1) / 2.0);
    for (int y = 0; y < grid.height; ++y) {
        for (int x = 0; x < grid.width; ++x) {
            const SyntheticLayer* front = nullptr;
            double frontX = 0.0, frontY = 0.0;
            for (const SyntheticLayer& layer : scene.layers) {
                if (front && layer.disparity <= front->disparity) {
                    continue;
                }
                const double px = double(x) + 0.5 + double(layer.disparity) * offsetX;
                const double py = double(y) + 0.5 + double(layer.disparity) * offsetY;
                const bool covers = !layer.rect || (px >= layer.rect->x0 && px < layer.rect->x1 &&
                                                    py >= layer.rect->y0 && py < layer.rect->y1);
                if (covers) {
                    front = &layer;
                    frontX = px;
                    frontY = py;
                }
            }
            visit(x, y, front, frontX, frontY);
        }
    }
}

} // namespace

std::array<float, 3> SyntheticTexture::colourAt(double x, double y) const {
    std::array<double, 3> colour = {base[0], base[1], base[2]};
    for (const TextureWave& wave : waves) {
        const double s =
            std::sin(2.0 * std::numbers::pi * (wave.frequencyX * x + wave.frequencyY * y) + wave.phase);
        for (std::size_t c = 0; c < 3; ++c) {
            colour[c] += double(wave.amplitude[c]) * s;
        }
    }
    return {float(colour[0]), float(colour[1]), float(colour[2])};
}

SyntheticTexture randomTexture(std::uint64_t seed, int waveCount, double minPeriod, double maxPeriod) {
    if (waveCount < 0 || !(minPeriod >= 2.0) || maxPeriod < minPeriod) {
        fail(Errc::InvalidArgument,
             "randomTexture needs waveCount >= 0 and 2 <= minPeriod <= maxPeriod, got ", waveCount, ", ",
             minPeriod, ", ", maxPeriod);
    }
    SplitMix64 random{seed};
    SyntheticTexture texture;
    for (float& channel : texture.base) {
        channel = float(random.uniform(0.35, 0.65));
    }
    for (int i = 0; i < waveCount; ++i) {
        TextureWave wave;
        const double period = random.uniform(minPeriod, maxPeriod);
        const double angle = random.uniform(0.0, 2.0 * std::numbers::pi);
        wave.frequencyX = std::cos(angle) / period;
        wave.frequencyY = std::sin(angle) / period;
        wave.phase = random.uniform(0.0, 2.0 * std::numbers::pi);
        // The amplitudes sum to at most 0.3 per channel, so base ± sum stays inside [0.05, 0.95].
        for (float& amplitude : wave.amplitude) {
            amplitude = float(0.3 / waveCount * random.uniform(0.5, 1.0));
        }
        texture.waves.push_back(wave);
    }
    return texture;
}

SyntheticScene planeScene(float disparity, std::uint64_t seed) {
    return {{SyntheticLayer{disparity, std::nullopt, randomTexture(seed)}}};
}

SyntheticScene layeredScene(int width, int height, std::uint64_t seed) {
    const double w = width, h = height;
    SyntheticScene scene;
    scene.layers.push_back({-1.0f, std::nullopt, randomTexture(seed)});
    scene.layers.push_back({0.5f, LayerRect{0.15 * w, 0.2 * h, 0.6 * w, 0.65 * h}, randomTexture(seed + 1)});
    scene.layers.push_back({1.5f, LayerRect{0.45 * w, 0.45 * h, 0.85 * w, 0.8 * h}, randomTexture(seed + 2)});
    return scene;
}

ImageF renderSyntheticView(const SyntheticScene& scene, const GridMetadata& grid, float column, float row) {
    ImageF image(grid.width, grid.height, 4);
    forEachPixel(scene, grid, column, row,
                 [&](int x, int y, const SyntheticLayer* layer, double px, double py) {
                     float* out = image.pixel(x, y);
                     const auto colour =
                         layer ? layer->texture.colourAt(px, py) : std::array<float, 3>{0.0f, 0.0f, 0.0f};
                     out[0] = colour[0];
                     out[1] = colour[1];
                     out[2] = colour[2];
                     out[3] = 1.0f;
                 });
    return image;
}

ImageF syntheticDisparity(const SyntheticScene& scene, const GridMetadata& grid, float column, float row) {
    ImageF map(grid.width, grid.height, 1);
    forEachPixel(scene, grid, column, row, [&](int x, int y, const SyntheticLayer* layer, double, double) {
        map.at(x, y) = layer ? layer->disparity : std::numeric_limits<float>::quiet_NaN();
    });
    return map;
}

LightField makeSyntheticLightField(const SyntheticScene& scene, GridMetadata grid) {
    requireRenderableGrid(grid);
    if (!grid.focusRange && !scene.layers.empty()) {
        const auto [low, high] = std::minmax_element(
            scene.layers.begin(), scene.layers.end(),
            [](const SyntheticLayer& a, const SyntheticLayer& b) { return a.disparity < b.disparity; });
        // A scan needs min < max: a single plane gets a 1 px margin on both sides.
        const float margin = low->disparity < high->disparity ? 0.0f : 1.0f;
        grid.focusRange = FocusRange{low->disparity - margin, high->disparity + margin};
    }
    LightField lightField;
    lightField.grid = grid;
    lightField.views.reserve(std::size_t(grid.viewCount()));
    for (int row = 0; row < grid.rows; ++row) {
        for (int column = 0; column < grid.columns; ++column) {
            lightField.views.push_back(toRGBA8(renderSyntheticView(scene, grid, float(column), float(row))));
        }
    }
    return lightField;
}

} // namespace lf
