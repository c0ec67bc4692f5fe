#include "Node/TemporalPrior/TemporalPrior.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

namespace lf::node {

namespace {

glm::vec3 cameraPosition(const glm::mat4& modelView) {
    const glm::vec4 p = glm::inverse(modelView) * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    return glm::vec3(p) / p.w;
}

glm::vec3 viewDirection(const glm::mat4& modelView) {
    return glm::normalize(glm::vec3(glm::inverse(modelView) * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f)));
}

} // namespace

bool isCameraCut(const TemporalSettings& settings, const glm::mat4& previousModelView,
                 const glm::mat4& modelView, const GridMetadata& grid) {
    const glm::vec3 before = cameraPosition(previousModelView);
    const glm::vec3 after = cameraPosition(modelView);
    const float gridWidth = float(std::max(grid.columns - 1, 1) * grid.spacingX);
    const float reach = std::max(glm::length(before), gridWidth); // the grid's centre is the origin
    if (!(glm::length(after - before) <= settings.cutDistance * reach))
        return true;
    const float cosine = glm::dot(viewDirection(previousModelView), viewDirection(modelView));
    return !(cosine >= std::cos(settings.cutAngle));
}

bool sameRays(const shader::ProxyRays& a, const shader::ProxyRays& b) {
    // Both are built field by field from value-initialised blocks (padding zero): bytes compare.
    return std::memcmp(&a, &b, sizeof(a)) == 0;
}

shader::PriorRays priorRays(const TemporalHistory& history, const TemporalSettings& settings,
                            float hypothesisStep, bool still, bool writeRaw) {
    const shader::ProxyRays& r = history.rays;
    shader::PriorRays p{};
    p.assetToClip = r.assetToClip;
    p.camera = r.camera;
    // Settled within one hypothesis step: the same surface the previous frame chose.
    p.tolerance = hypothesisStep;
    p.viewportOrigin = r.viewportOrigin;
    p.viewportSize = r.viewportSize;
    p.rectOrigin = r.rectOrigin;
    p.mapSize = r.mapSize;
    p.mapScale = r.mapScale;
    p.steps = settings.steps;
    p.iterations = settings.iterations;
    p.followSteps = settings.followSteps;
    p.refreshPeriod = settings.refreshPeriod;
    p.refreshPhase = still && settings.refreshPeriod > 0 ? history.stillFrames % settings.refreshPeriod : -1;
    p.writeRaw = writeRaw ? 1 : 0;
    // A live scan's turns; the previous frame's ages exist where it scanned live around a prior too.
    p.scanPeriod = writeRaw ? std::max(settings.scanPeriod, 1) : 1;
    p.scanPhase = history.frames % p.scanPeriod;
    p.previousAges = history.rawWritten ? 1 : 0;
    return p;
}

void commitHistory(FocusMaps& written, TemporalHistory& history, const shader::ProxyRays& rays,
                   int resultIndex, bool rawWritten) {
    history.stillFrames = history.valid && sameRays(history.rays, rays) ? history.stillFrames + 1 : 0;
    history.rawWritten = rawWritten;
    history.frames = history.valid ? history.frames + 1 : 0;
    std::swap(written, history.previous);
    history.resultIndex = resultIndex;
    history.rays = rays;
    history.valid = true;
}

} // namespace lf::node
