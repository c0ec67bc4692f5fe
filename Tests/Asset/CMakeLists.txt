# PkgConfig::STB: the fixtures write real JPEG files with stb_image_write.
lf_add_test(lf_tests_asset
    SOURCES NamingTests.cpp LoaderErrorTests.cpp MetadataTests.cpp SyntheticSceneTests.cpp WriterTests.cpp
            DatasetTests.cpp ViewDepthTests.cpp
    LIBRARIES lf_asset PkgConfig::STB)

lf_add_test(lf_tests_lfa
    SOURCES LfaTests.cpp LfaCorruptionTests.cpp LfaPartialTests.cpp LfaViewDisparityTests.cpp
    LIBRARIES lf_lfa)
