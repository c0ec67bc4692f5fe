# Modules depend only downward: Core <- Asset, Codec, Gpu <- Render <- Tools.
add_subdirectory(Core)
add_subdirectory(Asset)
add_subdirectory(Gpu)
add_subdirectory(Codec)
add_subdirectory(Render)
if(LF_BUILD_TOOLS)
    add_subdirectory(Tools)
endif()
