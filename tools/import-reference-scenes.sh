#!/usr/bin/env bash
# Regenerates scenes/*.json from the reference implementation's rai
# scenes with `segman_bench import-rai`. The task table below follows Table I of the
# paper: file, paper name, category, and the movable obstacles the reference test scripts give
# the planner.
#
# usage: tools/import-reference-scenes.sh [RAI_DIR]
#   RAI_DIR   the reference's rai scene folder (default: ../shared/reference-scenes/rai, relative
#             to the repository root)
#   SEGMAN_BENCH=path  the binary to use (default: build/segman_bench)
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rai_dir="${1:-$repo/../shared/reference-scenes/rai}"
bench="${SEGMAN_BENCH:-$repo/build/segman_bench}"

if [[ ! -d "$rai_dir" ]]; then
  echo "import-reference-scenes: no rai scene folder at '$rai_dir'" >&2
  exit 2
fi
rai_dir="$(cd "$rai_dir" && pwd)"
if [[ ! -x "$bench" ]]; then
  echo "import-reference-scenes: '$bench' not built (cmake --build build)" >&2
  exit 2
fi

# file | paper name | category | movable obstacles (comma-separated). In Table I order.
# PCG 2: the reference test script also names obj2, which pcg-2.g does not contain; only obj1 is
# a movable obstacle of that scene (import-rai rejects the missing one).
tasks=(
  "maze-easy|Maze Easy|no-obstacle|"
  "maze|Maze Hard|no-obstacle|"
  "wall-easy|Wall Easy|no-obstacle|"
  "wall|Wall|no-obstacle|"
  "o-room|O-Room|no-obstacle|"
  "corner|Corner|no-obstacle|"
  "pcg-1|PCG 1|no-obstacle|obj1"
  "pcg-2|PCG 2|no-obstacle|obj1"
  "two-blocks|Two Blocks|with-obstacle|obj1,obj2"
  "four-blocks|Four Blocks|with-obstacle|obj1,obj2,obj3,obj4"
  "wall-hard|Wall Hard|with-obstacle|obj1,obj2,obj3,obj4"
  "slot|Slot|with-obstacle|obj1,obj2,obj3,obj4,obj5"
  "multi-block|Multi Block|with-obstacle|obj1,obj3,obj4,obj5,obj6"
  "pcg-1-hard|PCG 1 Hard|with-obstacle|obj1,obj2,obj3"
  "lock|Lock|with-obstacle|obj1,obj2,obj3"
)

count=0
for row in "${tasks[@]}"; do
  IFS='|' read -r file paper category obstacles <<<"$row"
  args=(import-rai "$rai_dir/$file/$file.g" --agent ego --object obj --goal goal
        --task "$file" --paper-name "$paper" --category "$category" --out "$repo/scenes/$file.json")
  [[ -n "$obstacles" ]] && args+=(--obstacles "$obstacles")
  "$bench" "${args[@]}"
  count=$((count + 1))
done

echo "wrote $count scenes to $repo/scenes"
