#include "Codec/CodecTypes.hpp"

#include "Core/Error.hpp"

namespace lf::codec {

int YuvFrame::planeWidth(int plane) const {
    if (plane == 0 || chroma == ChromaFormat::Yuv444) {
        return width;
    }
    return (width + 1) / 2;
}

int YuvFrame::planeHeight(int plane) const {
    if (plane == 0 || chroma == ChromaFormat::Yuv444) {
        return height;
    }
    return (height + 1) / 2;
}

size_t YuvFrame::byteSize() const {
    const size_t bytesPerSample = bitDepth > 8 ? 2 : 1;
    size_t samples = 0;
    for (int plane = 0; plane < 3; ++plane) {
        samples += size_t(planeWidth(plane)) * size_t(planeHeight(plane));
    }
    return samples * bytesPerSample;
}

void validateStreamDescription(const StreamDescription& d) {
    if (d.codec != VideoCodec::Vp9 && d.codec != VideoCodec::Hevc) {
        fail(Errc::BadAsset, "stream codec ", int(d.codec), " is unknown (1 = VP9, 2 = HEVC)");
    }
    if (d.scheme < Scheme::SingleI || d.scheme > Scheme::OneGop) {
        fail(Errc::BadAsset, "stream scheme ", int(d.scheme), " is unknown (1..4)");
    }
    if (d.chroma != ChromaFormat::Yuv420 && d.chroma != ChromaFormat::Yuv444) {
        fail(Errc::BadAsset, "stream chroma format ", int(d.chroma), " is unknown (1 = 4:2:0, 2 = 4:4:4)");
    }
    if (d.bitDepth != 8 && d.bitDepth != 10) {
        fail(Errc::BadAsset, "stream bit depth ", d.bitDepth, " is not supported (8 or 10)");
    }
    if (d.matrix != YuvMatrix::Bt601 && d.matrix != YuvMatrix::Bt709) {
        fail(Errc::BadAsset, "stream YUV matrix ", int(d.matrix), " is unknown (1 = BT.601, 2 = BT.709)");
    }
    if (d.range != YuvRange::Limited && d.range != YuvRange::Full) {
        fail(Errc::BadAsset, "stream YUV range ", int(d.range), " is unknown (1 = limited, 2 = full)");
    }
    constexpr int kMaxSide = 16384;
    if (d.width < 1 || d.height < 1 || d.width > kMaxSide || d.height > kMaxSide) {
        fail(Errc::BadAsset, "stream view size ", d.width, " x ", d.height, " is outside 1..", kMaxSide);
    }
    if (d.chroma == ChromaFormat::Yuv420 && (d.width % 2 != 0 || d.height % 2 != 0)) {
        fail(Errc::BadAsset, "stream view size ", d.width, " x ", d.height,
             " is odd, which 4:2:0 streams never are");
    }
    if (d.scheme == Scheme::Gop && d.gopLength < 1) {
        fail(Errc::BadAsset, "GOP stream has GOP length ", d.gopLength);
    }
}

} // namespace lf::codec
