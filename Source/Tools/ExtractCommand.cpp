// lightfield extract: one view of an .lfa decoded to a PNG (checks what a cook kept of a view).
#include "Cook/LfaLightField.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"

#include <cstdio>

namespace lf::tools {

namespace {

struct ExtractArguments {
    std::string asset;
    std::string out;
    std::pair<int, int> view;
};

Command declare(ExtractArguments& a) {
    Command command("lightfield extract", "decode one view of an .lfa asset",
                    "Decodes view C,R of an .lfa asset (the reference first when the scheme needs\n"
                    "it) and writes it as an RGBA PNG.");
    command.argument("FILE", a.asset, "the .lfa asset")
        .argument("OUT", a.out, "the PNG to write")
        .value(
            "view", "C,R", a.view, [](const std::string& text) { return cli::parseViewIndex("view", text); },
            "the grid view, column then row (0,0 is the top-left view)")
        .required();
    return command;
}

int run(const ExtractArguments& a) {
    const auto [column, row] = a.view;
    cook::LfaViews views(lfa::Reader::open(a.asset));
    const ImageRGBA8 image = views.decodeRgba(column, row);
    writePng(a.out, image);
    std::printf("wrote %s: view %d,%d, %d x %d px\n", a.out.c_str(), column, row, image.width, image.height);
    return 0;
}

} // namespace

std::unique_ptr<cli::Subcommand> extractCommand() {
    return std::make_unique<cli::DeclaredCommand<ExtractArguments>>(declare, run);
}

} // namespace lf::tools
