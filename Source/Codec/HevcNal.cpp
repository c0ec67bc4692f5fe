#include "Codec/HevcNal.hpp"

#include "Core/Error.hpp"

namespace lf::codec::hevc {

namespace {

// Length of the start code at `i` (3 or 4 bytes), or 0 when none starts there.
size_t startCodeAt(std::span<const uint8_t> s, size_t i) {
    if (i + 3 <= s.size() && s[i] == 0 && s[i + 1] == 0 && s[i + 2] == 1) {
        return 3;
    }
    if (i + 4 <= s.size() && s[i] == 0 && s[i + 1] == 0 && s[i + 2] == 0 && s[i + 3] == 1) {
        return 4;
    }
    return 0;
}

} // namespace

std::vector<std::span<const uint8_t>> splitAnnexB(std::span<const uint8_t> stream) {
    if (startCodeAt(stream, 0) == 0) {
        fail(Errc::BadAsset, "HEVC data does not start with an Annex B start code (", stream.size(),
             " bytes)");
    }
    std::vector<std::span<const uint8_t>> units;
    size_t begin = startCodeAt(stream, 0);
    size_t i = begin;
    while (i < stream.size()) {
        const size_t code = startCodeAt(stream, i);
        if (code == 0) {
            ++i;
            continue;
        }
        units.push_back(stream.subspan(begin, i - begin));
        begin = i + code;
        i = begin;
    }
    units.push_back(stream.subspan(begin));
    for (auto& unit : units) {
        // Zero bytes before the next start code belong to the byte stream, not to the unit (an escaped
        // unit never ends in zero: its RBSP ends with the stop bit, cabac_zero_words end in 0x03).
        while (!unit.empty() && unit.back() == 0) {
            unit = unit.first(unit.size() - 1);
        }
        if (unit.size() < kNalHeaderBytes) {
            fail(Errc::BadAsset, "HEVC NAL unit of ", unit.size(), " bytes is shorter than its header");
        }
    }
    return units;
}

int nalType(std::span<const uint8_t> nal) {
    if (nal.size() < kNalHeaderBytes) {
        fail(Errc::BadAsset, "HEVC NAL unit of ", nal.size(), " bytes is shorter than its header");
    }
    return (nal[0] >> 1) & 0x3F;
}

std::vector<uint8_t> removeEmulationPrevention(std::span<const uint8_t> payload) {
    std::vector<uint8_t> rbsp;
    rbsp.reserve(payload.size());
    int zeros = 0;
    for (const uint8_t byte : payload) {
        if (zeros >= 2 && byte == 0x03) {
            zeros = 0;
            continue;
        }
        zeros = byte == 0 ? zeros + 1 : 0;
        rbsp.push_back(byte);
    }
    return rbsp;
}

std::vector<uint8_t> addEmulationPrevention(std::span<const uint8_t> rbsp) {
    std::vector<uint8_t> payload;
    payload.reserve(rbsp.size() + rbsp.size() / 64 + 1);
    int zeros = 0;
    for (const uint8_t byte : rbsp) {
        if (zeros >= 2 && byte <= 0x03) {
            payload.push_back(0x03);
            zeros = 0;
        }
        zeros = byte == 0 ? zeros + 1 : 0;
        payload.push_back(byte);
    }
    if (!payload.empty() && payload.back() == 0) {
        payload.push_back(0x03);
    }
    return payload;
}

void appendAnnexB(std::vector<uint8_t>& stream, std::span<const uint8_t> nal) {
    static constexpr uint8_t kStartCode[] = {0, 0, 0, 1};
    stream.insert(stream.end(), std::begin(kStartCode), std::end(kStartCode));
    stream.insert(stream.end(), nal.begin(), nal.end());
}

} // namespace lf::codec::hevc
