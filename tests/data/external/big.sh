#!/bin/sh
# Hostile: writes 1 GB of zeros as its plan, then claims it (exit 0). The runner's file size cap
# stops the writer; the plan reader refuses what was written.
. "$(dirname "$0")/args.sh"
head -c 1073741824 /dev/zero > "$PLAN_OUT"
echo "wrote what I could" >&2
exit 0
