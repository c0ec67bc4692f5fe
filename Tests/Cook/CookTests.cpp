// The cooking pipeline: determinism (cook twice -> the same bytes), decoded views close to the inputs,
// focus maps that hold the scene's disparity, and settings errors.
#include "Asset/Lfa/LfaReader.hpp"
#include "Asset/Lfa/LfaWriter.hpp"
#include "Asset/LightFieldWriter.hpp"
#include "Asset/SyntheticScene.hpp"
#include "Cook/Cooker.hpp"
#include "Cook/LfaLightField.hpp"
#include "Core/Metrics.hpp"
#include "Core/TestFiles.hpp"
#include "TestGrids.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

namespace lf {
namespace {

GridMetadata smallGrid(int side = 3, int size = 48) {
    return test::smallGrid(side, side, size, size);
}

double meanPsnr(const LightField& a, const LightField& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.views.size(); ++i) {
        sum += psnr(toFloat(a.views[i]), toFloat(b.views[i]));
    }
    return sum / double(a.views.size());
}

} // namespace

TEST_CASE("cooking the same folder twice gives identical files", "[cook]") {
    const auto root = test::freshFolder("cook-twice");
    writeLightFieldFolder(root / "lf", makeSyntheticLightField(layeredScene(48, 48), smallGrid()));
    cook::CookSettings settings;
    SECTION("vp9 single-i") {}
    SECTION("hevc single-i") {
        settings.encode.codec = codec::VideoCodec::Hevc;
    }
    SECTION("vp9 gop:3 with focus maps") {
        settings.encode.scheme = codec::Scheme::Gop;
        settings.encode.gopLength = 3;
        settings.focusMaps = true;
        settings.focusMapDivisor = 4;
    }
    cook::cookFolder(root / "lf", root / "a.lfa", settings);
    cook::cookFolder(root / "lf", root / "b.lfa", settings);
    const std::vector<std::uint8_t> a = test::readBytes(root / "a.lfa");
    REQUIRE(a.size() > 200);
    CHECK(a == test::readBytes(root / "b.lfa"));
    CHECK(test::temporaryFileCount(root) == 0);
    const lfa::Reader reader = lfa::Reader::open(root / "a.lfa");
    CHECK(reader.metadata().cookerParameters == cook::parametersText(settings));
    CHECK(reader.metadata().cookerVersion == cook::cookerVersion());
    CHECK(reader.hasFocusMaps() == settings.focusMaps);
}

TEST_CASE("a cooked asset decodes back to its views", "[cook]") {
    const LightField original = makeSyntheticLightField(layeredScene(48, 48), smallGrid());
    for (codec::VideoCodec videoCodec : {codec::VideoCodec::Vp9, codec::VideoCodec::Hevc}) {
        cook::CookSettings settings;
        settings.encode.codec = videoCodec;
        const lfa::Reader reader =
            lfa::Reader::fromBytes(lfa::serialize(cook::cookContents(original, settings)));
        CHECK(reader.metadata().stream.scheme == codec::Scheme::SingleI);
        CHECK(reader.metadata().stream.referenceView == 4); // the centre of 3 x 3
        const LightField decoded = cook::decodeLightField(reader);
        REQUIRE(decoded.views.size() == original.views.size());
        CHECK(decoded.grid.columns == 3);
        CHECK(decoded.grid.focusRange == original.grid.focusRange);
        const double quality = meanPsnr(original, decoded);
        INFO("codec " << int(videoCodec) << ": mean PSNR " << quality << " dB");
        CHECK(quality > 30.0);
    }
}

TEST_CASE("the reference option picks the intra view", "[cook]") {
    const LightField original = makeSyntheticLightField(planeScene(0.5f), smallGrid(3, 32));
    cook::CookSettings settings;
    settings.reference = std::pair{0, 2};
    const lfa::Contents contents = cook::cookContents(original, settings);
    CHECK(contents.metadata.stream.referenceView == 6);
    const auto intra = std::find_if(contents.packets.begin(), contents.packets.end(),
                                    [](const auto& p) { return p.info.type == codec::FrameType::Intra; });
    REQUIRE(intra != contents.packets.end());
    CHECK(intra->info.view == 6);
    settings.reference = std::pair{3, 0};
    CHECK_THROWS_WITH(cook::cookContents(original, settings),
                      Catch::Contains("reference view 3,0 is outside the 3 x 3 grid"));
}

TEST_CASE("cooked focus maps hold the scene's disparity at each cell centre", "[cook]") {
    constexpr float kDisparity = 0.75f;
    LightField original = makeSyntheticLightField(planeScene(kDisparity), smallGrid(3, 48));
    const lfa::FocusMaps maps = cook::computeFocusMaps(original, 2);
    REQUIRE(maps.maps.size() == 4);
    CHECK(maps.width == 24);
    CHECK(maps.height == 24);
    for (const ImageF& map : maps.maps) {
        std::vector<float> values = map.data;
        std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(values.size() / 2), values.end());
        CHECK(values[values.size() / 2] == Approx(kDisparity).margin(0.15));
    }
    // They survive the file byte for byte.
    cook::CookSettings settings;
    settings.focusMaps = true;
    settings.focusMapDivisor = 2;
    const lfa::Reader reader = lfa::Reader::fromBytes(lfa::serialize(cook::cookContents(original, settings)));
    CHECK(reader.focusMap(1, 0).data == maps.maps[1].data);
}

TEST_CASE("cook settings have one text form", "[cook]") {
    cook::CookSettings settings;
    CHECK(cook::parametersText(settings) ==
          "codec=vp9 scheme=single-i crf=0 chroma=420 bit-depth=8 matrix=bt709 "
          "range=limited reference=centre focus-maps=no");
    settings.encode.scheme = codec::Scheme::Gop;
    settings.encode.gopLength = 5;
    settings.reference = std::pair{1, 2};
    settings.focusMaps = true;
    settings.focusMapDivisor = 4;
    CHECK_THAT(cook::parametersText(settings),
               Catch::Contains("scheme=gop-5") && Catch::Contains("reference=1,2 focus-maps=1/4"));
}

} // namespace lf
