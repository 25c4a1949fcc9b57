# Built only with -DAETHER_BUILD_FUZZERS=ON and clang (the `fuzz` preset); run by scripts/fuzz.
add_executable(aether_frontend_fuzzer frontend_fuzzer.cpp)
target_link_libraries(aether_frontend_fuzzer PRIVATE aether_frontend aether_sema aether_warnings)
target_link_options(aether_frontend_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
