#!/bin/sh
# Hostile: ignores SIGTERM (and so does its sleep) and runs while the file $HANG_WHILE exists
# (this script itself when unset: forever); then gives up. Writes its pid to $PID_FILE if set.
trap '' TERM INT HUP
[ -z "$PID_FILE" ] || echo $$ > "$PID_FILE"
while [ -e "${HANG_WHILE:-$0}" ]; do sleep 0.1; done
echo "stopped hanging" >&2
exit 1
