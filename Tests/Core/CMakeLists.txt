lf_add_test(lf_tests_core
    SOURCES ErrorTests.cpp ImageIOTests.cpp PfmTests.cpp MetricsTests.cpp
    LIBRARIES lf_core)
