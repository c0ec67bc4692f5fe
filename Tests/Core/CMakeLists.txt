lf_add_test(lf_tests_core
    SOURCES ImageIOTests.cpp PfmTests.cpp MetricsTests.cpp
    LIBRARIES lf_core)
