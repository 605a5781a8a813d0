#!/usr/bin/env python3
"""Trims a search trace of `segman_bench --dump-search` into the small test fixture beside it.

Made with (from a build folder; the planner's numbers can differ a little between runs, so
the tests check the values of this file, not of a fresh run):
  ./segman_bench --scene two-blocks --seed 1 --timeout 30 --dump-search /tmp/two-blocks.json
  python3 tests/plot/data/trim_search_dump.py /tmp/two-blocks.json \
      tests/plot/data/two-blocks-seed1.search.json

The result stays in the writer's format (lib/planner/phase2/search_dump.hpp, format_version 1)
and keeps every value it keeps exactly as written; only these parts are left out:
  - the trees' removal_path and segment keep every 10th point (and the last one);
  - the LOG polygons ("polygons") of relocations are kept only for the nodes listed in
    KEEP_POLYGONS (round, node id); elsewhere they are dropped, as the writer does when no
    pictures were recorded.
Arrays of numbers (points [x, y], id lists) are written on one line each, so that the file can
be read by hand.
"""
import json
import sys

KEEP_POLYGONS = {(0, 2), (1, 1)}


def thin(points, every=10):
    if len(points) <= 2:
        return points
    kept = points[::every]
    if kept[-1] != points[-1]:
        kept.append(points[-1])
    return kept


def dumps(value, indent=0):
    """JSON with one member or element a line, except that arrays of numbers, strings and the
    like (points, id lists, subsets) stay on one line."""
    pad, inner = " " * indent, " " * (indent + 1)
    if isinstance(value, dict):
        if not value:
            return "{}"
        members = [inner + json.dumps(k) + ": " + dumps(v, indent + 1) for k, v in value.items()]
        return "{\n" + ",\n".join(members) + "\n" + pad + "}"
    if isinstance(value, list):
        if all(not isinstance(v, (dict, list)) for v in value):
            return "[" + ", ".join(json.dumps(v) for v in value) + "]"
        return "[\n" + ",\n".join(inner + dumps(v, indent + 1) for v in value) + "\n" + pad + "]"
    return json.dumps(value)


def main(source, target):
    with open(source) as f:
        trace = json.load(f)
    assert trace["format"] == "segman-search-trace" and trace["format_version"] == 1
    for search in trace["rounds"]:
        for tree in search["trees"]:
            tree["removal_path"] = thin(tree["removal_path"])
            tree["segment"] = thin(tree["segment"])
        for node in search["nodes"]:
            if (search["round"], node["id"]) in KEEP_POLYGONS:
                continue
            for relocation in node["relocations"]:
                relocation.pop("polygons", None)
    text = dumps(trace)
    assert json.loads(text) == trace
    with open(target, "w") as f:
        f.write(text + "\n")


if __name__ == "__main__":
    main(*sys.argv[1:3])
