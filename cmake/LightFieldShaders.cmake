# Build-time shaders: GLSL compute shaders -> SPIR-V (glslangValidator) -> C++ arrays in a static library.
#
#   lf_add_shader_library(TARGET name SOURCES a.comp b.comp INCLUDE_DIRS dir...
#                         VARIANTS a_fast=a.comp:FAST a_both=a.comp:FAST+WIDE ...)
#
# A variant compiles a source once more with the given macros defined (glslangValidator -D), under a stem
# of its own: for code a pipeline must not contain at all when unused (drivers such as lavapipe compile the
# branches a false specialisation constant removes, and inlined into every call site they cost many times
# the live code's compile time).
#
# Each shader is compiled by its own custom command with a depfile, so editing an included header recompiles
# exactly the shaders that include it. The SPIR-V is embedded by cmake/EmbedSpirv.cmake (CMake script mode,
# no Python) and looked up by file stem through the generated header <name>/Shaders.hpp:
#
#   #include "lf_shaders/Shaders.hpp"
#   std::span<const std::uint32_t> words = lf::shaders::lf_shaders::spirv("focus_scan");
#
# The include dirs are also PUBLIC include dirs of the library: they hold the headers shared by GLSL and C++.
# With no SOURCES the library still builds (an empty table), so dependants can link it before shaders exist.

set(LF_EMBED_SPIRV_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/EmbedSpirv.cmake)

function(lf_add_shader_library)
    cmake_parse_arguments(ARG "" "TARGET" "SOURCES;INCLUDE_DIRS;VARIANTS" ${ARGN})
    if(NOT ARG_TARGET)
        message(FATAL_ERROR "lf_add_shader_library: TARGET is required")
    endif()
    if(NOT Vulkan_GLSLANG_VALIDATOR_EXECUTABLE)
        message(FATAL_ERROR "lf_add_shader_library(${ARG_TARGET}): glslangValidator not found "
                            "(find_package(Vulkan COMPONENTS glslangValidator); Debian: glslang-tools)")
    endif()

    set(name ${ARG_TARGET})
    string(MAKE_C_IDENTIFIER "${name}" namespace)
    set(outDir ${CMAKE_CURRENT_BINARY_DIR}/${name})
    set(spvDir ${outDir}/spv)
    file(MAKE_DIRECTORY ${spvDir})

    set(includeFlags "")
    set(includeDirs "")
    foreach(dir IN LISTS ARG_INCLUDE_DIRS)
        get_filename_component(dir "${dir}" ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
        list(APPEND includeFlags "-I${dir}")
        list(APPEND includeDirs "${dir}")
    endforeach()

    # Each entry is stem|source|defines (defines separated by '+'). Sorted so the generated file is stable.
    set(shaders "")
    foreach(source IN LISTS ARG_SOURCES)
        get_filename_component(source "${source}" ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
        get_filename_component(stem "${source}" NAME_WE)
        list(APPEND shaders "${stem}|${source}|")
    endforeach()
    foreach(variant IN LISTS ARG_VARIANTS)
        if(NOT variant MATCHES "^([A-Za-z0-9_]+)=([^:]+):([A-Za-z0-9_+]+)$")
            message(FATAL_ERROR "lf_add_shader_library(${name}): variant '${variant}' is not stem=source:MACRO[+MACRO]")
        endif()
        set(stem "${CMAKE_MATCH_1}")
        set(defines "${CMAKE_MATCH_3}")
        get_filename_component(source "${CMAKE_MATCH_2}" ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
        list(APPEND shaders "${stem}|${source}|${defines}")
    endforeach()
    list(SORT shaders)

    set(includes "")
    set(arrays "")
    set(entries "")
    set(seen "")
    foreach(shader IN LISTS shaders)
        string(REPLACE "|" ";" fields "${shader}")
        list(GET fields 0 stem)
        list(GET fields 1 source)
        list(LENGTH fields fieldCount)
        set(defineFlags "")
        if(fieldCount GREATER 2)
            list(GET fields 2 defines)
            string(REPLACE "+" ";" defines "${defines}")
            foreach(define IN LISTS defines)
                list(APPEND defineFlags "-D${define}")
            endforeach()
        endif()
        if(stem IN_LIST seen)
            message(FATAL_ERROR "lf_add_shader_library(${name}): two shaders named '${stem}'")
        endif()
        list(APPEND seen "${stem}")
        string(MAKE_C_IDENTIFIER "${stem}" ident)
        set(spv ${spvDir}/${stem}.spv)
        set(inc ${spvDir}/${stem}.spv.inc)
        add_custom_command(
            OUTPUT ${spv}
            COMMAND ${Vulkan_GLSLANG_VALIDATOR_EXECUTABLE} --quiet --target-env vulkan1.1 ${includeFlags}
                    ${defineFlags} --depfile ${spv}.d -o ${spv} ${source}
            DEPENDS ${source}
            DEPFILE ${spv}.d
            COMMENT "GLSL -> SPIR-V ${stem}"
            VERBATIM)
        add_custom_command(
            OUTPUT ${inc}
            COMMAND ${CMAKE_COMMAND} -DINPUT=${spv} -DOUTPUT=${inc} -P ${LF_EMBED_SPIRV_SCRIPT}
            DEPENDS ${spv} ${LF_EMBED_SPIRV_SCRIPT}
            COMMENT "Embedding SPIR-V ${stem}"
            VERBATIM)
        list(APPEND includes ${inc})
        string(APPEND arrays "alignas(4) constexpr std::uint32_t k_${ident}[] = {\n#include \"spv/${stem}.spv.inc\"\n};\n")
        string(APPEND entries "    Entry{\"${stem}\", k_${ident}},\n")
    endforeach()
    list(LENGTH shaders count)

    set(header ${outDir}/Shaders.hpp)
    file(CONFIGURE OUTPUT ${header} @ONLY CONTENT [=[
#pragma once
// Generated by lf_add_shader_library(@name@): SPIR-V of every compute shader of the library, by file stem.
#include <cstdint>
#include <span>
#include <string_view>

namespace lf::shaders::@namespace@ {

// The SPIR-V words of "<name>.comp". Throws lf::Error("unknown shader '<name>' ...") for a missing name.
std::span<const std::uint32_t> spirv(std::string_view name);
// Whether the library holds a shader of that name.
bool contains(std::string_view name);
// Every shader name, sorted.
std::span<const std::string_view> names();

} // namespace lf::shaders::@namespace@
]=])

    set(table ${outDir}/Shaders.cpp)
    file(CONFIGURE OUTPUT ${table} @ONLY CONTENT [=[
// Generated by lf_add_shader_library(@name@). Do not edit.
#include "@name@/Shaders.hpp"

#include "Core/Error.hpp"

#include <algorithm>
#include <array>
#include <string>

namespace lf::shaders::@namespace@ {
namespace {

@arrays@
struct Entry {
    std::string_view name;
    std::span<const std::uint32_t> words;
};

constexpr std::array<Entry, @count@> kEntries{{
@entries@}};

constexpr auto kNames = [] {
    std::array<std::string_view, @count@> result{};
    for (std::size_t i = 0; i < kEntries.size(); ++i)
        result[i] = kEntries[i].name;
    return result;
}();

const Entry* find(std::string_view name) {
    for (const Entry& entry : kEntries)
        if (entry.name == name)
            return &entry;
    return nullptr;
}

} // namespace

std::span<const std::uint32_t> spirv(std::string_view name) {
    if (const Entry* entry = find(name))
        return entry->words;
    std::string known;
    for (std::string_view n : kNames)
        known += (known.empty() ? "" : ", ") + std::string(n);
    throw Error(Errc::InvalidArgument, "unknown shader '" + std::string(name) + "' in shader library @name@ (has: " +
                (known.empty() ? std::string("none") : known) + ")");
}

bool contains(std::string_view name) { return find(name) != nullptr; }

std::span<const std::string_view> names() { return kNames; }

} // namespace lf::shaders::@namespace@
]=])

    add_library(${name} STATIC ${header} ${table} ${includes})
    set_source_files_properties(${table} PROPERTIES OBJECT_DEPENDS "${includes}")
    target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>)
    foreach(dir IN LISTS includeDirs)
        target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${dir}>)
    endforeach()
    target_link_libraries(${name} PUBLIC lf_core)
    target_compile_features(${name} PUBLIC cxx_std_20)
    if(COMMAND lf_set_warnings)
        lf_set_warnings(${name})
    endif()
endfunction()
