#include "Tools/BenchConfig.hpp"

#include "Tools/CommonOptions.hpp"

#include <algorithm>

namespace lf::tools {

namespace {

// "a=1,b,a=2" -> {"--a=2", "--b"}: a later key replaces an earlier one, so a spec can extend another.
std::vector<std::string> specArguments(const std::string& spec) {
    std::vector<std::pair<std::string, std::string>> pairs;
    std::size_t start = 0;
    while (start < spec.size()) {
        const std::size_t end = std::min(spec.find(',', start), spec.size());
        const std::string pair = spec.substr(start, end - start);
        const std::size_t equals = pair.find('=');
        const std::string key = pair.substr(0, equals);
        const auto same =
            std::find_if(pairs.begin(), pairs.end(), [&](const auto& p) { return p.first == key; });
        if (same != pairs.end()) {
            pairs.erase(same);
        }
        pairs.emplace_back(key, equals == std::string::npos ? "" : pair.substr(equals));
        start = end + 1;
    }
    std::vector<std::string> arguments;
    for (const auto& [key, value] : pairs) {
        arguments.push_back("--" + key + value);
    }
    return arguments;
}

} // namespace

BenchConfig parseBenchConfig(const std::string& text) {
    BenchConfig config;
    const std::size_t colon = text.find(':');
    config.spec = colon == std::string::npos ? text : text.substr(colon + 1);
    config.name = colon == std::string::npos ? (text.empty() ? "default" : text) : text.substr(0, colon);
    if (config.name.empty()) {
        throw UsageError("configuration '" + text + "' has an empty name before ':'");
    }
    try {
        // The focus options of `render` and `eval`, so a spec key is exactly a command-line option.
        Command command("lightfield bench focus --config", "a configuration");
        addFocusOptions(command, config.settings);
        const std::vector<std::string> arguments = specArguments(config.spec);
        // "help" would print the help of the options instead of configuring anything.
        if (std::find(arguments.begin(), arguments.end(), "--help") != arguments.end() ||
            !command.parse(arguments)) {
            throw UsageError("keys are the focus options of 'lightfield render' without '--'");
        }
    } catch (const std::exception& error) {
        throw UsageError("configuration '" + text + "': " + error.what());
    }
    return config;
}

std::string baselineSpec() {
    return "scan=brute,dispersion=variance,colour=rgb,edges=clamp,resampling=bilinear,views=4,block=pinwheel,"
           "hypotheses=32,filters=median";
}

std::vector<std::string> builtInBenchConfigs() {
    const std::string base = baselineSpec();
    return {
        std::string(kBaselineName) + ":" + base,
        "pyramid:" + base + ",scan=pyramid",
        "erange:" + base + ",dispersion=erange",
        "views16:" + base + ",views=16",
        "brute16:" + base + ",hypotheses=16",
        "kuwahara:" + base + ",filters=kuwahara",
        "thesis-best:" + base +
            ",scan=pyramid,dispersion=erange,colour=wyuv,edges=alternate,filters=kuwahara",
        "default:",
    };
}

} // namespace lf::tools
