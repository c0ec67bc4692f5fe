#include "QuiltHost.hpp"

#include "Codec/VideoFileWriter.hpp"
#include "CommandLine/ValueParsing.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/Metrics.hpp"
#include "Core/ProgressBar.hpp"
#include "Display/Calibration.hpp"
#include "Display/DisplayPresets.hpp"
#include "Display/GpuInterleave.hpp"
#include "FrameTimings.hpp"
#include "QuiltFrames.hpp"
#include "Scene/SceneAnimation.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace lf::host {
namespace {

struct QuiltChoice {
    display::QuiltLayout layout;
    double cone = 40.0;
    std::string preset;
};

// A preset's quilt, or CxR tiles of the frame size.
QuiltChoice chooseQuilt(const HostSettings& settings) {
    QuiltChoice choice;
    const std::string& name = *settings.quilt;
    if (name.find('x') != std::string::npos && std::isdigit(static_cast<unsigned char>(name.front()))) {
        const auto [columns, rows] = cli::parseSize("quilt", name, 1, display::kMaxQuiltViews);
        choice.layout = display::layoutForTiles(columns, rows, settings.width, settings.height);
    } else {
        const display::DisplayPreset& preset = display::findPreset(name);
        choice.layout = preset.layout;
        choice.cone = preset.viewConeDegrees;
        choice.preset = std::string(preset.name);
    }
    if (settings.quiltCone)
        choice.cone = *settings.quiltCone;
    display::validate(choice.layout);
    return choice;
}

} // namespace

HostResult runQuiltHost(const HostSettings& settings, const scene::Scene& scene, const CameraPath& path,
                        int animation, float duration) {
    const QuiltChoice quilt = chooseQuilt(settings);
    const display::QuiltLayout& layout = quilt.layout;
    std::optional<display::Calibration> calibration;
    if (settings.lenticular)
        calibration = display::loadCalibration(*settings.lenticular);

    gpu::Context context(settings.device);
    scene::SceneRasteriser rasteriser(context, scene);
    std::unique_ptr<LightFieldPass> quiltPass, alonePass;
    if (settings.lightFields && !scene.lightFields.empty()) {
        quiltPass = createLightFieldPass(context, scene);
        if (settings.quiltCheck) // a node of its own, so the quilt's per-camera state is not disturbed
            alonePass = createLightFieldPass(context, scene);
    }
    QuiltOptions options;
    options.layout = layout;
    options.viewConeDegrees = quilt.cone;
    options.focusDistance = settings.quiltFocus;
    options.check = settings.quiltCheck;
    QuiltFrames frames(context, rasteriser, scene, quiltPass.get(), alonePass.get(), options);
    std::unique_ptr<display::GpuInterleave> interleave;
    if (calibration)
        interleave = std::make_unique<display::GpuInterleave>(context);

    std::filesystem::create_directories(settings.out);
    HostResult result;
    result.deviceName = context.deviceName();
    result.lightFields = quiltPass ? quiltPass->description() : "none placed";
    const std::string suffix = display::quiltSuffix(layout);
    std::unique_ptr<codec::VideoFileWriter> video;
    if (!settings.noVideo) {
        result.video =
            settings.video.value_or(settings.out / (settings.scene.stem().string() + suffix + ".mp4"));
        video = std::make_unique<codec::VideoFileWriter>(result.video, layout.width + layout.width % 2,
                                                         layout.height + layout.height % 2, settings.fps,
                                                         settings.videoCodec);
        result.videoCodec = video->codecName();
    }

    enum Stage : std::size_t { Animate, Opaque, LightFields, Alone, Render, Interleave, Stills, Encode };
    FrameTimings timings({{"animate"},
                          {"opaque tiles (gpu)", false},
                          {"lightfield " + std::to_string(layout.viewCount()) + " views (gpu)", false},
                          {"lightfield 1 view (gpu)", false},
                          {"quilt render"},
                          {"interleave"},
                          {"png write"},
                          {"video encode"}});
    std::vector<double> perView, alonePerView;
    QuiltSummary summary;
    summary.views = layout.viewCount();
    summary.minPsnr = std::numeric_limits<double>::infinity();
    const scene::Lighting lighting;
    ProgressBar bar("rendering quilts");
    for (int frame = 0; frame < settings.frames; ++frame) {
        auto start = std::chrono::steady_clock::now();
        const float time = frameTime(frame, settings.frames, duration);
        const std::vector<glm::mat4> world = scene::worldTransformsAt(scene, animation, time);
        const scene::Camera camera = path.at(time, world);
        timings.add(Animate, millisecondsSince(start));

        start = std::chrono::steady_clock::now();
        QuiltFrameStats stats;
        const ImageRGBA8 pixels = frames.render(camera, world, lighting, stats);
        timings.add(Render, millisecondsSince(start));
        timings.add(Opaque, stats.opaqueMs);
        timings.add(LightFields, stats.lightFieldMs);
        timings.add(Alone, stats.aloneMs);
        perView.push_back(stats.lightFieldMs / layout.viewCount());
        alonePerView.push_back(stats.aloneMs);
        if (frame == 0)
            summary.focusDistance = stats.focusDistance;
        if (settings.quiltCheck && (summary.worstTile < 0 || stats.minPsnr < summary.minPsnr)) {
            summary.minPsnr = stats.minPsnr;
            summary.worstTile = stats.worstTile;
        }

        const bool still = settings.allFrames || std::find(settings.stills.begin(), settings.stills.end(),
                                                           frame) != settings.stills.end();
        start = std::chrono::steady_clock::now();
        ImageRGBA8 panel;
        if (interleave && still) {
            interleave->setQuilt(pixels, layout);
            panel = interleave->interleave(*calibration);
        }
        timings.add(Interleave, millisecondsSince(start));

        start = std::chrono::steady_clock::now();
        if (still) {
            char name[32];
            std::snprintf(name, sizeof(name), "frame_%04d", frame);
            const std::filesystem::path file = settings.out / (name + suffix + ".png");
            writePng(file, pixels);
            result.stills.push_back(file);
            if (interleave) {
                const std::filesystem::path panelFile = settings.out / (std::string(name) + "_panel.png");
                writePng(panelFile, panel);
                result.panels.push_back(panelFile);
            }
        }
        timings.add(Stills, millisecondsSince(start));

        start = std::chrono::steady_clock::now();
        if (video)
            video->add(display::evenSidedQuilt(pixels));
        timings.add(Encode, millisecondsSince(start));
        timings.endFrame();
        bar.update(frame + 1, settings.frames);
    }
    if (video)
        video->finish();
    summary.layout = concat(layout.columns, "x", layout.rows, " = ", layout.viewCount(), " views of ",
                            layout.tileWidth(), " x ", layout.tileHeight(), " px",
                            quilt.preset.empty() ? std::string() : " (preset " + quilt.preset + ")");
    summary.lightFieldMsPerView = median(perView);
    summary.aloneMsPerView = median(alonePerView);
    if (!settings.quiltCheck)
        summary.minPsnr = 0.0;
    if (quiltPass) {
        const PassMemory memory = quiltPass->memory();
        summary.assetBytes = memory.assets;
        summary.focusMapBytes = memory.focusMaps;
    }
    if (alonePass)
        summary.aloneFocusMapBytes = alonePass->memory().focusMaps;
    summary.targetBytes = frames.targetBytes();
    result.quilt = summary;
    result.frames = timings.frames();
    result.timingTable = timings.table();
    result.validationMessages = context.validationErrorCount() + context.validationWarningCount();
    if (settings.timingsJson)
        timings.writeJson(*settings.timingsJson);
    return result;
}

} // namespace lf::host
