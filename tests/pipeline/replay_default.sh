#!/usr/bin/env bash
# replay_default.sh GRASPBENCH SOURCE_DIR
# Runs the shipped default experiment with two workers, then `graspbench replay`s every record
# from the folder alone: each must come out identical to what the run recorded (outcome, slip,
# every number but the timings), exit 0 per record.
set -euo pipefail
gb=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rc=0
"$gb" run "$source/experiments/default.yaml" --jobs 2 --out "$work/default" --quiet > "$work/run.log" 2>&1 || rc=$?
[ "$rc" -le 1 ] || { cat "$work/run.log"; exit 1; }
ids=$(python3 -c "import json,sys; [print(json.loads(l)['id']) for l in open(sys.argv[1]) if l.strip()]" \
      "$work/default/results.jsonl")
count=0
for id in $ids; do
  "$gb" replay "$work/default" --record "$id" > "$work/replay.log" 2>&1 || { echo "record $id:"; cat "$work/replay.log"; exit 1; }
  count=$((count + 1))
done
[ "$count" -eq 15 ] || { echo "expected the default experiment's 15 records, replayed $count"; exit 1; }
echo "all $count records of default.yaml replayed identically"
