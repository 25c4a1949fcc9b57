# Catch2's main, compiled once and linked into every component's test binary
# (see aether_add_unit_tests() in cmake/AetherTargets.cmake).
add_library(aether_catch_main STATIC main.cpp)
target_link_libraries(aether_catch_main PUBLIC Catch2::Catch2)
