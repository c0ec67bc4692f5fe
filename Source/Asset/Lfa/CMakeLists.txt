# Lfa: the .lfa asset file (docs/asset-format.md): writer, validating reader, shared block encodings.
# Depends on Core and on Codec's vocabulary header (CodecTypes.hpp / ViewDecoder.hpp's PacketFetcher),
# not on the codec implementation: packets are opaque bytes here.
find_package(ZLIB REQUIRED)
add_library(lf_lfa STATIC
    LfaFormat.hpp
    LfaBytes.hpp
    LfaCompression.hpp LfaCompression.cpp
    LfaSections.hpp LfaHeader.cpp LfaMetadata.cpp LfaIndex.cpp LfaFocusMaps.cpp LfaCodedMaps.cpp LfaLosslessMaps.cpp LfaShard.cpp
    LfaSource.hpp LfaSource.cpp
    LfaReader.hpp LfaReader.cpp
    LfaWriter.hpp LfaWriter.cpp
)
add_library(LightField::Lfa ALIAS lf_lfa)
target_link_libraries(lf_lfa PUBLIC lf_core PRIVATE ZLIB::ZLIB)
lf_set_warnings(lf_lfa)
