#!/usr/bin/env bash
# A real Slurm test on localhost (issue 8, docs/cluster.md): installs Debian's Slurm and munge if
# missing, starts munged, slurmctld and slurmd by hand (no systemd; proctrack/pgid, task/none,
# no accounting, a minimal slurm.conf in a temporary directory), submits a 4-task job array and
# a dependent merge job, waits with a bounded timeout, checks that the merged result equals an
# unsharded run byte for byte, and stops every daemon it started (trap).
#
# Usage: scripts/slurm-smoke.sh [--standin]
#   SEEBESEEN_EXE   the seebeseen binary (default: target/release/seebeseen, then target/debug)
#   SMOKE_TIMEOUT_S bound on the whole wait for the jobs (default 300)
# Mode: the real sweep (`seebeseen slurm submit` → `sweep --shard` ×4 → `merge`) when the binary
# has the `sweep` subcommand, else (or with --standin) a stand-in array of
# `encounters generate --shard` whose merge job concatenates the shards' records.
# If a daemon cannot start here the script prints exactly why (its log) and exits non-zero.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
timeout_s=${SMOKE_TIMEOUT_S:-300}
mode=sweep
[[ "${1:-}" == "--standin" ]] && mode=standin
start_s=$(date +%s)

say() { echo "slurm-smoke: $*"; }
die() { echo "slurm-smoke: FAILED: $*" >&2; exit 1; }

exe=${SEEBESEEN_EXE:-}
if [[ -z "$exe" ]]; then
  for c in "$root/target/release/seebeseen" "$root/target/debug/seebeseen"; do
    [[ -x "$c" ]] && { exe=$c; break; }
  done
fi
[[ -n "$exe" && -x "$exe" ]] || die "no seebeseen binary (build it with cargo build --release, or set SEEBESEEN_EXE)"
if [[ $mode == sweep ]] && ! "$exe" sweep --help >/dev/null 2>&1; then
  say "this binary has no 'sweep' subcommand yet: using the stand-in job (encounters generate --shard)"
  mode=standin
fi

# ---- install (quiet, only if missing)
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v sbatch >/dev/null \
   || ! command -v munged >/dev/null; then
  say "installing slurmctld slurmd slurm-client munge (apt-get)"
  command -v apt-get >/dev/null || die "Slurm is not installed and there is no apt-get to install it"
  [[ $(id -u) == 0 ]] || die "Slurm is not installed and installing needs root"
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y -qq --no-install-recommends slurmctld slurmd slurm-client munge >/dev/null 2>&1 \
    || { apt-get update -qq >/dev/null 2>&1 || true
         apt-get install -y -qq --no-install-recommends slurmctld slurmd slurm-client munge >/dev/null \
           || die "apt-get install slurmctld slurmd slurm-client munge failed"; }
fi
[[ $(id -u) == 0 ]] || die "slurmd must run as root to start jobs (this script runs everything as root)"

work=$(mktemp -d /tmp/slurm-smoke.XXXXXX)
pids=()
cleanup() {
  local rc=$?
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null || true
  done
  if [[ $rc != 0 ]]; then say "work directory kept for inspection: $work"; else rm -rf "$work"; fi
  exit $rc
}
trap cleanup EXIT INT TERM

show_log() { echo "---- $1 (last 20 lines)" >&2; tail -n 20 "$1" >&2 2>/dev/null || echo "(no log)" >&2; }

# ---- munge
mkdir -p "$work/munge" "$work/state" "$work/spool" "$work/log"
chmod 700 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
sock="$work/munge/munge.socket"
munged --foreground --force --key-file="$work/munge/munge.key" --socket="$sock" \
  --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/munged.seed" \
  --log-file="$work/log/munged.log" >"$work/log/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [[ -S "$sock" ]] && break; sleep 0.1; done
[[ -S "$sock" ]] || { show_log "$work/log/munged.out"; show_log "$work/log/munged.log"; die "munged did not start"; }
munge --socket="$sock" -n | unmunge --socket="$sock" >/dev/null || die "munge credential round trip failed"

# ---- slurm.conf (ports away from the defaults so a site daemon is never touched)
host=$(hostname -s)
cpus=$(nproc)
mem_mb=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2 ))
conf="$work/slurm.conf"
cat >"$conf" <<EOF
ClusterName=smoke
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$sock
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool/%n
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
MinJobAge=600
SlurmdTimeout=60
InactiveLimit=0
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=smoke Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$conf

slurmctld -D -c -f "$conf" >"$work/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$conf" >"$work/log/slurmd.out" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 120); do
  for p in "${pids[@]}"; do
    kill -0 "$p" 2>/dev/null || {
      show_log "$work/log/slurmctld.out"; show_log "$work/log/slurmctld.log"
      show_log "$work/log/slurmd.out"; show_log "$work/log/slurmd.log"
      die "a daemon exited during start-up (pid $p; logs above)"; }
  done
  state=$(sinfo -h -n "$host" -o %T 2>/dev/null | head -n 1 || true)
  [[ "$state" == idle* ]] && break
  sleep 0.5
done
[[ "$state" == idle* ]] || {
  show_log "$work/log/slurmctld.log"; show_log "$work/log/slurmd.log"
  die "node $host did not become idle within 60 s (state: ${state:-none})"; }
say "slurmctld + slurmd up on $host ($cpus CPUs), $(sinfo --version)"

out="$work/out"
mkdir -p "$out"
wait_jobs() { # ids...: wait until none is pending or running; then every one must be COMPLETED
  local deadline=$(( start_s + timeout_s ))
  while [[ -n "$(squeue -h -j "$(IFS=,; echo "$*")" -o %i 2>/dev/null)" ]]; do
    (( $(date +%s) < deadline )) || { squeue >&2 || true; die "jobs $* not finished within ${timeout_s} s"; }
    sleep 1
  done
  for j in "$@"; do
    local st
    st=$(scontrol show job "$j" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | sort -u | tr '\n' ' ')
    [[ "$st" == "JobState=COMPLETED " ]] || {
      for f in "$out"/slurm/*.out "$out"/*.log; do [[ -f "$f" ]] && show_log "$f"; done
      die "job $j ended as: ${st:-unknown}"; }
  done
}

if [[ $mode == standin ]]; then
  count=40
  mkdir -p "$out/slurm"
  cat >"$out/slurm/array.sbatch" <<EOF
#!/bin/bash
#SBATCH --job-name=smoke-array
#SBATCH --array=0-3
#SBATCH --output=$out/slurm/array-%A_%a.out
set -euo pipefail
# encounters generate shards are 0-based (I/N), like the Slurm array index.
exec "$exe" encounters generate --count $count --seed 3 --threads 1 \\
  --shard "\$SLURM_ARRAY_TASK_ID/\$SLURM_ARRAY_TASK_COUNT" --out "$out/shard-\$SLURM_ARRAY_TASK_ID.jsonl"
EOF
  cat >"$out/slurm/merge.sbatch" <<EOF
#!/bin/bash
#SBATCH --job-name=smoke-merge
#SBATCH --output=$out/slurm/merge-%j.out
set -euo pipefail
for i in 0 1 2 3; do tail -n +2 "$out/shard-\$i.jsonl"; done > "$out/merged.records"
EOF
  array=$(sbatch --parsable "$out/slurm/array.sbatch" | cut -d';' -f1)
  merge=$(sbatch --parsable --dependency=afterok:"$array" --kill-on-invalid-dep=yes "$out/slurm/merge.sbatch" | cut -d';' -f1)
  say "submitted array job $array (4 tasks) and merge job $merge (afterok)"
  wait_jobs "$array" "$merge"
  "$exe" encounters generate --count $count --seed 3 --threads 2 --out "$work/single.jsonl" >/dev/null 2>&1
  tail -n +2 "$work/single.jsonl" >"$work/single.records"
  cmp "$out/merged.records" "$work/single.records" || die "merged shard records differ from the unsharded run"
  say "PASS (stand-in): 4 array shards + merge job = unsharded $count encounters byte for byte ($(wc -c <"$work/single.records") bytes) in $(( $(date +%s) - start_s )) s"
else
  exp=${SMOKE_EXPERIMENT:-$root/scripts/slurm-smoke.toml}
  [[ -f "$exp" ]] || die "experiment file $exp not found"
  submit=$("$exe" slurm submit "$exp" --tasks 4 --out "$out" --exe "$exe" --time 00:10:00)
  echo "$submit"
  array=$(sed -n 's/^submitted array job \([0-9]*\).*/\1/p' <<<"$submit")
  merge=$(sed -n 's/.*merge job \([0-9]*\).*/\1/p' <<<"$submit")
  [[ -n "$array" && -n "$merge" ]] || die "could not read the job ids from: $submit"
  wait_jobs "$array" "$merge"
  "$exe" sweep "$exp" --out "$work/single" --threads 2 --no-report >"$work/log/single.out" 2>&1 \
    || { show_log "$work/log/single.out"; die "the unsharded sweep failed"; }
  n=0
  while IFS= read -r -d '' f; do
    rel=${f#"$work/single/"}
    # timing.json is not deterministic; chunks/ is the unsharded run's resume bookkeeping.
    [[ "$rel" == timing.json || "$rel" == chunks/* ]] && continue
    cmp "$f" "$out/$rel" || die "merged $rel differs from the unsharded run"
    n=$((n + 1))
  done < <(find "$work/single" -type f -print0)
  (( n >= 5 )) || die "only $n result files to compare"
  say "PASS: 4-task array sweep + merge job = unsharded sweep byte for byte ($n files: manifest, experiment, configurations, encounters/*, failures; timing.json excluded) in $(( $(date +%s) - start_s )) s"
fi
