#pragma once
// Where a Reader's bytes come from: a file read with pread (thread-safe, no shared file position) or a
// buffer in memory. Reads outside the source are errors, never short reads.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace lf::lfa {

class ByteSource {
public:
    virtual ~ByteSource() = default;
    virtual std::uint64_t size() const = 0;
    // Fills `out` from `offset`; throws lf::Error naming `what` when the bytes cannot be read.
    virtual void read(std::uint64_t offset, std::span<std::uint8_t> out, const std::string& what) const = 0;

    std::vector<std::uint8_t> read(std::uint64_t offset, std::size_t size, const std::string& what) const {
        std::vector<std::uint8_t> bytes(size);
        read(offset, bytes, what);
        return bytes;
    }
};

std::unique_ptr<ByteSource> openFileSource(const std::filesystem::path& path);
std::unique_ptr<ByteSource> memorySource(std::vector<std::uint8_t> bytes);

} // namespace lf::lfa
