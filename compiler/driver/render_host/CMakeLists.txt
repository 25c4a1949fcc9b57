# The renderer behind `aethc render`, a module aethc loads only for that command (why: see
# render_host.h). The runtime is linked whole, so that every one of its functions is there for
# the compiled integrators the module loads.
aether_add_library(aether_render_host
    SOURCES
        sha256.cpp
        subprocess.cpp
        integrator_build.cpp
        integrator_library.cpp
        integrator_parameters.cpp
        interrupt.cpp
        render_host.cpp
    DEPENDS
        "$<LINK_LIBRARY:WHOLE_ARCHIVE,aether_rt>"
        aether_version
        ${CMAKE_DL_LIBS})

add_library(aether_render MODULE render_module.cpp)
target_link_libraries(aether_render PRIVATE aether_render_host aether_warnings)
# aether_render.so, not libaether_render.so: nothing links it by name.
set_target_properties(aether_render PROPERTIES PREFIX "")

aether_add_unit_tests(aether_render_host_tests
    SOURCES
        sha256_test.cpp
        integrator_build_test.cpp
        integrator_parameters_test.cpp
    DEPENDS aether_render_host)
if(TARGET aether_render_host_tests)
    # The test plugins call runtime functions, which they find in the test binary.
    set_target_properties(aether_render_host_tests PROPERTIES ENABLE_EXPORTS ON)
    target_compile_definitions(aether_render_host_tests PRIVATE
        AETHER_BUILD_RUNTIME_HEADERS="${PROJECT_SOURCE_DIR}/runtime"
        AETHER_TEST_PLUGIN_DIR="${PROJECT_SOURCE_DIR}/tests/render_host/plugins"
        AETHER_TEST_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/integrator-cache")
endif()
