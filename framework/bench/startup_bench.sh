#!/bin/sh
# framework/bench/startup_bench.sh [BUILD_DIR] [BASELINE_BUILD_DIR] [REPS]
# Process wall time of /bin/true (creating a process at all), of `graspbench --help` (start-up
# alone) and of `graspbench grasp` on a 10 000-point object cloud (start-up + PCD read + plugin
# load + C-shape `first`): median and minimum of REPS runs each (default 21). With a baseline
# build (say, one of main before a change) both builds run in one session, interleaved run by
# run, so their ratio is measured under one load.
# The cloud is generated, not rendered: the camera-facing half of a can-sized cylinder (radius
# 0.03 m, height 0.16 m, axis along the camera's y, 0.60 m in front of it), 100 rings of 100
# points, camera frame, binary PCD; the C-shape finds a grasp on it.
# A build is a folder with bin/graspbench and lib/; its own plugins/ are used.
set -eu
src=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$src/build}" && pwd)
baseline=${2:-}
[ -n "$baseline" ] && baseline=$(cd "$baseline" && pwd)
reps=${3:-21}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT INT TERM
cloud=$work/cloud10k.pcd

python3 - "$cloud" <<'PY'
import math, struct, sys
n, rows = 10000, 100
cols = n // rows
pts = []
for r in range(rows):            # rings from y = -0.08 m to +0.08 m
    y = -0.08 + 0.16 * r / (rows - 1)
    for c in range(cols):        # the half facing the camera, less the grazing 6 degrees each side
        a = 0.1 + (math.pi - 0.2) * c / (cols - 1)
        pts.append((0.03 * math.cos(a), y, 0.60 - 0.03 * math.sin(a)))
with open(sys.argv[1], 'wb') as f:
    f.write(('# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n'
             'TYPE F F F\nCOUNT 1 1 1\nWIDTH %d\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\n'
             'DATA binary\n' % (n, n)).encode())
    for p in pts:
        f.write(struct.pack('<fff', *p))
PY

# run BUILD ARGS...: one run of BUILD's graspbench with its own libraries and plugins.
run() {
  b=$1
  shift
  env -u GRASPBENCH_PLUGIN_PATH LD_LIBRARY_PATH="$b/lib" "$b/bin/graspbench" "$@"
}
# sample FILE COMMAND...: one timed run in microseconds, appended to FILE.
sample() {
  out=$1
  shift
  t0=$(date +%s%N)
  "$@" > /dev/null 2>&1 || { echo "failed: $*" >&2; exit 1; }
  t1=$(date +%s%N)
  echo $(( (t1 - t0) / 1000 )) >> "$out"
}
summary() {  # median and min of a file of microseconds, in ms
  sort -n "$1" | awk '{a[NR] = $1} END {printf "median %6.1f ms, min %6.1f ms (%d runs)", a[int((NR + 1) / 2)] / 1000, a[1] / 1000, NR}'
}
median() { sort -n "$1" | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }

run "$build" grasp --cloud "$cloud" > "$work/check.txt" 2>&1 || { cat "$work/check.txt"; exit 1; }
echo "load before: $(uptime | sed 's/.*load average: //')"
for i in $(seq "$reps"); do
  sample "$work/true" /bin/true
  for b in "$build" $baseline; do
    tag=$( [ "$b" = "$build" ] && echo build || echo baseline )
    sample "$work/help.$tag" run "$b" --help
    sample "$work/grasp.$tag" run "$b" grasp --cloud "$cloud"
  done
done
echo "load after:  $(uptime | sed 's/.*load average: //')"
echo "/bin/true (process creation)              $(summary "$work/true")"
for case in help grasp; do
  label=$( [ "$case" = help ] && echo "graspbench --help (start-up alone)" || echo "graspbench grasp, 10k-point PCD   " )
  echo "$label  build:    $(summary "$work/$case.build")"
  [ -n "$baseline" ] || continue
  echo "$label  baseline: $(summary "$work/$case.baseline")"
  echo "$label  baseline / build: $(awk -v a="$(median "$work/$case.baseline")" -v b="$(median "$work/$case.build")" \
    'BEGIN {printf "%.2f x", a / b}')"
done
