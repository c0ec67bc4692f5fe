#pragma once
// The vocabulary shared by the encoder, the decoders, the .lfa reader/writer and the cooker
// (DESIGN §4). Packets are opaque bytes to everything except Codec/; the .lfa index stores the
// per-packet fields below, and the metadata stores StreamDescription.
#include <cstdint>
#include <optional>
#include <vector>

namespace lf::codec {

// Numeric values are stored in .lfa files: never renumber.
enum class VideoCodec : uint8_t { Vp9 = 1, Hevc = 2 };
enum class Scheme : uint8_t {
    SingleI = 1,  // the reference view is the only intra frame; every other view predicts from it alone
    AllIntra = 2, // every view an intra frame
    Gop = 3,      // views in grid order, an intra frame every `gopLength` views
    OneGop = 4,   // one intra frame, then every view predicts from the previous one
};
enum class ChromaFormat : uint8_t { Yuv420 = 1, Yuv444 = 2 };
enum class FrameType : uint8_t { Intra = 1, Predicted = 2 };
enum class YuvMatrix : uint8_t { Bt601 = 1, Bt709 = 2 };
enum class YuvRange : uint8_t { Limited = 1, Full = 2 };

// The quality scale of each encoder, 1 (best) .. max; 0 in EncodeSettings means the codec's default.
constexpr int maxCrf(VideoCodec codec) {
    return codec == VideoCodec::Hevc ? 51 : 63;
}

struct EncodeSettings {
    VideoCodec codec = VideoCodec::Vp9;
    Scheme scheme = Scheme::SingleI;
    int gopLength = 30; // Scheme::Gop only
    int crf = 0;        // 0 = the codec's default quality (documented in docs/asset-format.md)
    ChromaFormat chroma = ChromaFormat::Yuv420;
    int bitDepth = 8;                 // 8 or 10 where the codec build allows
    std::optional<int> referenceView; // index in the view order; unset = the grid centre
    YuvMatrix matrix = YuvMatrix::Bt709;
    YuvRange range = YuvRange::Limited;
};

// Everything a decoder needs besides the packets; stored in the .lfa metadata.
struct StreamDescription {
    VideoCodec codec = VideoCodec::Vp9;
    Scheme scheme = Scheme::SingleI;
    int width = 0;
    int height = 0;
    ChromaFormat chroma = ChromaFormat::Yuv420;
    int bitDepth = 8;
    YuvMatrix matrix = YuvMatrix::Bt709;
    YuvRange range = YuvRange::Limited;
    uint32_t referenceView = 0;
    uint32_t gopLength = 0;
    std::vector<uint8_t> codecPrivate; // extradata (HEVC parameter sets), may be empty
};

// Throws lf::Error naming the field when a description (e.g. read from a file) holds a value no decoder
// accepts: unknown enum values, a size outside 1..16384, a bit depth other than 8 or 10, a 4:2:0 odd size.
void validateStreamDescription(const StreamDescription& description);

// One packet, in decode order. `dependsOn` is the packet that must have been decoded (with its
// own dependencies) immediately before this one, or -1 for an intra packet.
struct PacketInfo {
    FrameType type = FrameType::Intra;
    uint32_t view = 0; // index in the grid's view order (row-major, c + r * columns)
    uint32_t time = 0; // time frame, reserved: 0
    int32_t dependsOn = -1;
    // The packet's length in bytes as encoded; 0 = not recorded. ViewDecoder refuses fetched bytes of
    // another length: codecs conceal a truncated frame instead of reporting it, so this is what turns
    // a short read into an error (bit flips are the container's checksums' job).
    uint32_t size = 0;
};

struct EncodedPacket {
    PacketInfo info;
    std::vector<uint8_t> bytes;
};

struct EncodedStream {
    StreamDescription description;
    std::vector<EncodedPacket> packets; // decode order
};

// A decoded view in planar YUV: 8-bit data in `planes8`, 10-bit in `planes16` (values 0..1023).
struct YuvFrame {
    int width = 0;
    int height = 0;
    ChromaFormat chroma = ChromaFormat::Yuv420;
    int bitDepth = 8;
    std::vector<uint8_t> planes8[3];
    std::vector<uint16_t> planes16[3];
    int planeWidth(int plane) const;
    int planeHeight(int plane) const;
    size_t byteSize() const;
};

} // namespace lf::codec
