#include "Asset/LightFieldLoader.hpp"
#include "Asset/ViewNaming.hpp"
#include "Core/Error.hpp"
#include "Fixtures.hpp"

#include <catch2/catch.hpp>

#include <iomanip>
#include <sstream>

using namespace lf;

namespace {

// Every view sits where its tag says: naming read row and column the right way round.
void checkUnflippedOrder(const LightField& lightField) {
    for (int row = 0; row < lightField.grid.rows; ++row) {
        for (int column = 0; column < lightField.grid.columns; ++column) {
            INFO("view " << column << ", " << row);
            CHECK(test::viewTag(lightField.view(column, row)) == std::pair{column, row});
        }
    }
}

// Names are built with streams: GCC 12 warns falsely (-Wrestrict) on chains of std::string +.
std::string zeroPadded(int value, int digits) {
    std::ostringstream out;
    out << std::setw(digits) << std::setfill('0') << value;
    return out.str();
}

} // namespace

TEST_CASE("Naming: HCI input_CamNNN with a square count infers the grid", "[asset][naming]") {
    const auto folder = test::freshFolder("naming-hci-square");
    test::writeTaggedGrid(folder, 3, 3,
                          [](int c, int r) { return concat("input_Cam", zeroPadded(r * 3 + c, 3), ".png"); });
    test::writeText(folder / "gt_disp_lowres.pfm", "ignored");
    test::writeView(folder / "mask_edges.png", test::taggedView(8, 8, 0, 0)); // not a view: ignored
    const LightField lightField = loadLightField(folder);
    CHECK(lightField.grid.columns == 3);
    CHECK(lightField.grid.rows == 3);
    CHECK(lightField.grid.width == 8);
    checkUnflippedOrder(lightField);
}

TEST_CASE("Naming: HCI with parameters.cfg takes a non-square grid from num_cams_x/y", "[asset][naming]") {
    const auto folder = test::freshFolder("naming-hci-cfg");
    test::writeTaggedGrid(folder, 4, 2,
                          [](int c, int r) { return concat("input_Cam", zeroPadded(r * 4 + c, 3), ".png"); });
    test::writeText(folder / "parameters.cfg", "[extrinsics]\nnum_cams_x = 4\nnum_cams_y = 2\n");
    const LightField lightField = loadLightField(folder);
    CHECK(lightField.grid.columns == 4);
    CHECK(lightField.grid.rows == 2);
    checkUnflippedOrder(lightField);
}

TEST_CASE("Naming: Stanford out_RR_CC_Y_X.jpg is row then column", "[asset][naming]") {
    const auto folder = test::freshFolder("naming-stanford");
    test::writeTaggedGrid(folder, 3, 2, [](int c, int r) {
        return concat("out_", zeroPadded(r, 2), "_", zeroPadded(c, 2), "_-", r * 3, ".5_", c * 7, ".25.jpg");
    });
    const LightField lightField = loadLightField(folder);
    CHECK(lightField.grid.columns == 3);
    CHECK(lightField.grid.rows == 2);
    // Stanford gantry grids run against the convention on both axes (measured, see ViewNaming.cpp): the
    // loader flips both by default, so file (c, r) lands at (S-1-c, T-1-r).
    CHECK(lightField.grid.flipColumns);
    CHECK(lightField.grid.flipRows);
    for (int row = 0; row < lightField.grid.rows; ++row) {
        for (int column = 0; column < lightField.grid.columns; ++column) {
            INFO("view " << column << ", " << row);
            CHECK(test::viewTag(lightField.view(column, row)) == std::pair{2 - column, 1 - row});
        }
    }
    CHECK(detectViews(folder).scheme == NamingScheme::Stanford);
}

TEST_CASE("Naming: generic {row}_{col}, r{row}_c{col} and view_{row}_{col} in png, jpg, jpeg",
          "[asset][naming]") {
    struct Case {
        const char* folderName;
        NamingScheme scheme;
        test::NameFunction name;
    };
    const std::vector<Case> cases = {
        {"naming-rowcol", NamingScheme::RowColumn, test::rowColumnName},
        {"naming-rowcol-padded", NamingScheme::RowColumn,
         [](int c, int r) {
             return concat(zeroPadded(r, 2), "_", zeroPadded(c, 2), ".PNG");
         }},
        {"naming-prefixed", NamingScheme::PrefixedRowColumn,
         [](int c, int r) {
             return concat("r", r, "_c", c, ".jpg");
         }},
        {"naming-view", NamingScheme::ViewRowColumn,
         [](int c, int r) {
             return concat("view_", r, "_", c, ".jpeg");
         }},
    };
    for (const Case& c : cases) {
        INFO(c.folderName);
        const auto folder = test::freshFolder(c.folderName);
        test::writeTaggedGrid(folder, 3, 2, c.name);
        CHECK(detectViews(folder).scheme == c.scheme);
        const LightField lightField = loadLightField(folder);
        CHECK(lightField.grid.columns == 3);
        CHECK(lightField.grid.rows == 2);
        checkUnflippedOrder(lightField);
    }
}

TEST_CASE("Naming: progress is reported once per view, ending at the total", "[asset][naming]") {
    const auto folder = test::freshFolder("naming-progress");
    test::writeTaggedGrid(folder, 2, 3, test::rowColumnName);
    std::vector<std::pair<int, int>> calls;
    LoadOptions options;
    options.progress = [&](int done, int total) {
        calls.emplace_back(done, total);
    };
    loadLightField(folder, options);
    REQUIRE(calls.size() == 7);
    CHECK(calls.front() == std::pair{0, 6});
    CHECK(calls.back() == std::pair{6, 6});
}
