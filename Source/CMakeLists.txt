# Modules depend only downward: Core <- Asset, Gpu <- Render, Scene <- Tools.
add_subdirectory(Core)
add_subdirectory(Asset)
add_subdirectory(Gpu)
add_subdirectory(Render)
add_subdirectory(Scene)
if(LF_BUILD_TOOLS)
    add_subdirectory(Tools)
endif()
