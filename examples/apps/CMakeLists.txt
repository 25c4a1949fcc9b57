add_executable(raycast-smoke raycast_smoke.cpp)
target_link_libraries(raycast-smoke PRIVATE aether_rt aether_warnings)
