// lightfield eval: the stride-k protocol (shared/datasets/README.md) on a dataset.
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/ProgressBar.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/EvaluationReport.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace lf::tools {

namespace {

struct EvalArguments {
    std::string dataset;
    int stride = 0;
    std::optional<std::string> json;
    std::optional<std::string> out;
    std::vector<std::string> masks;
    LoadOptions load;
    FocusSettings focus;
    BackendChoice backend;
};

Command declare(EvalArguments& a) {
    Command command("lightfield eval", "measure view synthesis with the stride-K protocol",
                    "Evaluates view synthesis with the stride-K protocol: inputs are the views whose column\n"
                    "and row are multiples of K, targets the views at K/2 (mod K) between them. Each target\n"
                    "is rendered from its four corner inputs and compared with the real view (PSNR on RGB,\n"
                    "SSIM on luma).");
    addDatasetArgument(command, a.dataset);
    command.integer("stride", "K", a.stride, {2, 64}, "input spacing in views")
        .required()
        .outputFile("json", a.json, "also write the results as JSON (fields in docs/cli.md)")
        .text("out", "DIR", a.out,
              "also write each target's render (render_C_R.png), its error against the real view\n"
              "(error_C_R.png: |difference| x 8 per channel) and its focus map (focus_C_R.png) into\n"
              "this folder (created when missing)")
        .values(
            "mask", "IMAGE", a.masks, [](const std::string& text) { return text; },
            "also report PSNR over the pixels where this image is not black (view-sized; repeatable;\n"
            "e.g. the HCI masks mask_discontinuities_lowres.png, which describe the centre view)")
        .defaultText("none");
    addDatasetOptions(command, a.load);
    addFocusOptions(command, a.focus);
    addBackendOptions(command, a.backend);
    return command;
}

// What --out writes for one target: the render, its error (|rendered − real| × 8, so a 1/32 error is
// mid-grey) and its focus map in false colour over the scan range.
void writeTargetImages(const std::filesystem::path& folder, const LightField& lightField,
                       const TargetResult& target) {
    const std::string name = std::to_string(target.column) + "_" + std::to_string(target.row) + ".png";
    writePng(folder / ("render_" + name), target.colour);
    const ImageF real = toFloat(lightField.view(target.column, target.row));
    ImageF error = target.colour;
    for (std::size_t i = 0; i < error.data.size(); ++i) {
        error.data[i] = i % 4 == 3 ? 1.0f : std::min(1.0f, 8.0f * std::abs(error.data[i] - real.data[i]));
    }
    writePng(folder / ("error_" + name), error);
    writePng(folder / ("focus_" + name), falseColour(target.focusMap, target.range.min, target.range.max));
}

// A mask image as an EvaluationMask named by its file's stem: inside where any colour channel is not 0.
EvaluationMask loadMask(const std::string& path) {
    const ImageRGBA8 image = loadImage(path);
    EvaluationMask mask{std::filesystem::path(path).stem().string(), {}};
    mask.inside.reserve(std::size_t(image.width) * std::size_t(image.height));
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            mask.inside.push_back(p[0] != 0 || p[1] != 0 || p[2] != 0 ? 1 : 0);
        }
    }
    return mask;
}

int run(const EvalArguments& a) {
    const LightField lightField = loadDataset(a.dataset, a.load);
    std::vector<EvaluationMask> masks;
    for (const std::string& path : a.masks) {
        masks.push_back(loadMask(path));
    }
    strideTargets(lightField.grid, a.stride); // a stride too large for the grid fails before the GPU starts
    RendererBackend backend(a.backend.backend, a.backend.device);

    EvaluationResult result;
    {
        ProgressBar bar("evaluating");
        result = evaluateStride(
            lightField, a.stride, [&](const LightField& inputs) { return backend.create(inputs); }, a.focus,
            bar.callback(), masks);
    }
    const EvaluationContext context{a.dataset, a.focus, backend.backend(), backend.deviceName()};
    std::fputs(evaluationTable(result, context).c_str(), stdout);
    if (a.json) {
        writeTextFileAtomically(*a.json, evaluationJson(result, context));
    }
    if (a.out) {
        std::filesystem::create_directories(*a.out);
        for (const TargetResult& target : result.targets) {
            writeTargetImages(*a.out, lightField, target);
        }
    }
    return 0;
}

} // namespace

std::unique_ptr<cli::Subcommand> evalCommand() {
    return std::make_unique<cli::DeclaredCommand<EvalArguments>>(declare, run);
}

} // namespace lf::tools
