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

# aether_add_library(NAME SOURCES... [DEPENDS targets...])
#   A static library for one component folder. Its headers are included as
#   "component/file.h", relative to AETHER_INCLUDE_ROOT (compiler/ or runtime/, set there).
function(aether_add_library name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
    add_library(${name} STATIC ${ARG_SOURCES})
    target_include_directories(${name} PUBLIC ${AETHER_INCLUDE_ROOT})
    target_link_libraries(${name} PUBLIC ${ARG_DEPENDS} PRIVATE aether_warnings)
    set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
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
