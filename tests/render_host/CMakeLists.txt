# The renderer's side of `aethc render`, tested with a hand-written integrator plugin
# (plugins/constant.cpp) through the renderer module aethc loads: images, errors, the cache,
# SIGINT. Compiled integrators go into a cache inside the build tree, not the user's home.
add_executable(render-plugin render_plugin.cpp)
target_link_libraries(render-plugin PRIVATE aether_driver aether_warnings)
add_dependencies(render-plugin aether_render)

set(aether_render_host_env "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/cache")
add_test(NAME render_host.plugin_renders
    COMMAND ${AETHER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/render_test.py
            $<TARGET_FILE:render-plugin> ${CMAKE_CURRENT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/render)
add_test(NAME render_host.plugin_interrupted
    COMMAND ${AETHER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.py
            ${CMAKE_CURRENT_BINARY_DIR}/interrupted --ready-marker "constant: first sample" --
            $<TARGET_FILE:render-plugin> ${CMAKE_CURRENT_SOURCE_DIR}/plugins/constant.cpp
            --scene ${CMAKE_CURRENT_SOURCE_DIR}/scenes/slow.xml)
# plugin_renders checks that nothing in its cache changes when nothing needs compiling: a cache of
# its own, which no test running beside it writes to.
set_tests_properties(render_host.plugin_renders
    PROPERTIES ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/cache-renders")
set_tests_properties(render_host.plugin_interrupted
    PROPERTIES ENVIRONMENT "${aether_render_host_env}")

# The same through aethc with the language's path tracer: SIGINT stops it within a second. Few
# samples per pixel and many pixels, so that however loaded the machine, the pixels finished
# before the signal are more than a handful (the render loop takes a pixel's samples in turn).
add_test(NAME render_host.aethc_interrupted
    COMMAND ${AETHER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.py
            ${CMAKE_CURRENT_BINARY_DIR}/aethc-interrupted --ready-after 1.5 --warm-up
            --long "--resolution 256x256 --spp 2000" --
            $<TARGET_FILE:aethc> render ${PROJECT_SOURCE_DIR}/examples/integrators/path.aeth
            --scene ${PROJECT_SOURCE_DIR}/examples/scenes/cornell-box/scene.xml)
set_tests_properties(render_host.aethc_interrupted PROPERTIES ENVIRONMENT "${aether_render_host_env}")

# An integrator loop that never ends (for most pixels, once max_depth says so) stops on SIGINT
# all the same, within a second: the pixels before it are rendered, none after.
add_test(NAME render_host.aethc_interrupted_endless_loop
    COMMAND ${AETHER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.py
            ${CMAKE_CURRENT_BINARY_DIR}/aethc-endless --ready-after 1.5 --warm-up
            --long "--resolution 64x64 --spp 4 --max-depth 1000" --
            $<TARGET_FILE:aethc> render ${CMAKE_CURRENT_SOURCE_DIR}/integrators/endless.aeth
            --scene ${PROJECT_SOURCE_DIR}/examples/scenes/cornell-box/scene.xml)
set_tests_properties(render_host.aethc_interrupted_endless_loop PROPERTIES
    ENVIRONMENT "${aether_render_host_env}")
