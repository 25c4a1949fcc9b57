# Aether's environment map lookup, cameras, textures and textured BSDFs against Mitsuba 3.9.1
# (scalar_rgb): endpoint-eval evaluates Aether's side, compare_mitsuba.py writes the scenes and
# queries, calls Mitsuba and compares. A missing mitsuba module fails the test rather than
# skipping it.
add_executable(endpoint-eval endpoint_eval.cpp)
target_link_libraries(endpoint-eval PRIVATE aether_rt aether_warnings)

add_test(NAME endpoints.mitsuba
    COMMAND ${AETHER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_mitsuba.py
            $<TARGET_FILE:endpoint-eval> ${CMAKE_CURRENT_BINARY_DIR}/mitsuba_endpoints)
