#include "Asset/LightFieldLoader.hpp"
#include "Core/Error.hpp"
#include "Fixtures.hpp"

#include <catch2/catch.hpp>

using namespace lf;
using Catch::Matchers::Contains;

namespace {

// Loader errors are one line: they go straight into logs and UI.
std::string loadError(const std::filesystem::path& folder) {
    try {
        loadLightField(folder);
    } catch (const Error& error) {
        const std::string message = error.what();
        CHECK(message.find('\n') == std::string::npos);
        return message;
    }
    FAIL("loading " << folder.string() << " did not fail");
    return {};
}

} // namespace

TEST_CASE("Loader errors: missing, not a folder, empty", "[asset][loader]") {
    const auto folder = test::freshFolder("loader-errors-folder");
    CHECK_THAT(loadError(folder / "absent"), Contains("absent") && Contains("does not exist"));
    test::writeText(folder / "file.txt", "x");
    CHECK_THAT(loadError(folder / "file.txt"), Contains("file.txt") && Contains("is not a folder"));
    std::filesystem::create_directories(folder / "empty");
    CHECK_THAT(loadError(folder / "empty"), Contains("empty") && Contains("is empty"));
}

TEST_CASE("Loader errors: no recognised naming lists the expected ones", "[asset][loader]") {
    const auto folder = test::freshFolder("loader-errors-naming");
    test::writeView(folder / "holiday.png", test::taggedView(4, 4, 0, 0));
    test::writeView(folder / "1-2.png", test::taggedView(4, 4, 0, 0));
    CHECK_THAT(loadError(folder),
               Contains("no light field views found in") && Contains("loader-errors-naming") &&
                   Contains("expected input_CamNNN.png, out_RR_CC_*.jpg or {row}_{col}.png"));
}

TEST_CASE("Loader errors: mixed namings name both files", "[asset][loader]") {
    const auto folder = test::freshFolder("loader-errors-mixed-naming");
    test::writeTaggedGrid(folder, 2, 2, test::rowColumnName);
    test::writeView(folder / "view_0_2.png", test::taggedView(8, 8, 2, 0));
    CHECK_THAT(loadError(folder),
               Contains("mixed view namings") && Contains("0_0.png") && Contains("view_0_2.png"));
}

TEST_CASE("Loader errors: a missing view names the file expected", "[asset][loader]") {
    const auto folder = test::freshFolder("loader-errors-missing");
    test::writeTaggedGrid(folder, 3, 2, test::rowColumnName);
    std::filesystem::remove(folder / "1_2.png"); // row 1, column 2: the last view, grid still 3 x 2 from 0_2
    std::filesystem::remove(folder / "0_1.png");
    CHECK_THAT(loadError(folder), Contains("view (1, 0) is missing: expected file") && Contains("0_1.png"));

    const auto hci = test::freshFolder("loader-errors-missing-hci");
    test::writeText(hci / "parameters.cfg", "[extrinsics]\nnum_cams_x = 2\nnum_cams_y = 2\n");
    for (int i : {0, 1, 3}) {
        test::writeView(hci / concat("input_Cam00", i, ".png"), test::taggedView(4, 4, 0, 0));
    }
    CHECK_THAT(loadError(hci),
               Contains("view (0, 1) is missing: expected file") && Contains("input_Cam002.png"));
}

TEST_CASE("Loader errors: duplicate views name both files", "[asset][loader]") {
    const auto folder = test::freshFolder("loader-errors-duplicate");
    test::writeTaggedGrid(folder, 2, 2, test::rowColumnName);
    test::writeView(folder / "01_01.png", test::taggedView(8, 8, 1, 1));
    CHECK_THAT(loadError(folder),
               Contains("duplicate view (1, 1)") && Contains("01_01.png") && Contains("1_1.png"));
}

TEST_CASE("Loader errors: views outside the declared grid", "[asset][loader]") {
    const auto folder = test::freshFolder("loader-errors-outside");
    test::writeTaggedGrid(folder, 3, 3, test::rowColumnName);
    test::writeText(folder / "lightfield.json", R"({"columns": 2, "rows": 3})");
    CHECK_THAT(loadError(folder), Contains("is outside the 2 x 3 grid") && Contains("_2.png"));
}

TEST_CASE("Loader errors: mixed image sizes name both files and sizes", "[asset][loader]") {
    const auto folder = test::freshFolder("loader-errors-sizes");
    test::writeTaggedGrid(folder, 2, 2, test::rowColumnName);
    test::writeView(folder / "1_0.png", test::taggedView(8, 6, 0, 1));
    CHECK_THAT(loadError(folder),
               Contains("mixed image sizes") && Contains("0_0.png is 8 x 8") && Contains("1_0.png is 8 x 6"));
}

TEST_CASE("Loader errors: mixed formats by name and by content", "[asset][loader]") {
    const auto byName = test::freshFolder("loader-errors-formats-name");
    test::writeTaggedGrid(byName, 2, 2, test::rowColumnName);
    std::filesystem::remove(byName / "1_1.png");
    test::writeView(byName / "1_1.jpg", test::taggedView(8, 8, 1, 1));
    CHECK_THAT(loadError(byName),
               Contains("mixed image formats") && Contains("0_0.png") && Contains("1_1.jpg"));

    // A JPEG renamed to .png: the content decides.
    const auto byContent = test::freshFolder("loader-errors-formats-content");
    test::writeTaggedGrid(byContent, 2, 2, test::rowColumnName);
    test::writeView(byContent / "renamed.jpg", test::taggedView(8, 8, 1, 1));
    std::filesystem::rename(byContent / "renamed.jpg", byContent / "1_1.png");
    CHECK_THAT(loadError(byContent), Contains("mixed image formats") && Contains("1_1.png holds JPEG"));
}

TEST_CASE("Loader errors: unreadable and corrupt views name the file", "[asset][loader]") {
    const auto folder = test::freshFolder("loader-errors-corrupt");
    test::writeTaggedGrid(folder, 2, 2, test::rowColumnName);
    test::writeText(folder / "0_1.png", "not a png at all");
    CHECK_THAT(loadError(folder), Contains("0_1.png") && Contains("unsupported image format"));
    // A sound header with no image data passes the probe and fails at decoding.
    test::writeBytes(folder / "0_1.png", test::pngHeaderOnly(8, 8));
    CHECK_THAT(loadError(folder), Contains("0_1.png") && Contains("corrupt PNG"));
}

TEST_CASE("Loader errors: absurd grids and sizes", "[asset][loader]") {
    const auto tooWide = test::freshFolder("loader-errors-too-wide");
    test::writeTaggedGrid(tooWide, 65, 2, test::rowColumnName, 1, 1);
    CHECK_THAT(loadError(tooWide), Contains("65 x 2 grid") && Contains("64 x 64"));

    const auto oneRow = test::freshFolder("loader-errors-one-row");
    test::writeTaggedGrid(oneRow, 3, 1, test::rowColumnName);
    CHECK_THAT(loadError(oneRow), Contains("3 x 1 grid") && Contains("2 x 2"));

    // Nine headers claiming 16384 x 16384 RGBA: 9 GiB decoded. Rejected before any decoding.
    const auto huge = test::freshFolder("loader-errors-huge");
    for (int row = 0; row < 3; ++row) {
        for (int column = 0; column < 3; ++column) {
            test::writeBytes(huge / test::rowColumnName(column, row), test::pngHeaderOnly(16384, 16384));
        }
    }
    CHECK_THAT(loadError(huge), Contains("9216 MiB") && Contains("8 GiB"));
}

TEST_CASE("Loader errors: malformed sidecar and parameters.cfg name file and field", "[asset][loader]") {
    const auto folder = test::freshFolder("loader-errors-metadata");
    test::writeTaggedGrid(folder, 2, 2, test::rowColumnName);
    test::writeText(folder / "lightfield.json", "{\"columns\": 2,");
    CHECK_THAT(loadError(folder), Contains("lightfield.json is not valid JSON"));
    test::writeText(folder / "lightfield.json", R"({"flip_colums": true})");
    CHECK_THAT(loadError(folder), Contains("lightfield.json") && Contains("unknown field 'flip_colums'"));
    test::writeText(folder / "lightfield.json", R"({"spacing_x": "5 cm"})");
    CHECK_THAT(loadError(folder), Contains("field 'spacing_x' must be a number, got string"));
    std::filesystem::remove(folder / "lightfield.json");

    test::writeText(folder / "parameters.cfg", "[extrinsics]\nbaseline_mm = 25\nnum_cams_x = nine\n");
    CHECK_THAT(loadError(folder),
               Contains("parameters.cfg line 3") && Contains("'num_cams_x' must be a positive integer"));
    test::writeText(folder / "parameters.cfg", "[intrinsics]\nfocal length\n");
    CHECK_THAT(loadError(folder), Contains("parameters.cfg line 2") && Contains("expected 'key = value'"));
    test::writeText(folder / "parameters.cfg", "[meta\n");
    CHECK_THAT(loadError(folder), Contains("malformed section header"));
}
