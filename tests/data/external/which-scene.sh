#!/bin/sh
# Names the scene file it was given (its file name and first line) and gives up (exit 1): shows
# which scene format the runner handed over.
. "$(dirname "$0")/args.sh"
echo "$(basename "$SCENE"): $(head -n 1 "$SCENE")" >&2
exit 1
