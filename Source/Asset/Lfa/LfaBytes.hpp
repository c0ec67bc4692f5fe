#pragma once
// Little-endian field encoding for the .lfa writer and bounds-checked decoding for the reader. Every
// read names its field, so a short block reports "metadata: field 'rows' needs 4 bytes at offset 4".
#include "Core/Error.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

namespace lf::lfa {

class ByteWriter {
public:
    void u8(std::uint8_t value) { bytes_.push_back(value); }
    void u16(std::uint16_t value) { little(value, 2); }
    void u32(std::uint32_t value) { little(value, 4); }
    void u64(std::uint64_t value) { little(value, 8); }
    void i32(std::int32_t value) { u32(std::uint32_t(value)); }
    void f32(float value) { u32(std::bit_cast<std::uint32_t>(value)); }
    void f64(double value) { u64(std::bit_cast<std::uint64_t>(value)); }
    void zeros(std::size_t count) { bytes_.insert(bytes_.end(), count, 0); }
    void append(std::span<const std::uint8_t> bytes) {
        bytes_.insert(bytes_.end(), bytes.begin(), bytes.end());
    }
    // A u32 length, then the bytes.
    void blob(std::span<const std::uint8_t> bytes) {
        u32(std::uint32_t(bytes.size()));
        append(bytes);
    }
    void patchU32(std::size_t offset, std::uint32_t value) {
        for (int i = 0; i < 4; ++i) {
            bytes_[offset + i] = std::uint8_t(value >> (8 * i));
        }
    }
    std::size_t size() const { return bytes_.size(); }
    std::vector<std::uint8_t>& bytes() { return bytes_; }

private:
    void little(std::uint64_t value, int count) {
        for (int i = 0; i < count; ++i) {
            bytes_.push_back(std::uint8_t(value >> (8 * i)));
        }
    }
    std::vector<std::uint8_t> bytes_;
};

class ByteReader {
public:
    // `block` names the block in messages, e.g. "game.lfa: metadata".
    ByteReader(std::span<const std::uint8_t> bytes, std::string block)
        : bytes_(bytes), block_(std::move(block)) {}

    std::uint8_t u8(const char* field) { return std::uint8_t(little(field, 1)); }
    std::uint16_t u16(const char* field) { return std::uint16_t(little(field, 2)); }
    std::uint32_t u32(const char* field) { return std::uint32_t(little(field, 4)); }
    std::uint64_t u64(const char* field) { return little(field, 8); }
    std::int32_t i32(const char* field) { return std::int32_t(u32(field)); }
    float f32(const char* field) { return std::bit_cast<float>(u32(field)); }
    double f64(const char* field) { return std::bit_cast<double>(u64(field)); }
    std::span<const std::uint8_t> take(std::size_t count, const char* field) {
        require(count, field);
        const auto part = bytes_.subspan(position_, count);
        position_ += count;
        return part;
    }
    // A u32 length (at most `maxSize`), then the bytes.
    std::span<const std::uint8_t> blob(const char* field, std::uint32_t maxSize) {
        const std::uint32_t size = u32(field);
        if (size > maxSize) {
            fail(Errc::BadAsset, block_, ": field '", field, "' is ", size, " bytes, more than the limit of ",
                 maxSize);
        }
        return take(size, field);
    }
    void skip(std::size_t count, const char* field) { take(count, field); }
    std::size_t position() const { return position_; }
    std::size_t remaining() const { return bytes_.size() - position_; }
    const std::string& block() const { return block_; }

private:
    void require(std::size_t count, const char* field) const {
        if (count > remaining()) {
            fail(Errc::BadAsset, block_, " is truncated: field '", field, "' needs ", count,
                 " bytes at offset ", position_, ", the block has ", bytes_.size());
        }
    }
    std::uint64_t little(const char* field, int count) {
        require(std::size_t(count), field);
        std::uint64_t value = 0;
        for (int i = 0; i < count; ++i) {
            value |= std::uint64_t(bytes_[position_ + i]) << (8 * i);
        }
        position_ += std::size_t(count);
        return value;
    }
    std::span<const std::uint8_t> bytes_;
    std::string block_;
    std::size_t position_ = 0;
};

} // namespace lf::lfa
