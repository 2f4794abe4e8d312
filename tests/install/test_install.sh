#!/usr/bin/env bash
# test_install.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 source=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
test -x "$prefix/bin/graspbench"
test -f "$prefix/include/graspbench/plugin.hpp"
test -f "$prefix/lib/cmake/graspbench/graspbenchConfig.cmake"
# The example is built from the installed SDK's copy, as a plugin author would.
example=$prefix/share/doc/graspbench/examples/example_centroid
test -f "$example/CMakeLists.txt"
test -f "$prefix/share/doc/graspbench/writing_plugins.md"
cmake -S "$example" -B "$work/example" -DCMAKE_PREFIX_PATH="$prefix" > "$work/configure.log"
cmake --build "$work/example" > "$work/build.log"
plugin=$work/example/plugins/libgraspbench_example_centroid.so
test -f "$plugin"
# The installed CLI finds its own plugins and the example through GRASPBENCH_PLUGIN_PATH.
listing=$(GRASPBENCH_PLUGIN_PATH="$work/example/plugins" "$prefix/bin/graspbench" plugins)
echo "$listing" | grep -q "example_centroid"
echo "$listing" | grep -q "table_segmenter"
"$prefix/bin/graspbench" conformance "$plugin"
echo "out-of-tree plugin built against the install and loaded"
