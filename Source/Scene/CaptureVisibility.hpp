#pragma once
// What a capture's grid views saw, read back from `lightfield capture`'s output (capture.json and the views'
// depth maps, docs/capture.md) for the in-scene evaluation: a pixel of a frame is scored against the ground
// truth only where some grid view saw its surface, since no light field can show what none of its views saw.
// Points and directions are in the asset frame (grid camera plane z = 0, views looking along -Z).
#include "Core/Grid.hpp"
#include "Core/Image.hpp"

#include <glm/glm.hpp>

#include <filesystem>
#include <vector>

namespace lf::scene {

class CaptureVisibility {
public:
    // Reads FOLDER/capture.json and FOLDER/depth/{row}_{col}_span.pfm. Errors name the file and the field.
    explicit CaptureVisibility(const std::filesystem::path& folder);

    const GridMetadata& grid() const { return grid_; }
    int animation() const { return animation_; }
    float time() const { return time_; }
    double distance() const { return distance_; } // metres from the plane to the scene (the blend's focus)
    const glm::mat4& assetToWorld() const { return assetToWorld_; }

    // Some view has `point` inside its image and saw a surface at its depth there (within the depth span of
    // samples in the 3 x 3 texels around it, 1 % either side): not outside every view, not behind nearer
    // content.
    bool surfaceSeen(const glm::dvec3& point) const;
    // Some view saw past `point`: inside its image, and every surface it saw around there is farther (or
    // none).
    bool seenPast(const glm::dvec3& point) const;
    // Some view saw no geometry at all in `direction` (z < 0): the background there was captured.
    bool backgroundSeen(const glm::dvec3& direction) const;

private:
    // Whether test(nearest, farthest) holds for the depth span around `point` in some view that sees it.
    template <typename Test>
    bool anyView(const glm::dvec3& point, Test test) const;
    // Continuous pixel position of `point` in view (column, row); false when behind the plane.
    bool project(const glm::dvec3& point, int column, int row, glm::dvec2& pixel) const;
    const ImageF& span(int column, int row) const {
        return spans_[std::size_t(row) * std::size_t(grid_.columns) + std::size_t(column)];
    }

    GridMetadata grid_;
    double fx_ = 0.0;
    double fy_ = 0.0;
    int animation_ = -1;
    float time_ = 0.0f;
    double distance_ = 0.0;
    glm::mat4 assetToWorld_{1.0f};
    // Row-major views' span maps: per texel the nearest and farthest depth (along -Z, metres) its samples saw
    // and the fraction of them that saw geometry.
    std::vector<ImageF> spans_;
};

} // namespace lf::scene
