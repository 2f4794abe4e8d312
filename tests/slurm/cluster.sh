#!/usr/bin/env bash
# A private one-node Slurm cluster for the tests (issue 16): munged, slurmctld and slurmd of this
# machine, with every file (configuration, munge key and socket, state, spool, logs, pid files)
# under one folder, on TCP ports free at start, so it needs no /etc/slurm, no systemd and cannot
# collide with another test run or a real Slurm on the same machine.
#   cluster.sh start DIR   write DIR/slurm.conf, start the daemons, wait until the node is idle,
#                          write DIR/env (exports SLURM_CONF) and print its path
#   cluster.sh stop DIR    cancel the cluster's jobs, stop exactly the daemons `start` started
#                          (by their pid files) and wait until they are gone; safe to repeat
# Needs root (SlurmUser=root: jobs may run as any user, and munged must own its key).
set -euo pipefail

die() { echo "cluster.sh: $*" >&2; exit 1; }
log() { echo "cluster.sh: $*" >&2; }

# ---- configuration --------------------------------------------------------------------------

# A TCP port nobody listens on now (the kernel's pick for port 0). Two runs asking at the same
# moment get different ports; a port taken between this call and the daemon's bind makes the
# daemon fail its start, which `start` reports with the daemon's log.
free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

mem_total_mb() { awk '/^MemTotal:/ { print int($2 / 1024) }' /proc/meminfo; }

write_slurm_conf() {
  local dir=$1 node=$2 cpus=$3 mem_mb=$4 ctld_port=$5 slurmd_port=$6
  cat > "$dir/slurm.conf" <<EOF
# One-node test cluster written by tests/slurm/cluster.sh; everything lives under $dir.
ClusterName=graspbench_test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
TmpFS=$dir/tmp
MailProg=/bin/true
# No cgroups (a container rarely delegates them): processes tracked through /proc, tasks not
# bound. A real cluster uses proctrack/cgroup and task/cgroup,task/affinity instead.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
# Cores are the consumable, so 1-CPU array tasks run side by side.
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
# The node line below is what this machine has; do not drain it when slurmd counts differently.
SlurmdParameters=config_overrides
NodeName=$node NodeAddr=127.0.0.1 NodeHostname=$node CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

# ---- processes ------------------------------------------------------------------------------

# The pid in FILE if that process is alive and is the daemon started for DIR (its command line
# names DIR), so a stale pid file never makes us signal an unrelated process.
our_pid() {
  local file=$1 dir=$2 pid
  # munged deletes its pid file as it exits, so the file may go while we read it.
  pid=$(tr -dc '0-9' 2> /dev/null < "$file") || return 1
  [ -n "$pid" ] || return 1
  tr '\0' ' ' 2> /dev/null < "/proc/$pid/cmdline" | grep -qF -- "$dir/" || return 1
  echo "$pid"
}

alive() {  # a zombie has exited, whether or not its parent has reaped it yet
  kill -0 "$1" 2>/dev/null && ! grep -q '^[0-9]* (.*) Z' "/proc/$1/stat" 2>/dev/null
}

wait_gone() {
  local pid=$1 tenths=$2
  while [ "$tenths" -gt 0 ] && alive "$pid"; do sleep 0.1; tenths=$((tenths - 1)); done
  ! alive "$pid"
}

# SIGTERM to every daemon named (NAME:PIDFILE) at once, then waits for each (SIGKILL after 10 s);
# a pid file goes only once its daemon is gone, so an interrupted stop can be repeated.
stop_daemons() {
  local dir=$1 item name file pid
  shift
  for item in "$@"; do
    pid=$(our_pid "${item#*:}" "$dir") && kill -TERM "$pid" 2>/dev/null || true
  done
  for item in "$@"; do
    name=${item%%:*} file=${item#*:}
    if pid=$(our_pid "$file" "$dir") && ! wait_gone "$pid" 100; then
      log "$name (pid $pid) still alive 10 s after SIGTERM; sending SIGKILL"
      kill -KILL "$pid" 2>/dev/null || true
      wait_gone "$pid" 50 || { log "$name (pid $pid) did not exit"; continue; }
    fi
    rm -f "$file"
  done
}

# Processes of this cluster's jobs, found by the SLURM_CONF=DIR/slurm.conf in their environment:
# slurmstepd (inherits slurmd's) and the job scripts' trees (sbatch passes the submitter's, and
# they carry SLURM_JOB_ID). Used only as a last resort after scancel, because slurmstepd outlives
# slurmd by design.
job_pids() {
  local dir=$1 file p
  for file in $(grep -lzxF "SLURM_CONF=$dir/slurm.conf" /proc/[0-9]*/environ 2> /dev/null); do
    p=${file#/proc/}; p=${p%/environ}
    [ "$p" = $$ ] && continue
    if grep -qz '^SLURM_JOB_ID=' "/proc/$p/environ" 2> /dev/null \
       || grep -qz '^slurmstepd' "/proc/$p/cmdline" 2> /dev/null; then
      echo "$p"
    fi
  done
}

print_logs() {
  local dir=$1 f
  for f in "$dir"/log/*.log; do
    [ -f "$f" ] || continue
    echo "---- $f (last 30 lines)" >&2
    tail -n 30 "$f" >&2
  done
}

# ---- start / stop ---------------------------------------------------------------------------

# A failed start leaves nothing running: the caller may not know it has anything to stop.
start_failed() {
  print_logs "$1"
  stop "$1"
  die "$2"
}

start() {
  local dir=$1
  [ "$(id -u)" -eq 0 ] || die "needs root (SlurmUser=root and a private munged)"
  local bin
  for bin in munged slurmctld slurmd sinfo scontrol python3; do
    command -v "$bin" > /dev/null || [ -x "/usr/sbin/$bin" ] || die "$bin not found (apt-get install slurm-wlm munge)"
  done
  export PATH=$PATH:/usr/sbin
  mkdir -p "$dir"
  dir=$(cd "$dir" && pwd -P)
  # A unix socket path holds at most 107 bytes.
  [ ${#dir} -le 80 ] || die "folder path too long for the munge socket: $dir"
  mkdir -p "$dir"/{munge,state,spool,run,log,tmp}
  chmod 755 "$dir/munge"  # clients of any user reach the socket; the key itself is 0400

  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge/munge.key"
  # --force: munged refuses to run as root without it.
  munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
         --pid-file="$dir/run/munged.pid" --log-file="$dir/log/munged.log" \
         --seed-file="$dir/munge/munged.seed" \
    || start_failed "$dir" "munged failed to start"

  local node cpus mem_mb
  node=$(hostname -s)
  cpus=$(nproc)
  mem_mb=$(mem_total_mb)
  local ctld_port slurmd_port
  ctld_port=$(free_port)
  slurmd_port=$(free_port)
  while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port=$(free_port); done
  write_slurm_conf "$dir" "$node" "$cpus" "$mem_mb" "$ctld_port" "$slurmd_port"
  export SLURM_CONF=$dir/slurm.conf
  printf 'export SLURM_CONF=%q\n' "$SLURM_CONF" > "$dir/env"

  # -i: ignore state of an earlier run (there is none: the folder is fresh).
  slurmctld -i -f "$SLURM_CONF" || start_failed "$dir" "slurmctld failed to start"
  slurmd -f "$SLURM_CONF" -N "$node" || start_failed "$dir" "slurmd failed to start"

  local tenths=300 state=""
  while [ $tenths -gt 0 ]; do
    state=$(sinfo -h -n "$node" -o %T 2>/dev/null || true)
    [ "$state" = idle ] && break
    sleep 0.2; tenths=$((tenths - 2))
  done
  [ "$state" = idle ] || start_failed "$dir" "node $node not idle 30 s after start (sinfo says '${state:-nothing}')"
  log "one-node cluster up: node $node, $cpus CPUs, $mem_mb MB, SLURM_CONF=$SLURM_CONF"
  echo "$dir/env"
}

stop() {
  local dir=$1
  [ -d "$dir" ] || return 0
  dir=$(cd "$dir" && pwd -P)
  export PATH=$PATH:/usr/sbin SLURM_CONF=$dir/slurm.conf
  # Jobs first, while slurmctld and slurmd can still end them cleanly.
  if our_pid "$dir/run/slurmctld.pid" "$dir" > /dev/null; then
    scancel --quiet --full --user=root 2>/dev/null || true
    local tenths=100
    while [ $tenths -gt 0 ] && [ -n "$(squeue -h -o %i 2>/dev/null)" ]; do sleep 0.2; tenths=$((tenths - 2)); done
  fi
  stop_daemons "$dir" "slurmd:$dir/run/slurmd.pid" "slurmctld:$dir/run/slurmctld.pid"
  local pid leftovers
  leftovers=$(job_pids "$dir")
  if [ -n "$leftovers" ]; then
    log "killing job processes left behind: $(echo $leftovers)"
    for pid in $leftovers; do kill -KILL "$pid" 2>/dev/null || true; done
  fi
  stop_daemons "$dir" "munged:$dir/run/munged.pid"
}

case "${1:-}" in
  start) [ $# -eq 2 ] || die "usage: cluster.sh start DIR"; start "$2" ;;
  stop) [ $# -eq 2 ] || die "usage: cluster.sh stop DIR"; stop "$2" ;;
  *) sed -n '2,10p' "$0" >&2; exit 2 ;;
esac
