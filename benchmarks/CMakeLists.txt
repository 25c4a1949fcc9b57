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
