#include "Codec/BitReader.hpp"

#include "Core/Error.hpp"

namespace lf::codec {

BitReader::BitReader(std::span<const uint8_t> bytes, size_t bitPosition)
    : bytes_(bytes), position_(bitPosition) {
    if (bitPosition > bytes.size() * 8) {
        fail(Errc::BadAsset, "bit reader start ", bitPosition, " lies beyond the ", bytes.size(),
             "-byte buffer");
    }
}

uint32_t BitReader::bits(int count) {
    if (count < 0 || count > 32) {
        fail(Errc::InvalidArgument, "cannot read ", count, " bits at once");
    }
    if (size_t(count) > remaining()) {
        fail(Errc::BadAsset, "bitstream truncated: needed ", count, " bits at bit ", position_, " of ",
             bytes_.size() * 8);
    }
    uint32_t value = 0;
    for (int i = 0; i < count; ++i) {
        const uint8_t byte = bytes_[position_ >> 3];
        value = (value << 1) | uint32_t((byte >> (7 - (position_ & 7))) & 1);
        ++position_;
    }
    return value;
}

uint32_t BitReader::ue() {
    int leadingZeros = 0;
    while (!flag()) {
        if (++leadingZeros > 31) {
            fail(Errc::BadAsset, "invalid exp-Golomb code at bit ", position_,
                 " (more than 31 leading zeros)");
        }
    }
    if (leadingZeros == 0) {
        return 0;
    }
    return uint32_t((uint64_t(1) << leadingZeros) - 1 + bits(leadingZeros));
}

int32_t BitReader::se() {
    const uint32_t code = ue();
    const int32_t magnitude = int32_t((code + 1) / 2);
    return (code & 1) ? magnitude : -magnitude;
}

void BitReader::skip(size_t count) {
    if (count > remaining()) {
        fail(Errc::BadAsset, "bitstream truncated: cannot skip ", count, " bits at bit ", position_);
    }
    position_ += count;
}

} // namespace lf::codec
