#pragma once
// MSB-first bit reader over an RBSP (emulation-prevention bytes already removed), with the H.265
// exp-Golomb codes ue(v) and se(v). Reading past the end throws lf::Error: a truncated parameter set or
// slice header is bad input, not a crash.
#include <cstddef>
#include <cstdint>
#include <span>

namespace lf::codec {

class BitReader {
public:
    explicit BitReader(std::span<const uint8_t> bytes, size_t bitPosition = 0);

    uint32_t bits(int count); // 0..32 bits, u(n)
    bool flag() { return bits(1) != 0; }
    uint32_t ue(); // ue(v), up to 2^32 - 2
    int32_t se();  // se(v)
    void skip(size_t count);

    size_t position() const { return position_; } // in bits from the start
    size_t remaining() const { return bytes_.size() * 8 - position_; }

private:
    std::span<const uint8_t> bytes_;
    size_t position_ = 0;
};

} // namespace lf::codec
