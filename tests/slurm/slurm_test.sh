#!/usr/bin/env bash
# The sharded sweep through a real Slurm (issue 16): a private one-node cluster (cluster.sh) runs
# `graspbench slurm EXP --array 4 --submit`, and the merged folder must hold the same records as a
# local run of EXP with the same seed (`graspbench diff`). No mock scheduler: munged, slurmctld
# and slurmd of Debian's slurm-wlm and munge, started here and stopped whatever happens.
#   slurm_test.sh GRASPBENCH_BIN SOURCE_DIR
# Exit 0 pass, 1 fail, 77 skipped (not root, and the packages missing or no way to run a cluster).
# Prints the wall times, records/s and the scheduler's overhead per task (see README.md).
set -euo pipefail

readonly SKIP=77 TASKS=4 EXPERIMENT=experiments/default.yaml
# Measurements only: GRASPBENCH_SLURM_TRIALS=12 runs 12 trials per scene (60 records) both ways.
trials=()
[ -n "${GRASPBENCH_SLURM_TRIALS:-}" ] && trials=(--trials "$GRASPBENCH_SLURM_TRIALS")
# Every wait is bounded well inside CTest's TIMEOUT (tests/slurm/CMakeLists.txt): CTest ends a
# test with SIGKILL, which no trap sees, and the daemons would outlive it.
readonly LOCAL_TIMEOUT_S=120 ARRAY_TIMEOUT_S=180

[ $# -eq 2 ] || { echo "usage: slurm_test.sh GRASPBENCH_BIN SOURCE_DIR" >&2; exit 2; }
gb=$(realpath "$1")
src=$(realpath "$2")
here=$(cd "$(dirname "$0")" && pwd)
export PATH=$PATH:/usr/sbin:/sbin

skip() { echo "slurm test SKIPPED: $*"; exit $SKIP; }
fail() { echo "slurm test FAILED: $*" >&2; exit 1; }
now() { date +%s.%N; }
seconds() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }

install_packages() {
  local missing=() pkg
  for pkg in slurm-wlm munge; do
    dpkg-query -W -f='${Status}' "$pkg" 2> /dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  [ ${#missing[@]} -eq 0 ] && return
  [ "$(id -u)" -eq 0 ] || skip "${missing[*]} not installed, and installing needs root (./setup.sh deps)"
  echo "slurm test: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

install_packages
[ "$(id -u)" -eq 0 ] || skip "a private slurmd and munged need root (SlurmUser=root)"

# Nothing of an enclosing Slurm job or the caller's sbatch defaults may reach our sbatch.
for var in $(compgen -e); do
  case $var in SLURM_* | SBATCH_* | SALLOC_* | SRUN_*) unset "$var" ;; esac
done

# /tmp, not TMPDIR: the munge socket's path must fit a unix socket address.
work=$(mktemp -d /tmp/graspbench-slurm.XXXXXX)
cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  "$here/cluster.sh" stop "$work/cluster" || { echo "slurm test: stopping the cluster failed" >&2; rc=1; }
  if [ "$rc" -eq 0 ]; then rm -rf "$work"; else echo "slurm test: kept $work for inspection" >&2; fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

print_diagnostics() {
  local f
  echo "---- scontrol show job (array $array_job, merge $merge_job)" >&2
  scontrol show job "$array_job" >&2 || true
  scontrol show job "$merge_job" >&2 || true
  for f in "$work"/slurm/slurm/logs/* "$work"/cluster/log/slurmctld.log "$work"/cluster/log/slurmd.log; do
    [ -f "$f" ] || continue
    echo "---- $f (last 40 lines)" >&2
    tail -n 40 "$f" >&2
  done
}

field() { sed -n "s/.*\b$1=\([^ ]*\).*/\1/p" | head -n 1; }  # KEY=value out of `scontrol -o` output

# Polls the merge job until it ends: sets merge_state, and merge_seen_s to when a poll first saw
# it leave PENDING (its start, 0.2 s late at most; Slurm's own times are whole seconds). A merge
# whose dependency failed stays PENDING forever (DependencyNeverSatisfied), which ends the wait.
merge_state="" merge_seen_s=""
wait_for_merge() {
  local deadline=$(($(date +%s) + ARRAY_TIMEOUT_S)) line state="" reason
  while [ "$(date +%s)" -lt "$deadline" ]; do
    line=$(scontrol -o show job "$merge_job" 2> /dev/null || true)
    state=$(field JobState <<< "$line")
    reason=$(field Reason <<< "$line")
    [ -z "$merge_seen_s" ] && [ -n "$state" ] && [ "$state" != PENDING ] && merge_seen_s=$(now)
    case $state in
      COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE | PREEMPTED)
        merge_state=$state; return ;;
    esac
    [ "$reason" = DependencyNeverSatisfied ] && { merge_state="PENDING (DependencyNeverSatisfied)"; return; }
    sleep 0.2
  done
  merge_state="${state:-UNKNOWN} after ${ARRAY_TIMEOUT_S} s"
}

# ---- the cluster ---------------------------------------------------------------------------
t=$(now)
env_file=$("$here/cluster.sh" start "$work/cluster") || fail "the one-node cluster did not start"
# shellcheck source=/dev/null
. "$env_file"
cluster_up_s=$(seconds "$t" "$(now)")

# ---- local reference run -------------------------------------------------------------------
cd "$src"
t=$(now)
rc=0
timeout "$LOCAL_TIMEOUT_S" "$gb" run "$EXPERIMENT" ${trials[@]+"${trials[@]}"} --out "$work/local" --jobs 2 --quiet || rc=$?
local_s=$(seconds "$t" "$(now)")
# 1: some records are failures (written like any other record); the comparison decides.
[ "$rc" -le 1 ] || fail "local run of $EXPERIMENT exited $rc"
records=$(wc -l < "$work/local/results.jsonl")

# ---- the same experiment through the array ---------------------------------------------------
array_job="" merge_job=""
t_submit=$(now)
submitted=$("$gb" slurm "$EXPERIMENT" ${trials[@]+"${trials[@]}"} --array "$TASKS" --cpus-per-task 1 \
  --out "$work/slurm" --submit) \
  || fail "graspbench slurm --submit failed: $submitted"
t_submitted=$(now)
echo "$submitted"
array_job=$(sed -n 's/^array job: \([0-9]*\)$/\1/p' <<< "$submitted")
merge_job=$(sed -n 's/^merge job: \([0-9]*\)$/\1/p' <<< "$submitted")
[ -n "$array_job" ] && [ -n "$merge_job" ] || fail "no 'array job: <id>' and 'merge job: <id>' lines in: $submitted"
wait_for_merge
t_done=$(now)
if [ "$merge_state" != COMPLETED ]; then
  print_diagnostics
  fail "merge job $merge_job ended $merge_state"
fi
array_s=$(seconds "$t_submit" "$t_done")

# ---- the assertion -------------------------------------------------------------------------
if ! "$gb" diff "$work/local" "$work/slurm"; then
  print_diagnostics
  fail "the merged array results differ from the local run"
fi

# ---- figures -------------------------------------------------------------------------------
echo "slurm test: $TASKS-task array of $EXPERIMENT ($records records) equals the local run"
echo "  cluster start (munged, slurmctld, slurmd, node idle): $cluster_up_s s"
awk -v n="$records" -v s="$local_s" 'BEGIN { printf "  local run, --jobs 2: %.1f s, %.2f records/s\n", s, n / s }'
awk -v n="$records" -v s="$array_s" -v t="$TASKS" -v c="$(nproc)" \
  'BEGIN { printf "  array of %d x 1 CPU on %d cores, submit to merge done: %.1f s, %.2f records/s\n", t, c, s, n / s }'
echo "  graspbench slurm --submit (scripts written, two sbatch calls): $(seconds "$t_submit" "$t_submitted") s"
python3 "$here/overhead.py" "$work/slurm" "$TASKS" "$(nproc)" "$t_submitted" "$merge_seen_s" "$t_done" \
  || echo "  (overhead not computed: shard logs without start/end lines?)"
