lf_add_test(lf_tests_scene
    SOURCES
        SceneFixtures.hpp
        LoaderTests.cpp
        BadInputTests.cpp
        RasteriserTests.cpp
        CaptureTests.cpp
        HostTests.cpp
    LIBRARIES lf_scene lf_scene_host nlohmann_json::nlohmann_json)
target_compile_definitions(lf_tests_scene PRIVATE LF_TEST_DATA="${PROJECT_SOURCE_DIR}/Tests/Data")
