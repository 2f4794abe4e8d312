#!/usr/bin/env bash
# test_relocated.sh BUILD_DIR WORK_DIR
# An install is relocatable: install into one prefix, copy it elsewhere, delete the first, and the
# copy still runs the shipped default experiment from a folder outside any source tree, finding
# its plugins and data beside itself (nothing from the build or the source tree it came from).
set -euo pipefail
build=$1 work=$2
rm -rf "$work"
mkdir -p "$work/elsewhere"
cmake --install "$build" --prefix "$work/first" > "$work/install.log"
cp -a "$work/first" "$work/moved"
rm -rf "$work/first"
cd "$work/elsewhere"
gb=$work/moved/bin/graspbench
"$gb" --version | grep -Eq '^graspbench [0-9]+\.[0-9]+\.[0-9]+ \(plugin ABI [0-9]+\)$'
"$gb" plugins | grep -q "cshape"
# A command-line path is looked up like a YAML path: from any folder, in the data roots.
"$gb" validate experiments/default.yaml > "$work/validate.log"
# The words: from the prefix, run share/graspbench/experiments/default.yaml.
(cd "$work/moved" && bin/graspbench run share/graspbench/experiments/default.yaml --trials 1 --jobs 2 \
   --out "$work/elsewhere/out" --quiet > "$work/run.log" 2>&1) || { rc=$?; [ "$rc" = 1 ] || { cat "$work/run.log"; exit "$rc"; }; }
records=$(wc -l < "$work/elsewhere/out/results.jsonl")
[ "$records" = 5 ] || { echo "expected 5 records, got $records"; cat "$work/run.log"; exit 1; }
# Every record was perceived: the scenes, objects and gripper were found in the moved prefix.
! grep -q '"failed_stage":"scene"\|"failed_stage":"sensor"' "$work/elsewhere/out/results.jsonl"
# A relative command-line path resolves in the data roots from any folder.
"$gb" scene render objects/scenes/table_single.yaml --object objects/mug/object.yaml --out "$work/elsewhere/mug.pcd" \
  > "$work/render.log" 2>&1 || { cat "$work/render.log"; exit 1; }
test -s "$work/elsewhere/mug.pcd"
echo "relocated install ran the default experiment from $work/moved"
