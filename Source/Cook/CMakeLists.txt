# Cook: the asset cooker (folder -> encoded views -> optional focus maps -> .lfa) and CPU playback of an
# .lfa (decode views back into a LightField). Depends on Asset, Lfa, Codec and Render (focus maps).
add_library(lf_cook STATIC
    CookSettings.hpp CookSettings.cpp
    CookQuality.hpp CookQuality.cpp
    QualitySearch.hpp QualitySearch.cpp
    QualityChoice.hpp QualityChoice.cpp
    CookShard.hpp CookShard.cpp
    CellMaps.hpp CellMaps.cpp
    ViewDisparityCoding.hpp ViewDisparityCoding.cpp
    Cooker.hpp Cooker.cpp
    CookMerge.hpp CookMerge.cpp
    LfaLightField.hpp LfaLightField.cpp
)
add_library(LightField::Cook ALIAS lf_cook)
target_link_libraries(lf_cook PUBLIC lf_lfa lf_codec lf_asset lf_render)
target_compile_definitions(lf_cook PRIVATE LF_COOK_VERSION="${PROJECT_VERSION}")
lf_set_warnings(lf_cook)
