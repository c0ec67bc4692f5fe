lf_add_test(lf_tests_render
    SOURCES EvaluationTests.cpp CpuRendererTests.cpp GpuRendererTests.cpp FocusVariantGpuTests.cpp FocusVariantCpuTests.cpp
            MapFilterTests.cpp DepthOfFieldTests.cpp
    LIBRARIES lf_render lf_asset)

# A C++/GLSL enum order mismatch fails the build: a unit that swaps two of lf_shared.h's values before the
# checks, outside the normal build; the test builds it and expects the checks' message (the unswapped
# checks compile in every build, in FocusSettings.cpp).
add_library(lf_shader_enum_mismatch OBJECT EXCLUDE_FROM_ALL ShaderEnumMismatch.cpp)
target_link_libraries(lf_shader_enum_mismatch PRIVATE lf_render)
add_test(NAME shader_enum_mismatch_fails_the_build
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target lf_shader_enum_mismatch)
set_tests_properties(shader_enum_mismatch_fails_the_build PROPERTIES
    PASS_REGULAR_EXPRESSION "DispersionMetric::TotalRange is not LF_METRIC_RANGE")
