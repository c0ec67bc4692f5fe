# A project that cooks one asset at build time with lightfield_cook(), as a game's build would (driven by
# Tests/Cook/CookFunctionTest.cmake and CookShardsFunctionTest.cmake): whole, or in SHARDS build steps and a
# merge when SHARDS is set.
cmake_minimum_required(VERSION 3.25)
project(CookProject NONE)
include(${LIGHTFIELD_COOK_MODULE})
# CRF empty: the default --quality auto.
set(quality "")
if(CRF)
    set(quality CRF ${CRF})
endif()
if(SHARDS)
    lightfield_cook(TARGET cooked ALL INPUT ${INPUT} OUTPUT ${CMAKE_BINARY_DIR}/asset.lfa ${quality} SHARDS ${SHARDS})
else()
    lightfield_cook(TARGET cooked ALL INPUT ${INPUT} OUTPUT ${CMAKE_BINARY_DIR}/asset.lfa ${quality})
endif()
