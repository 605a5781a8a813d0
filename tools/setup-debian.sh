#!/usr/bin/env bash
# Installs exactly the Debian 12 packages segman-bench builds, runs and is tested with.
# Idempotent, quiet, non-interactive. Needs root (or passwordless sudo); says so clearly otherwise.
#   --browser  also Debian's chromium, with which tools/plannerarena-check.sh renders Planner
#              Arena's page (large: about 300 MB installed, so not part of the default set)
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libeigen3-dev libbox2d-dev libnlopt-dev libnlopt-cxx-dev
  libompl-dev
  # Debian's OMPL CMake config names these Boost libraries but libompl-dev does not pull them in.
  libboost-filesystem-dev libboost-system-dev libboost-serialization-dev
  libcgal-dev libgmp-dev libmpfr-dev
  libspdlog-dev libcli11-dev catch2 nlohmann-json3-dev
  libpng-dev libosmesa6-dev
  # Text in the plots: DejaVu Sans through FreeType.
  libfreetype-dev fonts-dejavu-core
  # The libFuzzer harnesses (docs/testing.md, "Fuzzing"): clang 14 and its sanitizer runtimes.
  clang libclang-rt-14-dev
  # OMPL's ompl_benchmark_statistics turns the runs' OMPL logs into a benchmark database; the
  # tests read that database with sqlite3.
  ompl-demos sqlite3
  # The JSON Schemas of docs/schema/ are checked against every committed scene and plan with a real
  # validator (tools/check-json-schema.py; the tests print SKIPPED without it).
  python3-jsonschema
)
case "${1:-}" in
  "") ;;
  --browser) packages+=(chromium) ;;
  *) echo "setup-debian.sh: unknown option '$1' (only --browser)" >&2; exit 2 ;;
esac

if [ "$(id -u)" -eq 0 ]; then
  sudo=()
elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
  sudo=(sudo -n)
else
  echo "setup-debian.sh: installing packages needs root (run as root or with passwordless sudo)" >&2
  exit 1
fi
if ! command -v apt-get >/dev/null 2>&1; then
  echo "setup-debian.sh: apt-get not found: this script is for Debian 12" >&2
  exit 1
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-debian.sh: all ${#packages[@]} packages already installed"
  exit 0
fi
echo "setup-debian.sh: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup-debian.sh: done"
