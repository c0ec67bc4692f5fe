#include "PathEvaluation.hpp"

#include "Codec/VideoFileWriter.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/Metrics.hpp"
#include "Gpu/TimestampQueries.hpp"
#include "Gpu/Transfer.hpp"
#include "InSceneTruth.hpp"
#include "LightFieldPass.hpp"
#include "Scene/GltfLoader.hpp"
#include "Scene/SceneAnimation.hpp"
#include "Scene/SceneRasteriser.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace lf::host {
namespace {

constexpr double kOffBy = 0.1; // a pixel is "off" when some channel differs by more than this (RGB in [0, 1])

struct ResolvedPath {
    std::string name;
    CameraPath camera;
    std::optional<PathKeys> keys; // when the path is made of keys (to write it)
    int animation = -1;           // the scene's animation played along it
    float fps = 24.0f;
    int frames = 1;
};

int cameraAnimation(const scene::Scene& scene, int cameraNode) {
    for (std::size_t a = 0; a < scene.animations.size(); ++a)
        for (const scene::AnimationChannel& channel : scene.animations[a].channels)
            if (channel.node == cameraNode)
                return int(a);
    return scene.animations.empty() ? -1 : 0;
}

// A camera path file's keys; lf::Error naming the spec when it is neither a path name nor a .json file.
PathKeys readPathFile(const std::string& spec) {
    if (std::filesystem::path(spec).extension() != ".json")
        fail(Errc::InvalidArgument, "camera path '", spec, "' is not a generated path (", kGeneratedPathNames,
             "), 'camera' or a .json file");
    return readCameraPath(spec);
}

ResolvedPath resolvePath(const std::string& spec, const scene::Scene& scene, const DrawnPlacement& anchor,
                         const EvaluationSettings& settings) {
    ResolvedPath path;
    if (isGeneratedPath(spec)) {
        const PathAnchor frame{anchor.assetToWorld, float(anchor.grid.spacingX * (anchor.grid.columns - 1))};
        GeneratedPathSettings generated = settings.generated;
        if (settings.fps)
            generated.fps = *settings.fps;
        path.name = spec;
        path.keys = generatePath(spec, frame, generated);
        path.camera = keyedCameraPath(*path.keys);
    } else if (spec == "camera") {
        const int node = scene::findCameraNode(scene, std::nullopt);
        path.name = spec;
        path.animation = cameraAnimation(scene, node);
        path.camera = gltfCameraPath(scene, node, path.animation);
    } else {
        path.name = std::filesystem::path(spec).stem().string();
        path.keys = readPathFile(spec);
        path.camera = keyedCameraPath(*path.keys);
    }
    path.fps = settings.fps ? *settings.fps : path.camera.fps.value_or(24.0f);
    path.frames = int(std::floor(double(path.camera.duration) * path.fps + 1e-3)) + 1;
    if (path.frames > 100000)
        fail(Errc::InvalidArgument, "camera path '", spec, "': ", path.frames, " frames at ", path.fps,
             " fps is too many");
    return path;
}

// One frame to look at, side by side: the node's, the blend's, the truth, the masks (white: seen, grey: only
// covered) and the node's error (|node - truth| x 4 on the covered pixels, dark blue elsewhere).
ImageRGBA8 comparisonStrip(const ImageRGBA8& node, const ImageRGBA8& blend, const TruthFrame& truth) {
    const int w = node.width, h = node.height, gap = 2;
    ImageRGBA8 strip(5 * w + 4 * gap, h);
    const auto put = [&](int panel, int x, int y, const std::uint8_t* rgb) {
        std::uint8_t* p = strip.pixel(panel * (w + gap) + x, y);
        p[0] = rgb[0];
        p[1] = rgb[1];
        p[2] = rgb[2];
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
            put(0, x, y, node.pixel(x, y));
            put(1, x, y, blend.pixel(x, y));
            put(2, x, y, truth.colour.pixel(x, y));
            const std::uint8_t m = truth.seen[i] ? 255 : truth.covered[i] ? 110 : 0;
            const std::uint8_t mask[3] = {m, m, m};
            put(3, x, y, mask);
            std::uint8_t error[3] = {20, 20, 60};
            if (truth.covered[i])
                for (int c = 0; c < 3; ++c)
                    error[c] = std::uint8_t(std::min(
                        255, 4 * std::abs(int(node.pixel(x, y)[c]) - int(truth.colour.pixel(x, y)[c]))));
            put(4, x, y, error);
        }
    return strip;
}

std::size_t count(const std::vector<std::uint8_t>& mask) {
    std::size_t n = 0;
    for (const std::uint8_t m : mask)
        n += m != 0;
    return n;
}

std::vector<std::uint8_t> both(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    std::vector<std::uint8_t> out(a.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        out[i] = a[i] && b[i];
    return out;
}

std::size_t countOff(const ImageF& a, const ImageF& b, const std::vector<std::uint8_t>& mask) {
    std::size_t off = 0;
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (!mask[i])
            continue;
        bool differs = false;
        for (std::size_t c = 0; c < 3; ++c)
            differs = differs || std::abs(double(a.data[4 * i + c]) - double(b.data[4 * i + c])) > kOffBy;
        off += differs;
    }
    return off;
}

// One frame of the host with the light field pass: opaque scene, then the pass, timed on the GPU.
class NodeFrames {
public:
    NodeFrames(gpu::Context& context, const scene::Scene& scene, int width, int height)
        : context_(&context), rasteriser_(context, scene),
          target_(rasteriser_.createTarget(std::uint32_t(width), std::uint32_t(height))),
          timestamps_(context, 2) {}

    ImageRGBA8 render(LightFieldPass& pass, std::uint64_t frame, const scene::Camera& camera,
                      const std::vector<glm::mat4>& world, double& gpuMs,
                      std::optional<node::PassTimes>* passes = nullptr) {
        const FrameInfo info{frame, frame - 1};
        context_->submitAndWait([&](VkCommandBuffer cmd) {
            timestamps_.reset(cmd);
            rasteriser_.record(cmd, *target_, camera, world, scene::Lighting{});
            timestamps_.write(cmd, 0, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
            pass.record(cmd, *target_, camera, world, info);
            timestamps_.write(cmd, 1, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
        });
        gpuMs = timestamps_.elapsedMs(0, 1).value_or(std::numeric_limits<double>::quiet_NaN());
        if (passes)
            *passes = pass.passTimes(frame);
        return gpu::readbackRGBA8(*context_, target_->colour());
    }

private:
    gpu::Context* context_;
    scene::SceneRasteriser rasteriser_;
    std::unique_ptr<scene::RenderTarget> target_;
    gpu::TimestampQueries timestamps_;
};

std::string frameName(const char* kind, int index) {
    char name[48];
    std::snprintf(name, sizeof(name), "%s_%04d.png", kind, index);
    return name;
}

} // namespace

double FrameMetrics::msPerCoveredMegapixel() const {
    return covered ? gpuMs / (double(covered) * 1e-6) : std::numeric_limits<double>::quiet_NaN();
}

EvaluationResult evaluateScene(const EvaluationSettings& settings, const ProgressCallback& progress) {
    if (settings.width < 16 || settings.height < 16 || settings.width > 4096 || settings.height > 4096)
        fail(Errc::InvalidArgument, "frame size ", settings.width, "x", settings.height,
             " is not within 16..4096 px a side");
    if (settings.timingRuns < 1 || settings.timingRuns > 100)
        fail(Errc::InvalidArgument, "timing runs ", settings.timingRuns, " is not in 1..100");
    if (settings.paths.empty())
        fail(Errc::InvalidArgument, "no camera path to evaluate");
    const scene::Scene scene = scene::loadGltf(settings.scene);
    if (scene.lightFields.empty())
        fail(Errc::BadAsset, settings.scene.string(), ": no LF_light_field placement to evaluate");
    if (settings.anchor >= scene.lightFields.size())
        fail(Errc::InvalidArgument, "placement ", settings.anchor, " does not exist (the scene places ",
             scene.lightFields.size(), ")");

    // Path names and files are checked before any GPU work, so a misspelt or malformed one fails at once.
    for (const std::string& spec : settings.paths)
        if (!isGeneratedPath(spec) && spec != "camera")
            readPathFile(spec);

    gpu::Context context(settings.device);
    NodeFrames frames(context, scene, settings.width, settings.height);
    std::unique_ptr<LightFieldPass> firstPass = createLightFieldPass(context, scene);
    const std::vector<DrawnPlacement> rest = firstPass->placements(scene::worldTransformsAt(scene, -1, 0.0f));
    InSceneTruth truth(context, scene, rest, settings.supersample);

    EvaluationResult result;
    result.device = context.deviceName();
    result.scene = settings.scene.string();
    result.lightFields = firstPass->description();
    result.width = settings.width;
    result.height = settings.height;
    result.supersample = truth.supersample();
    result.seenDecided = truth.decidesSeen();
    PassOptions blendOptions;
    for (std::size_t i = 0; i < scene.lightFields.size(); ++i)
        blendOptions.fixedFocus.push_back(truth.blendFocus(i));
    result.blendFocus = blendOptions.fixedFocus;

    std::vector<ResolvedPath> paths;
    int totalFrames = 0;
    for (const std::string& spec : settings.paths) {
        paths.push_back(resolvePath(spec, scene, rest[settings.anchor], settings));
        totalFrames += paths.back().frames * settings.timingRuns;
        if (settings.writePaths && paths.back().keys) {
            std::filesystem::create_directories(*settings.writePaths);
            writeCameraPath(*settings.writePaths / (paths.back().name + ".json"), *paths.back().keys);
        }
    }

    int done = 0;
    totalFrames *= int(settings.variants.size());
    const auto optionsOf = [&settings](const EvaluationSettings::Variant& variant) {
        PassOptions options = variant.options;
        options.passTimestamps = options.passTimestamps || settings.passTimes;
        return options;
    };
    for (ResolvedPath& path : paths) {
        // A fresh node per path and variant: each path is measured as if it ran alone, the variants
        // interleaved frame by frame.
        struct Measured {
            std::unique_ptr<LightFieldPass> pass;
            PathResult result;
            ImageF previous;
        };
        std::vector<Measured> measured;
        for (const EvaluationSettings::Variant& variant : settings.variants) {
            Measured m;
            // The pass made to resolve the scene has no options: only a variant with none may reuse it
            // (every option, not a list of some, or a new one is silently measured without it).
            const bool plain = optionsOf(variant) == PassOptions{};
            m.pass = plain && firstPass ? std::move(firstPass)
                                        : createLightFieldPass(context, scene, optionsOf(variant));
            m.result.name = variant.label.empty() ? path.name : path.name + " [" + variant.label + "]";
            m.result.fps = path.fps;
            measured.push_back(std::move(m));
        }
        std::unique_ptr<LightFieldPass> blend = createLightFieldPass(context, scene, blendOptions);
        std::optional<std::filesystem::path> save;
        if (settings.saveFolder) {
            save = *settings.saveFolder / path.name;
            std::filesystem::create_directories(*save);
        }
        std::unique_ptr<codec::VideoFileWriter> video;
        if (settings.videoFolder) {
            std::filesystem::create_directories(*settings.videoFolder);
            video = std::make_unique<codec::VideoFileWriter>(
                *settings.videoFolder / (path.name + ".mp4"), settings.width * int(measured.size()),
                settings.height, std::max(1, int(std::lround(path.fps))));
        }
        ImageF previousBlend, previousTruth;
        std::vector<std::uint8_t> previousCovered, previousSeen;
        for (int k = 0; k < path.frames; ++k) {
            const float time = float(k) / path.fps;
            const std::vector<glm::mat4> world = scene::worldTransformsAt(scene, path.animation, time);
            const scene::Camera camera = path.camera.at(time, world);
            double blendGpuMs = 0.0;
            const ImageRGBA8 blendFrame =
                frames.render(*blend, std::uint64_t(k + 1), camera, world, blendGpuMs);
            const TruthFrame truthFrame = truth.render(camera, world, measured[0].pass->placements(world),
                                                       settings.width, settings.height);
            const ImageF blended = toFloat(blendFrame), truthImage = toFloat(truthFrame.colour);
            const double none = std::numeric_limits<double>::quiet_NaN();
            const auto covered = both(previousCovered, truthFrame.covered);
            const auto seen = both(previousSeen, truthFrame.seen);
            ImageRGBA8 sideBySide(settings.width * int(measured.size()), settings.height);
            for (std::size_t v = 0; v < measured.size(); ++v) {
                Measured& variant = measured[v];
                FrameMetrics m;
                m.index = k;
                m.time = time;
                m.position = camera.position();
                m.blendGpuMs = blendGpuMs;
                const ImageRGBA8 nodeFrame =
                    frames.render(*variant.pass, std::uint64_t(k + 1), camera, world, m.gpuMs, &m.passes);
                const ImageF node = toFloat(nodeFrame);
                m.pixels = truthFrame.covered.size();
                m.covered = count(truthFrame.covered);
                m.seen = count(truthFrame.seen);
                m.psnrCovered = maskedPsnr(node, truthImage, truthFrame.covered);
                m.ssimCovered = maskedSsim(node, truthImage, truthFrame.covered);
                m.psnrSeen = maskedPsnr(node, truthImage, truthFrame.seen);
                m.ssimSeen = maskedSsim(node, truthImage, truthFrame.seen);
                m.blendPsnrCovered = maskedPsnr(blended, truthImage, truthFrame.covered);
                m.blendSsimCovered = maskedSsim(blended, truthImage, truthFrame.covered);
                m.blendPsnrSeen = maskedPsnr(blended, truthImage, truthFrame.seen);
                m.blendSsimSeen = maskedSsim(blended, truthImage, truthFrame.seen);
                m.seenOff = countOff(node, truthImage, truthFrame.seen);
                m.temporal = m.temporalSeen = m.blendTemporal = none;
                if (k > 0) {
                    m.temporal = temporalError(variant.previous, node, previousTruth, truthImage, covered);
                    m.temporalSeen = temporalError(variant.previous, node, previousTruth, truthImage, seen);
                    m.blendTemporal =
                        temporalError(previousBlend, blended, previousTruth, truthImage, covered);
                }
                if (save && v == 0) {
                    writePng(*save / frameName("frame", k),
                             comparisonStrip(nodeFrame, blendFrame, truthFrame));
                } else if (save) { // the other variants' node frames, beside the strips
                    std::string kind = "node_" + settings.variants[v].label;
                    std::replace(kind.begin(), kind.end(), ' ', '_');
                    writePng(*save / frameName(kind.c_str(), k), nodeFrame);
                }
                for (int y = 0; y < settings.height; ++y)
                    std::copy_n(
                        nodeFrame.rgba.begin() + std::ptrdiff_t(y) * settings.width * 4, settings.width * 4,
                        sideBySide.rgba.begin() +
                            (std::ptrdiff_t(y) * sideBySide.width + std::ptrdiff_t(v) * settings.width) * 4);
                variant.previous = node;
                variant.result.frames.push_back(m);
                reportProgress(progress, ++done, totalFrames);
            }
            if (video)
                video->add(sideBySide);
            previousBlend = blended;
            previousTruth = truthImage;
            previousCovered = truthFrame.covered;
            previousSeen = truthFrame.seen;
        }
        if (video)
            video->finish();
        // More runs of each variant alone along the same path, each with a fresh node (so a node that keeps
        // state from frame to frame goes through the same states): every frame keeps its least GPU time,
        // since what other processes take from a shared machine only ever adds to it.
        for (int run = 1; run < settings.timingRuns; ++run) {
            for (std::size_t v = 0; v < measured.size(); ++v) {
                std::unique_ptr<LightFieldPass> timed =
                    createLightFieldPass(context, scene, optionsOf(settings.variants[v]));
                for (FrameMetrics& m : measured[v].result.frames) {
                    const float time = float(m.index) / path.fps;
                    const std::vector<glm::mat4> world =
                        scene::worldTransformsAt(scene, path.animation, time);
                    double ms = 0.0;
                    std::optional<node::PassTimes> passes;
                    frames.render(*timed, std::uint64_t(m.index + 1), path.camera.at(time, world), world, ms,
                                  &passes);
                    if (ms < m.gpuMs) {
                        m.gpuMs = ms;
                        m.passes = passes;
                    }
                    reportProgress(progress, ++done, totalFrames);
                }
            }
        }
        for (Measured& variant : measured)
            result.paths.push_back(std::move(variant.result));
    }
    result.validationMessages = context.validationErrorCount() + context.validationWarningCount();
    return result;
}

} // namespace lf::host
