cmake_minimum_required(VERSION 3.25)

project(Aether
    VERSION 0.1.0
    DESCRIPTION "A sampling language and compiler for Monte Carlo rendering"
    LANGUAGES CXX)

if(PROJECT_SOURCE_DIR STREQUAL PROJECT_BINARY_DIR)
    message(FATAL_ERROR "Build outside the source tree, e.g. `cmake --preset release` (build/release).")
endif()

option(AETHER_BUILD_TESTS "Build the unit tests and register the test suite with CTest" ON)
option(AETHER_BUILD_BENCHMARKS "Build the benchmarks in benchmarks/ (never part of the test suite)" ON)
option(AETHER_WERROR "Treat compiler warnings as errors" OFF)
option(AETHER_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
option(AETHER_PRECOMPILED_HEADERS "Precompile the standard library headers once for all libraries" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

# Options for every target come first: the precompiled headers (AetherTargets) are built with
# them.

# Nothing in Aether reads errno after a math function; without this, every sqrt is a call.
add_compile_options(-fno-math-errno)

if(AETHER_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "AETHER_BUILD_FUZZERS needs clang (libFuzzer): use the `fuzz` preset, "
            "or -DCMAKE_CXX_COMPILER=clang++-19 (Debian packages clang-19, libclang-rt-19-dev).")
    endif()
    # Coverage instrumentation for all of Aether's code, so the fuzzer sees inside the libraries.
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(AetherDependencies)
include(AetherTargets)
include(AetherCompile)

configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/generated/aether/version.h @ONLY)
add_library(aether_version INTERFACE)
target_include_directories(aether_version INTERFACE ${PROJECT_BINARY_DIR}/generated)

if(AETHER_BUILD_TESTS)
    enable_testing()
endif()

add_subdirectory(runtime)
add_subdirectory(compiler)
include(AetherInstall)
add_subdirectory(examples)
if(AETHER_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()
if(AETHER_BUILD_TESTS)
    add_subdirectory(tests)
endif()
if(AETHER_BUILD_FUZZERS)
    add_subdirectory(tests/fuzz)
endif()
