#!/usr/bin/env python3
"""Converts a frame-state trajectory of the published SeGMan into a segman-bench plan.

The published SeGMan (robotic / rai) records its solution as `SeGMan.FS`: a list of frame
states, each the pose of every frame of the configuration, (frames x 7) rows of
(x, y, z, qw, qx, qy, qz) in the order of `C.getFrameNames()` of the loaded scene; some states
have frames appended after the scene's own (markers its steps add), which are ignored. A plan
(docs/formats.md, "Plans") is a sequence of transits (the agent alone) and transfers (the agent
carrying one body at a constant offset). This module infers one from the other:

* A step (state k-1 to k) carries body B when B moves with the agent: B moved by more than
  `move_eps_m` and its offset from the agent changed by at most `rigid_tol_m`. Two bodies carried
  in one step cannot be a plan (ConversionError).
* Consecutive steps carrying the same body are one transfer; the others are transits. A step in
  which nothing moves (the agent pausing) continues the current segment.
* The offset of a transfer is the carried body's pose as the plan has it (where the previous
  transfers left it, from its initial pose) minus the agent's position at the grasp, so the plan
  is consistent by construction; how far the plan's bodies are from the trajectory's (its largest
  deviation, at any step) is reported, and above `fidelity_tol_m` the trajectory is not a
  sequence of rigid carries (a body pushed, or moved apart from the agent): ConversionError.

Only the standard library: the conversion runs (and is tested) without the reference installed.

    fs_to_plan.py --trajectory FS.json --plan-out PLAN.json

converts a recorded trajectory (the JSON the adapter's --record writes: frame names, agent,
bodies, task, seed, planning time and the states, the first being the initial one).
"""

import argparse
import json
import math
import sys
from dataclasses import dataclass


@dataclass(frozen=True)
class ConversionParameters:
    # A body "moved" in a step when its position changed by more than this (m). Above the float
    # noise of the recorded states (1e-16 m seen on Corner), below the optimizer's sub-micrometre
    # nudges of a body at a grasp (4e-8 to 7e-7 m seen on Corner), which are then no carry.
    # This project's choice.
    move_eps_m: float = 1e-9
    # A moved body moves *with* the agent when its offset from the agent changed by at most this
    # (m): the validator's tolerance of the paper's stable (1 um, docs/design.md "The validator").
    rigid_tol_m: float = 1e-6
    # Largest distance (m) between a body as the plan has it and as the trajectory has it: the
    # validator's collision tolerance (1 mm), so that no collision of the trajectory can hide in
    # the difference. This project's choice.
    fidelity_tol_m: float = 1e-3


class ConversionError(Exception):
    """The trajectory is not a sequence of transits and rigid carries."""


def _xy(state, index):
    row = state[index]
    return (float(row[0]), float(row[1]))


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1])


def _add(a, b):
    return (a[0] + b[0], a[1] + b[1])


def _norm(v):
    return math.hypot(v[0], v[1])


def fs_to_plan(frame_names, states, agent, bodies, *, task, seed, planning_time_s,
               planner="reference-segman", parameters=ConversionParameters()):
    """Returns (plan, report) for `states` (the first is the initial state).

    frame_names: the scene's frame names, in the order of the states' rows.
    agent: the agent's frame name. bodies: the frame names of the bodies (every one watched).
    report: {"steps", "transits", "transfers", "max_deviation_m", "deviation_body",
             "deviation_step"}.
    """
    if not states:
        raise ConversionError("empty trajectory")
    index = {name: i for i, name in enumerate(frame_names)}
    for name in [agent] + list(bodies):
        if name not in index:
            raise ConversionError(f"frame '{name}' is not in the trajectory's frame names")
    for k, state in enumerate(states):
        if len(state) < len(frame_names):
            raise ConversionError(f"state {k} has {len(state)} frames, fewer than the scene's {len(frame_names)}")

    p = parameters
    tracked = {b: _xy(states[0], index[b]) for b in bodies}  # the bodies as the plan has them
    segments = [{"kind": "transit", "agent_path": [list(_xy(states[0], index[agent]))]}]
    carried, offset = None, None
    worst = (0.0, None, None)
    for k in range(1, len(states)):
        a_prev, a = _xy(states[k - 1], index[agent]), _xy(states[k], index[agent])
        moved_with = []
        anything_moved = _norm(_sub(a, a_prev)) > p.move_eps_m
        for b in bodies:
            b_prev, b_now = _xy(states[k - 1], index[b]), _xy(states[k], index[b])
            if _norm(_sub(b_now, b_prev)) <= p.move_eps_m:
                continue
            anything_moved = True
            if _norm(_sub(_sub(b_now, a), _sub(b_prev, a_prev))) <= p.rigid_tol_m:
                moved_with.append(b)
        if len(moved_with) > 1:
            raise ConversionError(f"step {k} moves {', '.join(moved_with)} with the agent: two bodies carried at once")
        if not anything_moved:
            continue
        now = moved_with[0] if moved_with else None
        if now != carried:
            start = segments[-1]["agent_path"][-1]
            if now is None:
                segments.append({"kind": "transit", "agent_path": [start]})
            else:
                offset = _sub(tracked[now], tuple(start))
                segments.append({"kind": "transfer", "object": now, "offset": list(offset), "agent_path": [start]})
            carried = now
        if a != tuple(segments[-1]["agent_path"][-1]):
            segments[-1]["agent_path"].append(list(a))
        if carried is not None:
            tracked[carried] = _add(a, offset)
        for b in bodies:
            d = _norm(_sub(tracked[b], _xy(states[k], index[b])))
            if d > worst[0]:
                worst = (d, b, k)
    # A transit of a single point (the agent standing where the previous segment ended) says
    # nothing: left out, except a plan's only segment.
    segments = [s for s in segments if len(s["agent_path"]) > 1 or s["kind"] == "transfer"] or segments[:1]
    if worst[0] > p.fidelity_tol_m:
        raise ConversionError(
            f"the trajectory moves {worst[1]} {worst[0] * 1000:.1f} mm away from where rigid carries put it "
            f"(state {worst[2]}): not a sequence of transits and rigid carries")
    transfers = sum(1 for s in segments if s["kind"] == "transfer")
    plan = {"format_version": 1, "task": task, "planner": planner, "seed": int(seed),
            "planning_time_s": float(planning_time_s), "pnp_count": transfers, "segments": segments}
    report = {"steps": len(states) - 1, "transits": len(segments) - transfers, "transfers": transfers,
              "max_deviation_m": worst[0], "deviation_body": worst[1], "deviation_step": worst[2]}
    return plan, report


def describe(report):
    """One line about a conversion (for the run's log)."""
    line = (f"{report['steps']} steps -> {report['transits']} transits, {report['transfers']} transfers; "
            f"bodies within {report['max_deviation_m'] * 1e6:.2f} um of the trajectory")
    if report["deviation_body"]:
        line += f" (largest: {report['deviation_body']} at state {report['deviation_step']})"
    return line


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--trajectory", required=True, help="a recorded trajectory (JSON)")
    parser.add_argument("--plan-out", required=True, help="the plan to write")
    args = parser.parse_args(argv)
    try:
        with open(args.trajectory) as f:
            t = json.load(f)
        plan, report = fs_to_plan(t["frames"], t["states"], t["agent"], t["bodies"], task=t["task"],
                                  seed=t["seed"], planning_time_s=t["planning_time_s"])
    except (OSError, ValueError, KeyError) as e:
        print(f"fs_to_plan: {args.trajectory}: {e}", file=sys.stderr)
        return 2
    except ConversionError as e:
        print(f"fs_to_plan: {args.trajectory}: {e}", file=sys.stderr)
        return 1
    with open(args.plan_out, "w") as f:
        json.dump(plan, f)
    print(describe(report))
    return 0


if __name__ == "__main__":
    sys.exit(main())
