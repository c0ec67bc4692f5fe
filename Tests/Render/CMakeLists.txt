lf_add_test(lf_tests_render
    SOURCES EvaluationTests.cpp CpuRendererTests.cpp GpuRendererTests.cpp FocusVariantGpuTests.cpp FocusVariantCpuTests.cpp
            MapFilterTests.cpp DepthOfFieldTests.cpp
    LIBRARIES lf_render lf_asset)
