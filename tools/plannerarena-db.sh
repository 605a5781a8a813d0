#!/usr/bin/env bash
# OMPL's benchmark database of one or more run folders, with a manifest that says what it holds:
#
#   tools/plannerarena-db.sh OUT_DIR RUN_DIR...
#
# 1. `segman_bench table RUN_DIR` writes each folder's OMPL logs again from its runs.csv;
# 2. OMPL's `ompl_benchmark_statistics` (Debian's ompl-demos) builds OUT_DIR/benchmark.db from
#    them (a new database: an old one in OUT_DIR is replaced);
# 3. OUT_DIR/manifest.json records each source folder (its path relative to the checkout), the
#    SHA-256 of its runs.csv, its own manifest.json in full (planners, their parameters, scenes
#    and their hashes, build), the database's runs per planner, and the OMPL version.
# Render Planner Arena's view of it with tools/plannerarena-check.sh OUT_DIR/benchmark.db PNG.
# Exit 0 on success, 2 on bad usage or a folder without runs.csv, 1 when a step fails.
set -euo pipefail

usage() { echo "usage: tools/plannerarena-db.sh OUT_DIR RUN_DIR..." >&2; exit 2; }
[ $# -ge 2 ] || usage
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${SEGMAN_BENCH:-$root/build/segman_bench}
out=$1; shift
for dir in "$@"; do
  [ -f "$dir/runs.csv" ] || { echo "plannerarena-db: $dir/runs.csv: no such file" >&2; exit 2; }
  [ -f "$dir/manifest.json" ] || { echo "plannerarena-db: $dir/manifest.json: no such file" >&2; exit 2; }
done
command -v ompl_benchmark_statistics >/dev/null ||
  { echo "plannerarena-db: ompl_benchmark_statistics not found (tools/setup-debian.sh installs ompl-demos)" >&2; exit 1; }
[ -x "$bin" ] || { echo "plannerarena-db: $bin: no segman_bench (build it, or set SEGMAN_BENCH)" >&2; exit 1; }

mkdir -p "$out"
rm -f "$out/benchmark.db"
logs=()
for dir in "$@"; do
  "$bin" table "$dir" >/dev/null
  logs+=("$dir"/logs/ompl/*.log)
done
ompl_benchmark_statistics -d "$out/benchmark.db" "${logs[@]}" >/dev/null

python3 - "$root" "$out" "$@" <<'EOF'
import hashlib, json, os, sqlite3, subprocess, sys
root, out, dirs = sys.argv[1], sys.argv[2], sys.argv[3:]
def rel(path):
    return os.path.relpath(os.path.realpath(path), root)
sources = []
for d in dirs:
    with open(os.path.join(d, "runs.csv"), "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    with open(os.path.join(d, "manifest.json")) as f:
        manifest = json.load(f)
    sources.append({"folder": rel(d), "runs_csv_sha256": digest, "manifest": manifest})
conn = sqlite3.connect(os.path.join(out, "benchmark.db"))
per_planner = [{"version": v, "planner": p, "runs": n, "solved": s} for v, p, n, s in conn.execute(
    "SELECT e.version, p.name, COUNT(*), SUM(r.solved) FROM runs r JOIN experiments e ON "
    "e.id = r.experimentid JOIN plannerConfigs p ON p.id = r.plannerid "
    "GROUP BY e.version, p.name ORDER BY e.version, p.id")]
ompl = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "ompl-demos"],
                      capture_output=True, text=True).stdout.strip()
manifest = {"format_version": 1,
            "what": "OMPL benchmark database (benchmark.db) of the source run folders' OMPL logs",
            "command": ["tools/plannerarena-db.sh", rel(out)] + [rel(d) for d in dirs],
            "ompl_demos_version": ompl or None,
            "runs_per_planner": per_planner,
            "sources": sources}
with open(os.path.join(out, "manifest.json"), "w") as f:
    json.dump(manifest, f, indent=1)
    f.write("\n")
print(f"plannerarena-db: {sum(p['runs'] for p in per_planner)} runs in {rel(out)}/benchmark.db")
EOF
