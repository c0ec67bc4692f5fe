// Errors carry the category chosen where they are thrown, and LF_ASSERT is live in the test build.
#include "Core/Assert.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/TestFiles.hpp"

#include <catch2/catch.hpp>

using namespace lf;

namespace {

template <typename Body>
Errc categoryOf(Body&& body) {
    try {
        body();
    } catch (const Error& error) {
        return error.category();
    }
    FAIL("no lf::Error was thrown");
    return Errc::Internal;
}

int checkedHalf(int even) {
    LF_ASSERT(even % 2 == 0, "checkedHalf of ", even);
    return even / 2;
}

} // namespace

TEST_CASE("fail throws an lf::Error with its category and message", "[core][error]") {
    try {
        fail(Errc::Unsupported, "codec ", 7, " is not built");
        FAIL("fail returned");
    } catch (const Error& error) {
        CHECK(error.category() == Errc::Unsupported);
        CHECK(std::string(error.what()) == "codec 7 is not built");
    }
    CHECK(std::string(errcName(Errc::BadAsset)) == "bad asset");
    CHECK(std::string(errcName(Errc::DeviceLost)) == "device lost");
}

TEST_CASE("the test build checks LF_ASSERT, and a failed assertion is an internal error", "[core][error]") {
    REQUIRE(LF_ASSERTIONS == 1); // docs/architecture.md: on in Debug and whenever the tests are built
    CHECK(checkedHalf(4) == 2);
    try {
        checkedHalf(3);
        FAIL("the assertion did not fire");
    } catch (const Error& error) {
        CHECK(error.category() == Errc::Internal);
        CHECK_THAT(error.what(), Catch::Contains("checkedHalf of 3") && Catch::Contains("even % 2 == 0") &&
                                     Catch::Contains("ErrorTests.cpp:"));
    }
}

TEST_CASE("image files: what cannot be read is a bad asset, what cannot be written an invalid argument",
          "[core][error]") {
    const auto folder = test::freshFolder("error-categories");
    CHECK(categoryOf([&] { loadImage(folder / "missing.png"); }) == Errc::BadAsset);
    test::writeText(folder / "broken.png", "not a PNG");
    CHECK(categoryOf([&] { loadImage(folder / "broken.png"); }) == Errc::BadAsset);
    CHECK(categoryOf([&] { writePng(folder / "empty.png", ImageRGBA8()); }) == Errc::InvalidArgument);
}
