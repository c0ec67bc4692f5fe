// Lossless map packets (docs/asset-format.md, "View-disparity section"): a map's codes predicted from their
// decoded neighbours (LOCO-I's median edge detector: exact on planes, never across an edge it can see), the
// residuals zigzagged and Deflated. Each packet stands alone, so any view's map is one packet.
#include "Asset/Lfa/LfaCompression.hpp"
#include "Asset/Lfa/LfaSections.hpp"
#include "Core/Error.hpp"

#include <algorithm>

namespace lf::lfa {

namespace {

// The median edge detector of LOCO-I / JPEG-LS: left a, up b, up-left c.
int predict(const std::vector<std::uint16_t>& codes, int width, int x, int y) {
    const auto at = [&](int px, int py) {
        return int(codes[std::size_t(py) * std::size_t(width) + std::size_t(px)]);
    };
    if (y == 0) {
        return x == 0 ? 0 : at(x - 1, 0);
    }
    if (x == 0) {
        return at(0, y - 1);
    }
    const int a = at(x - 1, y), b = at(x, y - 1), c = at(x - 1, y - 1);
    if (c >= std::max(a, b)) {
        return std::min(a, b);
    }
    if (c <= std::min(a, b)) {
        return std::max(a, b);
    }
    return a + b - c;
}

// The residual modulo 2^bits, as the signed value nearest zero, zigzagged (0, -1, 1, -2 ... -> 0, 1, 2, 3
// ...): it fits the bit depth, and small residuals of either sign stay small.
std::uint16_t zigzag(int residual, int bits) {
    const int half = 1 << (bits - 1);
    const int wrapped = ((residual + half) & ((1 << bits) - 1)) - half;
    return std::uint16_t(wrapped >= 0 ? 2 * wrapped : -2 * wrapped - 1);
}

int unzigzag(std::uint16_t value) {
    return (value & 1) != 0 ? -int((value + 1) / 2) : int(value / 2);
}

bool wide(const CodedMaps& maps) {
    return maps.stream.bitDepth > 8;
}

} // namespace

std::vector<std::uint8_t> encodeLosslessMap(const ImageF& map, const CodedMaps& maps) {
    const std::vector<std::uint16_t> codes = mapCodes(map, maps);
    const int width = maps.stream.width;
    const std::size_t count = codes.size();
    // Low bytes, then (codes wider than 8 bits) high bytes: Deflate finds the runs of each plane.
    std::vector<std::uint8_t> planes(count * (wide(maps) ? 2 : 1));
    for (int y = 0; y < maps.stream.height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(width) + std::size_t(x);
            const std::uint16_t residual =
                zigzag(int(codes[i]) - predict(codes, width, x, y), maps.stream.bitDepth);
            planes[i] = std::uint8_t(residual & 0xff);
            if (wide(maps)) {
                planes[count + i] = std::uint8_t(residual >> 8);
            }
        }
    }
    return deflate(planes);
}

ImageF decodeLosslessMap(std::span<const std::uint8_t> packet, const CodedMaps& maps,
                         const std::string& what) {
    const int width = maps.stream.width;
    const std::size_t count = std::size_t(width) * std::size_t(maps.stream.height);
    const std::vector<std::uint8_t> planes = inflate(packet, count * (wide(maps) ? 2 : 1), what);
    const int top = (1 << maps.stream.bitDepth) - 1;
    std::vector<std::uint16_t> codes(count);
    for (int y = 0; y < maps.stream.height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(width) + std::size_t(x);
            const auto residual =
                std::uint16_t(planes[i] | (wide(maps) ? std::uint16_t(planes[count + i] << 8) : 0));
            if (residual > top) {
                fail(Errc::BadAsset, what, ": sample ", x, ",", y, " holds residual ", residual,
                     ", outside the ", maps.stream.bitDepth, "-bit codes' 0..", top);
            }
            codes[i] = std::uint16_t((predict(codes, width, x, y) + unzigzag(residual)) & top);
        }
    }
    return mapValues(codes, maps);
}

} // namespace lf::lfa
