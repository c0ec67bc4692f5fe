lf_add_test(lf_tests_view_cache
    SOURCES ViewCacheTests.cpp
    LIBRARIES lf_view_cache)
