#!/bin/sh
# `cmake --install` of the build, then examples/apps/estimate built against the installed
# package alone (find_package(Aether) and aeth_add_library, the installed aethc and standard
# library) and run: its estimate of pi must be within 1 %. The installed aethc also renders,
# with the renderer and runtime headers installed beside it.
# Usage: find_package.sh CMAKE BUILD_DIR SOURCE_DIR WORK_DIR
set -eu
cmake=$1 build=$2 source=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
"$cmake" --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -x "$work/prefix/bin/aethc"
test -f "$work/prefix/share/aether/stdlib/sampling/hemisphere.aeth"
# The installed aethc looks for the standard library beside itself, not in the source tree.
printf 'import stdlib.nothing;\n' > "$work/missing.aeth"
if "$work/prefix/bin/aethc" check "$work/missing.aeth" 2> "$work/missing.log"; then
    exit 1
fi
grep -q "in: $work/prefix/share/aether)" "$work/missing.log"
XDG_CACHE_HOME="$work/cache" "$work/prefix/bin/aethc" render \
    "$source/examples/integrators/path.aeth" --scene "$source/examples/scenes/cornell-box/scene.xml" \
    --resolution 4x4 --spp 1 -o "$work/cornell.pfm" 2> "$work/render.log"
test -f "$work/cornell.pfm"
test -f "$work/prefix/include/aether/integrator/plugin.h"
"$cmake" -S "$source/examples/apps/estimate" -B "$work/estimate" -G Ninja \
    -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
"$cmake" --build "$work/estimate" > "$work/build.log"
"$work/estimate/estimate"
