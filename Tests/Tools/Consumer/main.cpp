// Uses the installed headers and libraries: a synthetic light field, the CPU renderer and the stride-2
// evaluation. Prints the mean PSNR; exits non-zero when the result is implausible.
#include <lightfield/Asset/SyntheticScene.hpp>
#include <lightfield/Render/CpuRenderer.hpp>
#include <lightfield/Render/Evaluation.hpp>

#include <cstdio>

int main() {
    lf::GridMetadata grid;
    grid.columns = grid.rows = 3;
    grid.width = grid.height = 32;
    const lf::LightField lightField = lf::makeSyntheticLightField(lf::planeScene(0.5f), grid);
    lf::FocusSettings settings;
    settings.hypotheses = 4;
    const lf::EvaluationResult result = lf::evaluateStride(
        lightField, 2, [](const lf::LightField& inputs) { return std::make_unique<lf::CpuRenderer>(inputs); },
        settings);
    std::printf("consumer: mean PSNR %.2f dB\n", result.meanPsnr);
    return result.meanPsnr > 30.0 ? 0 : 1;
}
