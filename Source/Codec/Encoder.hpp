#pragma once
// Encodes a grid's views into one video stream with the chosen scheme (DESIGN §4).
// Deterministic: the same views and settings give the same bytes.
#include "Codec/CodecTypes.hpp"
#include "Core/Image.hpp"
#include "Core/Progress.hpp"

#include <vector>

namespace lf::codec {

// `views` in the grid's view order (row-major), all the same size. `columns` x `rows` is the grid,
// used to place the default reference at its centre. Throws lf::Error naming the problem.
EncodedStream encodeViews(const std::vector<ImageRGBA8>& views, int columns, int rows,
                          const EncodeSettings& settings, const ProgressCallback& progress = {});

// The quality used for crf = 0 (docs/codec.md). VP9's is the cook's, chosen by measurement with 4:4:4 chroma
// (docs/benchmarks.md "Cook quality": the smallest measured setting whose rendered novel views stay within
// 0.5 dB of the uncooked ones on lego and the bundled captures); HEVC's is x265's own, not measured.
inline constexpr int kDefaultVp9Crf = 26;
inline constexpr int kDefaultHevcCrf = 28;
int resolvedCrf(const EncodeSettings& settings);
// `settings` checked for views of `width` x `height` (lf::Error naming the problem: odd 4:2:0 size, bit
// depth, crf out of range, GOP length), with the crf resolved.
EncodeSettings checkedSettings(const EncodeSettings& settings, int width, int height);

// The view encodeViews uses as the single-I reference when none is chosen: the grid centre
// (column columns / 2, row rows / 2), in view order.
uint32_t defaultReferenceView(int columns, int rows);

} // namespace lf::codec
