// lightfield eval: the stride-k protocol (shared/datasets/README.md) on a dataset.
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/EvaluationReport.hpp"
#include "Tools/ProgressBar.hpp"
#include "Tools/ValueParsing.hpp"

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace lf::tools {

namespace {

ArgumentParser evalParser() {
    ArgumentParser parser(
        "lightfield eval", "DATASET --stride K [--json FILE] [options]",
        "Evaluates view synthesis with the stride-K protocol: inputs are the views whose column\n"
        "and row are multiples of K, targets the views at K/2 (mod K) between them. Each target\n"
        "is rendered from its four corner inputs and compared with the real view (PSNR on RGB,\n"
        "SSIM on luma).");
    parser.positional("DATASET", "light field folder (see docs/datasets.md)")
        .option("stride", "K", "input spacing in views, 2..64")
        .option("json", "FILE", "also write the results as JSON (fields in docs/cli.md)");
    addDatasetOptions(parser);
    addFocusOptions(parser);
    addBackendOptions(parser);
    return parser;
}

} // namespace

int runEval(std::span<const std::string> arguments) {
    const ArgumentParser parser = evalParser();
    const ParsedArguments parsed = parser.parse(arguments);
    if (parsed.helpRequested) {
        std::fputs(parser.help().c_str(), stdout);
        return 0;
    }
    const auto strideText = parsed.value("stride");
    if (!strideText) {
        throw UsageError("'lightfield eval' needs --stride K");
    }
    const int stride = parseInt("stride", *strideText, 2, 64);
    // An evaluation can take minutes: refuse an unwritable destination before it, not after.
    const auto json = readJsonPath(parsed);
    const FocusSettings settings = readFocusSettings(parsed);
    const BackendChoice choice = readBackendChoice(parsed);

    const std::string dataset = parsed.positionals[0];
    const LightField lightField = loadDataset(dataset, readLoadOptions(parsed));
    strideTargets(lightField.grid, stride); // a stride too large for the grid fails before the GPU starts
    RendererBackend backend(choice.backend, choice.device);

    EvaluationResult result;
    {
        ProgressBar bar("evaluating");
        result = evaluateStride(
            lightField, stride, [&](const LightField& inputs) { return backend.create(inputs); }, settings,
            bar.callback());
    }
    const EvaluationContext context{dataset, settings, backend.backend(), backend.deviceName()};
    std::fputs(evaluationTable(result, context).c_str(), stdout);
    if (json) {
        const std::string text = evaluationJson(result, context);
        writeFileAtomically(*json,
                            std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
    }
    return 0;
}

} // namespace lf::tools
