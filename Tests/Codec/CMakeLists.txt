# Codec tests on a small synthetic grid (5 x 5 views of 64 x 64 px): bit-level HEVC pieces, colour
# conversion, encoder determinism, random access bit-exact to sequential decoding, bad packets, and the
# GPU YUV -> RGB pass against the CPU reference (lavapipe, validation on).
lf_add_test(lf_tests_codec
    SOURCES CodecFixtures.hpp BitstreamTests.cpp YuvConversionTests.cpp EncoderTests.cpp RandomAccessTests.cpp
            DecoderErrorTests.cpp GpuYuvToRgbTests.cpp
            RecompileProbe.cpp
    LIBRARIES lf_codec lf_codec_gpu lf_asset)

# lf_video_file: MP4s written and read back.
lf_add_test(lf_tests_video_file
    SOURCES VideoFileTests.cpp
    LIBRARIES lf_video_file)

# The view cache with a fake decode function (no codec needed).
lf_add_test(lf_tests_view_cache
    SOURCES ViewCacheTests.cpp
    LIBRARIES lf_view_cache)
