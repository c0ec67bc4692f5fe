# Asset: light field folders (dataset loaders, sidecar metadata) and procedural light fields.
# Depends on Core only.
add_library(lf_asset STATIC
    ViewNaming.hpp ViewNaming.cpp
    Sidecar.hpp Sidecar.cpp
    HciParameters.hpp HciParameters.cpp
    LightFieldLoader.hpp LightFieldLoader.cpp
    LightFieldWriter.hpp LightFieldWriter.cpp
    FolderViewDepth.hpp FolderViewDepth.cpp
    SyntheticScene.hpp SyntheticScene.cpp
)
add_library(LightField::Asset ALIAS lf_asset)
target_link_libraries(lf_asset PUBLIC lf_core PRIVATE nlohmann_json::nlohmann_json)
lf_set_warnings(lf_asset)
add_subdirectory(Lfa)
