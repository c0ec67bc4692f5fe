#pragma once
// One libvpx VP9 encoder, used directly rather than through FFmpeg, for the single-I scheme: it needs
// VP8_SET_REFERENCE, which FFmpeg does not expose. With it, a fresh encoder whose LAST slot holds the
// reference's reconstruction encodes any view as a P-frame exactly as after the reference itself, so each P
// depends on the reference, its view and the settings only (docs/codec.md, "Single-I with VP9").
// Private to Source/Codec; SingleIEncoder.cpp drives it. Same settings as the FFmpeg sessions: constant
// quality, one pass, good deadline at cpu-used 2, no alt-ref, no look-ahead, one thread, one tile.
#include "Codec/CodecTypes.hpp"
#include "Codec/YuvConversion.hpp"

#include <memory>
#include <vector>

namespace lf::codec {

struct LibvpxConfig {
    int width = 0;
    int height = 0;
    YuvFormat format;
    int crf = 0; // already resolved, 1..63
};

class LibvpxSession {
public:
    explicit LibvpxSession(const LibvpxConfig& config);
    ~LibvpxSession();
    LibvpxSession(const LibvpxSession&) = delete;
    LibvpxSession& operator=(const LibvpxSession&) = delete;

    // The first frame of a session: a key frame. `fast`: at the realtime deadline, for a placeholder whose
    // bytes are thrown away (its reconstruction is replaced by setLastReference before any P is encoded).
    std::vector<uint8_t> encodeKey(const YuvFrame& frame, bool fast = false);
    // The reconstruction in the LAST slot (after encodeKey: what a decoder holds after that key frame).
    YuvFrame lastReference() const;
    void setLastReference(const YuvFrame& reconstruction);
    // A P-frame predicted from LAST only that updates no reference slot and no entropy context, in
    // error-resilient mode: it leaves a decoder's state as the key frame left it. `refreshLast` (tests only)
    // lets it replace LAST, so libvpx loop-filters its own reconstruction (it skips that for frames nothing
    // references) and lastReconstruction() is what a decoder must show.
    std::vector<uint8_t> encodePredictedFromLast(const YuvFrame& frame, bool refreshLast = false);
    // The encoder's reconstruction of the frame it encoded last (see refreshLast).
    YuvFrame lastReconstruction() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace lf::codec
