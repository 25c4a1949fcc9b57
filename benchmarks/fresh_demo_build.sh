#!/usr/bin/env bash
# usage: benchmarks/fresh_demo_build.sh [COMMIT]
# What scripts/demo builds, from nothing: clones this repository at COMMIT (default HEAD) into a
# temporary directory, configures the release preset there and builds aethc, its renderer
# module and the runtime, then removes the clone. Dependencies must be installed. Run it for two
# commits in turn (A B A B ...) to compare their first builds on a noisy machine.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
commit=${1:-HEAD}
clone=$(mktemp -d)
trap 'rm -rf "$clone"' EXIT
git clone -q "$root" "$clone"
git -C "$clone" checkout -q "$commit"
"$clone/scripts/build" release --demo >/dev/null
