#include "SceneHost.hpp"

#include "Codec/VideoFileWriter.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/ProgressBar.hpp"
#include "FrameTimings.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/TimestampQueries.hpp"
#include "Gpu/Transfer.hpp"
#include "LightFieldPass.hpp"
#include "Node/PassTimestamps.hpp"
#include "QuiltHost.hpp"
#include "Scene/GltfLoader.hpp"
#include "Scene/SceneAnimation.hpp"
#include "Scene/SceneRasteriser.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace lf::host {
namespace {

enum Stage : std::size_t {
    Animate,
    Opaque,
    LightFields,
    SubmitWait,
    Readback,
    Stills,
    Encode,
    // The node's passes, with LF_NODE_PASS_TIMES=1 (parts of LightFields)
    PassUpload,
    PassFocus,
    PassFilter,
    PassComposite
};

// The animation to play: the one given, else the first that moves the camera node, else the first.
int animationOf(const scene::Scene& scene, const std::optional<int>& given, int cameraNode) {
    if (given) {
        if (*given < 0 || std::size_t(*given) >= scene.animations.size())
            fail(Errc::InvalidArgument, scene.source.string(), ": animation ", *given,
                 " does not exist (the scene has ", scene.animations.size(), ")");
        return *given;
    }
    for (std::size_t a = 0; a < scene.animations.size(); ++a)
        for (const scene::AnimationChannel& channel : scene.animations[a].channels)
            if (channel.node == cameraNode)
                return int(a);
    return scene.animations.empty() ? -1 : 0;
}

} // namespace

HostResult runHost(const HostSettings& settings) {
    if (settings.frames < 1)
        fail(Errc::InvalidArgument, "--frames must be at least 1");
    const scene::Scene scene = scene::loadGltf(settings.scene);
    const int cameraNode = settings.cameraPath ? -1 : scene::findCameraNode(scene, settings.cameraNode);
    const int animation = animationOf(scene, settings.animation, cameraNode);
    const CameraPath path = settings.cameraPath ? jsonCameraPath(*settings.cameraPath)
                                                : gltfCameraPath(scene, cameraNode, animation);
    const float duration = settings.cameraPath ? path.duration
                           : animation >= 0    ? scene.animations[std::size_t(animation)].duration()
                                               : 0.0f;

    if (settings.quilt)
        return runQuiltHost(settings, scene, path, animation, duration);

    gpu::Context context(settings.device);
    scene::SceneRasteriser rasteriser(context, scene);
    auto target = rasteriser.createTarget(std::uint32_t(settings.width), std::uint32_t(settings.height));
    std::unique_ptr<LightFieldPass> lightFields;
    if (settings.lightFields && !scene.lightFields.empty())
        lightFields = createLightFieldPass(context, scene);
    gpu::TimestampQueries timestamps(context, 3);

    std::filesystem::create_directories(settings.out);
    HostResult result;
    result.deviceName = context.deviceName();
    result.lightFields = lightFields ? lightFields->description() : "none placed";
    std::unique_ptr<codec::VideoFileWriter> video;
    if (!settings.noVideo) {
        result.video = settings.video.value_or(settings.out / (settings.scene.stem().string() + ".mp4"));
        video = std::make_unique<codec::VideoFileWriter>(result.video, settings.width, settings.height,
                                                         settings.fps, settings.videoCodec);
        result.videoCodec = video->codecName();
    }

    std::vector<StageSpec> stages{
        {"animate"},   {"opaque (gpu)", false}, {"lightfield (gpu)", false}, {"submit+wait"}, {"readback"},
        {"png write"}, {"video encode"}};
    const bool passStages = lightFields && node::passTimesRequestedByEnvironment(); // the pass sets it on
    if (passStages)
        stages.insert(stages.end(), {{"lf upload (gpu)", false},
                                     {"lf focus (gpu)", false},
                                     {"lf filter (gpu)", false},
                                     {"lf composite (gpu)", false}});
    FrameTimings timings(stages);
    const scene::Lighting lighting;
    ProgressBar bar("rendering");
    for (int frame = 0; frame < settings.frames; ++frame) {
        auto start = std::chrono::steady_clock::now();
        const float time = frameTime(frame, settings.frames, duration);
        const std::vector<glm::mat4> world = scene::worldTransformsAt(scene, animation, time);
        const scene::Camera camera = path.at(time, world);
        timings.add(Animate, millisecondsSince(start));

        start = std::chrono::steady_clock::now();
        const FrameInfo info{context.completedSubmissions() + 1, context.completedSubmissions()};
        context.submitAndWait([&](VkCommandBuffer cmd) {
            timestamps.reset(cmd);
            timestamps.write(cmd, 0, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
            rasteriser.record(cmd, *target, camera, world, lighting);
            timestamps.write(cmd, 1, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
            if (lightFields)
                lightFields->record(cmd, *target, camera, world, info);
            timestamps.write(cmd, 2, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
        });
        timings.add(SubmitWait, millisecondsSince(start));
        timings.add(Opaque, timestamps.elapsedMs(0, 1).value_or(0.0));
        timings.add(LightFields, timestamps.elapsedMs(1, 2).value_or(0.0));
        if (const std::optional<node::PassTimes> passes =
                lightFields ? lightFields->passTimes(info.frame) : std::nullopt;
            passes && passStages) {
            timings.add(PassUpload, passes->uploadMs);
            timings.add(PassFocus, passes->focusMs);
            timings.add(PassFilter, passes->filterMs);
            timings.add(PassComposite, passes->compositeMs);
        }

        start = std::chrono::steady_clock::now();
        const ImageRGBA8 pixels = gpu::readbackRGBA8(context, target->colour());
        timings.add(Readback, millisecondsSince(start));

        start = std::chrono::steady_clock::now();
        if (settings.allFrames ||
            std::find(settings.stills.begin(), settings.stills.end(), frame) != settings.stills.end()) {
            char name[32];
            std::snprintf(name, sizeof(name), "frame_%04d.png", frame);
            writePng(settings.out / name, pixels);
            result.stills.push_back(settings.out / name);
        }
        timings.add(Stills, millisecondsSince(start));

        start = std::chrono::steady_clock::now();
        if (video)
            video->add(pixels);
        timings.add(Encode, millisecondsSince(start));
        timings.endFrame();
        bar.update(frame + 1, settings.frames);
    }
    if (video)
        video->finish();
    result.frames = timings.frames();
    result.timingTable = timings.table();
    result.validationMessages = context.validationErrorCount() + context.validationWarningCount();
    if (settings.timingsJson)
        timings.writeJson(*settings.timingsJson);
    return result;
}

} // namespace lf::host
