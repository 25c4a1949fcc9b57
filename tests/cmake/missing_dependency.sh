#!/usr/bin/env bash
# Configures Aether once per dependency with that dependency hidden from find_package, and
# checks that configuration fails with a message naming the Debian package to install.
# usage: missing_dependency.sh CMAKE SOURCE_DIR SCRATCH_DIR
set -u
cmake=$1 src=$2 scratch=$3

# find_package name -> Debian package
cases=(
    "LLVM llvm-19-dev"
    "embree libembree-dev"
    "OpenImageIO libopenimageio-dev"
    "TBB libtbb-dev"
    "ZLIB zlib1g-dev"
    "pugixml libpugixml-dev"
    "CLI11 libcli11-dev"
    "Catch2 catch2"
    "benchmark libbenchmark-dev"
)

failures=0
for c in "${cases[@]}"; do
    read -r name package <<<"$c"
    rm -rf "$scratch"
    log=$("$cmake" -S "$src" -B "$scratch" -G Ninja "-DCMAKE_DISABLE_FIND_PACKAGE_$name=ON" 2>&1)
    status=$?
    if [ $status -eq 0 ]; then
        echo "FAIL: configuring without $name succeeded"
        failures=$((failures + 1))
    elif ! grep -q "apt-get install $package" <<<"$log"; then
        echo "FAIL: configuring without $name did not name the package $package:"
        echo "$log" | tail -n 15
        failures=$((failures + 1))
    else
        echo "ok: without $name, configuration names $package"
    fi
done
rm -rf "$scratch"
exit $((failures > 0))
