#include "Textures.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace lf::content {
namespace {

std::uint32_t hash(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
    std::uint32_t h = x * 374761393u + y * 668265263u + seed * 2246822519u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return h ^ (h >> 16);
}

float lattice(int x, int y, int period, std::uint32_t seed) {
    const auto wrap = [period](int v) {
        return std::uint32_t(((v % period) + period) % period);
    };
    return float(hash(wrap(x), wrap(y), seed) & 0xffffu) / 65535.0f;
}

// Tileable value noise at `period` cells across the texture.
float valueNoise(float u, float v, int period, std::uint32_t seed) {
    const float x = u * float(period), y = v * float(period);
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    float fx = x - float(x0), fy = y - float(y0);
    fx = fx * fx * (3.0f - 2.0f * fx);
    fy = fy * fy * (3.0f - 2.0f * fy);
    const float a = lattice(x0, y0, period, seed), b = lattice(x0 + 1, y0, period, seed);
    const float c = lattice(x0, y0 + 1, period, seed), d = lattice(x0 + 1, y0 + 1, period, seed);
    return (a + (b - a) * fx) + ((c + (d - c) * fx) - (a + (b - a) * fx)) * fy;
}

float fractal(float u, float v, int octaves, std::uint32_t seed) {
    float sum = 0.0f, weight = 0.5f, total = 0.0f;
    int period = 4;
    for (int o = 0; o < octaves; ++o) {
        sum += weight * valueNoise(u, v, period, seed + std::uint32_t(o));
        total += weight;
        weight *= 0.5f;
        period *= 2;
    }
    return sum / total;
}

void put(ImageRGBA8& image, int x, int y, glm::vec3 colour) {
    std::uint8_t* p = image.pixel(x, y);
    for (int c = 0; c < 3; ++c)
        p[c] = std::uint8_t(std::clamp(colour[c], 0.0f, 1.0f) * 255.0f + 0.5f);
    p[3] = 255;
}

} // namespace

ImageRGBA8 noiseTexture(int size, glm::vec3 dark, glm::vec3 light, int octaves, std::uint32_t seed) {
    ImageRGBA8 image(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float n =
                fractal((float(x) + 0.5f) / float(size), (float(y) + 0.5f) / float(size), octaves, seed);
            put(image, x, y, glm::mix(dark, light, n));
        }
    return image;
}

ImageRGBA8 brickTexture(int size, glm::vec3 brick, glm::vec3 mortar, std::uint32_t seed) {
    ImageRGBA8 image(size, size);
    const int rows = 8, columns = 4;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float v = float(y) / float(size) * float(rows);
            const int row = int(v);
            const float u = float(x) / float(size) * float(columns) + (row % 2 ? 0.5f : 0.0f);
            const int column = int(u) % columns;
            const float fu = u - std::floor(u), fv = v - float(row);
            // Soft joints: a ramp instead of a hard line, so the texture stays band-limited.
            const float edge = std::min({fu, 1.0f - fu, fv * 0.5f, (1.0f - fv) * 0.5f});
            const float joint = 1.0f - std::clamp((edge - 0.01f) / 0.05f, 0.0f, 1.0f);
            const float tint = 0.85f + 0.3f * lattice(column, row, 64, seed);
            const float grain =
                0.9f + 0.2f * fractal(float(x) / float(size), float(y) / float(size), 4, seed + 9);
            put(image, x, y, glm::mix(brick * tint, mortar, joint) * grain);
        }
    return image;
}

ImageRGBA8 plankTexture(int size, glm::vec3 wood, std::uint32_t seed) {
    ImageRGBA8 image(size, size);
    const int planks = 6;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float u = float(x) / float(size) * float(planks);
            const int plank = int(u);
            const float v = float(y) / float(size);
            const float grain =
                0.5f + 0.5f * std::sin(16.0f * v +
                                       6.0f * fractal(u / float(planks), v, 3, seed + std::uint32_t(plank)));
            const float shade = 0.75f + 0.25f * grain + 0.1f * lattice(plank, 0, 64, seed);
            const float fu = u - float(plank);
            const float gap = 1.0f - std::clamp(std::min(fu, 1.0f - fu) / 0.04f, 0.0f, 1.0f);
            put(image, x, y, wood * glm::mix(shade, 0.5f, gap));
        }
    return image;
}

ImageRGBA8 printTexture(int size, std::uint32_t seed) {
    ImageRGBA8 image(size, size);
    const glm::vec3 paper(0.93f, 0.9f, 0.82f), ink(0.38f, 0.36f, 0.42f);
    const int lineHeight = std::max(4, size / 14);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const int line = y / lineHeight;
            const int inLine = y % lineHeight;
            const int word = x / std::max(3, size / 24);
            const bool margin =
                x < size / 12 || x > size - size / 12 || y < size / 12 || y > size - size / 12;
            const bool letterRow = inLine >= lineHeight / 4 && inLine < lineHeight * 3 / 4;
            const bool letter = (hash(std::uint32_t(word), std::uint32_t(line), seed) % 5) != 0 &&
                                (hash(std::uint32_t(x / 5), std::uint32_t(line), seed + 1) % 3) != 0;
            const bool isInk = !margin && letterRow && letter;
            put(image, x, y, isInk ? ink : paper);
        }
    return image;
}

ImageRGBA8 tileTexture(int size, int cells, glm::vec3 a, glm::vec3 b) {
    ImageRGBA8 image(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            // A checker whose cells blend over a ramp: band-limited, so resampled views stay close to it.
            const float u = (float(x) + 0.5f) / float(size) * float(cells) * glm::pi<float>();
            const float v = (float(y) + 0.5f) / float(size) * float(cells) * glm::pi<float>();
            const float s = std::clamp(2.5f * std::sin(u) * std::sin(v), -1.0f, 1.0f);
            put(image, x, y, glm::mix(b, a, 0.5f + 0.5f * s));
        }
    return image;
}

} // namespace lf::content
