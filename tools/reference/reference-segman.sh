#!/bin/sh
# The external planner `reference-segman` (planners.json): runs segman_adapter.py with the
# contract's arguments in the virtual environment of setup.sh (SEGMAN_REFERENCE_VENV, default
# tools/reference/.venv), with robotic's libglut.so.3 on LD_LIBRARY_PATH, and under a virtual X
# display (xvfb-run -a) when there is no DISPLAY: the reference's node score renders its heatmap
# with OpenGL, which needs a display even when nothing is shown.
here=$(cd "$(dirname "$0")" && pwd)
venv=${SEGMAN_REFERENCE_VENV:-$here/.venv}
if [ ! -x "$venv/bin/python" ]; then
  echo "reference-segman: no virtual environment at $venv (run tools/reference/setup.sh)" >&2
  exit 3
fi
LD_LIBRARY_PATH="$venv/lib-glut${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export LD_LIBRARY_PATH
if [ -z "$DISPLAY" ]; then
  if ! command -v xvfb-run >/dev/null 2>&1; then
    echo "reference-segman: no DISPLAY and no xvfb-run (Debian package xvfb; tools/reference/setup.sh)" >&2
    exit 3
  fi
  exec xvfb-run -a "$venv/bin/python" -u "$here/segman_adapter.py" "$@"
fi
exec "$venv/bin/python" -u "$here/segman_adapter.py" "$@"
