# A project that cooks one asset at build time with lightfield_cook(), as a game's build would
# (driven by Tests/Cook/CookFunctionTest.cmake).
cmake_minimum_required(VERSION 3.25)
project(CookProject NONE)
include(${LIGHTFIELD_COOK_MODULE})
lightfield_cook(TARGET cooked ALL INPUT ${INPUT} OUTPUT ${CMAKE_BINARY_DIR}/asset.lfa CRF ${CRF})
