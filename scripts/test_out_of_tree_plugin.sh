#!/usr/bin/env bash
# Installs PBS into a scratch prefix, builds the tutorial base map against the installed SDK as a
# separate CMake project, and checks that the installed pbs (not rebuilt) loads it.
# usage: test_out_of_tree_plugin.sh BUILD_DIR EXAMPLE_DIR WORK_DIR
set -euo pipefail
build=$1 example=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
cmake -S "$example" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >"$work/configure.log"
cmake --build "$work/build" >"$work/build.log"
before=$(stat -c %Y "$work/prefix/bin/pbs")
PBS_PLUGIN_PATH="$work/build/plugins" "$work/prefix/bin/pbs" plugins --json >"$work/plugins.json"
grep -q '"name": "ring_map"' "$work/plugins.json" || { echo "ring_map not listed by the installed pbs"; exit 1; }
grep -q '"value": 2.5' "$work/plugins.json" || { echo "manifest override radius_m=2.5 not applied"; exit 1; }
grep -q '"name": "forward_field"' "$work/plugins.json" || { echo "installed built-ins not found"; exit 1; }
[ "$(stat -c %Y "$work/prefix/bin/pbs")" = "$before" ] || { echo "pbs was rebuilt"; exit 1; }
echo "out-of-tree ring_map built against the installed SDK and loaded by the installed pbs"
