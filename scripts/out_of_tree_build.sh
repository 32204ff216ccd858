# Sourced by the out-of-tree tests: installs PBS from BUILD_DIR into "$work/prefix" and builds
# the example at EXAMPLE_DIR against that installed SDK as a separate CMake project in
# "$work/build", each step's output in a log under WORK_DIR.
# usage: source out_of_tree_build.sh BUILD_DIR EXAMPLE_DIR WORK_DIR   (sets build, example, work)
build=$1 example=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
cmake -S "$example" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >"$work/configure.log"
cmake --build "$work/build" >"$work/build.log"
