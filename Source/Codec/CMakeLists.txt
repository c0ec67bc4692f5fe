# Codec: encoding views into one video stream and decoding any view of it (DESIGN §4).
#
# lf_view_cache: decoded views under a byte budget with decode-ahead on a worker thread. Its own library
# because it needs only the codec vocabulary (CodecTypes.hpp) and a decode function, not FFmpeg.
add_library(lf_view_cache STATIC
    CodecTypes.hpp
    ViewCache.hpp ViewCache.cpp
)
add_library(LightField::ViewCache ALIAS lf_view_cache)
target_link_libraries(lf_view_cache PUBLIC lf_core Threads::Threads)
lf_set_warnings(lf_view_cache)
