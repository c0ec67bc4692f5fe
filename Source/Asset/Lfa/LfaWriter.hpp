#pragma once
// Writing .lfa files (docs/asset-format.md). The same contents always give the same bytes: no time
// stamps, no addresses, fixed compression level.
#include "Asset/Lfa/LfaFormat.hpp"

#include <filesystem>

namespace lf::lfa {

// The file's bytes. Checks the contents first (lf::Error naming the field), and reads the result back
// with the reader's validation, so the writer never produces a file the reader refuses.
std::vector<std::uint8_t> serialize(const Contents& contents);

// serialize(), then an atomic write: a temporary beside `path`, renamed over it.
void writeFile(const std::filesystem::path& path, const Contents& contents);

} // namespace lf::lfa
