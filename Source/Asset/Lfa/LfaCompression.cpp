#include "Asset/Lfa/LfaCompression.hpp"

#include "Core/Error.hpp"

#include <zlib.h>

#include <limits>

namespace lf::lfa {

std::uint32_t crc32(std::span<const std::uint8_t> bytes) {
    uLong crc = ::crc32(0L, Z_NULL, 0);
    std::size_t done = 0;
    while (done < bytes.size()) { // uInt is 32 bits: feed large spans in pieces
        const auto piece = uInt(std::min<std::size_t>(bytes.size() - done, std::numeric_limits<uInt>::max()));
        crc = ::crc32(crc, bytes.data() + done, piece);
        done += piece;
    }
    return std::uint32_t(crc);
}

std::vector<std::uint8_t> deflate(std::span<const std::uint8_t> bytes) {
    uLongf size = compressBound(uLong(bytes.size()));
    std::vector<std::uint8_t> out(size);
    if (compress2(out.data(), &size, bytes.data(), uLong(bytes.size()), 9) != Z_OK) {
        fail(Errc::OutOfMemory, "cannot compress ", bytes.size(), " bytes with zlib");
    }
    out.resize(size);
    return out;
}

std::vector<std::uint8_t> inflate(std::span<const std::uint8_t> compressed, std::size_t expectedSize,
                                  const std::string& what) {
    std::vector<std::uint8_t> out(expectedSize);
    z_stream stream{};
    if (inflateInit(&stream) != Z_OK) {
        fail(Errc::OutOfMemory, what, ": cannot start zlib");
    }
    stream.next_in = const_cast<Bytef*>(compressed.data());
    stream.avail_in = uInt(compressed.size());
    stream.next_out = out.data();
    stream.avail_out = uInt(out.size());
    const int status = ::inflate(&stream, Z_FINISH);
    const std::size_t produced = expectedSize - stream.avail_out;
    const bool trailing = stream.avail_in != 0;
    const std::string message = stream.msg ? stream.msg : "unknown error";
    inflateEnd(&stream);
    if (status == Z_STREAM_END && produced == expectedSize && !trailing) {
        return out;
    }
    if (status == Z_STREAM_END) {
        fail(Errc::BadAsset, what, ": inflates to ", produced, " bytes",
             trailing ? " followed by extra data" : "", ", expected ", expectedSize);
    }
    if (status == Z_BUF_ERROR && produced == expectedSize) {
        fail(Errc::BadAsset, what, ": inflates to more than the ", expectedSize, " bytes declared");
    }
    if (status == Z_BUF_ERROR || status == Z_OK) {
        fail(Errc::BadAsset, what, ": the compressed data is truncated (", produced, " of ", expectedSize,
             " bytes inflated)");
    }
    fail(Errc::BadAsset, what, ": corrupt compressed data (zlib: ", message, ")");
}

} // namespace lf::lfa
