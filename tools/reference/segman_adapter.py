#!/usr/bin/env python3
"""The published SeGMan (Python, PyPI `robotic` 0.2.2) as an external planner of segman-bench.

    segman_adapter.py --scene SCENE --seed S --timeout T --plan-out PLAN.json
                      [--reference-src DIR] [--record FILE]

The external planner contract (docs/external-planners.md): exit 0 with a plan in PLAN.json,
exit 1 when there is none (the reason is the last line on stderr), any other code when the
adapter or the reference broke. Run it through tools/reference/reference-segman.sh, which picks
the virtual environment of tools/reference/setup.sh and a virtual display.

The reference's source (the folder holding its src/ and test/, a checkout of
github.com/CankutBoraTuncer/SeGMan) is given by --reference-src or SEGMAN_REFERENCE_SRC; it is
imported from there, never copied.

Per run, as the reference's test scripts run a task:
1. The scene as rai: SCENE itself when it is a .g file (the runner's `scene_format: rai`), else
   the JSON scene written by `segman_bench export-rai` (SEGMAN_BENCH, else segman_bench on PATH,
   else the checkout's build/segman_bench) into a temporary folder.
2. `C = ry.Config(); C.addFile(...)`; the agent (the `gripper` frame), the goal object
   (`movable_go`), the goal position (`goal` frame's x, y) and the obstacle list (the `movable_o`
   frames, the scene's movable obstacles) as export-rai marks them; the heatmap configuration
   `src/config/<task>/<task>-heatmap.g` of the reference where it has one for the task and the
   task has obstacles, else None (as the scripts of the tasks without one pass).
3. `SeGMan(C, C_hm, agent, object, goal, obstacles, 0).run()` (verbosity 0: it prints less and
   opens no viewer; the blocking view and display_solution calls of the scripts are left out).
4. Its trajectory `SeGMan.FS`, after the initial state, converted to a plan by fs_to_plan.py.

Python's and numpy's random generators are seeded with S; rai's own generator (the KOMO random
restarts, the RRT) keeps its default, which the reference does not expose.
"""

import argparse
import json
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from fs_to_plan import ConversionError, describe, fs_to_plan  # noqa: E402

# Exit codes of the contract.
SOLVED, NOT_SOLVED, BROKEN = 0, 1, 3
FRAME = re.compile(r"^(\S+) \((\S+)\) \{(.*)\}\s*$")


def fail(code, message):
    print(message, file=sys.stderr, flush=True)
    sys.exit(code)


def segman_bench():
    if os.environ.get("SEGMAN_BENCH"):
        return os.environ["SEGMAN_BENCH"]
    found = shutil.which("segman_bench")
    if found:
        return found
    built = HERE.parent.parent / "build" / "segman_bench"
    if built.is_file():
        return str(built)
    fail(BROKEN, "reference-segman: segman_bench not found (set SEGMAN_BENCH) to write the scene as rai")


def rai_scene(scene, folder):
    """The .g file of `scene` (itself, or written by export-rai into `folder`)."""
    if scene.suffix == ".g":
        return scene
    out = Path(folder) / (scene.stem + ".g")
    r = subprocess.run([segman_bench(), "export-rai", str(scene), "--out", str(out)],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        why = (r.stderr.strip().splitlines() or ["export-rai failed"])[-1]
        fail(NOT_SOLVED, f"reference-segman: the scene cannot be written as rai: {why}")
    return out


def read_marks(g_file):
    """Task, agent, goal objects, goal frames, obstacles and bodies of a file export-rai wrote."""
    marks = {"task": None, "agent": None, "objects": [], "goals": [], "obstacles": [], "bodies": []}
    with open(g_file) as f:
        lines = f.read().splitlines()
    if lines and lines[0].startswith("# ") and "written by segman_bench export-rai" in lines[0]:
        marks["task"] = lines[0][2:].split(" ")[0]
    for line in lines:
        m = FRAME.match(line)
        if not m:
            continue
        name, body = m.group(1), m.group(3)
        if "logical:{gripper}" in body:
            marks["agent"] = name
        if "logical:{movable_go}" in body:
            marks["objects"].append(name)
        if "logical:{movable_o}" in body:
            marks["obstacles"].append(name)
        if "logical:{goal}" in body:
            marks["goals"].append(name)
        if "joint:rigid" in body:
            marks["bodies"].append(name)
    if not marks["task"] or not marks["agent"] or not marks["goals"]:
        fail(BROKEN, f"reference-segman: {g_file} is not a scene written by segman_bench export-rai")
    return marks


def main():
    parser = argparse.ArgumentParser(description="the published SeGMan as an external planner")
    parser.add_argument("--scene", required=True, type=Path)
    parser.add_argument("--seed", required=True, type=int)
    parser.add_argument("--timeout", required=True, type=float)
    parser.add_argument("--plan-out", required=True, type=Path)
    parser.add_argument("--reference-src", default=os.environ.get("SEGMAN_REFERENCE_SRC", ""),
                        help="the reference's source folder (default: $SEGMAN_REFERENCE_SRC)")
    parser.add_argument("--record", type=Path,
                        help="also write the trajectory (for fs_to_plan.py --trajectory); with "
                             "SEGMAN_REFERENCE_RECORD=1, next to the plan as PLAN.reference-fs.json")
    args = parser.parse_args()
    if args.record is None and os.environ.get("SEGMAN_REFERENCE_RECORD") == "1":
        args.record = args.plan_out.with_suffix(".reference-fs.json")

    src = Path(args.reference_src) if args.reference_src else None
    if src is None or not (src / "src" / "SeGMan.py").is_file():
        fail(BROKEN, "reference-segman: give the reference's source folder (holding src/SeGMan.py) "
                     "in SEGMAN_REFERENCE_SRC or --reference-src")
    args.scene, args.plan_out = args.scene.resolve(), args.plan_out.resolve()
    if args.record:
        args.record = args.record.resolve()
    src = src.resolve()
    with tempfile.TemporaryDirectory(prefix="reference-segman-") as tmp:
        os.chdir(tmp)  # rai writes its log (z.log.global) into the current folder
        g_file = rai_scene(args.scene, tmp)
        marks = read_marks(g_file)
        if len(marks["objects"]) != 1:
            fail(NOT_SOLVED, f"reference-segman: the published SeGMan moves one goal object; "
                             f"{marks['task']} has {len(marks['objects'])}")
        task, agent, obj, goal = marks["task"], marks["agent"], marks["objects"][0], marks["goals"][0]
        heatmap = src / "src" / "config" / task / f"{task}-heatmap.g"

        sys.path.insert(0, str(src))
        import numpy as np
        import robotic as ry
        from src.SeGMan import SeGMan

        random.seed(args.seed)
        np.random.seed(args.seed % 2**32)
        C = ry.Config()
        C.addFile(str(g_file))
        C_hm = None
        if marks["obstacles"] and heatmap.is_file():
            C_hm = ry.Config()
            C_hm.addFile(str(heatmap))
        frames = list(C.getFrameNames())
        initial = C.getFrameState()
        goal_xy = C.getFrame(goal).getPosition()[0:2]
        print(f"reference-segman: {task}: agent {agent}, object {obj}, goal {list(goal_xy)}, "
              f"obstacles {marks['obstacles']}, heatmap {heatmap.name if C_hm else None}", flush=True)

        segman = SeGMan(C, C_hm, agent, obj, goal_xy, list(marks["obstacles"]), 0)
        start = time.monotonic()
        try:
            outcome = segman.run()
        except Exception as e:  # the reference broke: a crash of the planner, not a failure
            fail(BROKEN, f"reference-segman: SeGMan.run raised {type(e).__name__}: {e}")
        seconds = time.monotonic() - start
        solved = outcome[0] if isinstance(outcome, tuple) else bool(outcome)
        if not solved:
            fail(NOT_SOLVED, f"reference-segman: SeGMan found no solution ({seconds:.2f} s)")
        reported_pnp = outcome[2] if isinstance(outcome, tuple) and len(outcome) > 2 else None

    states = [initial.tolist()] + [s.tolist() for s in segman.FS]
    bodies = marks["bodies"]
    if args.record:
        with open(args.record, "w") as f:
            json.dump({"task": task, "seed": args.seed, "planning_time_s": seconds, "frames": frames,
                       "agent": agent, "bodies": bodies, "states": states}, f)
    try:
        plan, report = fs_to_plan(frames, states, agent, bodies, task=task, seed=args.seed,
                                  planning_time_s=seconds)
    except ConversionError as e:
        fail(NOT_SOLVED, f"reference-segman: SeGMan claimed a solution ({seconds:.2f} s), but {e}")
    with open(args.plan_out, "w") as f:
        json.dump(plan, f)
    print(f"reference-segman: solved in {seconds:.3f} s (SeGMan's count: {reported_pnp} pick-place "
          f"sequences); {describe(report)}", flush=True)
    return SOLVED


if __name__ == "__main__":
    sys.exit(main())
