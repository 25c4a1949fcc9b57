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
