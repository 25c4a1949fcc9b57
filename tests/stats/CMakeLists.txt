# The statistical harness for sampling strategies (a library of checks over callables) and its
# tests; every TEST_CASE is its own CTest test, named "stats: <test case>".
if(NOT AETHER_BUILD_TESTS)
    return()
endif()

add_library(aether_stats STATIC
    chi_square.cpp
    closed_form.cpp
    direction_checks.cpp
    dump.cpp
    incomplete_gamma.cpp
    planar_checks.cpp
    quadrature.cpp
    sphere_grid.cpp)
target_include_directories(aether_stats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aether_stats PRIVATE aether_warnings)

add_executable(stats-tests
    direction_test.cpp
    float_test.cpp
    harness_test.cpp
    microfacet_test.cpp
    negative_test.cpp
    planar_test.cpp)
target_link_libraries(stats-tests PRIVATE aether_stats aether_catch_main aether_warnings)
catch_discover_tests(stats-tests TEST_PREFIX "stats: ")

# The standard library compiled by aethc, in both precisions, through the same checks.
set(aether_stats_stdlib
    ${PROJECT_SOURCE_DIR}/stdlib/bsdf/blinn_phong.aeth
    ${PROJECT_SOURCE_DIR}/stdlib/bsdf/microfacet.aeth
    ${PROJECT_SOURCE_DIR}/stdlib/bsdf/phong.aeth
    ${PROJECT_SOURCE_DIR}/stdlib/sampling/camera.aeth
    ${PROJECT_SOURCE_DIR}/stdlib/sampling/disk.aeth
    ${PROJECT_SOURCE_DIR}/stdlib/sampling/hemisphere.aeth
    ${PROJECT_SOURCE_DIR}/stdlib/sampling/sphere.aeth
    ${PROJECT_SOURCE_DIR}/stdlib/sampling/sphere_light.aeth
    ${PROJECT_SOURCE_DIR}/stdlib/sampling/triangle.aeth)
foreach(precision f32 f64)
    aeth_add_library(aether_stats_stdlib_${precision} SOURCES ${aether_stats_stdlib}
        PRECISION ${precision} NAMESPACE aeth::generated)
    # Generated code must compile warning-free under the project's warnings.
    target_link_libraries(aether_stats_stdlib_${precision} PRIVATE aether_warnings)
    add_executable(stats-generated-${precision} generated_bsdf_test.cpp generated_test.cpp)
    target_link_libraries(stats-generated-${precision} PRIVATE aether_stats aether_catch_main
        aether_warnings aether_stats_stdlib_${precision})
    catch_discover_tests(stats-generated-${precision} TEST_PREFIX "stats ${precision}: ")
endforeach()

# aether_stats_generated(NAME TEST SOURCES...): the .aeth SOURCES generated in both precisions
# (namespace aeth::generated) and the checks of TEST against each, as stats-NAME-<precision>.
function(aether_stats_generated name test)
    foreach(precision f32 f64)
        aeth_add_library(aether_stats_${name}_${precision} SOURCES ${ARGN}
            PRECISION ${precision} NAMESPACE aeth::generated)
        target_link_libraries(aether_stats_${name}_${precision} PRIVATE aether_warnings)
        add_executable(stats-${name}-${precision} ${test})
        target_link_libraries(stats-${name}-${precision} PRIVATE aether_stats aether_catch_main
            aether_warnings aether_stats_${name}_${precision})
        catch_discover_tests(stats-${name}-${precision} TEST_PREFIX "stats ${precision}: ")
    endforeach()
endfunction()

# Strategies with discrete choices.
aether_stats_generated(choice generated_choice_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/choice.aeth)
# The environment-map strategy and a strategy through a 1D table, through the runtime's tables.
aether_stats_generated(table generated_table_test.cpp
    ${PROJECT_SOURCE_DIR}/stdlib/sampling/environment.aeth ${CMAKE_CURRENT_SOURCE_DIR}/tables.aeth)
# A vertex strategy written in the language (examples/integrators/path_uniform.aeth), with its
# ray cast's record held fixed.
aether_stats_generated(vertex generated_vertex_test.cpp
    ${PROJECT_SOURCE_DIR}/examples/integrators/path_uniform.aeth)
