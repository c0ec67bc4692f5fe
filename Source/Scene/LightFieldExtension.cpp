#include "Scene/LightFieldExtension.hpp"

#include "Core/Error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace lf::scene {
namespace {

using nlohmann::json;

float positiveNumber(const json& value, const std::string& field) {
    if (!value.is_number())
        fail(Errc::BadAsset, field, ": expected a number, got ", value.dump());
    const double number = value.get<double>();
    if (!std::isfinite(number) || number <= 0.0)
        fail(Errc::BadAsset, field, ": must be a positive number, got ", value.dump());
    return float(number);
}

std::string text(const json& value, const std::string& field) {
    if (!value.is_string())
        fail(Errc::BadAsset, field, ": expected a string, got ", value.dump());
    return value.get<std::string>();
}

ProxyKind parseProxy(const json& value, const std::string& field) {
    const std::string name = text(value, field);
    if (name == "window")
        return ProxyKind::Window;
    if (name == "box")
        return ProxyKind::Box;
    fail(Errc::BadAsset, field, ": '", name, "' is not a proxy kind (window, box)");
}

FocusMode parseFocus(const json& value, const std::string& field) {
    const std::string name = text(value, field);
    if (name == "live")
        return FocusMode::Live;
    if (name == "precomputed")
        return FocusMode::Precomputed;
    if (name == "hybrid")
        return FocusMode::Hybrid;
    fail(Errc::BadAsset, field, ": '", name, "' is not a focus mode (live, precomputed, hybrid)");
}

glm::vec2 parseSize(const json& value, const std::string& field) {
    if (!value.is_array() || value.size() != 2)
        fail(Errc::BadAsset, field, ": expected [width, height] in metres, got ", value.dump());
    return {positiveNumber(value[0], field + "[0]"), positiveNumber(value[1], field + "[1]")};
}

std::map<std::string, std::string> parseOptions(const json& value, const std::string& field) {
    if (!value.is_object())
        fail(Errc::BadAsset, field, ": expected an object of renderer options, got ", value.dump());
    std::map<std::string, std::string> options;
    for (const auto& [key, option] : value.items()) {
        if (option.is_string())
            options[key] = option.get<std::string>();
        else if (option.is_number() || option.is_boolean())
            options[key] = option.dump();
        else
            fail(Errc::BadAsset, field, ".", key, ": expected a string, number or boolean, got ",
                 option.dump());
    }
    return options;
}

} // namespace

const char* proxyKindName(ProxyKind kind) {
    return kind == ProxyKind::Box ? "box" : "window";
}

const char* focusModeName(FocusMode mode) {
    switch (mode) {
    case FocusMode::Precomputed:
        return "precomputed";
    case FocusMode::Hybrid:
        return "hybrid";
    default:
        return "live";
    }
}

LightFieldPlacement parseLightFieldExtension(const json& value, const std::string& field,
                                             const std::filesystem::path& baseFolder) {
    if (!value.is_object())
        fail(Errc::BadAsset, field, ": expected an object, got ", value.dump());
    LightFieldPlacement placement;
    bool hasAsset = false;
    bool hasSize = false;
    for (const auto& [key, member] : value.items()) {
        const std::string name = field + "." + key;
        if (key == "asset") {
            const std::string path = text(member, name);
            if (path.empty())
                fail(Errc::BadAsset, name, ": must not be empty");
            placement.asset =
                std::filesystem::path(path).is_absolute() ? std::filesystem::path(path) : baseFolder / path;
            hasAsset = true;
        } else if (key == "proxy") {
            placement.proxy = parseProxy(member, name);
        } else if (key == "size") {
            placement.size = parseSize(member, name);
            hasSize = true;
        } else if (key == "depth") {
            placement.depth = positiveNumber(member, name);
        } else if (key == "focus") {
            placement.focus = parseFocus(member, name);
        } else if (key == "options") {
            placement.options = parseOptions(member, name);
        } else if (key == "extensions" || key == "extras") {
            continue; // allowed on every glTF object
        } else {
            fail(Errc::BadAsset, name, ": unknown field (fields: asset, proxy, size, depth, focus, options)");
        }
    }
    if (!hasAsset)
        fail(Errc::BadAsset, field, ".asset: required field is missing");
    if (!hasSize)
        fail(Errc::BadAsset, field, ".size: required field is missing");
    if (placement.proxy == ProxyKind::Box && placement.depth <= 0.0f)
        fail(Errc::BadAsset, field,
             ".depth: required for proxy 'box' (the box's depth behind the window, metres)");
    if (placement.proxy == ProxyKind::Window && placement.depth > 0.0f)
        fail(Errc::BadAsset, field, ".depth: only a 'box' proxy has a depth");
    std::error_code error;
    if (!std::filesystem::exists(placement.asset, error))
        fail(Errc::BadAsset, field, ".asset: '", placement.asset.string(), "': no such file or folder");
    return placement;
}

} // namespace lf::scene
