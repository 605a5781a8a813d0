#!/bin/bash
# Submits a segman-bench protocol to Slurm as an array of shards, and a merge job that runs when
# every shard has ended:
#   tools/slurm/submit.sh [--shards N] [--cpus C] [--out DIR] [--bench EXE] [--sbatch "OPTS"] -- PROTOCOL...
# e.g.
#   tools/slurm/submit.sh --shards 15 --out results/slurm -- --all --repeats 10
# PROTOCOL is what `segman_bench` takes for the protocol (--all, --tasks, --planner, --repeats,
# --timeout, --planners, ...), without --shard, --out and --jobs, which this sets: shard K of N
# goes to DIR/shard-K-of-N with C jobs (default 1), and the merge job runs
#   segman_bench table DIR/shard-*-of-N --out DIR/merged
# Prints the array job's id and the merge job's id, one per line ("array JOBID", "merge JOBID").
# sbatch options (partition, time limit, account) go in --sbatch "...".
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
shards=15 cpus=1 out="" bench="$source_dir/build/segman_bench" extra=""
while [ $# -gt 0 ]; do
  case "$1" in
    --shards) shards=$2; shift 2 ;;
    --cpus) cpus=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --bench) bench=$2; shift 2 ;;
    --sbatch) extra=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "submit.sh: unknown option '$1' (see the comment at the top)" >&2; exit 2 ;;
  esac
done
[ $# -gt 0 ] || { echo "submit.sh: no protocol given after --" >&2; exit 2; }
[ -n "$out" ] || out="$source_dir/results/runs/slurm-$(date +%Y%m%d-%H%M%S)"
[ -x "$bench" ] || { echo "submit.sh: $bench is not executable (build first, or --bench)" >&2; exit 2; }
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: --shards must be a positive integer" >&2; exit 2; }
command -v sbatch >/dev/null || { echo "submit.sh: sbatch not found (is this a Slurm login node?)" >&2; exit 2; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
export SEGMAN_BENCH=$(realpath "$bench") SEGMAN_OUT="$out" SEGMAN_SOURCE="$source_dir"
# The protocol's arguments, NUL-separated in a file (any character survives, newlines included).
printf '%s\0' "$@" > "$out/protocol.args"
# shellcheck disable=SC2086  # $extra is a list of sbatch options
array=$(sbatch --parsable --array="1-$shards" --cpus-per-task="$cpus" --chdir="$out" \
  --export=ALL $extra "$here/protocol-array.sbatch")
array=${array%%;*}
merge=$(sbatch --parsable --dependency="afterany:$array" --job-name=segman-merge --chdir="$out" \
  --output="%x-%j.out" $extra \
  --wrap="'$SEGMAN_BENCH' table '$out'/shard-*-of-$shards --out '$out/merged'")
merge=${merge%%;*}
echo "array $array"
echo "merge $merge"
