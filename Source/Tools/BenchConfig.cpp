#include "Tools/BenchConfig.hpp"

#include "Core/Error.hpp"
#include "Render/FocusOptionNames.hpp"
#include "Tools/ArgumentParser.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/ValueParsing.hpp"

#include <functional>
#include <map>

namespace lf::tools {

namespace {

using Setter = std::function<void(FocusSettings&, const std::string& value)>;

template <class E>
Setter optionSetter(E FocusSettings::*field, const char* key) {
    return [field, key](FocusSettings& s, const std::string& value) {
        s.*field = parseOption<E>(key, value);
    };
}

const std::map<std::string, Setter>& setters() {
    static const std::map<std::string, Setter> table = {
        {"scan", optionSetter(&FocusSettings::scan, "scan")},
        {"dispersion", optionSetter(&FocusSettings::dispersion, "dispersion")},
        {"colour", optionSetter(&FocusSettings::colourDistance, "colour")},
        {"edges", optionSetter(&FocusSettings::edges, "edges")},
        {"block", optionSetter(&FocusSettings::block, "block")},
        {"views",
         [](FocusSettings& s, const std::string& v) {
             s.dispersionViews = parseChoice("views", v, "4|16") == 0 ? 4 : 16;
         }},
        {"hypotheses",
         [](FocusSettings& s, const std::string& v) {
             s.hypotheses = parseInt("hypotheses", v, 2, 256);
         }},
        {"radius",
         [](FocusSettings& s, const std::string& v) {
             s.blockRadius = parseFloat("radius", v, 0.0f, 64.0f);
         }},
        {"map-scale",
         [](FocusSettings& s, const std::string& v) {
             s.mapDivisor = parseMapScale("map-scale", v);
         }},
        {"filters",
         [](FocusSettings& s, const std::string& v) {
             s.filters = parseMapFilters("filters", v);
         }},
        {"saddle",
         [](FocusSettings& s, const std::string& v) {
             s.saddleDetection = true;
             if (!v.empty()) {
                 s.saddleSensitivity = parseFloat("saddle", v, 0.0f, 1000.0f);
             }
         }},
        {"border",
         [](FocusSettings& s, const std::string& v) {
             if (!v.empty()) {
                 throw UsageError("border takes no value, got '" + v + "'");
             }
             s.borderDetection = true;
         }},
    };
    return table;
}

std::string keyList() {
    std::string out;
    for (const auto& entry : setters()) {
        out += (out.empty() ? "" : ", ") + entry.first;
    }
    return out;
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
    std::size_t start = 0;
    while (start < config.spec.size()) {
        const std::size_t end = std::min(config.spec.find(',', start), config.spec.size());
        const std::string pair = config.spec.substr(start, end - start);
        const std::size_t equals = pair.find('=');
        const std::string key = pair.substr(0, equals);
        const std::string value = equals == std::string::npos ? "" : pair.substr(equals + 1);
        const auto setter = setters().find(key);
        if (setter == setters().end()) {
            throw UsageError("configuration '" + text + "': unknown key '" + key + "' (keys: " + keyList() +
                             ")");
        }
        if (equals == std::string::npos && key != "saddle" && key != "border") {
            throw UsageError("configuration '" + text + "': key '" + key + "' needs a value (" + key +
                             "=...)");
        }
        try {
            setter->second(config.settings, value);
            validate(config.settings);
        } catch (const std::exception& error) {
            throw UsageError("configuration '" + text + "': " + error.what());
        }
        start = end + 1;
    }
    return config;
}

std::string baselineSpec() {
    return "scan=brute,dispersion=variance,colour=rgb,edges=clamp,views=4,block=pinwheel,hypotheses=32,"
           "filters=median";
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
        "snn:" + base + ",filters=snn",
        "thesis-best:" + base +
            ",scan=pyramid,dispersion=erange,colour=wyuv,edges=alternate,filters=kuwahara",
        "default:",
    };
}

} // namespace lf::tools
