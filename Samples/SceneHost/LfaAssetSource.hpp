#pragma once
// A cooked .lfa as a source of views for the render-graph node (node::AssetSource): the reader validates
// the file when it is opened, and each view is decoded from its packet when the node asks for it.
#include "Cook/LfaLightField.hpp"
#include "Node/AssetSource.hpp"

#include <filesystem>

namespace lf::host {

class LfaAssetSource final : public node::AssetSource {
public:
    explicit LfaAssetSource(const std::filesystem::path& file);
    const GridMetadata& grid() const override { return views_.grid(); }
    ImageRGBA8 view(int column, int row) override { return views_.decodeRgba(column, row); }
    std::string name() const override { return name_; }

private:
    cook::LfaViews views_;
    std::string name_;
};

} // namespace lf::host
