#!/usr/bin/env bash
# Planner Arena on a benchmark database, headless: does it really load and serve the database?
#
#   tools/plannerarena-check.sh DATABASE [SCREENSHOT.png]
#
# 1. installs Planner Arena (`pip install plannerarena`) in a venv, $PLANNERARENA_VENV or
#    ~/.cache/segman-bench/plannerarena-venv, kept for the next check (the install is about 1 GB
#    of wheels and takes minutes);
# 2. loads DATABASE with Planner Arena's own loader and checks that it holds every run of the
#    database's `runs` table, per planner;
# 3. serves DATABASE on 127.0.0.1 (a free port), fetches its page;
# 4. with Debian's chromium (tools/setup-debian.sh --browser): renders the page headless, checks
#    that the rendered "Overall performance" view lists the database's problems and planners and
#    shows its plot, and saves a screenshot (SCREENSHOT.png, when given);
# 5. stops the server.
# Exit 0 when every step that could run passed; a step that cannot run here (no network for pip,
# no chromium) prints one "SKIPPED: why" line instead. Exit 1 when a check fails, 2 on bad usage.
set -euo pipefail

usage() { echo "usage: tools/plannerarena-check.sh DATABASE [SCREENSHOT.png]" >&2; exit 2; }
[ $# -ge 1 ] && [ $# -le 2 ] || usage
db=$(realpath "$1")
screenshot=${2:+$(realpath -m "$2")}
[ -f "$db" ] || { echo "plannerarena-check: $1: no such database" >&2; exit 2; }

# Bounds of the waits (seconds): the server imports polars and plotnine before it answers, which
# takes 15-25 s on a loaded 2-core machine; the plot of a render comes after that, and a virtual
# time budget (chromium --dump-dom) ran out before it under a load average of 4 on 2 cores.
server_start_limit=180
render_wait=300

say() { echo "plannerarena-check: $*"; }
work=$(mktemp -d)
server=""
cleanup() {
  if [ -n "$server" ]; then kill "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

venv=${PLANNERARENA_VENV:-${XDG_CACHE_HOME:-$HOME/.cache}/segman-bench/plannerarena-venv}
vpython="$venv/bin/python"
if ! "$vpython" -c "import plannerarena.app" >/dev/null 2>&1; then
  python=$(command -v python3 || true)
  [ -n "$python" ] || { say "SKIPPED: no python3 to install Planner Arena with"; exit 0; }
  rm -rf "$venv"
  mkdir -p "$(dirname "$venv")"
  if ! "$python" -m venv "$venv" >"$work/venv.log" 2>&1; then
    say "SKIPPED: python3 cannot create a venv ($(tail -1 "$work/venv.log"))"; rm -rf "$venv"; exit 0
  fi
  if ! "$venv/bin/pip" install -q --disable-pip-version-check plannerarena >"$work/pip.log" 2>&1; then
    say "SKIPPED: pip cannot install plannerarena here ($(grep -m1 -iE 'error|could not' "$work/pip.log" || tail -1 "$work/pip.log"))"
    rm -rf "$venv"; exit 0
  fi
fi
version=$("$venv/bin/pip" show plannerarena 2>/dev/null | sed -n 's/^Version: //p')
say "Planner Arena $version in $venv"

# --- 2. Planner Arena's own loader: every run of the database, per planner ---
"$vpython" - "$db" "$work/expected.txt" <<'EOF'
import sqlite3, sys
from plannerarena.database import load_database
db, expected_file = sys.argv[1], sys.argv[2]
conn = sqlite3.connect(db)
per_planner = dict(conn.execute(
    "SELECT p.name, COUNT(*) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id GROUP BY p.name"))
problems = [row[0] for row in conn.execute("SELECT DISTINCT name FROM experiments")]
if not per_planner:
    sys.exit(f"plannerarena-check: FAILED: {db} holds no run")
data = load_database(db)
loaded = {str(k): v for k, v in data["runs"].group_by("planner").len().iter_rows()}
total = sum(per_planner.values())
if loaded != per_planner or data["problem_names"] != problems:
    sys.exit(f"plannerarena-check: FAILED: Planner Arena loaded {loaded} over "
             f"{data['problem_names']}, the database has {per_planner} over {problems}")
print(f"plannerarena-check: Planner Arena loads {total} runs, {len(problems)} problems, "
      f"planners {', '.join(f'{p} {n}' for p, n in sorted(per_planner.items()))}; "
      f"attributes: {', '.join(data['attributes'])}")
with open(expected_file, "w") as f:
    f.write("\n".join([problems[0]] + sorted(per_planner)) + "\n")
EOF

# --- 3. serve it on 127.0.0.1 and fetch the page ---
port=$("$vpython" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
url="http://127.0.0.1:$port/"
DATABASE="$db" "$venv/bin/shiny" run --host 127.0.0.1 --port "$port" plannerarena.app:app \
  >"$work/server.log" 2>&1 &
server=$!
fetch() {
  "$vpython" - "$url" "$1" <<'EOF'
import sys, urllib.request
with urllib.request.urlopen(sys.argv[1], timeout=10) as page:
    open(sys.argv[2], "wb").write(page.read())
EOF
}
started=$SECONDS
until fetch "$work/page.html" 2>/dev/null; do
  if ! kill -0 "$server" 2>/dev/null; then
    cat "$work/server.log"; say "FAILED: the server exited"; exit 1
  fi
  if (( SECONDS - started > server_start_limit )); then
    cat "$work/server.log"; say "FAILED: no answer from $url in $server_start_limit s"; exit 1
  fi
  sleep 2
done
grep -q "<title>Planner Arena" "$work/page.html" || { say "FAILED: $url is not Planner Arena's page"; exit 1; }
say "serves $url (answered after $(( SECONDS - started )) s)"

# --- 4. render it headless: the page a person sees, with the database's data in it ---
chromium=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$chromium" ]; then
  say "SKIPPED: rendering the page needs Debian's chromium (tools/setup-debian.sh --browser)"
  exit 0
fi
# Driven over the DevTools protocol (tools/plannerarena-render.py): it waits in real time for
# the plot, which arrives over Shiny's websocket after the page has loaded.
render_script="$(dirname "$(realpath "$0")")/plannerarena-render.py"
if ! "$vpython" "$render_script" "$chromium" "$url" "$work/dom.html" ${screenshot:+"$screenshot"} \
    --wait "$render_wait" 2>>"$work/chromium.log"; then
  tail -5 "$work/chromium.log"
  say "FAILED: no plot rendered in $render_wait s"; exit 1
fi
missing=()
while read -r name; do
  grep -q "value=\"$name\"" "$work/dom.html" || missing+=("$name")
done <"$work/expected.txt"
[ ${#missing[@]} -eq 0 ] || { say "FAILED: the rendered page lacks ${missing[*]}"; exit 1; }
say "renders the Overall performance view of $(head -1 "$work/expected.txt") with planners" \
  "$(tail -n +2 "$work/expected.txt" | paste -sd, -) and its plot"
if [ -n "$screenshot" ]; then
  [ -s "$screenshot" ] || { say "FAILED: no screenshot written"; exit 1; }
  say "screenshot: $screenshot"
fi
