#!/bin/sh
# Hostile: claims a plan (exit 0) and writes garbage instead.
. "$(dirname "$0")/args.sh"
printf '{"format_version": 1, "segments": [[[garbage\n' > "$PLAN_OUT"
