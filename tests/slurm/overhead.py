#!/usr/bin/env python3
"""Scheduler overhead per array task, from the times the tasks' scripts log (README.md).

  overhead.py OUT_DIR TASKS SLOTS SUBMITTED_EPOCH_S MERGE_SEEN_RUNNING_EPOCH_S MERGE_DONE_EPOCH_S

A task's wait is the time from when it could have started to the first line of its script: the
submission for the first SLOTS tasks to start, else the moment an earlier task ended and freed
its core (greedy model: the k-th task to start takes the core of the (k - SLOTS)-th task to end).
So the wait is the scheduler's dispatch, slurmd's launch of slurmstepd and bash, and the time
slurmctld takes to notice a task ended; the graspbench run itself is not in it. The merge job's
script logs no times: its start and end are when the test's 0.2 s polls saw it running and done.
"""
import pathlib
import re
import statistics
import sys


def task_times(log: pathlib.Path):
    text = log.read_text()
    start = re.search(r"\bstarted (\d+(?:\.\d+)?)", text)
    end = re.search(r"\bended (\d+(?:\.\d+)?)", text)
    if not start or not end:
        raise SystemExit(f"{log}: no 'started <epoch>' and 'ended <epoch>' lines")
    return float(start.group(1)), float(end.group(1))


def records(shard: pathlib.Path) -> int:
    with open(shard / "results.jsonl") as f:
        return sum(1 for line in f if line.strip())


def main() -> None:
    out, tasks, slots = pathlib.Path(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
    submit, merge_start, merge_end = (float(a) for a in sys.argv[4:7])
    rows = []
    for k in range(1, tasks + 1):
        start, end = task_times(out / "slurm" / "logs" / f"shard-{k}.out")
        rows.append({"task": k, "start": start, "end": end, "records": records(out / "shards" / str(k))})
    ends = sorted(r["end"] for r in rows)
    for i, r in enumerate(sorted(rows, key=lambda r: r["start"])):
        r["ready"] = submit if i < slots else ends[i - slots]
    print(f"  task  records  wait_s  run_s   (wait: from submitted, or from a freed core, to the task's first line)")
    for r in rows:
        print(f"  {r['task']:4d}  {r['records']:7d}  {r['start'] - r['ready']:6.2f}  {r['end'] - r['start']:5.2f}")
    waits = [r["start"] - r["ready"] for r in rows]
    print(f"  scheduler overhead per task: median {statistics.median(waits):.2f} s, "
          f"max {max(waits):.2f} s ({tasks} tasks, {slots} at a time)")
    n = sum(r["records"] for r in rows)
    span = ends[-1] - submit
    print(f"  submitted to last task ended: {span:.1f} s, {n / span:.2f} records/s (before merge and report)")
    print(f"  merge job (afterok): seen running {merge_start - ends[-1]:.1f} s after the last task ended, "
          f"done {merge_end - merge_start:.1f} s later (0.2 s polls)")


if __name__ == "__main__":
    main()
