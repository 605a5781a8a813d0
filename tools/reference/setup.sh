#!/usr/bin/env bash
# Prepares the published Python SeGMan (PyPI `robotic` 0.2.2) to run headless as the external
# planner `reference-segman` (tools/reference/planners.json; docs/external-planners.md).
#
#   tools/reference/setup.sh [VENV_DIR]        (default: tools/reference/.venv)
#
# 1. Debian packages robotic's binary wheel loads (and Xvfb, for its OpenGL viewer code): installed
#    when root (or with passwordless sudo) and missing, otherwise named and the script stops.
# 2. A virtual environment of Debian's python3 with robotic==0.2.2 and the reference's
#    requirements (its requirements.txt pins versions for an older Python; current ones work on
#    Python 3.11).
# 3. VENV_DIR/lib-glut/libglut.so.3, a symlink to Debian's libglut.so.3.12: robotic's wheel
#    links against the soname libglut.so.3, which Debian 12 ships as libglut.so.3.12.
#    tools/reference/reference-segman.sh puts that folder on LD_LIBRARY_PATH.
#
# The reference's source itself is not fetched: give its folder in SEGMAN_REFERENCE_SRC when
# running (a checkout of github.com/CankutBoraTuncer/SeGMan, the folder holding src/ and test/).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
venv=${1:-$here/.venv}

debian_packages=(python3-venv liblapack3 libblas3 libglut3.12 libosmesa6 libgl1 libglu1-mesa xvfb xauth)
python_packages=(robotic==0.2.2 fastdtw networkx matplotlib pandas scipy numpy)

missing=()
for p in "${debian_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then sudo=()
  elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then sudo=(sudo -n)
  else
    echo "setup.sh: needs the Debian packages ${missing[*]} (install them as root)" >&2
    exit 1
  fi
  echo "setup.sh: installing ${missing[*]}"
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

if [ ! -x "$venv/bin/python" ]; then
  echo "setup.sh: creating $venv"
  /usr/bin/python3 -m venv "$venv"
fi
"$venv/bin/python" -m pip install -q --upgrade pip
"$venv/bin/python" -m pip install -q "${python_packages[@]}"

glut=$(ls /usr/lib/*-linux-gnu/libglut.so.3.12 2>/dev/null | head -n 1 || true)
if [ -z "$glut" ]; then
  echo "setup.sh: Debian's libglut.so.3.12 not found (package libglut3.12)" >&2
  exit 1
fi
mkdir -p "$venv/lib-glut"
ln -sf "$glut" "$venv/lib-glut/libglut.so.3"

LD_LIBRARY_PATH="$venv/lib-glut${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
  "$venv/bin/python" -c "import robotic, sys; print('setup.sh: robotic', robotic.__version__ if hasattr(robotic, '__version__') else '', 'imports in', sys.prefix)"
