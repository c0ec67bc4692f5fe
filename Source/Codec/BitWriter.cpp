#include "Codec/BitWriter.hpp"

#include "Core/Error.hpp"

namespace lf::codec {

void BitWriter::bits(uint32_t value, int count) {
    if (count < 0 || count > 32) {
        fail(Errc::InvalidArgument, "cannot write ", count, " bits at once");
    }
    for (int i = count - 1; i >= 0; --i) {
        if ((position_ & 7) == 0) {
            bytes_.push_back(0);
        }
        if ((value >> i) & 1) {
            bytes_.back() = uint8_t(bytes_.back() | (0x80u >> (position_ & 7)));
        }
        ++position_;
    }
}

void BitWriter::ue(uint32_t value) {
    if (value == 0xFFFFFFFFu) {
        fail(Errc::InvalidArgument, "exp-Golomb value ", value, " is too large");
    }
    const uint64_t coded = uint64_t(value) + 1;
    int length = 0;
    while ((coded >> (length + 1)) != 0) {
        ++length;
    }
    bits(0, length); // coded < 2^32, so length <= 31 and the value fits one call
    bits(uint32_t(coded), length + 1);
}

void BitWriter::se(int32_t value) {
    ue(value > 0 ? uint32_t(value) * 2 - 1 : uint32_t(-int64_t(value)) * 2);
}

void BitWriter::copy(std::span<const uint8_t> source, size_t from, size_t to) {
    if (from > to || to > source.size() * 8) {
        fail(Errc::InvalidArgument, "bit copy [", from, ", ", to, ") lies outside the ", source.size(),
             "-byte source");
    }
    for (size_t position = from; position < to; ++position) {
        flag(((source[position >> 3] >> (7 - (position & 7))) & 1) != 0);
    }
}

void BitWriter::trailingBits() {
    flag(true);
    while ((position_ & 7) != 0) {
        flag(false);
    }
}

void overwriteBits(std::span<uint8_t> bytes, size_t position, uint32_t value, int count) {
    if (count < 0 || count > 32 || position + size_t(count) > bytes.size() * 8) {
        fail(Errc::InvalidArgument, "bit field of ", count, " bits at bit ", position, " does not fit ",
             bytes.size(), " bytes");
    }
    for (int i = 0; i < count; ++i) {
        const size_t bit = position + size_t(i);
        const uint8_t mask = uint8_t(0x80u >> (bit & 7));
        if ((value >> (count - 1 - i)) & 1) {
            bytes[bit >> 3] = uint8_t(bytes[bit >> 3] | mask);
        } else {
            bytes[bit >> 3] = uint8_t(bytes[bit >> 3] & ~mask);
        }
    }
}

} // namespace lf::codec
