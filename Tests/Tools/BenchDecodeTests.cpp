// lightfield bench decode on a tiny synthetic folder (CPU renderer, so it is quick on 2 cores): the JSON
// holds the promised fields with sane values, the random views are reproducible, bad usage is refused.
#include "Asset/LightFieldWriter.hpp"
#include "Asset/SyntheticScene.hpp"
#include "Core/TestFiles.hpp"
#include "Tools/BenchDecode.hpp"
#include "Tools/ToolRunner.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <set>

using namespace lf;

TEST_CASE("lightfield bench decode --json reports every scheme's time, size and quality",
          "[tools][cli][codec]") {
    const auto root = test::freshFolder("cli-bench-decode");
    GridMetadata grid;
    grid.columns = 5;
    grid.rows = 5;
    grid.width = 32;
    grid.height = 32;
    const auto folder = root / "lf";
    writeLightFieldFolder(folder, makeSyntheticLightField(layeredScene(32, 32), grid));
    const auto json = root / "bench.json";
    const auto csv = root / "bench.csv";
    const auto run = test::runTool({"bench", "decode", folder.string(), "--codec=vp9,hevc",
                                    "--scheme=single-i,all-intra,gop-4", "--crf-vp9=30", "--crf-hevc=30",
                                    "--random-views=8", "--stride=2", "--backend=cpu", "--json",
                                    json.string(), "--csv", csv.string()},
                                   root);
    INFO(run.err);
    REQUIRE(run.status == 0);
    CHECK_THAT(run.out, Catch::Contains("x single-i"));
    CHECK_THAT(run.out, Catch::Contains("single-I reference kept"));
    const nlohmann::json rows = nlohmann::json::parse(test::readText(json));
    REQUIRE(rows.is_array());
    REQUIRE(rows.size() == 6);
    std::set<std::string> schemes;
    for (const auto& row : rows) {
        for (const char* field : {"codec", "scheme", "crf", "dataset", "random_view_ms_median", "size_bytes",
                                  "decoded_psnr", "rendered_psnr", "view_yuv_bytes", "reference_bytes"}) {
            REQUIRE(row.contains(field));
        }
        schemes.insert(row["scheme"].get<std::string>());
        CHECK(row["dataset"] == "lf");
        CHECK(row["crf"] == 30);
        CHECK(row["size_bytes"].get<double>() > 100);
        CHECK(row["random_view_ms_median"].get<double>() > 0.0);
        CHECK(row["decoded_psnr"].get<double>() > 20.0); // 32 x 32 busy views at crf 30: 24 to 32 dB
        CHECK(row["rendered_psnr"].get<double>() > 20.0);
        CHECK(row["view_yuv_bytes"] == 32 * 32 * 3 / 2);
        const bool single = row["scheme"] == "single-i";
        CHECK((row["reference_bytes"].get<int>() > 0) == single);
        // GOP-4: a random view needs its GOP's packets up to it; single-I and all-intra one packet.
        CHECK((row["packets_per_random_view"].get<double>() > 1.0) == (row["scheme"] == "gop-4"));
    }
    CHECK(schemes == std::set<std::string>{"single-i", "all-intra", "gop-4"});
    const std::string csvText = test::readText(csv);
    CHECK(std::count(csvText.begin(), csvText.end(), '\n') == 7); // header + 6 rows
}

TEST_CASE("The decode benchmark's random views are reproducible and skip the reference", "[tools][codec]") {
    const auto a = tools::randomViews(25, 12, 200, 7);
    CHECK(a == tools::randomViews(25, 12, 200, 7));
    CHECK(a != tools::randomViews(25, 12, 200, 8));
    CHECK(std::find(a.begin(), a.end(), 12u) == a.end());
    CHECK(std::set<uint32_t>(a.begin(), a.end()).size() == 24); // every other view comes up
    CHECK(*std::max_element(a.begin(), a.end()) == 24);
}

TEST_CASE("lightfield bench decode refuses bad usage", "[tools][cli][codec]") {
    const auto root = test::freshFolder("cli-bench-decode-usage");
    const auto noDataset = test::runTool({"bench", "decode"}, root);
    CHECK(noDataset.status == 2);
    CHECK(noDataset.errorLines() == 1);
    for (const std::vector<std::string>& arguments :
         std::vector<std::vector<std::string>>{{"--scheme", "gop"},
                                               {"--scheme", "intra"},
                                               {"--stride", "1"},
                                               {"--crf-hevc", "52"},
                                               {"--codec", "av1"}}) {
        std::vector<std::string> all{"bench", "decode", "nowhere"};
        all.insert(all.end(), arguments.begin(), arguments.end());
        const auto run = test::runTool(all, root);
        INFO(arguments[0] << " " << arguments[1] << ": " << run.err);
        CHECK(run.status == 2);
        CHECK(run.errorLines() == 1);
    }
    const auto unknown = test::runTool({"bench", "nothing"}, root);
    CHECK(unknown.status == 2);
    CHECK_THAT(unknown.err, Catch::Contains("decode"));
    const auto missing = test::runTool({"bench", "decode", (root / "missing").string()}, root);
    CHECK(missing.status == 1);
}
