#include "GpuTestSupport.hpp"

#include "Gpu/Buffer.hpp"
#include "Gpu/TimestampQueries.hpp"

using namespace lf;
using namespace lf::gpu;

TEST_CASE("TimestampQueries: a submission has a non-negative duration", "[gpu][timestamps]") {
    Context context(test::testContextOptions());
    TimestampQueries queries(context, 2);
    Buffer buffer(context, {1 << 20, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::DeviceLocal, "fill"});
    context.submitAndWait([&](VkCommandBuffer cmd) {
        queries.reset(cmd);
        queries.write(cmd, 0, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
        context.vk().vkCmdFillBuffer(cmd, buffer.handle(), 0, VK_WHOLE_SIZE, 0x12345678u);
        queries.write(cmd, 1, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
    });
    const std::optional<double> ms = queries.elapsedMs(0, 1);
    if (context.timestampsSupported()) {
        REQUIRE(queries.supported());
        REQUIRE(ms.has_value());
        CHECK(*ms >= 0.0);
        CHECK(*ms < 10000.0);
    } else {
        CHECK_FALSE(queries.supported());
        CHECK_FALSE(ms.has_value()); // "unsupported", not an error
    }
    test::requireNoValidationErrors(context);
}

TEST_CASE("TimestampQueries: tick deltas respect the valid bits and the period", "[gpu][timestamps]") {
    CHECK(timestampDeltaMs(1000, 3000, 64, 1.0f) == Approx(0.002));
    CHECK(timestampDeltaMs(0, 1'000'000, 64, 2.5f) == Approx(2.5));
    // A 36-bit counter that wrapped between the writes.
    const std::uint64_t top = (std::uint64_t(1) << 36) - 10;
    CHECK(timestampDeltaMs(top, 20, 36, 1.0f) == Approx(30e-6));
    // Bits above the valid ones are garbage and ignored.
    CHECK(timestampDeltaMs(std::uint64_t(0xAB) << 40 | 5, 105, 36, 1.0f) == Approx(100e-6));
}
