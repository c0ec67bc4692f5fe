#include "Asset/HciParameters.hpp"
#include "Asset/LightFieldLoader.hpp"
#include "Asset/Sidecar.hpp"
#include "Core/Error.hpp"
#include "Fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace lf;
using Catch::Matchers::Contains;

TEST_CASE("Sidecar: every documented field is parsed, degrees become radians", "[asset][sidecar]") {
    const Sidecar sidecar = parseSidecar(R"({
        "columns": 5, "rows": 3, "spacing_x": 0.02, "spacing_y": 0.04, "fov_x_deg": 90,
        "d0": 1.5, "flip_columns": true, "flip_rows": false, "focus_min": -2, "focus_max": 3.5
    })",
                                         "test.json");
    CHECK(sidecar.columns == 5);
    CHECK(sidecar.rows == 3);
    CHECK(sidecar.spacingX == 0.02);
    CHECK(sidecar.spacingY == 0.04);
    CHECK(*sidecar.fovX == Approx(std::numbers::pi / 2));
    CHECK(sidecar.d0 == 1.5);
    CHECK(sidecar.flipColumns == true);
    CHECK(sidecar.flipRows == false);
    CHECK(sidecar.focusRange == FocusRange{-2.0f, 3.5f});

    const Sidecar empty = parseSidecar("{}", "test.json");
    CHECK_FALSE(empty.columns);
    CHECK_FALSE(empty.flipColumns);
    CHECK_FALSE(empty.focusRange);
}

TEST_CASE("Sidecar: unknown fields, wrong types and bad values are named", "[asset][sidecar]") {
    struct Case {
        const char* json;
        const char* message;
    };
    const std::vector<Case> cases = {
        {R"({"colums": 5})", "unknown field 'colums'"},
        {R"({"columns": 2.5})", "field 'columns' must be an integer, got number"},
        {R"({"rows": "3"})", "field 'rows' must be an integer, got string"},
        {R"({"rows": 0})", "field 'rows' must be a positive view count"},
        {R"({"spacing_x": -1})", "field 'spacing_x' must be greater than 0"},
        {R"({"spacing_y": null})", "field 'spacing_y' must be a number, got null"},
        {R"({"fov_x_deg": 180})", "field 'fov_x_deg' must be between 0 and 180"},
        {R"({"d0": [1]})", "field 'd0' must be a number, got array"},
        {R"({"flip_columns": 1})", "field 'flip_columns' must be true or false, got number"},
        {R"({"flip_rows": "yes"})", "field 'flip_rows' must be true or false, got string"},
        {R"({"focus_min": -1})", "'focus_min' and 'focus_max' must be given together"},
        {R"({"focus_min": 2, "focus_max": 1})", "'focus_min' (2) is greater than 'focus_max' (1)"},
        {R"({"focus_max": true, "focus_min": 0})", "field 'focus_max' must be a number, got boolean"},
        {R"([1, 2])", "must hold a JSON object, got array"},
        {R"({"rows": 3,})", "is not valid JSON"},
    };
    for (const Case& c : cases) {
        INFO(c.json);
        CHECK_THROWS_WITH(parseSidecar(c.json, "dir/lightfield.json"),
                          Contains("dir/lightfield.json") && Contains(c.message));
    }
}

TEST_CASE("Metadata: parameters.cfg maps to fov, spacing, d0 and focus range", "[asset][metadata]") {
    const auto folder = test::freshFolder("metadata-hci");
    test::writeText(folder / "parameters.cfg",
                    "[intrinsics]\nfocal_length_mm = 100.0\nimage_resolution_x_px = 16\n"
                    "image_resolution_y_px = 8\nsensor_size_mm = 35.0\n\n"
                    "[extrinsics]\nnum_cams_x = 3\nnum_cams_y = 2\nbaseline_mm = 25.0\n"
                    "focus_distance_m = 4.25\n# comment\n[meta]\ndisp_min = -1.6\n"
                    "disp_max = 1.5\nauthors = Someone, Else\n");
    test::writeTaggedGrid(
        folder, 3, 2, [](int c, int r) { return concat("input_Cam00", r * 3 + c, ".png"); }, 16, 8);
    const GridMetadata grid = loadLightField(folder).grid;
    CHECK(grid.columns == 3);
    CHECK(grid.rows == 2);
    CHECK(grid.fovX == Approx(2 * std::atan(17.5 / 100.0)));
    CHECK(grid.spacingX == Approx(0.025));
    CHECK(grid.spacingY == Approx(0.025));
    const double fx = 16 * 100.0 / 35.0;
    CHECK(grid.focalLengthX() == Approx(fx));
    CHECK(grid.d0 == Approx(0.025 * fx / 4.25));
    REQUIRE(grid.focusRange);
    CHECK(grid.focusRange->min == Approx(-1.6f));
    CHECK(grid.focusRange->max == Approx(1.5f));
}

TEST_CASE("Metadata: parameters.cfg sensor spans the larger side; disparities scale with resolution",
          "[asset][metadata]") {
    HciParameters parameters;
    parameters.focalLengthMm = 50.0;
    parameters.sensorSizeMm = 36.0;
    parameters.resolutionX = 200;
    parameters.disparityMin = -2.0;
    parameters.disparityMax = 4.0;
    GridMetadata portrait;
    portrait.width = 100; // half the rendered resolution, portrait: the sensor spans the height
    portrait.height = 200;
    applyHciParameters(parameters, portrait);
    CHECK(std::tan(portrait.fovX / 2) == Approx(18.0 / 50.0 * 100.0 / 200.0));
    REQUIRE(portrait.focusRange);
    CHECK(portrait.focusRange->min == Approx(-1.0f));
    CHECK(portrait.focusRange->max == Approx(2.0f));
}

TEST_CASE("Metadata: sidecar beats parameters.cfg, LoadOptions beat both", "[asset][metadata]") {
    const auto folder = test::freshFolder("metadata-precedence");
    test::writeTaggedGrid(folder, 2, 2, test::rowColumnName);
    test::writeText(
        folder / "parameters.cfg",
        "[intrinsics]\nfocal_length_mm = 100\nsensor_size_mm = 35\n[extrinsics]\nbaseline_mm = 25\n"
        "focus_distance_m = 4\n[meta]\ndisp_min = -1\ndisp_max = 1\n");
    test::writeText(folder / "lightfield.json", R"({"spacing_x": 0.5, "focus_min": -3, "focus_max": 4})");
    GridMetadata grid = loadLightField(folder).grid;
    CHECK(grid.spacingX == 0.5);   // sidecar
    CHECK(grid.spacingY == 0.025); // parameters.cfg
    CHECK(grid.fovX == Approx(2 * std::atan(17.5 / 100.0)));
    CHECK(grid.focusRange == FocusRange{-3.0f, 4.0f});

    LoadOptions options;
    options.spacingX = 2.0;
    options.spacingY = 3.0;
    options.fovX = 1.0;
    options.d0 = 7.0;
    options.focusRange = FocusRange{-0.5f, 0.25f};
    grid = loadLightField(folder, options).grid;
    CHECK(grid.spacingX == 2.0);
    CHECK(grid.spacingY == 3.0);
    CHECK(grid.fovX == 1.0);
    CHECK(grid.d0 == 7.0);
    CHECK(grid.focusRange == FocusRange{-0.5f, 0.25f});
}

TEST_CASE("Metadata: flips reorder the views into the DESIGN convention and set the flags",
          "[asset][flips]") {
    const auto folder = test::freshFolder("metadata-flips");
    test::writeTaggedGrid(folder, 3, 2, test::rowColumnName);

    const LightField plain = loadLightField(folder);
    CHECK_FALSE(plain.grid.flipColumns);
    CHECK(test::viewTag(plain.view(0, 0)) == std::pair{0, 0});

    test::writeText(folder / "lightfield.json", R"({"flip_columns": true})");
    const LightField columnsFlipped = loadLightField(folder);
    CHECK(columnsFlipped.grid.flipColumns);
    CHECK_FALSE(columnsFlipped.grid.flipRows);
    for (int row = 0; row < 2; ++row) {
        for (int column = 0; column < 3; ++column) {
            CHECK(test::viewTag(columnsFlipped.view(column, row)) == std::pair{2 - column, row});
        }
    }

    LoadOptions options;
    options.flipColumns = false; // overrides the sidecar
    options.flipRows = true;
    const LightField rowsFlipped = loadLightField(folder, options);
    CHECK_FALSE(rowsFlipped.grid.flipColumns);
    CHECK(rowsFlipped.grid.flipRows);
    for (int row = 0; row < 2; ++row) {
        for (int column = 0; column < 3; ++column) {
            CHECK(test::viewTag(rowsFlipped.view(column, row)) == std::pair{column, 1 - row});
        }
    }
}

TEST_CASE("Metadata: disparityFromDepth inverts depthFromDisparity; no geometry is infinitely far",
          "[asset][metadata]") {
    lf::GridMetadata grid;
    grid.width = 256;
    grid.spacingX = 0.05;
    grid.fovX = 0.9;
    grid.d0 = 1.25;
    for (const double d : {-1.0, 0.0, 0.5, 3.0}) {
        CHECK(grid.disparityFromDepth(grid.depthFromDisparity(d)) == Approx(d));
    }
    CHECK(grid.disparityFromDepth(0.0) == Approx(-grid.d0));
    CHECK(grid.disparityFromDepth(1e9) == Approx(-grid.d0).margin(1e-6));
    grid.fovX = 0.0;
    CHECK(grid.disparityFromDepth(2.0) == 0.0);
}
