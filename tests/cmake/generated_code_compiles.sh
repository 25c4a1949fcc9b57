#!/bin/sh
# The C++ that aethc generates for the whole standard library and the statistical tests'
# modules (choices), in both precisions, and for the example integrators (their plugins)
# compiles warning-free (-Wall -Wextra -Werror) with each given compiler.
# Usage: generated_code_compiles.sh AETHC SOURCE_DIR WORK_DIR CXX...
set -eu
aethc=$1 source=$2 work=$3
shift 3
rm -rf "$work" && mkdir -p "$work"
for precision in f32 f64; do
    "$aethc" compile $(find "$source/stdlib" "$source/tests/stats" -name '*.aeth' | sort) \
        -o "$work/$precision" --precision "$precision"
    for cxx in "$@"; do
        for file in "$work/$precision"/*.cpp; do
            "$cxx" -std=c++20 -Wall -Wextra -Wpedantic -Wshadow -Werror -O1 -I "$source/runtime" \
                -c "$file" -o "$file.$(basename "$cxx").o"
        done
    done
done
for integrator in "$source"/examples/integrators/*.aeth; do
    "$aethc" compile "$integrator" -o "$work/integrators"
done
for cxx in "$@"; do
    for file in "$work/integrators"/*.integrator.cpp; do
        "$cxx" -std=c++20 -Wall -Wextra -Wpedantic -Wshadow -Werror -O1 -I "$source/runtime" \
            -c "$file" -o "$file.$(basename "$cxx").o"
    done
done
echo "generated code compiles with: $*"
