#!/usr/bin/env python3
"""An example external planner for segman-bench (docs/external-planners.md), standard library only.

The contract: called as
    lattice_planner.py --scene SCENE.json --seed S --timeout T --plan-out PLAN.json
it writes a plan in the project's plan format (docs/formats.md, "Plans") and exits 0, or exits 1
with the reason on the last line of stderr.

What it does: one transit and one straight carry, no obstacle ever moved. It picks a grasp on one
of the four sides of the goal object (the agent disc touching it), searches a square lattice with
A* for the agent alone (start -> grasp) and for the agent with the object at the grasp offset
(grasp -> the pose that puts the object's centre on the goal centre), and writes the two paths.
Every other body stays where it is, so a task that needs an obstacle moved, a rotation or a
re-grasp fails, honestly, saying how many grasps did not fit at the goal or found no path. With several goal objects it moves the first only, and
says so. The seed is unused: the search is deterministic.

Collision rules, exact for the scene's axis-aligned rounded boxes and the disc agent: every lattice
node keeps a clearance of at least `node_clearance` to every wall and standing body, which by the
1-Lipschitz bound of signed distance along an edge keeps at least node_clearance - h*sqrt(2)/2 > 0
along every edge between neighbours; the short edges off the lattice (to the grasp and from it)
are checked at points `sample` apart.
"""
import argparse
import heapq
import json
import math
import sys
import time

# The lattice: spacing (m) and clearance (m) of every node; clearance > spacing * sqrt(2) / 2, so
# that edges between free neighbours are free (this example's choice: fine enough for the 15
# tasks' corridors, coarse enough for Python).
SPACING = 0.02
NODE_CLEARANCE = 0.016
# Spacing (m) of the checks along the edges off the lattice, and the clearance they keep (m).
SAMPLE = 0.002
EDGE_CLEARANCE = 0.002
# How close (m) the agent may come to the goal object on its last edge before the grasp: the
# touch itself is within 0.1 mm, the validator's touch tolerance 1 mm.
TOUCH_SLACK = 0.0005
# How far (in lattice steps) the search looks for a node to join the grasp or the start.
JOIN_STEPS = 4


class Fail(Exception):
    """Not solved: the message is the reason."""


def rounded_box_distance(p, center, half, corner):
    """Signed distance from point p to an axis-aligned rounded box (centre, half extents, radius)."""
    qx = abs(p[0] - center[0]) - (half[0] - corner)
    qy = abs(p[1] - center[1]) - (half[1] - corner)
    outside = math.hypot(max(qx, 0.0), max(qy, 0.0))
    inside = min(max(qx, qy), 0.0)
    return outside + inside - corner


class Shape:
    """A rounded box at a fixed place: centre, half extents, corner radius."""

    def __init__(self, center, size, corner):
        self.center = (center[0], center[1])
        self.half = (size[0] / 2.0, size[1] / 2.0)
        self.corner = corner


def disc_to_box(p, radius, box):
    return rounded_box_distance(p, box.center, box.half, box.corner) - radius


def box_to_box(center, half, corner, box):
    """Signed distance between two axis-aligned rounded boxes (their Minkowski difference)."""
    core = (half[0] - corner + box.half[0] - box.corner, half[1] - corner + box.half[1] - box.corner)
    return rounded_box_distance(center, box.center, (core[0], core[1]), 0.0) - corner - box.corner


class World:
    def __init__(self, scene, goal_object):
        self.lo = scene["arena"]["min"]
        self.hi = scene["arena"]["max"]
        self.radius = scene["agent"]["radius"]
        self.start = tuple(scene["agent"]["position"])
        self.walls = [Shape(w["center"], w["size"], w["corner_radius"]) for w in scene["walls"]]
        self.bodies = {}
        for body in scene["bodies"]:
            x, y = body["position"]
            self.bodies[body["name"]] = [
                Shape((x + p["center"][0], y + p["center"][1]), p["size"], p["corner_radius"])
                for p in body["parts"]]
        self.object = goal_object
        # The object's parts relative to its origin.
        ox, oy = next(b["position"] for b in scene["bodies"] if b["name"] == goal_object)
        self.object_origin = (ox, oy)
        self.parts = [((s.center[0] - ox, s.center[1] - oy), s.half, s.corner)
                      for s in self.bodies[goal_object]]
        self.standing = self.walls + [s for n, b in self.bodies.items() if n != goal_object for s in b]
        self.everything = self.walls + [s for b in self.bodies.values() for s in b]

    def agent_clearance(self, p, with_object):
        """Clearance of the agent alone at p (the goal object an obstacle too when with_object)."""
        lo, hi, r = self.lo, self.hi, self.radius
        d = min(p[0] - r - lo[0], hi[0] - p[0] - r, p[1] - r - lo[1], hi[1] - p[1] - r)
        for s in (self.everything if with_object else self.standing):
            d = min(d, disc_to_box(p, r, s))
        return d

    def carry_clearance(self, p, offset):
        """Clearance of the agent at p carrying the goal object at `offset` (object origin - p)."""
        d = self.agent_clearance(p, with_object=False)
        o = (p[0] + offset[0], p[1] + offset[1])
        for rel, half, corner in self.parts:
            c = (o[0] + rel[0], o[1] + rel[1])
            d = min(d, c[0] - half[0] - self.lo[0], self.hi[0] - c[0] - half[0],
                    c[1] - half[1] - self.lo[1], self.hi[1] - c[1] - half[1])
            for s in self.standing:
                d = min(d, box_to_box(c, half, corner, s))
        return d

    def object_distance(self, p):
        """Signed distance of the agent disc at p to the goal object where it lies."""
        return min(disc_to_box(p, self.radius, s) for s in self.bodies[self.object])


def segment_clear(a, b, clearance_at, clearance):
    """Whether clearance_at stays >= clearance at points SAMPLE apart on a -> b."""
    n = max(1, math.ceil(math.dist(a, b) / SAMPLE))
    return all(clearance_at((a[0] + (b[0] - a[0]) * i / n, a[1] + (b[1] - a[1]) * i / n)) >= clearance
               for i in range(n + 1))


def grasps(world):
    """Agent positions touching the goal object on its four sides (middle of its bounding box)."""
    xs = [world.object_origin[0] + rel[0] + sx * half[0] for rel, half, _ in world.parts for sx in (-1, 1)]
    ys = [world.object_origin[1] + rel[1] + sy * half[1] for rel, half, _ in world.parts for sy in (-1, 1)]
    mid = ((min(xs) + max(xs)) / 2.0, (min(ys) + max(ys)) / 2.0)
    r = world.radius
    for direction, p in (((-1, 0), (min(xs) - r, mid[1])), ((1, 0), (max(xs) + r, mid[1])),
                         ((0, -1), (mid[0], min(ys) - r)), ((0, 1), (mid[0], max(ys) + r))):
        # Slide towards the object until the disc touches it (signed distance 0 within 0.1 mm).
        for _ in range(50):
            d = world.object_distance(p)
            if abs(d) < 1e-4:
                break
            p = (p[0] - direction[0] * d, p[1] - direction[1] * d)
        if abs(world.object_distance(p)) < 1e-4:
            yield p


def lattice_search(origin, start, goal, clearance_at, deadline, goal_clearance_at=None):
    """A* on the lattice through `origin` (8-connected, spacing SPACING) from point `start` to point
    `goal` (both joined to the lattice by a straight edge keeping EDGE_CLEARANCE, by
    goal_clearance_at >= 0 for the goal's when given). Returns the polyline or None."""
    def point(n):
        return (origin[0] + n[0] * SPACING, origin[1] + n[1] * SPACING)

    free_cache = {}

    def free(n):
        if n not in free_cache:
            free_cache[n] = clearance_at(point(n)) >= NODE_CLEARANCE
        return free_cache[n]

    def joins(p, at, clearance):
        base = (round((p[0] - origin[0]) / SPACING), round((p[1] - origin[1]) / SPACING))
        for i in range(-JOIN_STEPS, JOIN_STEPS + 1):
            for j in range(-JOIN_STEPS, JOIN_STEPS + 1):
                n = (base[0] + i, base[1] + j)
                if free(n) and segment_clear(p, point(n), at, clearance):
                    yield n

    if goal_clearance_at is None:
        targets = set(joins(goal, clearance_at, EDGE_CLEARANCE))
    else:
        targets = set(joins(goal, goal_clearance_at, 0.0))
    if not targets:
        return None
    frontier, came, cost = [], {}, {}
    for n in joins(start, clearance_at, EDGE_CLEARANCE):
        g = math.dist(start, point(n))
        if g < cost.get(n, math.inf):
            cost[n], came[n] = g, None
            heapq.heappush(frontier, (g + math.dist(point(n), goal), g, n))
    steps = [(i, j) for i in (-1, 0, 1) for j in (-1, 0, 1) if (i, j) != (0, 0)]
    while frontier:
        if time.monotonic() > deadline:
            raise Fail("gave up at the timeout")
        _, g, n = heapq.heappop(frontier)
        if g > cost[n]:
            continue
        if n in targets:
            path = [goal]
            while n is not None:
                path.append(point(n))
                n = came[n]
            path.append(start)
            return simplify(path[::-1])
        for step in steps:
            m = (n[0] + step[0], n[1] + step[1])
            gm = g + SPACING * math.hypot(*step)
            if gm < cost.get(m, math.inf) and free(m):
                cost[m], came[m] = gm, n
                heapq.heappush(frontier, (gm + math.dist(point(m), goal), gm, m))
    return None


def simplify(path):
    """Drops the points in the middle of straight runs (the path stays the same)."""
    out = [path[0]]
    for i in range(1, len(path) - 1):
        a, b, c = out[-1], path[i], path[i + 1]
        cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
        if abs(cross) > 1e-12 or math.dist(a, b) < 1e-12:
            out.append(b)
    out.append(path[-1])
    return [list(p) for p in out]


def plan(scene, deadline):
    if "goal_objects" in scene:
        if not scene["goal_objects"]:
            raise Fail("the scene has no goal object")
        target = scene["goal_objects"][0]
        obj, goal = target["object"], target["goal"]["center"]
        several = len(scene["goal_objects"]) > 1
    else:
        obj, goal, several = scene["goal_object"], scene["goal"]["center"], False
    if several:
        raise Fail("several goal objects: this example carries one")
    world = World(scene, obj)
    tried, blocked_goal, no_carry, no_transit = 0, 0, 0, 0
    for grasp in grasps(world):
        tried += 1
        offset = (world.object_origin[0] - grasp[0], world.object_origin[1] - grasp[1])
        end = (goal[0] - offset[0], goal[1] - offset[1])
        if world.carry_clearance(end, offset) < EDGE_CLEARANCE:
            blocked_goal += 1
            continue
        carry = lattice_search(end, grasp, end, lambda p: world.carry_clearance(p, offset), deadline)
        if carry is None:
            no_carry += 1
            continue
        # The last edge ends touching the object: it may come as close as touching, no closer.
        transit = lattice_search(
            world.start, world.start, grasp, lambda p: world.agent_clearance(p, with_object=True),
            deadline, lambda p: min(world.agent_clearance(p, with_object=False) - EDGE_CLEARANCE,
                                    world.object_distance(p) + TOUCH_SLACK))
        if transit is None:
            no_transit += 1
            continue
        return [{"kind": "transit", "agent_path": transit},
                {"kind": "transfer", "object": obj, "offset": list(offset), "agent_path": carry}]
    raise Fail(f"no plan with one straight carry and no obstacle moved: of {tried} side grasps, "
               f"{blocked_goal} do not fit at the goal, {no_carry} have no carry path, "
               f"{no_transit} no transit path")


def main():
    started = time.monotonic()
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", required=True)
    parser.add_argument("--seed", type=int, required=True)
    parser.add_argument("--timeout", type=float, required=True)
    parser.add_argument("--plan-out", required=True)
    args = parser.parse_args()
    with open(args.scene) as f:
        scene = json.load(f)
    try:
        segments = plan(scene, started + args.timeout)
    except Fail as e:
        print(e, file=sys.stderr)
        return 1
    document = {"format_version": 1, "task": scene["task"], "planner": "lattice-example",
                "seed": args.seed, "planning_time_s": time.monotonic() - started,
                "pnp_count": 1, "segments": segments}
    with open(args.plan_out, "w") as f:
        json.dump(document, f, indent=1)
        f.write("\n")
    print(f"carried {segments[1]['object']} with {len(segments[1]['agent_path'])} points", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
