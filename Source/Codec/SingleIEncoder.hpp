#pragma once
// The single-I scheme one view at a time (DESIGN §4, docs/codec.md): the reference view is encoded once as
// the only intra frame, and every other view as a P-frame predicted from it alone. Each P packet is a
// function of the reference view, that view and the settings only — never of which other views were
// encoded before it, in which order, or in which process. That is what lets a cook be split into shards
// whose packets, merged, are the bytes an unsharded cook writes (docs/asset-format.md, "Partial cooks").
#include "Codec/CodecTypes.hpp"
#include "Core/Image.hpp"

#include <memory>

namespace lf::codec {

class SingleIEncoder {
public:
    // Encodes the reference (grid view `referenceView`). `settings.scheme` must be single-I; the crf is
    // resolved (0 = the codec's default) and every field checked as encodeViews does (lf::Error otherwise).
    SingleIEncoder(const ImageRGBA8& reference, std::uint32_t referenceView, const EncodeSettings& settings);
    // The same from planes already in the settings' format (e.g. focus maps as luma codes).
    SingleIEncoder(const YuvFrame& reference, std::uint32_t referenceView, const EncodeSettings& settings);
    ~SingleIEncoder();
    SingleIEncoder(const SingleIEncoder&) = delete;
    SingleIEncoder& operator=(const SingleIEncoder&) = delete;

    // What a decoder needs besides the packets (HEVC: the parameter sets in codecPrivate).
    const StreamDescription& description() const;
    // The intra packet of the reference view (dependsOn -1): the first packet of the stream.
    const EncodedPacket& referencePacket() const;
    // View `view` (not the reference) as a predicted packet depending on the reference packet (dependsOn 0).
    EncodedPacket encode(std::uint32_t view, const ImageRGBA8& image);
    EncodedPacket encode(std::uint32_t view, const YuvFrame& planes);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace lf::codec
