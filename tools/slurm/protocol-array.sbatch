#!/bin/bash
# One shard of a segman-bench protocol, as one task of a Slurm array job (submit.sh submits it).
# Array task K of N runs `segman_bench PROTOCOL_ARGS --shard K/N --out OUT/shard-K-of-N`; the
# shards are disjoint slices of the one run list, with the seeds of the whole list, so their
# merge (`segman_bench table`) is the protocol run on one machine.
#
# Environment (exported by submit.sh): SEGMAN_BENCH (the executable), SEGMAN_OUT (the folder of
# the shards, holding protocol.args: the protocol's options, NUL-separated), SEGMAN_SOURCE (the
# source tree: the working folder, where scene names and relative paths resolve).
#SBATCH --job-name=segman-shard
#SBATCH --output=%x-%A_%a.out
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?run this through sbatch --array (tools/slurm/submit.sh)}"
count=${SLURM_ARRAY_TASK_COUNT:-$SLURM_ARRAY_TASK_MAX}
cd "$SEGMAN_SOURCE"
mapfile -d '' -t args < "$SEGMAN_OUT/protocol.args"
shard_dir="$SEGMAN_OUT/shard-$SLURM_ARRAY_TASK_ID-of-$count"
echo "segman-shard: array task $SLURM_ARRAY_TASK_ID of $count on $(hostname) -> $shard_dir"
if [ -f "$shard_dir/manifest.json" ]; then
  # A requeued task continues its shard instead of starting over.
  exec "$SEGMAN_BENCH" --resume "$shard_dir" --jobs "${SLURM_CPUS_PER_TASK:-1}" --no-plots
fi
exec "$SEGMAN_BENCH" "${args[@]}" --shard "$SLURM_ARRAY_TASK_ID/$count" --out "$shard_dir" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --no-plots
