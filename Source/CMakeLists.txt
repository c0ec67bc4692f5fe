# Modules depend only downward: Core <- Asset, Codec, Gpu <- Render, Scene <- Display, Cook <- Tools;
# CommandLine (Core only) serves the tools and the samples.
add_subdirectory(Core)
add_subdirectory(CommandLine)
add_subdirectory(Asset)
add_subdirectory(Gpu)
add_subdirectory(Codec)
add_subdirectory(Render)
add_subdirectory(Scene)
add_subdirectory(Display)
add_subdirectory(Cook)
if(LF_BUILD_TOOLS)
    add_subdirectory(Tools)
endif()
