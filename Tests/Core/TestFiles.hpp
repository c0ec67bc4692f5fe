#pragma once
// Helpers for tests that build fixtures on disk under LF_TEST_TMP (shared by the Core and Asset tests).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace lf::test {

// An empty folder of its own for one test case, so test cases can run in parallel.
inline std::filesystem::path freshFolder(const std::string& name) {
    const std::filesystem::path folder = std::filesystem::path(LF_TEST_TMP) / name;
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

inline void writeBytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

inline std::vector<std::uint8_t> readBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Files whose name contains ".tmp-": what an atomic write must never leave behind.
inline int temporaryFileCount(const std::filesystem::path& folder) {
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        count += entry.path().filename().string().find(".tmp-") != std::string::npos ? 1 : 0;
    }
    return count;
}

inline std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
    std::uint32_t crc = 0xffffffffu;
    for (std::size_t i = 0; i < size; ++i) {
        crc ^= data[i];
        for (int bit = 0; bit < 8; ++bit) {
            crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
        }
    }
    return ~crc;
}

// A PNG signature and a valid IHDR chunk claiming width x height RGBA, and nothing else: enough for a
// header probe, not for decoding. Lets tests claim absurd sizes without writing gigabytes.
inline std::vector<std::uint8_t> pngHeaderOnly(std::uint32_t width, std::uint32_t height) {
    // Built byte by byte: GCC 12 warns falsely (-Warray-bounds) on vector::insert of short lists.
    std::vector<std::uint8_t> bytes;
    auto put8 = [&](unsigned v) {
        bytes.push_back(std::uint8_t(v));
    };
    auto put32 = [&](std::uint32_t v) {
        for (int shift = 24; shift >= 0; shift -= 8) {
            put8(v >> shift);
        }
    };
    for (unsigned v : {0x89u, unsigned('P'), unsigned('N'), unsigned('G'), 13u, 10u, 0x1au, 10u}) {
        put8(v);
    }
    put32(13);
    const std::size_t chunkStart = bytes.size();
    for (char c : std::string("IHDR")) {
        put8(unsigned(c));
    }
    put32(width);
    put32(height);
    for (unsigned v : {8u, 6u, 0u, 0u, 0u}) {
        put8(v);
    }
    put32(crc32(bytes.data() + chunkStart, bytes.size() - chunkStart));
    return bytes;
}

} // namespace lf::test
