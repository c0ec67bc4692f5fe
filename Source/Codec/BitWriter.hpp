#pragma once
// MSB-first bit writer with ue(v) / se(v), and an in-place overwrite of a fixed-width field (what the
// HEVC slice patch needs: the patched fields keep their width, so nothing after them moves).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace lf::codec {

class BitWriter {
public:
    void bits(uint32_t value, int count); // the low `count` bits of value, 0..32
    void flag(bool value) { bits(value ? 1u : 0u, 1); }
    void ue(uint32_t value);
    void se(int32_t value);
    // Copies bits [from, to) of `source` (MSB-first bit positions).
    void copy(std::span<const uint8_t> source, size_t from, size_t to);
    // rbsp_trailing_bits(): a one, then zeros to the byte boundary.
    void trailingBits();

    size_t position() const { return position_; }
    const std::vector<uint8_t>& bytes() const { return bytes_; }

private:
    std::vector<uint8_t> bytes_;
    size_t position_ = 0;
};

// Writes the low `count` bits of `value` at bit `position` of `bytes`, leaving every other bit as it is.
// Throws lf::Error when the field does not fit.
void overwriteBits(std::span<uint8_t> bytes, size_t position, uint32_t value, int count);

} // namespace lf::codec
