# aether_add_benchmark(NAME SOURCES... [DEPENDS targets...]): a Google Benchmark binary.
# Benchmarks are run by hand (see README.md here), never by the test suite.
function(aether_add_benchmark name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE benchmark::benchmark_main aether_warnings ${ARG_DEPENDS})
endfunction()

aether_add_benchmark(bench_raycast SOURCES raycast_bench.cpp DEPENDS aether_rt)
aether_add_benchmark(bench_check SOURCES check_bench.cpp DEPENDS aether_sema)
aether_add_benchmark(bench_embree_throughput SOURCES embree_throughput_bench.cpp DEPENDS aether_rt)
target_compile_definitions(bench_embree_throughput PRIVATE
    AETHER_EXAMPLE_SCENES_DIR="${PROJECT_SOURCE_DIR}/examples/scenes")
aether_add_benchmark(bench_symbolic SOURCES symbolic_bench.cpp DEPENDS aether_symbolic_catalog)

# Generated strategies against the same closed forms written by hand.
aeth_add_library(aether_bench_stdlib PRECISION f32 NAMESPACE aeth::generated
    SOURCES
        ${PROJECT_SOURCE_DIR}/stdlib/sampling/environment.aeth
        ${PROJECT_SOURCE_DIR}/stdlib/sampling/hemisphere.aeth
        ${PROJECT_SOURCE_DIR}/stdlib/sampling/triangle.aeth
        ${PROJECT_SOURCE_DIR}/stdlib/bsdf/microfacet.aeth)
aether_add_benchmark(bench_sampling SOURCES sampling_bench.cpp hand_written_sampling.cpp
    DEPENDS aether_bench_stdlib)

# Whole renders: the path tracer aethc generates from examples/integrators/path.aeth (its
# plugin source, compiled in) against the same estimator written by hand. Both integrator
# translation units get -O2, the level `aethc render` compiles plugins with; the runtime they
# call is the release build's either way.
set(path_tracer_dir "${CMAKE_CURRENT_BINARY_DIR}/path_tracer.aeth")
add_custom_command(
    OUTPUT "${path_tracer_dir}/path.integrator.cpp"
    BYPRODUCTS "${path_tracer_dir}/path.h" "${path_tracer_dir}/path.cpp"
    COMMAND aethc compile "${PROJECT_SOURCE_DIR}/examples/integrators/path.aeth"
            -o "${path_tracer_dir}" --depfile "${path_tracer_dir}/path.d"
    DEPENDS "${PROJECT_SOURCE_DIR}/examples/integrators/path.aeth" aethc
    DEPFILE "${path_tracer_dir}/path.d"
    COMMENT "aethc compile examples/integrators/path.aeth"
    VERBATIM)
add_executable(bench_path_tracer path_tracer_bench.cpp hand_written_path.cpp
    "${path_tracer_dir}/path.integrator.cpp")
target_link_libraries(bench_path_tracer PRIVATE aether_rt aether_warnings)
target_compile_definitions(bench_path_tracer PRIVATE
    AETHER_EXAMPLE_SCENES_DIR="${PROJECT_SOURCE_DIR}/examples/scenes")
set_source_files_properties(hand_written_path.cpp "${path_tracer_dir}/path.integrator.cpp"
    PROPERTIES COMPILE_OPTIONS -O2)
