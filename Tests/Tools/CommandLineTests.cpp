// The option declarations (CommandLine/Command.hpp) on their own, where the edge cases are cheap to
// enumerate, and the tool's real declarations: every option of `lightfield render` is checked against
// its own declaration for help, parsing and limits, and every command's help is generated.
#include "CommandLine/Command.hpp"
#include "Core/Error.hpp"
#include "Tools/Commands.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>

using namespace lf::cli;
using Catch::Matchers::Contains;

namespace {

enum class Shape { Round, Square };
constexpr std::array kShapes{std::pair{Shape::Round, std::string_view("round")},
                             std::pair{Shape::Square, std::string_view("square")}};

struct Sample {
    std::string input;
    bool border = false;
    int stride = 4;
    std::optional<float> scale;
    std::vector<std::string> views;
    bool saddle = false;
    float sensitivity = 1.0f;
    Shape shape = Shape::Round;
    std::vector<int> list{1, 2};
};

Command sampleCommand(Sample& s) {
    Command command("lightfield test", "a test command");
    command.argument("IN", s.input, "input")
        .flag("border", s.border, "a flag")
        .integer("stride", "K", s.stride, {2, 64}, "a whole number")
        .number("scale", "S", s.scale, {0.0, 1.5}, "a number")
        .values(
            "view", "C,R", s.views, [](const std::string& text) { return text; }, "repeatable")
        .flagWithNumber("saddle", "SENS", s.saddle, s.sensitivity, {0.0, 10.0}, "optional value")
        .choice("shape", s.shape, NameTable<Shape>(kShapes), "a choice")
        .integerList("list", "LIST", s.list, {0, 9}, "a list");
    return command;
}

Sample parse(std::initializer_list<std::string> arguments) {
    Sample sample;
    const std::vector<std::string> list(arguments);
    if (!sampleCommand(sample).parse(list)) {
        throw std::logic_error("--help was not asked for");
    }
    return sample;
}

} // namespace

TEST_CASE("Command: spellings, repeats and positionals fill the declared fields", "[tools][parser]") {
    const Sample a = parse({"in", "--stride", "8", "--view=1,2", "--view", "3,4", "--border", "--saddle"});
    CHECK(a.input == "in");
    CHECK(a.stride == 8);
    CHECK(a.views == std::vector<std::string>{"1,2", "3,4"});
    CHECK(a.border);
    CHECK(a.saddle);
    CHECK(a.sensitivity == 1.0f); // present without a value
    CHECK_FALSE(a.scale.has_value());
    CHECK(parse({"in", "--saddle=0.5"}).sensitivity == 0.5f);
    CHECK(parse({"in", "--scale=1.25"}).scale == 1.25f);
    CHECK(parse({"in", "--shape", "square"}).shape == Shape::Square);
    CHECK(parse({"in", "--list", "3,4", "--list=5"}).list ==
          std::vector<int>{3, 4, 5}); // replaces the default
    CHECK(parse({"--", "-odd-name"}).input == "-odd-name");
    Sample untouched;
    CHECK_FALSE(sampleCommand(untouched).parse(std::vector<std::string>{"--help"})); // no positional needed
    CHECK(untouched.stride == 4);
}

TEST_CASE("Command: usage errors name the argument and the limits", "[tools][parser]") {
    CHECK_THROWS_WITH(parse({"in", "--nope"}), Contains("--nope"));
    CHECK_THROWS_WITH(parse({"in", "-x"}), Contains("-x"));
    CHECK_THROWS_WITH(parse({"in", "--stride"}), Contains("needs a value"));
    CHECK_THROWS_WITH(parse({"in", "--stride", "4", "--stride", "8"}), Contains("more than once"));
    CHECK_THROWS_WITH(parse({"in", "--border=yes"}), Contains("takes no value"));
    CHECK_THROWS_WITH(parse({"in", "--stride=1"}), Contains("--stride expects an integer in 2..64, got '1'"));
    CHECK_THROWS_WITH(parse({"in", "--stride=4x"}), Contains("'4x'"));
    CHECK_THROWS_WITH(parse({"in", "--scale=nan"}), Contains("--scale expects a number in 0..1.5"));
    CHECK_THROWS_WITH(parse({"in", "--saddle=11"}), Contains("0..10"));
    CHECK_THROWS_WITH(parse({"in", "--shape=oval"}),
                      Contains("--shape must be one of round|square, got 'oval'"));
    CHECK_THROWS_WITH(parse({"in", "--list=1,10"}), Contains("0..9"));
    CHECK_THROWS_WITH(parse({}), Contains("IN"));
    CHECK_THROWS_WITH(parse({"in", "out"}), Contains("'out'"));
    CHECK_THROWS_AS(parse({"in", "--nope"}), UsageError);
}

TEST_CASE("Command: help says each option's limits, choices and default", "[tools][parser]") {
    Sample sample;
    const std::string help = sampleCommand(sample).help();
    CHECK_THAT(help, Contains("usage: lightfield test IN [options]"));
    CHECK_THAT(help, Contains("--stride K") && Contains("a whole number, 2..64 (default 4)"));
    CHECK_THAT(help, Contains("--scale S") && Contains("a number, 0..1.5\n"));
    CHECK_THAT(help, Contains("--saddle[=SENS]") && Contains("optional value, 0..10 (default 1)"));
    CHECK_THAT(help, Contains("--shape round|square") && Contains("a choice (default round)"));
    CHECK_THAT(help, Contains("a list, 0..9 (default 1,2) (repeatable)"));
    CHECK_THAT(help, Contains("(repeatable)") && Contains("--help"));
}

TEST_CASE("ValueParsing: whole, finite, in range", "[tools][parser]") {
    CHECK(parseInteger("n", "12", 0, 20) == 12);
    CHECK(parseInteger("n", "+3", 0, 20) == 3);
    CHECK_THROWS_WITH(parseInteger("n", "12abc", 0, 20), Contains("--n") && Contains("'12abc'"));
    CHECK_THROWS_AS(parseInteger("n", "21", 0, 20), UsageError);
    CHECK_THROWS_AS(parseInteger("n", "99999999999999999999", 0, 20), UsageError);
    CHECK_THROWS_AS(parseInteger("n", "", 0, 20), UsageError);
    CHECK(parseNumber("f", "-1.5", -2.0f, 2.0f) == -1.5f);
    CHECK_THROWS_AS(parseNumber("f", "nan", -2.0f, 2.0f), UsageError);
    CHECK_THROWS_AS(parseNumber("f", "inf", -1e9f, 1e9f), UsageError);
    CHECK(parseFloatPair("view", "3.5,2") == std::pair{3.5f, 2.0f});
    CHECK_THROWS_AS(parseFloatPair("view", "3.5"), UsageError);
    CHECK_THROWS_AS(parseFloatPair("view", "1,2,3"), UsageError);
    CHECK(parseSize("grid", "9x5", 1, 64) == std::pair{9, 5});
    CHECK_THROWS_AS(parseSize("grid", "0x5", 1, 64), UsageError);
    CHECK_THROWS_AS(parseSize("grid", "65x5", 1, 64), UsageError);
    CHECK_THROWS_WITH(parseSize("size", "8x8", 16, 4096), Contains("16..4096"));
    CHECK(formatNumber(2.5f) == "2.5");
    CHECK(formatNumber(3.0f) == "3");
}

namespace {

// --help wraps long lines: compare texts with every run of white space as one space.
std::string flat(const std::string& text) {
    std::string out;
    for (const char c : text) {
        const bool space = c == ' ' || c == '\n';
        if (!space || (!out.empty() && out.back() != ' ')) {
            out += space ? ' ' : c;
        }
    }
    return out;
}

const lf::cli::Subcommand& command(const std::string& name) {
    const lf::cli::Subcommand* found = lf::tools::lightfieldCommands().find(name);
    REQUIRE(found != nullptr);
    return *found;
}

// Parses `extra` after the arguments `render` needs; the option's value stays readable afterwards.
struct RenderParse {
    std::unique_ptr<CommandInstance> instance = command("render").instantiate();
    void operator()(const std::string& option, const std::string& value) const {
        std::vector<std::string> arguments{"dataset"};
        if (option != "view") {
            arguments.insert(arguments.end(), {"--view", "1,1"});
        }
        if (option != "out") {
            arguments.insert(arguments.end(), {"--out", "out"});
        }
        arguments.push_back("--" + option + (value.empty() ? "" : "=" + value));
        try {
            instance->command().parse(arguments);
        } catch (const lf::Error&) {
            // A rule between options (FocusSettings' validate: early steps <= hypotheses) may refuse the
            // combination after the declaration has read the value; the value is still the field's.
        }
    }
    std::string current(const std::string& option) const {
        for (const OptionInfo& info : instance->command().options()) {
            if (info.name == option) {
                return info.current ? info.current() : std::string();
            }
        }
        FAIL("no option --" << option);
        return {};
    }
};

std::string bound(double value, bool integral) {
    return integral ? std::to_string((long long)value) : formatNumber(value);
}

} // namespace

TEST_CASE("lightfield render: help, parsing and limits of every option come from its declaration",
          "[tools][parser]") {
    const auto instance = command("render").instantiate();
    const std::vector<OptionInfo> options = instance->command().options();
    const std::string help = flat(instance->command().help());
    CHECK_THAT(help, Contains("usage: lightfield render DATASET --view C,R --out DIR [options]"));
    int limited = 0, enumerated = 0;
    for (const OptionInfo& info : options) {
        INFO("--" << info.name);
        // Help: the option, its value and the generated line (text, limits, choices, default).
        const std::string left = "--" + info.name +
                                 (info.arity == OptionInfo::Arity::One        ? " " + info.valueName
                                  : info.arity == OptionInfo::Arity::Optional ? "[=" + info.valueName + "]"
                                                                              : "");
        CHECK_THAT(help, Contains(" " + left + " "));
        CHECK_THAT(help, Contains(flat(info.help)));
        if (info.limits) {
            ++limited;
            const auto [min, max] = *info.limits;
            const std::string range = info.limitText.first + ".." + info.limitText.second;
            CHECK_THAT(info.help, Contains(range));
            // Both limits are accepted and stored; one step beyond either is a usage error naming them.
            for (const std::string& edge : {info.limitText.first, info.limitText.second}) {
                const RenderParse parse;
                parse(info.name, edge);
                CHECK(parse.current(info.name) == edge);
            }
            const double step = info.integral ? 1.0 : std::max(1.0, 0.01 * (max - min));
            for (const double outside : {min - step, max + step}) {
                const RenderParse parse;
                CHECK_THROWS_WITH(parse(info.name, bound(outside, info.integral)),
                                  Contains("--" + info.name) && Contains(range));
            }
        }
        if (!info.choices.empty()) {
            ++enumerated;
            for (const std::string& choice : info.choices) {
                CHECK_THAT(info.valueName + info.help, Contains(choice));
                const RenderParse parse;
                parse(info.name, choice);
                CHECK(parse.current(info.name) == choice);
            }
            const RenderParse parse;
            std::string all;
            for (const std::string& choice : info.choices) {
                all += (all.empty() ? "" : "|") + choice;
            }
            CHECK_THROWS_WITH(parse(info.name, "no-such-name"),
                              Contains("--" + info.name + " must be one of " + all));
        }
        if (info.arity == OptionInfo::Arity::One && !info.limits && info.choices.empty()) {
            const RenderParse
                parse; // free-form values (--range, --filters, --dof, --view, --out) still refuse junk
            if (info.name != "out") {
                CHECK_THROWS_AS(parse(info.name, "x,y,z,w"), UsageError);
            }
        }
    }
    // Every focus, scan, dataset and backend option: nothing above passed by checking nothing.
    CHECK(options.size() >= 27);
    CHECK(limited >= 8);
    CHECK(enumerated >= 10);
}

TEST_CASE("every command's help is generated from its declarations", "[tools][parser]") {
    const auto& tool = lf::tools::lightfieldCommands();
    const auto* bench = dynamic_cast<const lf::cli::CommandGroup*>(tool.find("bench"));
    REQUIRE(bench != nullptr);
    const std::string top = flat(tool.help());
    const std::string benchHelp = flat(bench->help());
    CHECK_THAT(top, Contains("bench decode|node|focus|maps ..."));
    const auto check = [](const lf::cli::Subcommand& subcommand, const std::string& list,
                          const std::string& path) {
        INFO(path);
        // Built with append: GCC 12's -Wrestrict misfires on a chain of operator+ here.
        std::string entry = " ";
        entry.append(subcommand.synopsis()).append(" ").append(subcommand.purpose());
        CHECK_THAT(list, Contains(entry));
        const auto instance = subcommand.instantiate();
        REQUIRE(instance);
        const std::string help = flat(instance->command().help());
        CHECK_THAT(help, Contains("usage: " + path));
        for (const OptionInfo& info : instance->command().options()) {
            CHECK_THAT(help, Contains("--" + info.name) && Contains(flat(info.help)));
        }
    };
    for (const std::string name :
         {"render", "eval", "synth", "info", "compare", "capture", "cook", "extract", "node-render"}) {
        check(command(name), top, "lightfield " + name);
    }
    for (const std::string name : {"decode", "node", "focus", "maps"}) {
        REQUIRE(bench->find(name) != nullptr);
        check(*bench->find(name), benchHelp, "lightfield bench " + name);
    }
}
