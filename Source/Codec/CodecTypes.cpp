#include "Codec/CodecTypes.hpp"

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

} // namespace lf::codec
