#include "InSceneTruth.hpp"

#include "Core/Error.hpp"
#include "PlacedAssets.hpp"
#include "ProxyCoverage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lf::host {
namespace {

constexpr int kCarveSamples = 16; // points along a ray's path through an empty box tested against the views

const DrawnPlacement& drawnOf(const std::vector<DrawnPlacement>& drawn, std::size_t placement) {
    for (const DrawnPlacement& d : drawn)
        if (d.placement == placement)
            return d;
    fail(Errc::InvalidArgument, "light field placement ", placement, " is not drawn by the pass");
}

scene::ProxyVolume volumeOf(const DrawnPlacement& drawn) {
    scene::ProxyVolume volume;
    volume.box = drawn.box;
    volume.halfExtent = glm::vec2(drawn.proxyMax);
    volume.depth = -drawn.proxyMin.z;
    return volume;
}

// The capture must be the asset's: same grid, same spacing.
void requireSameGrid(const GridMetadata& asset, const GridMetadata& capture) {
    const auto close = [](double a, double b) {
        return std::abs(a - b) <= 1e-4 * std::max(std::abs(a), std::abs(b));
    };
    if (asset.columns != capture.columns || asset.rows != capture.rows || asset.width != capture.width ||
        asset.height != capture.height || !close(asset.spacingX, capture.spacingX) ||
        !close(asset.spacingY, capture.spacingY))
        fail(Errc::BadAsset, "the capture's grid (", capture.columns, "x", capture.rows, " views of ",
             capture.width, "x", capture.height, ", spacing ", capture.spacingX, " x ", capture.spacingY,
             " m) is not the asset's (", asset.columns, "x", asset.rows, " views of ", asset.width, "x",
             asset.height, ", spacing ", asset.spacingX, " x ", asset.spacingY, " m)");
}

} // namespace

InSceneTruth::InSceneTruth(gpu::Context& context, const scene::Scene& host,
                           const std::vector<DrawnPlacement>& drawn, int supersample) {
    for (std::size_t i = 0; i < host.lightFields.size(); ++i) {
        const scene::LightFieldPlacement& placement = host.lightFields[i];
        const std::string field = host.source.string() + ": " + placementField(placement) + ".source";
        if (!placement.source)
            fail(Errc::BadAsset, field,
                 ": required for the in-scene evaluation (the captured scene and the capture's transform, "
                 "docs/gltf-extension.md)");
        const DrawnPlacement& d = drawnOf(drawn, i);
        Source source;
        try {
            int animation = -1;
            float time = 0.0f;
            if (placement.source->capture) {
                source.visibility.emplace(*placement.source->capture);
                requireSameGrid(d.grid, source.visibility->grid());
                animation = source.visibility->animation();
                time = source.visibility->time();
                source.blendFocus = float(
                    d.grid.spacingX * d.grid.focalLengthX() / source.visibility->distance() - d.grid.d0);
            } else {
                source.blendFocus = 0.5f * (d.range.min + d.range.max);
            }
            source.scene = std::make_unique<scene::PlacedSource>(context, *placement.source, volumeOf(d),
                                                                 animation, time);
        } catch (const Error& error) {
            fail(error.category(), field, ": ", error.what());
        }
        sources_.push_back(std::move(source));
    }
    supersample_ = supersample > 0 ? supersample : kDefaultSupersample;
    rasteriser_ = std::make_unique<scene::SceneRasteriser>(context, host);
}

InSceneTruth::~InSceneTruth() = default;

bool InSceneTruth::decidesSeen() const {
    return std::all_of(sources_.begin(), sources_.end(),
                       [](const Source& s) { return s.visibility.has_value(); });
}

float InSceneTruth::blendFocus(std::size_t placement) const {
    return sources_.at(placement).blendFocus;
}

TruthFrame InSceneTruth::render(const scene::Camera& camera, const std::vector<glm::mat4>& world,
                                const std::vector<DrawnPlacement>& drawn, int width, int height) {
    const int ss = supersample_;
    const int w = width * ss, h = height * ss;
    if (!target_ || int(target_->width()) != w || int(target_->height()) != h)
        target_ = rasteriser_->createTarget(std::uint32_t(w), std::uint32_t(h));
    const scene::RenderedFrame hostFrame =
        rasteriser_->render(*target_, camera, world, scene::Lighting{}, true);

    struct Placed {
        const DrawnPlacement* drawn;
        glm::dmat4 assetFromWorld;
        scene::SourceFrame frame;
        const scene::CaptureVisibility* visibility;
    };
    std::vector<Placed> placed;
    for (std::size_t i = 0; i < sources_.size(); ++i) {
        const DrawnPlacement& d = drawnOf(drawn, i);
        placed.push_back(
            {&d, glm::inverse(glm::dmat4(d.assetToWorld)),
             sources_[i].scene->render(camera, d.assetToWorld, std::uint32_t(w), std::uint32_t(h)),
             sources_[i].visibility ? &*sources_[i].visibility : nullptr});
    }

    // Per sample: the truth's colour, the placement whose proxy it is drawn on (-1: none) and whether that
    // placement's views saw the truth there.
    const std::size_t samples = std::size_t(w) * std::size_t(h);
    std::vector<const std::uint8_t*> colour(samples);
    std::vector<int> owner(samples, -1);
    std::vector<std::uint8_t> seen(samples, 0);
    const double aspect = double(width) / double(height);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t s = std::size_t(y) * std::size_t(w) + std::size_t(x);
            const float hostDepth = hostFrame.position.data[4 * s + 3];
            double nearest = hostDepth > 0.0f ? hostDepth : std::numeric_limits<double>::infinity();
            colour[s] = hostFrame.colour.pixel(x, y);
            int truthOwner = -1;
            for (std::size_t j = 0; j < placed.size(); ++j) {
                const float depth = placed[j].frame.hostDepth[s];
                if (depth > 0.0f && depth < nearest) {
                    nearest = depth;
                    colour[s] = placed[j].frame.colour.pixel(x, y);
                    truthOwner = int(j);
                }
            }
            const PixelRay ray = pixelRay(camera, aspect, x, y, w, h);
            double enter = std::numeric_limits<double>::infinity();
            ProxyHit hit;
            for (std::size_t j = 0; j < placed.size(); ++j) {
                const ProxyHit candidate = intersectProxy(*placed[j].drawn, placed[j].assetFromWorld, ray);
                if (candidate.hit && (hostDepth <= 0.0f || candidate.enter < hostDepth) &&
                    candidate.enter < enter) {
                    enter = candidate.enter;
                    owner[s] = int(j);
                    hit = candidate;
                }
            }
            if (owner[s] < 0 || !placed[std::size_t(owner[s])].visibility)
                continue;
            const Placed& p = placed[std::size_t(owner[s])];
            if (truthOwner == owner[s]) {
                seen[s] = p.visibility->surfaceSeen(glm::dvec3(p.frame.assetPoints[s]));
            } else if (p.frame.hostDepth[s] <= 0.0f) { // none of the captured content on this ray
                if (!p.drawn->box) {
                    seen[s] = truthOwner < 0 && hostDepth <= 0.0f &&
                              p.visibility->backgroundSeen(hit.assetDirection);
                } else {
                    bool carved = true;
                    for (int k = 0; k < kCarveSamples && carved; ++k) {
                        const double t = hit.enter + (k + 0.5) / kCarveSamples * (hit.exit - hit.enter);
                        carved = p.visibility->seenPast(hit.assetOrigin + t * hit.assetDirection);
                    }
                    seen[s] = carved;
                }
            }
        }

    TruthFrame frame;
    frame.colour = ImageRGBA8(width, height);
    frame.covered.assign(std::size_t(width) * std::size_t(height), 0);
    frame.seen.assign(frame.covered.size(), 0);
    const int n = ss * ss;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            int sum[4] = {0, 0, 0, 0};
            const int first = owner[std::size_t(y * ss) * std::size_t(w) + std::size_t(x * ss)];
            bool covered = first >= 0, allSeen = true;
            for (int sy = 0; sy < ss; ++sy)
                for (int sx = 0; sx < ss; ++sx) {
                    const std::size_t s =
                        std::size_t(y * ss + sy) * std::size_t(w) + std::size_t(x * ss + sx);
                    for (int c = 0; c < 4; ++c)
                        sum[c] += colour[s][c];
                    covered = covered && owner[s] == first;
                    allSeen = allSeen && seen[s];
                }
            std::uint8_t* out = frame.colour.pixel(x, y);
            for (int c = 0; c < 4; ++c)
                out[c] = std::uint8_t((sum[c] + n / 2) / n);
            const std::size_t p = std::size_t(y) * std::size_t(width) + std::size_t(x);
            frame.covered[p] = covered;
            frame.seen[p] = covered && allSeen;
        }
    return frame;
}

} // namespace lf::host
