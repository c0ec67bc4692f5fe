#include "GpuTestSupport.hpp"

#include "Gpu/UploadRing.hpp"

using namespace lf;
using namespace lf::gpu;

TEST_CASE("UploadRing: frames wrap around and in-flight data is never overwritten", "[gpu][ring]") {
    Context context(test::testContextOptions());
    UploadRing ring(context, 1024);

    const UploadAllocation a = ring.allocate(500);
    CHECK(a.offset == 0);
    CHECK(a.data.size() == 500);
    ring.endFrame(1);
    const UploadAllocation b = ring.allocate(300, 256);
    CHECK(b.offset == 512); // aligned up from 500
    ring.endFrame(2);
    CHECK(ring.bytesInFlight() == 812);
    CHECK_THROWS_WITH(ring.allocate(300), Catch::Contains("no room for 300 bytes"));

    ring.release(1); // frame 1's [0, 500) is free again
    const UploadAllocation c = ring.allocate(300);
    CHECK(c.offset == 0); // wrapped around the end
    ring.endFrame(3);
    CHECK(ring.bytesInFlight() ==
          1024 - 512 + 300); // frame 2 at [512, 1024) (its unused end included) + frame 3
    CHECK_THROWS_WITH(ring.allocate(300), Catch::Contains("still in flight")); // would overwrite frame 2
    ring.release(2);
    CHECK(ring.bytesInFlight() == 300);
    ring.release(3);
    CHECK(ring.bytesInFlight() == 0);
    CHECK(ring.allocate(1024).offset == 0); // everything free: the whole ring

    CHECK_THROWS_WITH(ring.allocate(2000), Catch::Contains("larger than the whole ring (1024 bytes)"));
    test::requireNoValidationErrors(context);
}
