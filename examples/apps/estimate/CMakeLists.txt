# A program outside Aether's build that uses an installed Aether: find_package gives
# aeth_add_library, which compiles estimate.aeth (and the standard library modules it imports)
# with aethc at build time.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<Aether's install prefix> && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(aether_estimate CXX)

find_package(Aether 0.1 REQUIRED)

aeth_add_library(estimate_strategies SOURCES estimate.aeth)
add_executable(estimate main.cpp)
target_link_libraries(estimate PRIVATE estimate_strategies)
