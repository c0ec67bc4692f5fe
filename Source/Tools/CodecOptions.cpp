#include "Tools/CodecOptions.hpp"

#include "Codec/CodecNames.hpp"
#include "Core/Error.hpp"

#include <array>

namespace lf::tools {

namespace {
using namespace std::string_view_literals;
constexpr std::array kBitDepths{std::pair{8, "8"sv}, std::pair{10, "10"sv}};
// The longest GOP a grid can use: every view of the largest grid the loader accepts.
constexpr long long kMaxGopLength = 64 * 64;
} // namespace

SchemeChoice parseSchemeChoice(const std::string& option, const std::string& text) {
    if (text.rfind("gop-", 0) == 0 || text.rfind("gop:", 0) == 0) {
        return {codec::Scheme::Gop, int(cli::parseInteger(option, text.substr(4), 1, kMaxGopLength))};
    }
    if (text == "all-i") {
        return {codec::Scheme::AllIntra, 0};
    }
    if (text != "gop") {
        try {
            return {codec::parseScheme(text), 0};
        } catch (const Error&) {
            // named below with the spellings the command line takes
        }
    }
    cli::throwExpected(option, text, "single-i, all-i, gop:N or one-gop (or all-intra, gop-N)");
}

std::string schemeChoiceName(const SchemeChoice& choice) {
    return codec::schemeLabel(choice.scheme, choice.gopLength);
}

void addPixelFormatOptions(cli::Command& command, codec::ChromaFormat& chroma, int& bitDepth) {
    command.choice("chroma", chroma, codec::chromaNames(), "chroma subsampling")
        .choice("bit-depth", bitDepth, cli::NameTable<int>(kBitDepths), "bits per sample");
}

void requireCrfFits(const std::string& option, int crf, codec::VideoCodec codec) {
    if (crf > codec::maxCrf(codec)) {
        cli::throwExpected(
            option, std::to_string(crf),
            concat("an integer in 1..", codec::maxCrf(codec), " for ", codec::codecName(codec)));
    }
}

} // namespace lf::tools
