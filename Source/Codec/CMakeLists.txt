# Codec: FFmpeg encode/decode of a grid's views with the single-I-frame scheme and the comparison
# schemes (DESIGN §4, docs/codec.md). Depends on Core only; FFmpeg (libavcodec, libavutil) comes from
# pkg-config. The HEVC bitstream patcher that makes random access work with FFmpeg's decoder lives in
# the Hevc*.cpp files; the GPU YUV -> RGB pass is in lf_codec_gpu (it also needs the Gpu module).
# The module lists are written once here; the installed package's config finds the same ones
# (cmake/LightFieldConfig.cmake.in), since a static lf_codec's consumers link what it links.
set(LF_CODEC_FFMPEG_MODULES libavcodec libavutil CACHE INTERNAL "FFmpeg pkg-config modules of lf_codec")
set(LF_CODEC_VPX_MODULES vpx CACHE INTERNAL "libvpx pkg-config module of lf_codec")
pkg_check_modules(LF_FFMPEG REQUIRED IMPORTED_TARGET ${LF_CODEC_FFMPEG_MODULES})
pkg_check_modules(LF_VPX REQUIRED IMPORTED_TARGET ${LF_CODEC_VPX_MODULES}) # the VP9 single-I encoder

add_library(lf_codec STATIC
    CodecTypes.hpp CodecTypes.cpp
    CodecNames.hpp CodecNames.cpp
    YuvConversion.hpp YuvConversion.cpp
    BitReader.hpp BitReader.cpp
    BitWriter.hpp BitWriter.cpp
    HevcNal.hpp HevcNal.cpp
    HevcParameterSets.hpp HevcParameterSets.cpp
    HevcSingleIPatcher.hpp HevcSingleIPatcher.cpp
    FfmpegSupport.hpp FfmpegSupport.cpp
    FfmpegLog.hpp FfmpegLog.cpp
    EncoderSession.hpp EncoderSession.cpp
    LibvpxSession.hpp LibvpxSession.cpp
    SingleIEncoder.hpp SingleIEncoder.cpp
    Encoder.hpp Encoder.cpp
    DecoderSession.hpp DecoderSession.cpp
    ViewDecoder.hpp ViewDecoder.cpp
)
add_library(LightField::Codec ALIAS lf_codec)
target_link_libraries(lf_codec PUBLIC lf_core PRIVATE PkgConfig::LF_FFMPEG PkgConfig::LF_VPX)
lf_set_warnings(lf_codec)

# Planes (not RGB) are uploaded and converted on the GPU (Shaders/yuv_to_rgb.comp).
add_library(lf_codec_gpu STATIC GpuYuvToRgb.hpp GpuYuvToRgb.cpp)
add_library(LightField::CodecGpu ALIAS lf_codec_gpu)
target_link_libraries(lf_codec_gpu PUBLIC lf_codec lf_gpu lf_shaders)
lf_set_warnings(lf_codec_gpu)

# lf_view_cache: decoded views under a byte budget with decode-ahead on a worker thread. Its own library
# because it needs only the codec vocabulary (CodecTypes.hpp) and a decode function, not FFmpeg.
add_library(lf_view_cache STATIC
    CodecTypes.hpp
    ViewCache.hpp ViewCache.cpp
)
add_library(LightField::ViewCache ALIAS lf_view_cache)
target_link_libraries(lf_view_cache PUBLIC lf_core Threads::Threads)
lf_set_warnings(lf_view_cache)

# lf_video_file: frames into an MP4 file (libavformat, libswscale), for what writes videos: the scene host and
# `lightfield quilt`'s animated quilts; the reader checks them in the tests. Not in the installed package.
pkg_check_modules(LF_VIDEO_FILE_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
add_library(lf_video_file STATIC VideoFileWriter.hpp VideoFileWriter.cpp VideoFileReader.hpp VideoFileReader.cpp)
target_link_libraries(lf_video_file PUBLIC lf_core PRIVATE PkgConfig::LF_VIDEO_FILE_FFMPEG)
lf_set_warnings(lf_video_file)
