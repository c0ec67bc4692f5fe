// lightfield lenticular: a quilt image interleaved for a lenticular display from the device's calibration
// (thesis Eq. 4.3, docs/display.md): the GPU compute pass, or the CPU reference it matches exactly.
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Display/Calibration.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/DisplayOptions.hpp"

#include <cstdio>

namespace lf::tools {

namespace {

struct LenticularArguments {
    std::string quilt;
    std::string calibration;
    std::string out;
    LayoutOptions layout;
    bool reference = false;
    DeviceChoice device = DeviceChoice::Auto;
};

Command declare(LenticularArguments& a) {
    Command command("lightfield lenticular", "a quilt interleaved for a lenticular display",
                    "Interleaves a quilt (its layout from the _qs{C}x{R}a{aspect} suffix of its name, or\n"
                    "--layout) into the panel-native image of a lenticular display, from the device's\n"
                    "calibration JSON (pitch, slope, center, DPI, screenW, screenH, flipImageX, subpixel\n"
                    "order; docs/display.md). The views are letterboxed, not stretched.");
    command.argument("QUILT", a.quilt, "quilt image (PNG)")
        .text("calibration", "FILE", a.calibration, "device calibration JSON")
        .required()
        .outputFile("out", a.out, "the interleaved panel image (PNG)")
        .required();
    addQuiltFileLayoutOptions(command, a.layout);
    command.section("device").flag("reference", a.reference,
                                   "the CPU reference instead of the GPU pass (the same bits)");
    addDeviceOption(command, a.device);
    return command;
}

int run(const LenticularArguments& a) {
    const display::Calibration calibration = display::loadCalibration(a.calibration);
    const ImageRGBA8 quilt = loadImage(a.quilt);
    const display::QuiltLayout layout = quiltLayoutOf(a.quilt, quilt.width, quilt.height, a.layout);
    Interleaver interleaver(a.reference, a.device);
    double milliseconds = 0.0;
    const ImageRGBA8 panel = interleaver.interleave(quilt, layout, calibration, milliseconds);
    writePng(a.out, panel);
    std::printf("quilt %d x %d views (%d) of %d x %d px, aspect %s -> panel %d x %d px\n", layout.columns,
                layout.rows, layout.viewCount(), layout.tileWidth(), layout.tileHeight(),
                formatNumber(layout.aspect).c_str(), panel.width, panel.height);
    std::printf("interleave on %s: %.2f ms\nwrote %s\n", interleaver.description().c_str(), milliseconds,
                a.out.c_str());
    return 0;
}

} // namespace

std::unique_ptr<cli::Subcommand> lenticularCommand() {
    return std::make_unique<cli::DeclaredCommand<LenticularArguments>>(declare, run);
}

} // namespace lf::tools
