# Image tests: integrators written in the language, rendered by aethc, against Mitsuba 3's
# references (references/, made by make_references.py), against exact values (the furnace) and
# against each other. image_test.py documents the statistics and thresholds. Compiled
# integrators go into a cache inside the build tree.
set(aether_image_test ${AETHER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/image_test.py $<TARGET_FILE:aethc>)
set(aether_integrators ${PROJECT_SOURCE_DIR}/examples/integrators)
set(aether_scenes ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
set(aether_cornell ${PROJECT_SOURCE_DIR}/examples/scenes/cornell-box/scene.xml)

# In a sanitizer build, LeakSanitizer runs without thread-local storage as a root in the
# renders (tests/sanitizers/lsan.supp says why); elsewhere the variable is not read.
set(aether_render_environment
    "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/cache"
    "LSAN_OPTIONS=use_tls=0:suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp")

# aether_image_test(NAME INTEGRATOR SCENE ARGS...): INTEGRATOR names one of examples/integrators/,
# or is the path of another .aeth file.
function(aether_image_test name integrator scene)
    if(NOT IS_ABSOLUTE ${integrator})
        set(integrator ${aether_integrators}/${integrator}.aeth)
    endif()
    add_test(NAME render.${name}
        COMMAND ${aether_image_test} ${integrator} ${scene} ${ARGN})
    set_tests_properties(render.${name} PROPERTIES
        ENVIRONMENT "${aether_render_environment}"
        RESOURCE_LOCK aether_render_cpu)
endfunction()

aether_image_test(cornell-box.path path ${aether_cornell}
    --reference cornell-box --resolution 128x128 --max-depth 8 --spp 512)
# Every contribution through film.record (at the film position its path projects to): the
# same reference.
aether_image_test(cornell-box.path-record path_record ${aether_cornell}
    --reference cornell-box --resolution 128x128 --max-depth 8 --spp 512)
# Embree's fast traversal, which Mitsuba renders with, against the same reference.
aether_image_test(cornell-box.path.fast-traversal path ${aether_cornell}
    --reference cornell-box --resolution 128x128 --max-depth 8 --spp 512 --fast-traversal)
# A bounce written in the language (uniform on the hemisphere), its density derived by the
# compiler: the same reference.
aether_image_test(cornell-box.path-uniform path_uniform ${aether_cornell}
    --reference cornell-box --resolution 128x128 --max-depth 8 --spp 512)
# A vertex strategy with a discrete choice (tests/render/integrators/path_mixture.aeth).
aether_image_test(cornell-box.path-mixture ${CMAKE_CURRENT_SOURCE_DIR}/integrators/path_mixture.aeth
    ${aether_cornell} --reference cornell-box --resolution 128x128 --max-depth 8 --spp 512)
aether_image_test(cornell-box.direct direct ${aether_cornell}
    --reference cornell-box-direct --resolution 128x128)
aether_image_test(veach-mis.path path ${aether_scenes}/veach-mis.xml
    --reference veach-mis --max-depth 4)
aether_image_test(veach-mis.direct direct ${aether_scenes}/veach-mis.xml
    --reference veach-mis-direct)
aether_image_test(envmap.path path ${aether_scenes}/envmap.xml --reference envmap --max-depth 3)
aether_image_test(envmap.path-uniform path_uniform ${aether_scenes}/envmap.xml --reference envmap
    --max-depth 3)
aether_image_test(materials.path path ${aether_scenes}/materials.xml
    --reference materials --max-depth 6)
aether_image_test(rough-glass.path path ${aether_scenes}/rough-glass.xml
    --reference rough-glass --max-depth 8)
# Exact values: radiance 1 at unlimited depth; 1/2 + 1/2 · 1/2 = 0.75 with one bounce.
aether_image_test(furnace.path path ${aether_scenes}/furnace.xml --furnace 1 --max-depth -1
    --spp 256)
# Depths past a path's capacity (64 vertices) render as -1 does, and end.
aether_image_test(furnace.path.depth-64 path ${aether_scenes}/furnace.xml --furnace 1
    --max-depth 64 --spp 256)
aether_image_test(furnace.path.depth-1000 path ${aether_scenes}/furnace.xml --furnace 1
    --max-depth 1000 --spp 256)
aether_image_test(furnace.path-uniform path_uniform ${aether_scenes}/furnace.xml --furnace 1
    --max-depth -1 --spp 256)
# Russian roulette as a choice of a vertex strategy, at unlimited depth.
aether_image_test(furnace.path-mixture ${CMAKE_CURRENT_SOURCE_DIR}/integrators/path_mixture.aeth
    ${aether_scenes}/furnace.xml --furnace 1 --max-depth -1 --spp 256)
aether_image_test(furnace.direct direct ${aether_scenes}/furnace.xml --furnace 0.75 --spp 256)
# The path tracer limited to one bounce and the direct-lighting integrator estimate the same.
aether_image_test(direct-agrees-with-path path ${aether_cornell} --against
    ${aether_integrators}/direct.aeth --resolution 64x64 --max-depth 2 --spp 256)

# README's demo command, as written there (paths relative to the repository root, which a
# directory of the build tree stands in for), writes both images.
add_test(NAME render.readme-demo
    COMMAND sh -c "rm -rf demo && mkdir demo && cd demo && ln -s \"$2\"/examples examples && \"$1\" render examples/integrators/path.aeth --scene examples/scenes/cornell-box/scene.xml --spp 64 -o cornell.png -o cornell.exr && test -s cornell.png && test -s cornell.exr" demo $<TARGET_FILE:aethc> ${PROJECT_SOURCE_DIR}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(render.readme-demo PROPERTIES
    ENVIRONMENT "${aether_render_environment}"
    RESOURCE_LOCK aether_render_cpu)
