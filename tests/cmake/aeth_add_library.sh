#!/bin/sh
# aeth_add_library in a project of its own: it builds, a second build does nothing, and editing
# a module that another one imports regenerates and rebuilds the importer.
# Usage: aeth_add_library.sh CMAKE AETHC SOURCE_DIR WORK_DIR
set -eu
cmake=$1 aethc=$2 source=$3 work=$4
rm -rf "$work" && mkdir -p "$work/project/lib"
cd "$work/project"
cat > CMakeLists.txt <<CMAKE
cmake_minimum_required(VERSION 3.25)
project(uses_aether CXX)
add_executable(aethc IMPORTED)
set_target_properties(aethc PROPERTIES IMPORTED_LOCATION "$aethc")
add_library(aether_kernel INTERFACE)
target_include_directories(aether_kernel INTERFACE "$source/runtime")
include("$source/cmake/AetherCompile.cmake")
aeth_add_library(warps SOURCES user.aeth INCLUDE_DIRS .)
add_executable(main main.cpp)
target_link_libraries(main PRIVATE warps)
CMAKE
printf 'strategy scaled() -> float {\n    return 2 * uniform();\n}\n' > lib/base.aeth
printf 'import lib.base;\n\nstrategy twice() -> float {\n    return scaled();\n}\n' > user.aeth
cat > main.cpp <<'CPP'
#include "user.h"
#include <cstdio>
int main() {
    const auto s = aeth::user::SampleTwice(0.25f);
    std::printf("x=%g pdf=%g\n", double(s.x), double(s.pdf));
}
CPP
"$cmake" -S . -B build -G Ninja > /dev/null
"$cmake" --build build > build1.log
./build/main | grep -x 'x=0.5 pdf=0.5'
"$cmake" --build build > build2.log
grep -q 'no work to do' build2.log
printf 'strategy scaled() -> float {\n    return 4 * uniform();\n}\n' > lib/base.aeth
"$cmake" --build build > build3.log
grep -q 'aethc compile user.aeth' build3.log
./build/main | grep -x 'x=1 pdf=0.25'
echo "aeth_add_library: built, no-op rebuild, import edit rebuilt the importer"
