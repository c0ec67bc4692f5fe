// The .lfa metadata block (docs/asset-format.md, "Metadata"): grid, camera, colour space, codec and
// cooker. Every value is checked before it is used: a reader must never size an allocation or a loop
// from an unchecked field.
#include "Asset/Lfa/LfaBytes.hpp"
#include "Asset/Lfa/LfaSections.hpp"

#include <cmath>
#include <numbers>

namespace lf::lfa {

namespace {

std::span<const std::uint8_t> asBytes(const std::string& text) {
    return {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()};
}

std::string asText(std::span<const std::uint8_t> bytes) {
    return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

std::uint32_t checkedCount(ByteReader& in, const char* field, std::uint32_t min, std::uint32_t max) {
    const std::uint32_t value = in.u32(field);
    if (value < min || value > max) {
        fail(Errc::BadAsset, in.block(), ": ", field, " ", value, " is outside ", min, "..", max);
    }
    return value;
}

double checkedReal(ByteReader& in, const char* field, double min, double max, bool minExclusive) {
    const double value = in.f64(field);
    if (!std::isfinite(value) || value < min || (minExclusive && value == min) || value > max) {
        fail(Errc::BadAsset, in.block(), ": ", field, " ", value, " is outside ", minExclusive ? "(" : "[",
             min, ", ", max, "]");
    }
    return value;
}

template <typename Enum>
Enum checkedEnum(ByteReader& in, const char* field, std::initializer_list<Enum> allowed) {
    const std::uint8_t value = in.u8(field);
    for (Enum candidate : allowed) {
        if (std::uint8_t(candidate) == value) {
            return candidate;
        }
    }
    fail(Errc::BadAsset, in.block(), ": ", field, " has the unknown value ", int(value));
}

} // namespace

std::vector<std::uint8_t> encodeMetadata(const Metadata& m) {
    const GridMetadata& g = m.grid;
    const codec::StreamDescription& s = m.stream;
    ByteWriter out;
    out.u32(std::uint32_t(g.columns));
    out.u32(std::uint32_t(g.rows));
    out.u32(std::uint32_t(g.width));
    out.u32(std::uint32_t(g.height));
    out.u32(m.timeFrames);
    out.u32(s.referenceView);
    out.f64(g.spacingX);
    out.f64(g.spacingY);
    out.f64(g.fovX);
    out.f64(g.d0);
    out.f32(g.focusRange ? g.focusRange->min : 0.0f);
    out.f32(g.focusRange ? g.focusRange->max : 0.0f);
    out.u8(g.focusRange ? 1 : 0);
    out.u8(std::uint8_t(s.codec));
    out.u8(std::uint8_t(s.scheme));
    out.u8(std::uint8_t(s.chroma));
    out.u8(std::uint8_t(s.bitDepth));
    out.u8(std::uint8_t(s.matrix));
    out.u8(std::uint8_t(s.range));
    out.u8(0); // reserved
    out.u32(s.gopLength);
    out.blob(s.codecPrivate);
    out.blob(asBytes(m.cookerVersion));
    out.blob(asBytes(m.cookerParameters));
    return std::move(out.bytes());
}

Metadata decodeMetadata(std::span<const std::uint8_t> bytes, std::uint16_t minor, const std::string& name) {
    using namespace codec;
    ByteReader in(bytes, name + ": metadata");
    Metadata m;
    GridMetadata& g = m.grid;
    StreamDescription& s = m.stream;
    g.columns = int(checkedCount(in, "columns", 2, kMaxGridSide));
    g.rows = int(checkedCount(in, "rows", 2, kMaxGridSide));
    g.width = int(checkedCount(in, "view width", 1, kMaxViewSide));
    g.height = int(checkedCount(in, "view height", 1, kMaxViewSide));
    m.timeFrames = checkedCount(in, "time frames", 1, kMaxTimeFrames);
    s.referenceView = checkedCount(in, "reference view", 0, std::uint32_t(g.viewCount() - 1));
    g.spacingX = checkedReal(in, "spacing x", 0.0, 1e6, true);
    g.spacingY = checkedReal(in, "spacing y", 0.0, 1e6, true);
    g.fovX = checkedReal(in, "fov x", 0.0, std::numbers::pi, false);
    g.d0 = checkedReal(in, "d0", -1e6, 1e6, false);
    const float focusMin = in.f32("focus min");
    const float focusMax = in.f32("focus max");
    const std::uint8_t hasRange = in.u8("has focus range");
    if (hasRange > 1) {
        fail(Errc::BadAsset, in.block(), ": has focus range is ", int(hasRange), ", expected 0 or 1");
    }
    if (hasRange == 1) {
        if (!std::isfinite(focusMin) || !std::isfinite(focusMax) || !(focusMin < focusMax)) {
            fail(Errc::BadAsset, in.block(), ": focus range ", focusMin, " .. ", focusMax,
                 " is not a finite MIN < MAX");
        }
        g.focusRange = FocusRange{focusMin, focusMax};
    }
    s.codec = checkedEnum(in, "codec", {VideoCodec::Vp9, VideoCodec::Hevc});
    s.scheme = checkedEnum(in, "scheme", {Scheme::SingleI, Scheme::AllIntra, Scheme::Gop, Scheme::OneGop});
    s.chroma = checkedEnum(in, "chroma format", {ChromaFormat::Yuv420, ChromaFormat::Yuv444});
    s.bitDepth = in.u8("bit depth");
    if (s.bitDepth != 8 && s.bitDepth != 10) {
        fail(Errc::BadAsset, in.block(), ": bit depth ", s.bitDepth, " is not 8 or 10");
    }
    s.matrix = checkedEnum(in, "YUV matrix", {YuvMatrix::Bt601, YuvMatrix::Bt709});
    s.range = checkedEnum(in, "YUV range", {YuvRange::Limited, YuvRange::Full});
    in.skip(1, "reserved");
    s.gopLength = in.u32("GOP length");
    if (s.scheme == Scheme::Gop && (s.gopLength < 1 || s.gopLength > std::uint32_t(g.viewCount()))) {
        fail(Errc::BadAsset, in.block(), ": GOP length ", s.gopLength, " is outside 1..", g.viewCount());
    }
    const auto codecPrivate = in.blob("codec private data", kMaxBlobSize);
    s.codecPrivate.assign(codecPrivate.begin(), codecPrivate.end());
    m.cookerVersion = asText(in.blob("cooker version", kMaxBlobSize));
    m.cookerParameters = asText(in.blob("cooker parameters", kMaxBlobSize));
    if (minor <= kMinorVersion && in.remaining() != 0) {
        fail(Errc::BadAsset, in.block(), ": ", in.remaining(), " unexpected bytes after the last field");
    }
    // A newer minor version may have appended fields: they are skipped.
    s.width = g.width;
    s.height = g.height;
    return m;
}

} // namespace lf::lfa
