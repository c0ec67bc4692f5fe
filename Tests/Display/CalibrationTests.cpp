// Device calibrations: the JSON the devices write, the constants of Eq. 4.3, and bad files refused by name.
#include "Display/Calibration.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace lf;
using namespace lf::display;

namespace {

const std::string kGood = R"({
  "pitch": {"value": 10.0}, "slope": {"value": 1.3333333333333333}, "center": {"value": 0.1},
  "DPI": {"value": 100}, "screenW": {"value": 100}, "screenH": {"value": 50}, "flipImageX": {"value": 0},
  "viewCone": {"value": 45}, "serial": "ignored"
})";

std::string without(const std::string& field) {
    std::string text = kGood;
    const std::size_t at = text.find("\"" + field + "\"");
    const std::size_t end = text.find('}', at);
    return text.erase(at, end + 2 - at); // the field, its object and the comma after it
}

} // namespace

TEST_CASE("a calibration in the device's {value} form and as plain numbers reads the same",
          "[display][calibration]") {
    const Calibration a = parseCalibration(kGood, "good.json");
    CHECK(a.pitch == 10.0);
    CHECK(a.slope == Approx(4.0 / 3.0));
    CHECK(a.center == 0.1);
    CHECK(a.dpi == 100.0);
    CHECK(a.screenWidth == 100);
    CHECK(a.screenHeight == 50);
    CHECK_FALSE(a.flipX);
    CHECK_FALSE(a.bgr);
    CHECK(a.viewConeDegrees == 45.0);
    const Calibration b = parseCalibration(calibrationJson(a), "round trip");
    CHECK(b.pitch == a.pitch);
    CHECK(b.slope == a.slope);
    CHECK(b.screenHeight == a.screenHeight);
    CHECK(b.viewConeDegrees == a.viewConeDegrees);

    // Eq. 4.3's constants, by hand: cos(atan(3/4)) = 0.8, so p = 10 · 100/100 · 0.8 = 8; t = 50/(100 · 4/3).
    const LenticularConstants lens = lenticularConstants(a);
    CHECK(lens.pitch == Approx(8.0));
    CHECK(lens.tilt == Approx(0.375));
    CHECK(lens.subpixel == Approx(1.0 / 300.0));
    CHECK(lens.centre == Approx(0.1));
    Calibration flipped = a;
    flipped.flipX = true;
    const LenticularConstants mirrored = lenticularConstants(flipped);
    CHECK(mirrored.pitch == Approx(8.0));
    CHECK(mirrored.tilt == Approx(-0.375));
    CHECK(mirrored.subpixel == Approx(-1.0 / 300.0));
    CHECK(mirrored.centre == Approx(0.6));
}

TEST_CASE("the subpixel order is RGB unless the file says BGR", "[display][calibration]") {
    std::string text = kGood;
    text.insert(text.rfind('}'), R"(, "subpixelOrder": "BGR")");
    CHECK(parseCalibration(text, "bgr.json").bgr);
    std::string vendor = kGood;
    vendor.insert(vendor.rfind('}'), R"(, "flipSubp": {"value": 1})");
    CHECK(parseCalibration(vendor, "vendor.json").bgr);
    std::string bad = kGood;
    bad.insert(bad.rfind('}'), R"(, "subpixelOrder": "GRB")");
    CHECK_THROWS_WITH(parseCalibration(bad, "grb.json"), Catch::Contains("'subpixelOrder'"));
}

TEST_CASE("a calibration with a missing or non-numeric field is refused with the field's name",
          "[display][calibration]") {
    for (const char* field : {"pitch", "slope", "center", "DPI", "screenW", "screenH"}) {
        INFO(field);
        CHECK_THROWS_WITH(parseCalibration(without(field), "lkg.json"),
                          Catch::Contains("lkg.json") &&
                              Catch::Contains(std::string("field '") + field + "' is missing"));
        std::string text = kGood;
        const std::size_t at = text.find(std::string("\"") + field + "\"");
        const std::size_t value = text.find("\"value\": ", at) + 9;
        text.replace(value, text.find('}', value) - value, "\"12abc\"");
        CHECK_THROWS_WITH(parseCalibration(text, "lkg.json"),
                          Catch::Contains(std::string("field '") + field + "' is not a number"));
    }
    std::string text = kGood;
    text.replace(text.find("\"flipImageX\": {\"value\": 0}"), 26, "\"flipImageX\": \"yes\"");
    CHECK_THROWS_WITH(parseCalibration(text, "lkg.json"), Catch::Contains("'flipImageX' is not a number"));
    text = kGood;
    text.replace(text.find("{\"value\": 100}, \"screenH\""), 14, "{\"value\": 99.5}");
    CHECK_THROWS_WITH(parseCalibration(text, "lkg.json"),
                      Catch::Contains("'screenW' must be a whole number"));
    text = kGood;
    text.replace(text.find("{\"value\": 1.3333333333333333}"), 29, "{\"value\": 0}");
    CHECK_THROWS_WITH(parseCalibration(text, "lkg.json"), Catch::Contains("'slope' must not be 0"));
    CHECK_THROWS_WITH(parseCalibration("{\"pitch\": [1]", "broken.json"), Catch::Contains("not valid JSON"));
    CHECK_THROWS_WITH(parseCalibration("[1, 2]", "list.json"), Catch::Contains("expected a JSON object"));
    CHECK_THROWS_WITH(loadCalibration("/nonexistent/lkg.json"), Catch::Contains("/nonexistent/lkg.json"));
}

TEST_CASE("the shipped sample calibration reads and describes a plausible panel", "[display][calibration]") {
    const Calibration sample = loadCalibration(LF_SAMPLE_CALIBRATION);
    CHECK(sample.screenWidth == 1536);
    CHECK(sample.screenHeight == 2048);
    const LenticularConstants lens = lenticularConstants(sample);
    const double pixelsPerLens = sample.screenWidth / lens.pitch;
    CHECK(pixelsPerLens > 4.0);
    CHECK(pixelsPerLens < 8.0);
}
