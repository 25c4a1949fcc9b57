# Every third-party dependency of Aether, found through CMake's package configs.
# Each comes from a Debian 12 package; a missing one stops configuration with the name of
# the package that provides it (scripts/install-deps installs all of them).
#
# `find_package(... REQUIRED)` is avoided on purpose: its failure message names a CMake
# config file, not the package a user has to install.

# A macro, not a function: the variables that find_package sets must reach the caller.
macro(aether_require_package name debian_package)
    find_package(${name} ${ARGN} QUIET)
    if(NOT ${name}_FOUND)
        message(FATAL_ERROR
            "Aether needs ${name}, which was not found.\n"
            "On Debian 12 install it with:  sudo apt-get install ${debian_package}\n"
            "(or run scripts/install-deps, which installs every dependency).")
    endif()
endmacro()

# Some third-party configs print status lines about optional parts of theirs that Aether does
# not use: LLVM's probes for LibEdit, zstd and CURL, and Imath's missing Python binding
# (PyImath, through OpenImageIO). They are not problems of Aether's, so status messages are
# hidden while those configs run; their warnings and errors still show, and `cmake
# --log-level=STATUS` (which takes precedence) brings the rest back.
macro(aether_hide_third_party_status)
    set(aether_saved_log_level "${CMAKE_MESSAGE_LOG_LEVEL}")
    set(CMAKE_MESSAGE_LOG_LEVEL NOTICE)
endmacro()
macro(aether_show_status)
    set(CMAKE_MESSAGE_LOG_LEVEL "${aether_saved_log_level}")
endmacro()

# LLVM: config files live under /usr/lib/llvm-19 on Debian; LLVM_DIR overrides the hint.
# The version must be given as major.minor: `find_package(LLVM 19)` rejects 19.1.
aether_hide_third_party_status()
aether_require_package(LLVM llvm-19-dev 19.1 CONFIG HINTS /usr/lib/llvm-19/lib/cmake/llvm)
aether_show_status()
message(STATUS "Aether: LLVM ${LLVM_VERSION} from ${LLVM_DIR}")

aether_require_package(embree libembree-dev 3.13 CONFIG)
# TBB and zlib before OpenImageIO, whose config looks for them too: a missing one is then
# reported under its own name rather than as a broken OpenImageIO.
aether_require_package(TBB libtbb-dev CONFIG)
aether_require_package(ZLIB zlib1g-dev)
aether_require_package(pugixml libpugixml-dev CONFIG)
# Debian 12's OpenImageIO config aborts configuration when the command-line tools of
# openimageio-tools (iconvert, oiiotool, ...) are absent, because it exports them as targets.
find_program(AETHER_OIIO_ICONVERT iconvert)
if(NOT AETHER_OIIO_ICONVERT AND NOT CMAKE_DISABLE_FIND_PACKAGE_OpenImageIO)
    message(FATAL_ERROR "OpenImageIO's CMake config needs its tools, which were not found.\n"
        "On Debian 12 install them with:  sudo apt-get install openimageio-tools")
endif()
aether_hide_third_party_status()
aether_require_package(OpenImageIO libopenimageio-dev 2.4 CONFIG)
aether_show_status()
# It also lists /usr/include/opencv4 among its include directories, which exists only with
# libopencv-dev (not needed by Aether); CMake rejects a non-existent one, so drop those.
get_target_property(aether_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(aether_oiio_existing_includes "")
foreach(dir IN LISTS aether_oiio_includes)
    if(EXISTS "${dir}")
        list(APPEND aether_oiio_existing_includes "${dir}")
    endif()
endforeach()
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${aether_oiio_existing_includes}")
aether_require_package(CLI11 libcli11-dev 2.1 CONFIG)
# The language server's JSON-RPC messages (compiler/driver/lsp/).
aether_require_package(nlohmann_json nlohmann-json3-dev 3.10 CONFIG)

if(AETHER_BUILD_TESTS)
    aether_require_package(Catch2 catch2 2.13 CONFIG)
    include(Catch)

    # LLVM's test tools (FileCheck, not) sit in LLVM's bin directory, not on PATH.
    find_program(AETHER_FILECHECK FileCheck HINTS ${LLVM_TOOLS_BINARY_DIR} NO_DEFAULT_PATH)
    if(NOT AETHER_FILECHECK)
        message(FATAL_ERROR "FileCheck was not found in ${LLVM_TOOLS_BINARY_DIR}.\n"
            "On Debian 12 install it with:  sudo apt-get install llvm-19-tools")
    endif()

    # lit: the project venv's (scripts/install-deps makes it), else one on PATH.
    find_program(AETHER_LIT lit HINTS ${PROJECT_SOURCE_DIR}/.venv/bin)
    if(NOT AETHER_LIT)
        message(FATAL_ERROR "lit was not found.\n"
            "Run scripts/install-deps (it makes .venv/ with lit), or pass -DAETHER_LIT=/path/to/lit.")
    endif()

    # Python for test tooling: the venv's interpreter, which has the packages of
    # tests/requirements.txt.
    find_program(AETHER_PYTHON NAMES python3 python HINTS ${PROJECT_SOURCE_DIR}/.venv/bin
        NO_DEFAULT_PATH)
    if(NOT AETHER_PYTHON)
        message(FATAL_ERROR "The test tooling's Python (.venv/bin/python3) was not found.\n"
            "Run scripts/install-deps, or pass -DAETHER_PYTHON=/path/to/python3.")
    endif()

    find_program(AETHER_CLANG_FORMAT NAMES clang-format-19 clang-format)
    if(NOT AETHER_CLANG_FORMAT)
        message(FATAL_ERROR "clang-format was not found (the test suite checks formatting).\n"
            "On Debian 12 install it with:  sudo apt-get install clang-format-19")
    endif()
endif()

if(AETHER_BUILD_BENCHMARKS)
    aether_require_package(benchmark libbenchmark-dev 1.7 CONFIG)
endif()
