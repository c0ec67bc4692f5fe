#include "LfaAssetSource.hpp"

namespace lf::host {

LfaAssetSource::LfaAssetSource(const std::filesystem::path& file)
    : views_(lfa::Reader::open(file)), name_(file.string()) {}

} // namespace lf::host
