# Aether's BSDFs against Mitsuba 3.9.1 (scalar_rgb): bsdf-eval evaluates Aether's side,
# compare_mitsuba.py writes the queries, calls Mitsuba and compares. A missing mitsuba module
# fails the test rather than skipping it.
add_executable(bsdf-eval bsdf_eval.cpp)
target_link_libraries(bsdf-eval PRIVATE aether_rt aether_warnings)

add_test(NAME bsdf.mitsuba_eval
    COMMAND ${AETHER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_mitsuba.py
            $<TARGET_FILE:bsdf-eval> ${CMAKE_CURRENT_BINARY_DIR}/mitsuba_eval)
