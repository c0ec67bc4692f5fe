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

} // namespace lf::codec
