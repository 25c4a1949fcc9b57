# Helpers shared by every component's CMakeLists.txt.

# Warnings for Aether's own code (never for third-party headers, which are SYSTEM includes).
add_library(aether_warnings INTERFACE)
target_compile_options(aether_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Woverloaded-virtual -Wimplicit-fallthrough
    $<$<BOOL:${AETHER_WERROR}>:-Werror>
    # GCC 12 and 13 warn falsely about overlapping copies inside std::string's operator+ at
    # -O2/-O3 (GCC bug 105329); the warning finds nothing in Aether's own code.
    $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,14>>:-Wno-restrict>)

# The standard library headers, precompiled once and reused by every library: parsing them in
# each file again was a sixth of the time a fresh build of aethc takes. GCC 12 does not carry
# `#pragma GCC diagnostic` through a precompiled header, so the three warnings that libstdc++'s
# char_traits.h turns off around its own code fire there, inlined into ours: they are turned off
# where the headers are precompiled. The asan and fuzz presets build without
# (AETHER_PRECOMPILED_HEADERS OFF): there those warnings still look at Aether's code, and a
# file that forgets a standard include does not compile.
if(AETHER_PRECOMPILED_HEADERS)
    add_library(aether_precompiled_std OBJECT ${CMAKE_CURRENT_LIST_DIR}/precompiled_std.cpp)
    target_link_libraries(aether_precompiled_std PRIVATE aether_warnings)
    set_target_properties(aether_precompiled_std PROPERTIES POSITION_INDEPENDENT_CODE ON)
    set(AETHER_PRECOMPILED_STD_OPTIONS
        $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds$<SEMICOLON>-Wno-stringop-overflow$<SEMICOLON>-Wno-stringop-overread>)
    target_compile_options(aether_precompiled_std PRIVATE ${AETHER_PRECOMPILED_STD_OPTIONS})
    target_precompile_headers(aether_precompiled_std PRIVATE
        <algorithm> <array> <cmath> <cstdint> <filesystem> <fstream> <functional> <iostream>
        <limits> <map> <memory> <optional> <ostream> <span> <sstream> <stdexcept> <string>
        <string_view> <unordered_map> <utility> <variant> <vector>)
endif()

# aether_add_library(NAME SOURCES... [DEPENDS targets...] [NO_PRECOMPILED_HEADERS])
#   A static library for one component folder. Its headers are included as
#   "component/file.h", relative to AETHER_INCLUDE_ROOT (compiler/ or runtime/, set there).
#   NO_PRECOMPILED_HEADERS: for a library whose definitions differ from everyone's (those the
#   standard headers were precompiled with).
function(aether_add_library name)
    cmake_parse_arguments(ARG "NO_PRECOMPILED_HEADERS" "" "SOURCES;DEPENDS" ${ARGN})
    add_library(${name} STATIC ${ARG_SOURCES})
    target_include_directories(${name} PUBLIC ${AETHER_INCLUDE_ROOT})
    target_link_libraries(${name} PUBLIC ${ARG_DEPENDS} PRIVATE aether_warnings)
    set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    if(AETHER_PRECOMPILED_HEADERS AND NOT ARG_NO_PRECOMPILED_HEADERS)
        target_precompile_headers(${name} REUSE_FROM aether_precompiled_std)
        target_compile_options(${name} PRIVATE ${AETHER_PRECOMPILED_STD_OPTIONS})
    endif()
endfunction()

# aether_add_unit_tests(NAME SOURCES... [DEPENDS targets...])
#   One Catch2 binary per component, from the foo_test.cpp files beside the code they test;
#   every TEST_CASE in it becomes its own CTest test, named "NAME: <test case>".
function(aether_add_unit_tests name)
    if(NOT AETHER_BUILD_TESTS)
        return()
    endif()
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE aether_catch_main aether_warnings ${ARG_DEPENDS})
    catch_discover_tests(${name} TEST_PREFIX "${name}: ")
endfunction()
