// Tests on the real datasets beside the checkout. They are skipped (and pass) when the folder is absent,
// as on a user's machine; the project's own tests never depend on them.
#include "Asset/LightFieldLoader.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

using namespace lf;

namespace {

const std::filesystem::path kDatasets = LF_SHARED_DATASETS;

} // namespace

TEST_CASE("Dataset: HCI cotton loads as 9 x 9 of 512 x 512 with parameters.cfg metadata (skipped if absent)",
          "[asset][dataset]") {
    const auto folder = kDatasets / "hci-cotton";
    if (!std::filesystem::exists(folder)) {
        SUCCEED("skipped: " << folder.string() << " is absent");
        return;
    }
    const LightField cotton = loadLightField(folder);
    CHECK(cotton.grid.columns == 9);
    CHECK(cotton.grid.rows == 9);
    CHECK(cotton.grid.width == 512);
    CHECK(cotton.grid.height == 512);
    CHECK(cotton.views.size() == 81);
    CHECK(cotton.grid.fovX == Approx(2.0 * std::atan(35.0 / 2.0 / 100.0)));
    const double fx = 512.0 * 100.0 / 35.0;
    CHECK(cotton.grid.focalLengthX() == Approx(fx));
    CHECK(cotton.grid.spacingX == Approx(0.025));
    CHECK(cotton.grid.d0 == Approx(0.025 * fx / 4.25));
    REQUIRE(cotton.grid.focusRange);
    CHECK(cotton.grid.focusRange->min == Approx(-1.6f));
    CHECK(cotton.grid.focusRange->max == Approx(1.5f));
    CHECK_FALSE(cotton.grid.flipColumns);
    CHECK_FALSE(cotton.grid.flipRows);
}

TEST_CASE("Dataset: Stanford lego knights loads as 17 x 17 of 256 x 256 (skipped if absent)",
          "[asset][dataset]") {
    const auto folder = kDatasets / "stanford-lego-knights-256";
    if (!std::filesystem::exists(folder)) {
        SUCCEED("skipped: " << folder.string() << " is absent");
        return;
    }
    const LightField lego = loadLightField(folder);
    CHECK(lego.grid.columns == 17);
    CHECK(lego.grid.rows == 17);
    CHECK(lego.grid.width == 256);
    CHECK(lego.grid.height == 256);
    CHECK(lego.views.size() == 289);
}
