// The cooking pipeline: determinism (cook twice -> the same bytes), decoded views close to the inputs,
// focus maps that hold the scene's disparity, and settings errors.
#include "Asset/Lfa/LfaReader.hpp"
#include "Asset/Lfa/LfaWriter.hpp"
#include "Asset/LightFieldWriter.hpp"
#include "Asset/SyntheticScene.hpp"
#include "Cook/CellMaps.hpp"
#include "Cook/CookQuality.hpp"
#include "Cook/Cooker.hpp"
#include "Cook/LfaLightField.hpp"
#include "Core/Metrics.hpp"
#include "Core/TestFiles.hpp"
#include "Render/CpuRenderer.hpp"
#include "TestGrids.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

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
    SECTION("vp9 single-i, the quality chosen by measurement (the default)") {}
    SECTION("hevc single-i") {
        settings.encode.codec = codec::VideoCodec::Hevc;
        settings.maxLossDb.reset(); // a fixed quality (the search's determinism is the section above's)
    }
    SECTION("vp9 gop:3 with focus maps") {
        settings.encode.scheme = codec::Scheme::Gop;
        settings.encode.gopLength = 3;
        settings.focusMaps = true;
        settings.focusMapDivisor = 4;
    }
    const cook::CookResult cooked = cook::cookFolder(root / "lf", root / "a.lfa", settings);
    cook::cookFolder(root / "lf", root / "b.lfa", settings);
    const std::vector<std::uint8_t> a = test::readBytes(root / "a.lfa");
    REQUIRE(a.size() > 200);
    CHECK(a == test::readBytes(root / "b.lfa"));
    CHECK(test::temporaryFileCount(root) == 0);
    const lfa::Reader reader = lfa::Reader::open(root / "a.lfa");
    // The settings it encoded with: the chosen CRF, bit depth and sample loss with --quality auto (single-I);
    // the fixed ones otherwise (gop:3 cannot choose).
    CHECK(reader.metadata().cookerParameters == cook::parametersText(cooked.settings));
    CHECK(cooked.settings.sampleLossDb.has_value() ==
          (settings.maxLossDb && settings.encode.scheme == codec::Scheme::SingleI));
    CHECK(reader.metadata().cookerVersion == cook::cookerVersion());
    CHECK(reader.hasFocusMaps() == settings.focusMaps);
}

TEST_CASE("a cooked asset decodes back to its views", "[cook]") {
    const LightField original = makeSyntheticLightField(layeredScene(48, 48), smallGrid());
    for (codec::VideoCodec videoCodec : {codec::VideoCodec::Vp9, codec::VideoCodec::Hevc}) {
        cook::CookSettings settings;
        settings.encode.codec = videoCodec;
        settings.maxLossDb.reset(); // fixed: what is checked here does not depend on the quality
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
    settings.maxLossDb.reset(); // fixed quality (QualitySearchTests has the reference's place in the sample)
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
    REQUIRE(original.grid.focusRange);
    REQUIRE(maps.maps.size() == 4);
    CHECK(maps.width == 24);
    CHECK(maps.height == 24);
    for (const ImageF& map : maps.maps) {
        std::vector<float> values = map.data;
        std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(values.size() / 2), values.end());
        CHECK(values[values.size() / 2] == Approx(kDisparity).margin(0.15));
    }
    // Stored quantised to the focus range and coded like the views: each sample within a code step plus the
    // codec's error of the computed one (docs/asset-format.md, "Coded focus-map section").
    cook::CookSettings settings;
    settings.maxLossDb.reset(); // fixed: the maps do not depend on the views' quality
    settings.focusMaps = true;
    settings.focusMapDivisor = 2;
    const lfa::Reader reader = lfa::Reader::fromBytes(lfa::serialize(cook::cookContents(original, settings)));
    REQUIRE(reader.hasCodedFocusMaps());
    const FocusRange range = *original.grid.focusRange;
    const float step = (range.max - range.min) / 255.0f;
    CHECK(reader.codedFocusMaps().codeMin == range.min);
    CHECK(reader.codedFocusMaps().codeMax == range.max);
    const lfa::FocusMaps stored = cook::decodeFocusMaps(reader);
    REQUIRE(stored.maps.size() == 4);
    CHECK(stored.width == 24);
    for (std::size_t cell = 0; cell < 4; ++cell) {
        double error = 0.0;
        for (std::size_t i = 0; i < maps.maps[cell].data.size(); ++i) {
            error += std::abs(stored.maps[cell].data[i] - maps.maps[cell].data[i]);
        }
        error /= double(maps.maps[cell].data.size());
        INFO("cell " << cell << ": mean |stored - computed| " << error << " px (code step " << step << ")");
        CHECK(error < 4.0 * step);
    }
}

TEST_CASE("a cell's map from its four views alone is the map of the whole grid at the cell centre",
          "[cook]") {
    // What lets a shard compute its cells' maps without the other views (Cook/CellMaps.hpp).
    LightField lightField = makeSyntheticLightField(layeredScene(40, 40), smallGrid(4, 40));
    for (const bool withRange : {true, false}) {
        if (!withRange) {
            lightField.grid.focusRange.reset(); // the automatic range, from the central cell's views
        }
        INFO((withRange ? "the grid's range" : "the automatic range"));
        CpuRenderer whole(lightField);
        const FocusRange range = cook::cellMapRange(lightField);
        if (!withRange) {
            CHECK(range == whole.automaticRange());
        }
        for (const std::uint32_t cell : {0u, 4u, 8u}) {
            const ImageF expected =
                whole.render({float(cell % 3) + 0.5f, float(cell / 3) + 0.5f}, cook::cellMapSettings(2))
                    .focusMap;
            CHECK(cook::cellFocusMap(lightField, cell, range, 2).data == expected.data);
        }
    }
}

TEST_CASE("the cook's fixed quality is a measured one, and a chosen one says what it measured", "[cook]") {
    const cook::CookSettings defaults; // its encode settings are --quality fixed's
    const std::optional<cook::MeasuredQuality> row = cook::measuredQuality(defaults.encode);
    REQUIRE(row);
    // It was chosen for 0.5 dB on lego and the captures; with today's renderer it loses 0.56 dB on lego
    // (docs/benchmarks.md "Cook quality"), which is why the default cook chooses its quality per asset.
    CHECK(row->crf == 26);
    CHECK_THAT(
        cook::expectedLossText(defaults.encode),
        Catch::Contains("lose 5.88 dB on hci-cotton, 0.56 dB on lego, 0.32 dB on the bundled captures"));
    codec::EncodeSettings hevc = defaults.encode;
    hevc.codec = codec::VideoCodec::Hevc;
    CHECK_THAT(cook::expectedLossText(hevc), Catch::Contains("not measured"));
    codec::StreamDescription stream;
    stream.chroma = codec::ChromaFormat::Yuv444;
    CHECK_THAT(cook::expectedLossText(stream, "codec=vp9 scheme=single-i crf=20 chroma=444"),
               Catch::Contains("lose 4.99 dB on hci-cotton, 0.31 dB on lego, 0.22 dB"));
    // Settings measured only with older renderers, or never, say so rather than print a stale figure.
    stream.chroma = codec::ChromaFormat::Yuv420;
    CHECK_THAT(cook::expectedLossText(stream, "codec=vp9 scheme=single-i crf=32 chroma=420"),
               Catch::Contains("not measured at these settings"));
    CHECK_THAT(cook::expectedLossText(stream, "made elsewhere"), Catch::Contains("give no CRF"));
    // A quality chosen by measurement (--quality auto) reports its own asset's figure, met or not.
    stream.bitDepth = 10;
    CHECK_THAT(cook::expectedLossText(stream, "codec=vp9 scheme=single-i quality=auto max-loss=0.50 crf=12 "
                                              "chroma=444 bit-depth=10 focus-maps=no sample-loss=0.31"),
               Catch::Contains("chosen by measurement: CRF 12, 10-bit") && Catch::Contains("lose 0.31 dB") &&
                   Catch::Contains("(target 0.50 dB;"));
    CHECK_THAT(cook::expectedLossText(stream, "quality=auto max-loss=0.25 crf=1 sample-loss=0.80"),
               Catch::Contains("lose 0.80 dB") && Catch::Contains("target 0.25 dB, missed"));
    CHECK_THAT(cook::expectedLossText(stream, "quality=auto max-loss=0.50 crf=36 sample-loss=-0.52"),
               Catch::Contains("views gain 0.52 dB against"));
    CHECK_THAT(cook::expectedLossText(stream, "crf=3x"), Catch::Contains("give no CRF"));
}

TEST_CASE("cook settings have one text form", "[cook]") {
    cook::CookSettings settings;
    CHECK(cook::parametersText(settings) ==
          "codec=vp9 scheme=single-i quality=auto max-loss=0.50 crf=26 chroma=444 bit-depth=8 matrix=bt709 "
          "range=limited reference=centre focus-maps=no");
    settings.sampleLossDb = -0.001; // what a cook measured: rounded, never "-0.00"
    CHECK_THAT(cook::parametersText(settings), Catch::EndsWith("focus-maps=no sample-loss=0.00"));
    settings.sampleLossDb.reset();
    settings.maxLossDb.reset(); // --quality fixed
    CHECK(cook::parametersText(settings) ==
          "codec=vp9 scheme=single-i crf=26 chroma=444 bit-depth=8 matrix=bt709 "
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
