lf_add_test(lf_tests_node
    SOURCES NodeFixtures.hpp NodeConsistencyTests.cpp NodeGeometryTests.cpp
    LIBRARIES lf_runner lf_asset)
