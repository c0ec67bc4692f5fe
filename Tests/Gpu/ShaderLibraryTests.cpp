#include "Core/Error.hpp"
#include "lf_gpu_test_no_shaders/Shaders.hpp"
#include "lf_gpu_test_shaders/Shaders.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

TEST_CASE("Shader library: embedded SPIR-V by name", "[gpu][shaders]") {
    namespace shaders = lf::shaders::lf_gpu_test_shaders;
    const auto words = shaders::spirv("fill_pattern");
    REQUIRE(words.size() > 5);
    CHECK(words[0] == 0x07230203u); // SPIR-V magic
    CHECK(words[1] >= 0x00010300u); // --target-env vulkan1.1 gives SPIR-V 1.3
    CHECK(shaders::contains("sample_array"));
    CHECK_FALSE(shaders::contains("fill_pattern.comp")); // names are file stems
    const auto names = shaders::names();
    CHECK(std::is_sorted(names.begin(), names.end()));
    CHECK(std::find(names.begin(), names.end(), "fill_pattern") != names.end());
}

TEST_CASE("Shader library: unknown names are clear errors", "[gpu][shaders]") {
    CHECK_THROWS_AS(lf::shaders::lf_gpu_test_shaders::spirv("focus_scan"), lf::Error);
    CHECK_THROWS_WITH(lf::shaders::lf_gpu_test_shaders::spirv("nope"),
                      Catch::StartsWith("unknown shader 'nope' in shader library lf_gpu_test_shaders") &&
                          Catch::Contains("fill_pattern"));
    // A library with no shaders builds and answers.
    CHECK(lf::shaders::lf_gpu_test_no_shaders::names().empty());
    CHECK_THROWS_WITH(lf::shaders::lf_gpu_test_no_shaders::spirv("x"), Catch::Contains("(has: none)"));
}
