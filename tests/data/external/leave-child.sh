#!/bin/sh
# Hostile: starts a helper that outlives it (its pid in $PID_FILE), then says it did not solve
# the task (exit 1, the reason on its last line).
sleep 300 &
[ -z "$PID_FILE" ] || echo $! > "$PID_FILE"
echo "no plan, but my helper keeps running" >&2
exit 1
