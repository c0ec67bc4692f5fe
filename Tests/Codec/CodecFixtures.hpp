#pragma once
// A small grid for codec tests: 5 x 5 views of 64 x 64 px of the layered synthetic scene (parallax
// between views, so P-frames have motion to predict), and helpers to encode and decode it.
#include "Asset/SyntheticScene.hpp"
#include "Codec/Encoder.hpp"
#include "Codec/FfmpegLog.hpp"
#include "Codec/ViewDecoder.hpp"
#include "Codec/YuvConversion.hpp"
#include "Core/Image.hpp"
#include "Core/Metrics.hpp"
#include "TestGrids.hpp"

#include <memory>
#include <vector>

namespace lf::test {

inline constexpr int kCodecGridSide = 5;
inline constexpr int kCodecViewSide = 64;

inline const std::vector<ImageRGBA8>& codecViews() {
    static const std::vector<ImageRGBA8> views = [] {
        codec::limitFfmpegLogToErrors(); // the test process owns FFmpeg's log: no encoder banners
        const GridMetadata grid = smallGrid(kCodecGridSide, kCodecGridSide, kCodecViewSide, kCodecViewSide);
        return makeSyntheticLightField(layeredScene(kCodecViewSide, kCodecViewSide), grid).views;
    }();
    return views;
}

inline codec::EncodedStream encodeTestGrid(const codec::EncodeSettings& settings) {
    return codec::encodeViews(codecViews(), kCodecGridSide, kCodecGridSide, settings);
}

inline codec::PacketFetcher fetcherOf(const codec::EncodedStream& stream) {
    return [&stream](uint32_t index) {
        return stream.packets.at(index).bytes;
    };
}

inline std::vector<codec::PacketInfo> packetInfos(const codec::EncodedStream& stream) {
    std::vector<codec::PacketInfo> infos;
    for (const auto& packet : stream.packets) {
        infos.push_back(packet.info);
    }
    return infos;
}

inline std::unique_ptr<codec::ViewDecoder> makeDecoder(const codec::EncodedStream& stream,
                                                       const codec::DecoderOptions& options = {}) {
    const std::vector<codec::PacketInfo> infos = packetInfos(stream);
    return std::make_unique<codec::ViewDecoder>(stream.description, infos, fetcherOf(stream), options);
}

inline ImageRGBA8 toRgb(const codec::YuvFrame& frame, const codec::StreamDescription& description) {
    return codec::yuvToRgb(frame, description.matrix, description.range);
}

inline double psnrRgb(const ImageRGBA8& a, const ImageRGBA8& b) {
    return psnr(toFloat(a), toFloat(b));
}

inline bool samePlanes(const codec::YuvFrame& a, const codec::YuvFrame& b) {
    if (a.width != b.width || a.height != b.height || a.chroma != b.chroma || a.bitDepth != b.bitDepth) {
        return false;
    }
    for (int plane = 0; plane < 3; ++plane) {
        if (a.planes8[plane] != b.planes8[plane] || a.planes16[plane] != b.planes16[plane]) {
            return false;
        }
    }
    return true;
}

} // namespace lf::test
