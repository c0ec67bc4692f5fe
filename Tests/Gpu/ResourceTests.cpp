#include "GpuTestSupport.hpp"

#include "Core/Error.hpp"
#include "Gpu/Buffer.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/Sampler.hpp"
#include "Gpu/Transfer.hpp"
#include "Gpu/UploadRing.hpp"

#include <cstddef>
#include <cstring>
#include <numeric>
#include <vector>

using namespace lf;
using namespace lf::gpu;

namespace {

ImageRGBA8 pattern(int width, int height, int seed) {
    ImageRGBA8 image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = image.pixel(x, y);
            p[0] = static_cast<std::uint8_t>(x * 7 + seed);
            p[1] = static_cast<std::uint8_t>(y * 13 + seed * 3);
            p[2] = static_cast<std::uint8_t>((x + y) * 3);
            p[3] = static_cast<std::uint8_t>(255 - seed);
        }
    return image;
}

} // namespace

TEST_CASE("Buffer: host-visible write/read and range checks", "[gpu][buffer]") {
    Context context(test::testContextOptions());
    Buffer buffer(context, {64, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryKind::Upload, "host"});
    REQUIRE(buffer.mapped() != nullptr);
    std::vector<std::byte> in(64);
    for (std::size_t i = 0; i < in.size(); ++i)
        in[i] = std::byte(i * 5);
    buffer.write(in);
    std::vector<std::byte> out(64);
    buffer.read(out);
    CHECK(out == in);
    CHECK_THROWS_WITH(buffer.write(in, 1), Catch::Contains("exceed the buffer's 64 bytes"));

    Buffer device(context, {64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryKind::DeviceLocal, "device"});
    CHECK(device.mapped() == nullptr);
    CHECK_THROWS_WITH(device.read(out), Catch::Contains("not host-visible"));

    Buffer moved = std::move(buffer);
    CHECK(moved.valid());
    CHECK_FALSE(buffer.valid()); // NOLINT(bugprone-use-after-move): moved-from state is specified
    test::requireNoValidationErrors(context);
}

TEST_CASE("Buffer: round trip through a device-local buffer", "[gpu][buffer]") {
    Context context(test::testContextOptions());
    UploadRing ring(context, 4096);
    const std::size_t count = 3000; // 12000 bytes: larger than the ring, takes the temporary-buffer path
    for (std::size_t size : {std::size_t(100), count}) {
        std::vector<std::uint32_t> values(size);
        std::iota(values.begin(), values.end(), 17u);
        Buffer buffer(context, {values.size() * sizeof(std::uint32_t),
                                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                    VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                MemoryKind::DeviceLocal, "round trip"});
        uploadBuffer(context, ring, buffer, std::as_bytes(std::span(values)));
        const std::vector<std::byte> back = readbackBuffer(context, buffer);
        REQUIRE(back.size() == values.size() * sizeof(std::uint32_t));
        std::vector<std::uint32_t> result(values.size());
        std::memcpy(result.data(), back.data(), back.size());
        CHECK(result == values);
    }
    CHECK(ring.bytesInFlight() == 0);
    test::requireNoValidationErrors(context);
}

TEST_CASE("Image: RGBA8 views uploaded into 2D array layers read back exactly", "[gpu][image]") {
    Context context(test::testContextOptions());
    UploadRing ring(context, 1 << 16);
    const int width = 37; // odd sizes catch row-pitch mistakes
    const int height = 23;
    Image views(context, {width, height, 3, VK_FORMAT_R8G8B8A8_UNORM,
                          VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                              VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                          false, "views"});
    CHECK(views.viewType() == VK_IMAGE_VIEW_TYPE_2D_ARRAY);
    const ImageRGBA8 layer0 = pattern(width, height, 1);
    const ImageRGBA8 layer2 = pattern(width, height, 9);
    uploadImage(context, ring, views, 0, layer0);
    uploadImage(context, ring, views, 2, layer2);
    CHECK(views.state().layout == VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);

    CHECK(readbackRGBA8(context, views, 2).rgba == layer2.rgba);
    CHECK(readbackRGBA8(context, views, 0).rgba == layer0.rgba);
    // Readback leaves the image as it found it.
    CHECK(views.state().layout == VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);

    const ImageF asFloat = readbackFloat(context, views, 2);
    REQUIRE(asFloat.channels == 4);
    CHECK(asFloat.at(5, 7, 0) == Approx(layer2.pixel(5, 7)[0] / 255.0f));

    CHECK_THROWS_WITH(uploadImage(context, ring, views, 3, layer0),
                      Catch::Contains("layer 3 of an image with 3"));
    CHECK_THROWS_WITH(uploadImage(context, ring, views, 1, pattern(8, 8, 0)),
                      Catch::Contains("8x8 view into a 37x23"));
    test::requireNoValidationErrors(context);
}

TEST_CASE("Image: a view larger than the ring goes through a temporary buffer", "[gpu][image]") {
    Context context(test::testContextOptions());
    UploadRing ring(context, 1024);
    Image image(context, {64, 64, 1, VK_FORMAT_B8G8R8A8_UNORM,
                          VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                              VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                          true, "bgra"});
    CHECK(image.viewType() == VK_IMAGE_VIEW_TYPE_2D_ARRAY); // arrayView forces an array for one layer
    const ImageRGBA8 view = pattern(64, 64, 4);
    uploadImage(context, ring, image, 0, view);
    CHECK(readbackRGBA8(context, image, 0).rgba == view.rgba); // BGRA swizzled both ways
    test::requireNoValidationErrors(context);
}

TEST_CASE("Image and Sampler: creation errors are clear", "[gpu][image]") {
    Context context(test::testContextOptions());
    CHECK_THROWS_WITH(
        Image(context, {0, 4, 1, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_SAMPLED_BIT, false, "zero"}),
        Catch::Contains("Image 'zero'") && Catch::Contains("must be non-zero"));
    Sampler linear(context, Filter::Linear, "linear");
    Sampler nearest(context, Filter::Nearest, "nearest");
    CHECK(linear.valid());
    CHECK(nearest.valid());
    test::requireNoValidationErrors(context);
}
