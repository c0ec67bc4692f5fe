#include "Scene/LightFieldExtension.hpp"

#include "Core/Error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace lf::scene {
namespace {

using nlohmann::json;
using std::filesystem::path;

// One member of an object: how to read it into the result. A new field is one more row of a table below
// (and a row in docs/gltf-extension.md and the schema).
template <typename Result>
struct Field {
    const char* name;
    void (*parse)(const json& value, const std::string& field, const path& baseFolder, Result& result);
};

// Reads every member of `value` through `fields`; "extensions" and "extras" are allowed as on every glTF
// object, anything else is an error listing the known fields.
template <typename Result, std::size_t N>
void parseMembers(const json& value, const std::string& field, const path& baseFolder,
                  const Field<Result> (&fields)[N], Result& result) {
    if (!value.is_object())
        fail(Errc::BadAsset, field, ": expected an object, got ", value.dump());
    for (const auto& [key, member] : value.items()) {
        if (key == "extensions" || key == "extras")
            continue;
        const Field<Result>* known = nullptr;
        for (const Field<Result>& candidate : fields)
            if (key == candidate.name)
                known = &candidate;
        if (!known) {
            std::string names;
            for (const Field<Result>& candidate : fields)
                names += std::string(names.empty() ? "" : ", ") + candidate.name;
            fail(Errc::BadAsset, field, ".", key, ": unknown field (fields: ", names, ")");
        }
        known->parse(member, field + "." + key, baseFolder, result);
    }
}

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

// A non-empty path resolved against the glTF file's folder, which must exist.
path existingPath(const json& value, const std::string& field, const path& baseFolder) {
    const std::string name = text(value, field);
    if (name.empty())
        fail(Errc::BadAsset, field, ": must not be empty");
    const path resolved = path(name).is_absolute() ? path(name) : baseFolder / name;
    std::error_code error;
    if (!std::filesystem::exists(resolved, error))
        fail(Errc::BadAsset, field, ": '", resolved.string(), "': no such file or folder");
    return resolved;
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

// A column-major 4 x 4 rigid transform (rotation and translation): the capture's asset frame in its scene.
glm::mat4 parseRigidTransform(const json& value, const std::string& field) {
    if (!value.is_array() || value.size() != 16)
        fail(Errc::BadAsset, field,
             ": expected 16 numbers (a column-major 4x4 matrix, as glTF node matrices), got ", value.dump());
    glm::mat4 m;
    for (int i = 0; i < 16; ++i) {
        const json& element = value[std::size_t(i)];
        if (!element.is_number() || !std::isfinite(element.get<double>()))
            fail(Errc::BadAsset, field, "[", i, "]: expected a finite number, got ", element.dump());
        m[i / 4][i % 4] = element.get<float>();
    }
    constexpr float kTolerance = 1e-3f;
    const glm::mat3 rotation(m);
    const glm::mat3 product = glm::transpose(rotation) * rotation;
    bool rigid =
        std::abs(m[0][3]) + std::abs(m[1][3]) + std::abs(m[2][3]) + std::abs(m[3][3] - 1.0f) < kTolerance &&
        glm::determinant(rotation) > 0.0f;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            rigid = rigid && std::abs(product[c][r] - (c == r ? 1.0f : 0.0f)) < kTolerance;
    if (!rigid)
        fail(Errc::BadAsset, field,
             ": not a rigid transform (a rotation and a translation; the capture camera's "
             "camera-to-world matrix, capture.json's asset_to_world)");
    return m;
}

const Field<CapturedSource> kSourceFields[] = {
    {"scene",
     [](const json& v, const std::string& f, const path& base, CapturedSource& s) {
         s.scene = existingPath(v, f, base);
     }},
    {"transform",
     [](const json& v, const std::string& f, const path&, CapturedSource& s) {
         s.assetToScene = parseRigidTransform(v, f);
     }},
    {"capture",
     [](const json& v, const std::string& f, const path& base, CapturedSource& s) {
         s.capture = existingPath(v, f, base);
         std::error_code error;
         if (!std::filesystem::exists(*s.capture / "capture.json", error))
             fail(Errc::BadAsset, f, ": '", s.capture->string(),
                  "' holds no capture.json (the output of `lightfield capture`)");
     }},
};

CapturedSource parseSource(const json& value, const std::string& field, const path& baseFolder) {
    CapturedSource source;
    bool hasScene = false, hasTransform = false;
    if (value.is_object()) {
        hasScene = value.contains("scene");
        hasTransform = value.contains("transform");
    }
    parseMembers(value, field, baseFolder, kSourceFields, source);
    if (!hasScene)
        fail(Errc::BadAsset, field, ".scene: required field is missing (the captured glTF scene)");
    if (!hasTransform)
        fail(Errc::BadAsset, field,
             ".transform: required field is missing (the capture's asset frame in that scene)");
    return source;
}

const Field<LightFieldPlacement> kPlacementFields[] = {
    {"asset",
     [](const json& v, const std::string& f, const path& base, LightFieldPlacement& p) {
         p.asset = existingPath(v, f, base);
     }},
    {"proxy",
     [](const json& v, const std::string& f, const path&, LightFieldPlacement& p) {
         p.proxy = parseProxy(v, f);
     }},
    {"size",
     [](const json& v, const std::string& f, const path&, LightFieldPlacement& p) {
         p.size = parseSize(v, f);
     }},
    {"depth",
     [](const json& v, const std::string& f, const path&, LightFieldPlacement& p) {
         p.depth = positiveNumber(v, f);
     }},
    {"focus",
     [](const json& v, const std::string& f, const path&, LightFieldPlacement& p) {
         p.focus = parseFocus(v, f);
     }},
    {"options",
     [](const json& v, const std::string& f, const path&, LightFieldPlacement& p) {
         p.options = parseOptions(v, f);
     }},
    {"source",
     [](const json& v, const std::string& f, const path& base, LightFieldPlacement& p) {
         p.source = parseSource(v, f, base);
     }},
};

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
                                             const path& baseFolder) {
    LightFieldPlacement placement;
    parseMembers(value, field, baseFolder, kPlacementFields, placement);
    if (!value.contains("asset"))
        fail(Errc::BadAsset, field, ".asset: required field is missing");
    if (!value.contains("size"))
        fail(Errc::BadAsset, field, ".size: required field is missing");
    if (placement.proxy == ProxyKind::Box && placement.depth <= 0.0f)
        fail(Errc::BadAsset, field,
             ".depth: required for proxy 'box' (the box's depth behind the window, metres)");
    if (placement.proxy == ProxyKind::Window && placement.depth > 0.0f)
        fail(Errc::BadAsset, field, ".depth: only a 'box' proxy has a depth");
    return placement;
}

} // namespace lf::scene
