lf_add_test(lf_tests_display
    SOURCES
        DisplayFixtures.hpp
        QuiltLayoutTests.cpp
        DisplayCameraTests.cpp
        CalibrationTests.cpp
        InterleaveTests.cpp
        AutofocusTests.cpp
        QuiltMakerTests.cpp
    LIBRARIES lf_display lf_asset)
target_compile_definitions(lf_tests_display PRIVATE
    LF_SAMPLE_CALIBRATION="${PROJECT_SOURCE_DIR}/Content/Display/sample_calibration.json")
