#!/bin/bash
# CI check of tools/slurm on a real single-node Slurm cluster: installs Debian's slurm-wlm and
# munge, starts munged, slurmctld and slurmd on localhost (a throw-away configuration in a
# temporary folder), submits a protocol as an array of shards with submit.sh, waits for the merge
# job, and checks that the merged runs have the outcomes (task, planner, repeat, seed, status) of
# the same protocol run on this machine alone. A step that cannot run here prints one
# `SKIPPED: why` line and the script exits 0; a mismatch exits 1.
#   tools/slurm/ci-check.sh [BUILD_DIR]        (default: build)
# The protocol (SEGMAN_SLURM_PROTOCOL overrides it, words split on spaces) is the example lattice
# planner on the 15 tasks: deterministic, about a minute, and its outcomes do not depend on the
# machine's load (no run comes near its cutoff).
set -uo pipefail
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-build}
bench="$source_dir/$build/segman_bench"
shards=3
read -r -a protocol <<< "${SEGMAN_SLURM_PROTOCOL:---all --planners tools/examples/planners.json --planner lattice --repeats 1 --timeout 300}"
skip() { echo "SKIPPED: $*"; exit 0; }

[ -x "$bench" ] || skip "slurm check: $bench is not built"
command -v python3 >/dev/null || skip "slurm check: python3 (the example planner) is missing"
if ! command -v sbatch >/dev/null || ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  [ "$(id -u)" -eq 0 ] || skip "slurm check: slurm-wlm and munge are not installed and this is not root"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge >/dev/null 2>&1 ||
    skip "slurm check: apt-get install slurm-wlm munge failed (no network or no apt here?)"
fi
[ "$(id -u)" -eq 0 ] || skip "slurm check: starting slurmctld and slurmd needs root"

work=$(mktemp -d /tmp/segman-slurm-XXXXXX)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

# munge: a key of its own, its own socket, so a munged already running is left alone.
mkdir -p "$work/munge" && chmod 700 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none && chmod 400 "$work/munge/munge.key"
socket="$work/munge/munge.socket"
munged --force --key-file="$work/munge/munge.key" --socket="$socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" \
  --seed-file="$work/munge/munged.seed" >/dev/null 2>&1 ||
  skip "slurm check: munged does not start ($(tail -1 "$work/munge/munged.log" 2>/dev/null))"
pids+=("$(cat "$work/munge/munged.pid")")

cpus=$(nproc)
mkdir -p "$work/spool/ctld" "$work/spool/d" "$work/log"
cat > "$work/slurm.conf" <<CONF
ClusterName=segman-ci
SlurmctldHost=localhost
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$work/spool/ctld
SlurmdSpoolDir=$work/spool/d
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=localhost CPUs=$cpus State=UNKNOWN
PartitionName=ci Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -D -i >/dev/null 2>&1 & pids+=($!)
slurmd -D -N localhost >/dev/null 2>&1 & pids+=($!)
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o %T 2>/dev/null | grep -q idle ||
  skip "slurm check: the node does not come up ($(tail -1 "$work/log/slurmctld.log" 2>/dev/null); $(tail -1 "$work/log/slurmd.log" 2>/dev/null))"
echo "slurm check: cluster up: $(sinfo -h -o '%P %D %C %T')"

cd "$source_dir"
ids=$("$source_dir/tools/slurm/submit.sh" --shards "$shards" --out "$work/slurm-run" --bench "$bench" -- "${protocol[@]}") ||
  { echo "slurm check: submit.sh failed"; exit 1; }
echo "$ids" | sed 's/^/slurm check: submitted /'
merge=$(echo "$ids" | awk '$1 == "merge" {print $2}')
for _ in $(seq 1800); do
  state=$(sacct -n -X -j "$merge" -o State 2>/dev/null | head -1 | tr -d ' ')
  [ -z "$state" ] && state=$(squeue -h -j "$merge" -o %T 2>/dev/null)
  [ -z "$state" ] && [ -f "$work/slurm-run/merged/runs.csv" ] && break
  case "$state" in COMPLETED|FAILED|CANCELLED*|TIMEOUT|NODE_FAIL) break ;; esac
  sleep 1
done
[ -f "$work/slurm-run/merged/runs.csv" ] ||
  { echo "slurm check: no merged runs.csv (merge job $merge: ${state:-gone})"; cat "$work/slurm-run"/*.out 2>/dev/null | tail -20; exit 1; }
for f in "$work/slurm-run"/*.out; do
  grep -E "^segman-shard|runs recorded|runs from" "$f" | sed "s|^|slurm check: $(basename "$f"): |"
done

"$bench" "${protocol[@]}" --jobs "$cpus" --no-plots --out "$work/single" >/dev/null 2>&1 ||
  { echo "slurm check: the single-machine run failed"; exit 1; }
outcomes() { python3 -c '
import csv, sys
for r in sorted(csv.DictReader(open(sys.argv[1])), key=lambda r: (r["task"], r["planner"], int(r["repeat"]))):
    print(r["task"], r["planner"], r["repeat"], r["seed"], r["status"])' "$1"; }
if diff <(outcomes "$work/slurm-run/merged/runs.csv") <(outcomes "$work/single/runs.csv") > "$work/diff.txt"; then
  echo "slurm check: $(outcomes "$work/single/runs.csv" | wc -l) runs, the $shards shards merged have the single-machine run's outcomes"
else
  echo "slurm check: the merged shards differ from the single-machine run:"; cat "$work/diff.txt"; exit 1
fi
