# Fuzzing (LF_BUILD_FUZZERS=ON, clang only): libFuzzer over the .lfa reader and the decoder front end,
# with AddressSanitizer and UndefinedBehaviorSanitizer on the whole build (set in the top CMakeLists).
# The seed corpus is generated at build time by lf_fuzz_seeds. Run: scripts/fuzz.sh.
add_executable(lf_fuzz_lfa LfaFuzzTarget.cpp FuzzInputs.hpp)
target_link_libraries(lf_fuzz_lfa PRIVATE lf_lfa lf_codec)
target_link_options(lf_fuzz_lfa PRIVATE -fsanitize=fuzzer)
lf_set_warnings(lf_fuzz_lfa)

add_executable(lf_fuzz_seeds FuzzSeeds.cpp FuzzInputs.hpp)
target_link_libraries(lf_fuzz_seeds PRIVATE lf_lfa lf_codec)
target_include_directories(lf_fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR}/Tests)
target_link_options(lf_fuzz_seeds PRIVATE -fsanitize=fuzzer-no-link) # the coverage hooks, without main()
lf_set_warnings(lf_fuzz_seeds)

set(LF_FUZZ_SEEDS ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_custom_command(
    OUTPUT ${LF_FUZZ_SEEDS}/real-vp9.lfa
    COMMAND ${CMAKE_COMMAND} -E env LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp
            $<TARGET_FILE:lf_fuzz_seeds> ${LF_FUZZ_SEEDS}
    DEPENDS lf_fuzz_seeds
    COMMENT "Generating the .lfa fuzz seed corpus"
    VERBATIM)
add_custom_target(lf_fuzz_corpus ALL DEPENDS ${LF_FUZZ_SEEDS}/real-vp9.lfa)
