// lightfield extract: one view of an .lfa decoded to a PNG (checks what a cook kept of a view).
#include "Cook/LfaLightField.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/ValueParsing.hpp"

#include <cstdio>

namespace lf::tools {

namespace {

ArgumentParser extractParser() {
    ArgumentParser parser("lightfield extract", "FILE.lfa --view C,R OUT.png",
                          "Decodes view C,R of an .lfa asset (the reference first when the scheme needs\n"
                          "it) and writes it as an RGBA PNG.");
    parser.positional("FILE", "the .lfa asset")
        .positional("OUT", "the PNG to write")
        .option("view", "C,R", "the grid view, column then row (0,0 is the top-left view)");
    return parser;
}

} // namespace

int runExtract(std::span<const std::string> arguments) {
    const ArgumentParser parser = extractParser();
    const ParsedArguments parsed = parser.parse(arguments);
    if (parsed.helpRequested) {
        std::fputs(parser.help().c_str(), stdout);
        return 0;
    }
    const auto viewText = parsed.value("view");
    if (!viewText) {
        throw UsageError("'lightfield extract' needs --view C,R");
    }
    const auto [column, row] = parseViewIndex("view", *viewText);
    cook::LfaViews views(lfa::Reader::open(parsed.positionals[0]));
    const ImageRGBA8 image = views.decodeRgba(column, row);
    writePng(parsed.positionals[1], image);
    std::printf("wrote %s: view %d,%d, %d x %d px\n", parsed.positionals[1].c_str(), column, row, image.width,
                image.height);
    return 0;
}

} // namespace lf::tools
