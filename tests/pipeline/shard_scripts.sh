#!/usr/bin/env bash
# shard_scripts.sh GRASPBENCH SOURCE_DIR
# The scripts `graspbench slurm` writes, run by hand as Slurm would run them (each array task
# with its SLURM_ARRAY_TASK_ID, then the merge job), from a folder outside the source tree: the
# merged folder must hold the same records as one local run with the same seed
# (`graspbench diff`), and a task run twice (a requeue) must add nothing. tests/slurm does the
# same through a real Slurm.
set -euo pipefail
gb=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
exp="$source/experiments/default.yaml"
rc=0
"$gb" run "$exp" --jobs 2 --out local --quiet > run.log 2>&1 || rc=$?
[ "$rc" -le 1 ] || { cat run.log; exit 1; }
"$gb" slurm "$exp" --array 3 --cpus-per-task 2 --out sweep > slurm.log
for k in 1 2 3; do
  SLURM_ARRAY_TASK_ID=$k SLURM_CPUS_PER_TASK=2 bash sweep/slurm/array.sbatch > "task$k.log" 2>&1 \
    || { echo "task $k failed:"; cat "task$k.log"; exit 1; }
done
# A requeued task resumes its shard: nothing is run twice.
SLURM_ARRAY_TASK_ID=2 SLURM_CPUS_PER_TASK=2 bash sweep/slurm/array.sbatch > requeue.log 2>&1
grep -q "wrote 0 records" requeue.log || { echo "the requeued task ran records again:"; cat requeue.log; exit 1; }
bash sweep/slurm/merge.sbatch > merge.log 2>&1 || { echo "merge job failed:"; cat merge.log; exit 1; }
grep -q "merged 3 folder(s): 15 of 15 records" merge.log || { cat merge.log; exit 1; }
[ -s sweep/report.html ] || { echo "the merge job wrote no report"; exit 1; }
"$gb" diff local sweep
echo "3 shards of default.yaml through the generated scripts equal the local run"
