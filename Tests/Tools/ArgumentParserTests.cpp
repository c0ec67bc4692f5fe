// The parser and value parsing on their own, where the edge cases are cheap to enumerate.
#include "Tools/ArgumentParser.hpp"
#include "Tools/ValueParsing.hpp"

#include <catch2/catch.hpp>

using namespace lf::tools;
using Catch::Matchers::Contains;

namespace {

ArgumentParser sampleParser() {
    ArgumentParser parser("lightfield test", "IN [options]", "A test command.");
    parser.positional("IN", "input")
        .flag("border", "a flag")
        .option("stride", "K", "a value")
        .option("view", "C,R", "repeatable", true)
        .optionalValue("saddle", "SENS", "optional value");
    return parser;
}

ParsedArguments parse(std::initializer_list<std::string> arguments) {
    const std::vector<std::string> list(arguments);
    return sampleParser().parse(list);
}

} // namespace

TEST_CASE("ArgumentParser: spellings, repeats and positionals", "[tools][parser]") {
    const ParsedArguments a =
        parse({"in", "--stride", "4", "--view=1,2", "--view", "3,4", "--border", "--saddle"});
    CHECK(a.positionals == std::vector<std::string>{"in"});
    CHECK(a.value("stride") == "4");
    CHECK(a.values("view") == std::vector<std::string>{"1,2", "3,4"});
    CHECK(a.has("border"));
    CHECK(a.has("saddle"));
    CHECK(a.value("saddle") == ""); // present without a value
    CHECK_FALSE(a.value("stride-missing").has_value());
    CHECK(parse({"in", "--saddle=0.5"}).value("saddle") == "0.5");
    CHECK(parse({"--", "-odd-name"}).positionals == std::vector<std::string>{"-odd-name"});
    CHECK(parse({"--help"}).helpRequested); // no positional needed for help
    CHECK(parse({"in", "--stride=-3"}).value("stride") == "-3");
}

TEST_CASE("ArgumentParser: usage errors name the argument", "[tools][parser]") {
    CHECK_THROWS_WITH(parse({"in", "--nope"}), Contains("--nope"));
    CHECK_THROWS_WITH(parse({"in", "-x"}), Contains("-x"));
    CHECK_THROWS_WITH(parse({"in", "--stride"}), Contains("needs a value"));
    CHECK_THROWS_WITH(parse({"in", "--stride", "1", "--stride", "2"}), Contains("more than once"));
    CHECK_THROWS_WITH(parse({"in", "--border=yes"}), Contains("takes no value"));
    CHECK_THROWS_WITH(parse({}), Contains("IN"));
    CHECK_THROWS_WITH(parse({"in", "out"}), Contains("'out'"));
    CHECK_THROWS_AS(parse({"in", "--nope"}), UsageError);
}

TEST_CASE("ArgumentParser: help lists every option", "[tools][parser]") {
    const std::string help = sampleParser().help();
    CHECK_THAT(help, Contains("usage: lightfield test IN [options]"));
    CHECK_THAT(help, Contains("--stride K") && Contains("--saddle[=SENS]") && Contains("(repeatable)") &&
                         Contains("--help"));
}

TEST_CASE("ValueParsing: whole, finite, in range", "[tools][parser]") {
    CHECK(parseInt("n", "12", 0, 20) == 12);
    CHECK(parseInt("n", "+3", 0, 20) == 3);
    CHECK_THROWS_WITH(parseInt("n", "12abc", 0, 20), Contains("--n") && Contains("'12abc'"));
    CHECK_THROWS_AS(parseInt("n", "21", 0, 20), UsageError);
    CHECK_THROWS_AS(parseInt("n", "99999999999999999999", 0, 20), UsageError);
    CHECK_THROWS_AS(parseInt("n", "", 0, 20), UsageError);
    CHECK(parseFloat("f", "-1.5", -2, 2) == -1.5f);
    CHECK_THROWS_AS(parseFloat("f", "nan", -2, 2), UsageError);
    CHECK_THROWS_AS(parseFloat("f", "inf", -1e9f, 1e9f), UsageError);
    CHECK(parseFloatPair("view", "3.5,2") == std::pair{3.5f, 2.0f});
    CHECK_THROWS_AS(parseFloatPair("view", "3.5"), UsageError);
    CHECK_THROWS_AS(parseFloatPair("view", "1,2,3"), UsageError);
    CHECK(parseSize("grid", "9x5", 64) == std::pair{9, 5});
    CHECK_THROWS_AS(parseSize("grid", "0x5", 64), UsageError);
    CHECK_THROWS_AS(parseSize("grid", "65x5", 64), UsageError);
    CHECK(parseMapScale("map-scale", "1") == 1);
    CHECK(parseMapScale("map-scale", "1/8") == 8);
    CHECK_THROWS_WITH(parseMapScale("map-scale", "1/3"), Contains("1/2"));
    CHECK(parseChoice("block", "pinwheel", "single|pinwheel") == 1);
    CHECK_THROWS_WITH(parseChoice("block", "box", "single|pinwheel"), Contains("single or pinwheel"));
    CHECK(formatNumber(2.5f) == "2.5");
    CHECK(formatNumber(3.0f) == "3");
}
