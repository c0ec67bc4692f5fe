#include "Codec/CodecNames.hpp"

#include "Core/Error.hpp"

#include <array>
#include <utility>

namespace lf::codec {

namespace {

template <typename Enum, size_t N>
const char* nameOf(const std::array<std::pair<Enum, std::string_view>, N>& table, Enum value) {
    for (const auto& [entry, name] : table) {
        if (entry == value) {
            return name.data(); // the tables hold literals, so they are terminated
        }
    }
    return "unknown";
}

template <typename Enum, size_t N>
Enum parse(const std::array<std::pair<Enum, std::string_view>, N>& table, std::string_view field,
           std::string_view text) {
    std::string accepted;
    for (const auto& [entry, name] : table) {
        if (text == name) {
            return entry;
        }
        accepted += (accepted.empty() ? "" : ", ") + std::string(name);
    }
    fail(Errc::InvalidArgument, field, " '", text, "' is not one of: ", accepted);
}

constexpr std::array<std::pair<VideoCodec, std::string_view>, 2> kCodecs{{
    {VideoCodec::Vp9, "vp9"},
    {VideoCodec::Hevc, "hevc"},
}};
constexpr std::array<std::pair<Scheme, std::string_view>, 4> kSchemes{{
    {Scheme::SingleI, "single-i"},
    {Scheme::AllIntra, "all-intra"},
    {Scheme::Gop, "gop"},
    {Scheme::OneGop, "one-gop"},
}};
constexpr std::array<std::pair<ChromaFormat, std::string_view>, 2> kChroma{{
    {ChromaFormat::Yuv420, "420"},
    {ChromaFormat::Yuv444, "444"},
}};
constexpr std::array<std::pair<YuvMatrix, std::string_view>, 2> kMatrices{{
    {YuvMatrix::Bt601, "bt601"},
    {YuvMatrix::Bt709, "bt709"},
}};
constexpr std::array<std::pair<YuvRange, std::string_view>, 2> kRanges{{
    {YuvRange::Limited, "limited"},
    {YuvRange::Full, "full"},
}};

} // namespace

const char* codecName(VideoCodec codec) {
    return nameOf(kCodecs, codec);
}
const char* schemeName(Scheme scheme) {
    return nameOf(kSchemes, scheme);
}
const char* chromaName(ChromaFormat chroma) {
    return nameOf(kChroma, chroma);
}
const char* matrixName(YuvMatrix matrix) {
    return nameOf(kMatrices, matrix);
}
const char* rangeName(YuvRange range) {
    return nameOf(kRanges, range);
}

std::span<const std::pair<VideoCodec, std::string_view>> codecNames() {
    return kCodecs;
}
std::span<const std::pair<ChromaFormat, std::string_view>> chromaNames() {
    return kChroma;
}
std::span<const std::pair<YuvMatrix, std::string_view>> matrixNames() {
    return kMatrices;
}
std::span<const std::pair<YuvRange, std::string_view>> rangeNames() {
    return kRanges;
}

VideoCodec parseCodec(std::string_view text) {
    return parse(kCodecs, "codec", text);
}
Scheme parseScheme(std::string_view text) {
    return parse(kSchemes, "scheme", text);
}
ChromaFormat parseChroma(std::string_view text) {
    return parse(kChroma, "chroma format", text);
}
YuvMatrix parseMatrix(std::string_view text) {
    return parse(kMatrices, "YUV matrix", text);
}
YuvRange parseRange(std::string_view text) {
    return parse(kRanges, "YUV range", text);
}

std::string schemeLabel(Scheme scheme, int gopLength) {
    if (scheme == Scheme::Gop) {
        return "gop-" + std::to_string(gopLength);
    }
    return schemeName(scheme);
}

} // namespace lf::codec
