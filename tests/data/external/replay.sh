#!/bin/sh
# Replays a stored plan: copies the plan file named by $REPLAY_PLAN (or its first argument) to
# --plan-out and claims it (exit 0). The cheapest external planner: what the contract costs.
plan=${REPLAY_PLAN:-$1}
[ -n "$REPLAY_PLAN" ] || shift
. "$(dirname "$0")/args.sh"
cp "$plan" "$PLAN_OUT"
