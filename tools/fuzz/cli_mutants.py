#!/usr/bin/env python3
"""Command-line mutant campaign: hostile input through the real segman_bench binary.

Takes the committed inputs as seeds (scenes, plans, rai .g files), derives mutants from them
with structure-aware mutations, runs the binary on each with a timeout, and classifies every
outcome. The rule for bad input (docs/design.md, "Input limits"): exit code 2 and exactly one
line on stderr that names the file; valid input may exit 0 (or 1, a negative answer, with one
line on stdout). Anything else is a failure and is kept under OUT/failures/CLASS/ with the
command that reproduces it.

Mutant i of a kind depends only on (--seed, kind, i): the same command makes the same mutants in
any order and with any --jobs, and `--kinds K --first I --count 1` makes mutant I again.

    tools/fuzz/cli_mutants.py --binary build-asan/segman_bench --count 10000 --out fuzz-work/cli

Kinds and what runs for each mutant:
  scene  `inspect --scene MUTANT`, then the planning run `--scene MUTANT --seed 1 --timeout T`
  plan   `validate --scene TASK --plan MUTANT` (TASK: the scene the seed plan was made for)
  rai    `import-rai MUTANT --out OUT.json` (sometimes with hostile --agent/--object/... options),
         then `inspect --scene OUT.json` when the import succeeded

Python 3 standard library only.
"""

import argparse
import concurrent.futures
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

# ----------------------------------------------------------------------------------------------
# A JSON tree that can hold what Python's json cannot write: duplicate keys, raw bytes in strings
# (invalid UTF-8), raw tokens (NaN, 1e999, 0x10). Objects are Obj (a list of [key, value] pairs).


class Obj(list):
    """A JSON object as a list of [key, value] pairs (keys may repeat)."""


class Raw:
    """Bytes written verbatim in place of a value (not valid JSON, or a number Python rounds)."""

    def __init__(self, data):
        self.data = data


class RawStr:
    """A string whose bytes are written between quotes unescaped (control bytes, bad UTF-8)."""

    def __init__(self, data):
        self.data = data


def parse_tree(text):
    return json.loads(text, object_pairs_hook=lambda pairs: Obj([list(p) for p in pairs]))


def dump_key(key):
    if isinstance(key, RawStr):
        return b'"' + key.data + b'"'
    return json.dumps(key).encode()


def dump_tree(node, out, indent, level=0, memo=None):
    """Serialises the tree (nesting past the seeds' few levels is added as Raw text). Grown
    arrays hold one element many times over: `memo` writes each shared container once."""
    if isinstance(node, list):
        memo = {} if memo is None else memo
        key = (id(node), level)
        if key in memo:
            out.append(memo[key])
            return
        part = []
        dump_container(node, part, indent, level, memo)
        memo[key] = b"".join(part)
        out.append(memo[key])
        return
    if isinstance(node, Raw):
        out.append(node.data)
    elif isinstance(node, RawStr):
        out.append(b'"' + node.data + b'"')
    elif isinstance(node, float):
        out.append(repr(node).encode() if node == node and abs(node) != float("inf") else b"0")
    else:
        out.append(json.dumps(node).encode())


def dump_container(node, out, indent, level, memo):
    nl = b"\n" + b" " * (indent * (level + 1)) if indent else b""
    close_nl = b"\n" + b" " * (indent * level) if indent else b""
    if isinstance(node, Obj):
        if not node:
            out.append(b"{}")
            return
        out.append(b"{")
        for i, (k, v) in enumerate(node):
            out.append((b"," if i else b"") + nl + dump_key(k) + (b": " if indent else b":"))
            dump_tree(v, out, indent, level + 1, memo)
        out.append(close_nl + b"}")
    else:
        if not node:
            out.append(b"[]")
            return
        out.append(b"[")
        for i, v in enumerate(node):
            out.append((b"," if i else b"") + (nl if indent and isinstance(v, (Obj, list)) else b""))
            dump_tree(v, out, indent, level + 1, memo)
        out.append(b"]")


def to_bytes(tree, rng):
    out = []
    dump_tree(tree, out, rng.choice([0, 2]))
    return b"".join(out) + b"\n"


def containers(node, path=()):
    """Every (container, path) of the tree, the root first."""
    found = []
    stack = [(node, path)]
    while stack:
        n, p = stack.pop()
        if isinstance(n, Obj):
            found.append((n, p))
            for i, (_, v) in enumerate(n):
                stack.append((v, p + (i,)))
        elif isinstance(n, list):
            found.append((n, p))
            for i, v in enumerate(n):
                stack.append((v, p + (i,)))
    return found


def slots(tree):
    """Every place a value sits: (container, index)."""
    return [(c, i) for c, _ in containers(tree) for i in range(len(c))]


def get_slot(c, i):
    return c[i][1] if isinstance(c, Obj) else c[i]


def set_slot(c, i, v):
    if isinstance(c, Obj):
        c[i][1] = v
    else:
        c[i] = v


HUGE_NUMBERS = [
    Raw(b"1e308"), Raw(b"-1e308"), Raw(b"1e309"), Raw(b"-1e309"), Raw(b"1e-320"), Raw(b"-0.0"),
    Raw(b"0"), Raw(b"-1"), Raw(b"-2147483649"), Raw(b"2147483648"), Raw(b"4294967296"),
    Raw(b"9223372036854775807"), Raw(b"9223372036854775808"), Raw(b"-9223372036854775808"),
    Raw(b"-9223372036854775809"), Raw(b"18446744073709551615"), Raw(b"18446744073709551616"),
    Raw(b"123456789012345678901234567890"), Raw(b"1e22"), Raw(b"9007199254740993"),
    Raw(b"0.1e-400"), Raw(b"1" + b"0" * 400), Raw(b"-" + b"9" * 400 + b".5"), Raw(b"999.9999"),
    Raw(b"1000.0000001"), Raw(b"-1000.0000001"), Raw(b"1e3"), Raw(b"4.9e-324"),
]
BAD_TOKENS = [
    Raw(b"NaN"), Raw(b"nan"), Raw(b"Infinity"), Raw(b"-Infinity"), Raw(b"inf"), Raw(b"0x10"),
    Raw(b"01"), Raw(b"+1"), Raw(b".5"), Raw(b"1."), Raw(b"1e"), Raw(b"--1"), Raw(b"undefined"),
    Raw(b"True"), Raw(b"'single'"), Raw(b"\"unterminated"), Raw(b""), Raw(b"\x00"),
]
NAN_STRINGS = ["NaN", "nan", "Infinity", "-Infinity", "1e999", "-0", "0x1p3", "1,5", " 1", "null"]
ODD_TEXT = [
    "", " ", "a\nb", "line1\r\nline2", "tab\there", "\x1b[2J\x1b[31mred", "\x00nul", "\x7f",
    "\u202eevil", "\ud800", "\udfff", "\ufeffbom", "ünïcödé", "\U0001f600", "'quote'", "\"dq\"",
    "back\\slash", "%s%n%x", "{}", "../../etc/passwd", "a" * 1000, "\n" * 50, "x" * 100000,
]
RAW_STRINGS = [
    RawStr(b"\xff\xfe"), RawStr(b"caf\xe9"), RawStr(b"\xc0\xaf"), RawStr(b"\xed\xa0\x80"),
    RawStr(b"\xf4\x90\x80\x80"), RawStr(b"a\nb"), RawStr(b"a\x01b"), RawStr(b"\x80"),
    RawStr(b"tab\tin"), RawStr(b"\xe2\x82"),
]


GROWTH = ("grow-array", "grow-top-array", "copy-frames", "duplicate-line", "many-attributes",
          "include-bomb", "deep-nesting", "deep-braces")


def growth_last(ops):
    """The chosen mutations with at most one that makes the input much larger, applied last: the
    others then work on a seed-sized input (fast), and the growth is not multiplied."""
    small = [op for op in ops if op[0] not in GROWTH]
    growth = [op for op in ops if op[0] in GROWTH]
    return small + growth[:1]


def minimal_copy(node):
    """`node` with every array cut to its first element (a segment to one point, a body to one
    part), objects kept whole."""
    if isinstance(node, Obj):
        return Obj([[k, minimal_copy(v)] for k, v in node])
    if isinstance(node, list):
        return [minimal_copy(node[0])] if node else []
    return node


def random_scalar(rng):
    r = rng.random()
    if r < 0.2:
        return rng.choice(HUGE_NUMBERS)
    if r < 0.3:
        return rng.choice(BAD_TOKENS)
    if r < 0.45:
        return rng.choice(NAN_STRINGS)
    if r < 0.6:
        return rng.choice(ODD_TEXT)
    if r < 0.7:
        return rng.choice(RAW_STRINGS)
    return rng.choice([None, True, False, 0, 1, -1, 0.5, -0.5, 2, 3, 1e3, -1e3, 1e-9, [], Obj(),
                       [0.0], [0.0, 0.0, 0.0], [[0.0, 0.0]], Obj([["x", 1]]), "x", "transfer",
                       "transit", "obj", "ego", "goal", "m", "mm", "with-obstacle"])


def nest(value, depth, rng):
    """`value` wrapped in `depth` levels of arrays or objects, built as raw text."""
    opener, closer = rng.choice([(b"[", b"]"), (b'{"a":', b"}"), (b'{"format_version":', b"}")])
    out = []
    dump_tree(value, out, 0)
    return Raw(opener * depth + b"".join(out) + closer * depth)


def mutate_number(x, rng):
    choices = [lambda: -x, lambda: x * 1.0000001, lambda: x + rng.uniform(-0.5, 0.5),
               lambda: x * rng.choice([0, 10, 100, 1e3, 1e6, -1]), lambda: x + 1e-9,
               lambda: float(int(x)) if abs(x) < 1e15 else x, lambda: rng.choice(HUGE_NUMBERS),
               lambda: x + rng.choice([1, -1, 2, 1000])]
    return rng.choice(choices)()


def mutate_string(s, rng):
    choices = [lambda: s + rng.choice(["\n", "\r\n", "\t", "\x1b", "\x00", "\u2028", "\x7f"]),
               lambda: s[: len(s) // 2] + "\n" + s[len(s) // 2:], lambda: "",
               lambda: s * rng.choice([2, 100, 10000]), lambda: s.upper(), lambda: s + " ",
               lambda: RawStr(s.encode("utf-8", "surrogatepass") + rng.choice(RAW_STRINGS).data),
               lambda: rng.choice(ODD_TEXT), lambda: rng.choice(NAN_STRINGS), lambda: s[:-1],
               lambda: s + "_" + str(rng.randint(0, 9))]
    return rng.choice(choices)()


class ByteOps:
    """The byte-level mutations both mutators share (`self.rng` draws them)."""

    def truncate(self, data):
        return data[: self.rng.randrange(len(data) + 1)]

    def flip_bytes(self, data):
        b = bytearray(data)
        for _ in range(self.rng.choice([1, 1, 2, 8])):
            if b:
                b[self.rng.randrange(len(b))] ^= 1 << self.rng.randrange(8)
        return bytes(b)


class JsonMutator(ByteOps):
    """Structure-aware mutations of one JSON document (its tree), plus byte-level ones."""

    def __init__(self, rng, donors):
        self.rng = rng
        self.donors = donors  # other parsed seeds of the same kind, for splicing

    def mutate(self, text):
        rng = self.rng
        try:
            tree = parse_tree(text)
        except ValueError:  # a seed that is not JSON (a hostile one): bytes only
            name, op = rng.choice(self.BYTE_OPS)
            return op(self, text), [name]
        applied = []
        if rng.random() < 0.3:
            # One small change that keeps the document well-formed: what reaches the checks
            # after parsing, and the planner or the validator when those pass.
            ops = [rng.choice(self.GENTLE_OPS)]
        else:
            ops = growth_last([rng.choice(self.TREE_OPS) for _ in range(rng.choice([1, 1, 1, 2, 2, 3]))])
        for name, op in ops:
            tree = op(self, tree)
            applied.append(name)
        if applied[0].startswith("gentle"):
            return to_bytes(tree, rng), applied
        data = to_bytes(tree, rng)
        if rng.random() < 0.12:
            name, op = rng.choice(self.BYTE_OPS)
            data = op(self, data)
            applied.append(name)
        return data, applied

    # --- tree mutations -----------------------------------------------------------------------
    def objects(self, tree):
        return [c for c, _ in containers(tree) if isinstance(c, Obj)]

    def delete_key(self, tree):
        objs = [o for o in self.objects(tree) if o]
        if objs:
            o = self.rng.choice(objs)
            del o[self.rng.randrange(len(o))]
        return tree

    def duplicate_key(self, tree):
        objs = [o for o in self.objects(tree) if o]
        if objs:
            o = self.rng.choice(objs)
            k, v = o[self.rng.randrange(len(o))]
            replacement = v if self.rng.random() < 0.5 else random_scalar(self.rng)
            o.insert(self.rng.randrange(len(o) + 1), [k, replacement])
        return tree

    def rename_key(self, tree):
        objs = [o for o in self.objects(tree) if o]
        if objs:
            o = self.rng.choice(objs)
            pair = o[self.rng.randrange(len(o))]
            k = pair[0] if isinstance(pair[0], str) else "k"
            pair[0] = self.rng.choice([k.upper(), k + " ", " " + k, k + "\n", "", k[:-1],
                                       RawStr(k.encode() + b"\xff"), k + "\x00", "\u0130" + k])
        return tree

    def add_key(self, tree):
        objs = self.objects(tree)
        if objs:
            o = self.rng.choice(objs)
            o.append([self.rng.choice(["extra", "generator", "pnp_count", "units", "offset",
                                       "object", "colour\nred", "", "\x1b[1m"]),
                      random_scalar(self.rng)])
        return tree

    def change_type(self, tree):
        s = slots(tree)
        if s:
            c, i = self.rng.choice(s)
            set_slot(c, i, random_scalar(self.rng))
        return tree

    def tweak_scalar(self, tree):
        """A small, often still valid change: the kind that reaches the checks after parsing."""
        s = [(c, i) for c, i in slots(tree)
             if isinstance(get_slot(c, i), (int, float, str)) and not isinstance(get_slot(c, i), bool)]
        if s:
            for _ in range(self.rng.choice([1, 1, 2, 5])):
                c, i = self.rng.choice(s)
                v = get_slot(c, i)
                if not isinstance(v, (int, float, str)) or isinstance(v, bool):
                    continue  # an earlier round of this loop made it a raw token
                set_slot(c, i, mutate_string(v, self.rng) if isinstance(v, str)
                         else mutate_number(float(v), self.rng))
        return tree

    def tweak_numbers_gently(self, tree):
        """Perturbs many coordinates a little: geometry that still parses, may now overlap."""
        s = [(c, i) for c, i in slots(tree)
             if isinstance(get_slot(c, i), float) or (isinstance(get_slot(c, i), int)
                                                       and not isinstance(get_slot(c, i), bool))]
        if s:
            scale = self.rng.choice([1e-6, 1e-3, 0.05, 0.3])
            for c, i in self.rng.sample(s, min(len(s), self.rng.randint(1, 20))):
                v = get_slot(c, i)
                if isinstance(v, float):
                    set_slot(c, i, v + self.rng.uniform(-scale, scale))
        return tree

    def gentle_geometry(self, tree):
        """A millimetre or a few centimetres on a few coordinates."""
        s = [(c, i) for c, i in slots(tree) if isinstance(get_slot(c, i), float)]
        if s:
            scale = self.rng.choice([1e-4, 1e-3, 0.01, 0.05])
            for c, i in self.rng.sample(s, min(len(s), self.rng.randint(1, 4))):
                set_slot(c, i, get_slot(c, i) + self.rng.uniform(-scale, scale))
        return tree

    def gentle_reorder(self, tree):
        arrays = [c for c, _ in containers(tree)
                  if isinstance(c, list) and not isinstance(c, Obj) and len(c) > 1]
        if arrays:
            self.rng.shuffle(self.rng.choice(arrays))
        return tree

    def negative_count(self, tree):
        s = [(c, i) for c, i in slots(tree)
             if isinstance(get_slot(c, i), int) and not isinstance(get_slot(c, i), bool)]
        if s:
            c, i = self.rng.choice(s)
            set_slot(c, i, self.rng.choice([-1, -2**31, -2**63, Raw(b"-0"), -get_slot(c, i) - 1]))
        return tree

    def huge_number(self, tree):
        s = [(c, i) for c, i in slots(tree) if isinstance(get_slot(c, i), (int, float))]
        if s:
            c, i = self.rng.choice(s)
            set_slot(c, i, self.rng.choice(HUGE_NUMBERS + BAD_TOKENS[:6]))
        return tree

    def odd_string(self, tree):
        s = [(c, i) for c, i in slots(tree) if isinstance(get_slot(c, i), str)]
        if s:
            c, i = self.rng.choice(s)
            set_slot(c, i, self.rng.choice(ODD_TEXT + RAW_STRINGS + NAN_STRINGS))
        return tree

    def deep_nesting(self, tree):
        s = slots(tree)
        depth = self.rng.choice([30, 31, 32, 33, 64, 1000, 100000])
        if s:
            c, i = self.rng.choice(s)
            set_slot(c, i, nest(get_slot(c, i), depth, self.rng))
        return tree

    def grow_array(self, tree):
        arrays = [c for c, _ in containers(tree) if isinstance(c, list) and not isinstance(c, Obj) and c]
        if arrays:
            a = self.rng.choice(arrays)
            n = self.rng.choice([1, 2, 10, 63, 64, 65, 1000, 9999, 10001, 100001])
            element = a[self.rng.randrange(len(a))]
            # Shared references are fine: serialisation only reads the tree.
            a.extend([element] * n)
        return tree

    def grow_top_array(self, tree):
        """Many copies of an element of a top-level array (walls, bodies, segments), each cut to
        its first point or part: counts at and past the caps in a file the size cap lets in."""
        tops = [c for c, p in containers(tree)
                if isinstance(c, list) and not isinstance(c, Obj) and c and len(p) <= 2]
        if tops:
            a = self.rng.choice(tops)
            element = minimal_copy(a[self.rng.randrange(len(a))])
            a.extend([element] * self.rng.choice([64, 65, 10000, 10001, 50000, 99999, 100000, 100001]))
        return tree

    def shrink_array(self, tree):
        arrays = [c for c, _ in containers(tree) if isinstance(c, list) and not isinstance(c, Obj) and c]
        if arrays:
            a = self.rng.choice(arrays)
            r = self.rng.random()
            if r < 0.4:
                del a[self.rng.randrange(len(a))]
            elif r < 0.6:
                a.clear()
            elif r < 0.8:
                del a[self.rng.randrange(len(a)):]
            else:
                self.rng.shuffle(a)
        return tree

    def swap_values(self, tree):
        s = slots(tree)
        if len(s) > 1:
            (c1, i1), (c2, i2) = self.rng.sample(s, 2)
            v1, v2 = get_slot(c1, i1), get_slot(c2, i2)
            try:
                set_slot(c1, i1, v2)
                set_slot(c2, i2, v1)
            except IndexError:
                pass
        return tree

    def splice(self, tree):
        if not self.donors:
            return tree
        donor = parse_tree(self.rng.choice(self.donors))
        ds = slots(donor)
        s = slots(tree)
        if ds and s:
            c, i = self.rng.choice(s)
            dc, di = self.rng.choice(ds)
            set_slot(c, i, get_slot(dc, di))
        return tree

    def replace_root(self, tree):
        return self.rng.choice([[], Obj(), None, 0, "scene", [tree], Obj([["format_version", tree]])])

    TREE_OPS = [("delete-key", delete_key), ("duplicate-key", duplicate_key),
                ("rename-key", rename_key), ("add-key", add_key), ("change-type", change_type),
                ("tweak-scalar", tweak_scalar), ("tweak-scalar", tweak_scalar),
                ("tweak-geometry", tweak_numbers_gently), ("tweak-geometry", tweak_numbers_gently),
                ("tweak-geometry", tweak_numbers_gently),
                ("negative-count", negative_count), ("huge-number", huge_number),
                ("odd-string", odd_string), ("deep-nesting", deep_nesting),
                ("grow-array", grow_array), ("grow-top-array", grow_top_array),
                ("shrink-array", shrink_array),
                ("swap-values", swap_values), ("splice", splice), ("replace-root", replace_root)]

    GENTLE_OPS = [("gentle-geometry", gentle_geometry), ("gentle-geometry", gentle_geometry),
                  ("gentle-geometry", gentle_geometry), ("gentle-reorder", gentle_reorder),
                  ("gentle-duplicate-key", duplicate_key)]

    # --- byte mutations -----------------------------------------------------------------------
    def insert_bytes(self, data):
        at = self.rng.randrange(len(data) + 1)
        junk = self.rng.choice([b"\x00", b"\xff", b"\n", b"\r", b"{", b"[", b"]", b"}", b",",
                                b'"', b"\\", b"\xef\xbb\xbf", b"/* c */", b"// c\n", b"\x1b[2J"])
        return data[:at] + junk + data[at:]

    def delete_bytes(self, data):
        if not data:
            return data
        at = self.rng.randrange(len(data))
        return data[:at] + data[at + self.rng.randint(1, 16):]

    def wrap(self, data):
        return self.rng.choice([b"\xef\xbb\xbf" + data, data + b"garbage", data + data, b" " + data,
                                data.rstrip() + b"\x00", b"", b"\n"])

    BYTE_OPS = [("truncate", ByteOps.truncate), ("flip-bytes", ByteOps.flip_bytes),
                ("insert-bytes", insert_bytes),
                ("delete-bytes", delete_bytes), ("wrap", wrap)]


# ----------------------------------------------------------------------------------------------
# rai .g text mutations: lines, tokens, brackets, includes, frames.

RAI_NUMBERS = [b"1e308", b"-1e308", b"1e309", b"nan", b"inf", b"-inf", b"NaN", b"0", b"-0",
               b"1e-320", b"999999999999999999999", b"-1", b"0x10", b"1.2.3", b"--1", b"+",
               b"-", b".", b"1e", b"1000.1", b"1e3", b"4.1", b"0.000000001"]
RAI_SHAPES = [b"ssBox", b"box", b"ssCylinder", b"cylinder", b"sphere", b"capsule", b"mesh",
              b"camera", b"marker", b"ssBoxx", b"0", b'"ssBox"']
RAI_LOGICAL = [b"logical:{gripper}", b"logical:{object}", b"logical:{movable_go}",
               b"logical:{movable_o}", b"logical:{goal}", b"logical:{table}", b"logical:{agent}",
               b"logical:{}", b"logical:[]", b"logical:1", b"joint:rigid", b"joint:transXY",
               b"joint:free", b"joint:hingeZ", b"contact: 1", b"contact: 0", b"contact: -1",
               b"contact: 1e308", b"contact: nan", b'Q:"t(0 0 0) d(90 0 0 1)"',
               b'Q:"d(45 0 0 1)"', b'Q:"d(90 1 0 0)"', b"Q:[0 0 0 1 0 0 0]",
               b"Q:[0 0 0 0 0 0 0]", b"Q:[0 0 0 0.7071 0 0 0.7071]", b"Q:[1e308 0 0]",
               b"X:[0 0 0 1 0 0 0]", b"size:[]", b"size:[1]", b"size:[1 1 1 1 1 1]",
               b"size:[0 0 0 0]", b"size:[-1 1 1 .01]", b"size:[1 1 1 2]", b"size:[a b]",
               b"shape:ssBox", b"shape:", b"Q:<t(1 1 1)>", b'Q:"t(1 1"', b'Q:"t(a b c)"',
               b'Q:"E(0 0 1.5707963)"', b'Q:"q(1 0 0 0)"', b'Q:"T"', b'Q:"t(1e400 0 0)"']
RAI_ODD_NAMES = [b"a\nb", b"a\rb", b"\xff\xfe", b"caf\xe9", b"\x1b[31m", b"\x00", b"x" * 300,
                 b"ego", b"obj", b"goal", b"world", b"floor", b"Include", b"a b", b"#"]


class RaiMutator(ByteOps):
    def __init__(self, rng, donors, seed_name, part_name):
        self.rng = rng
        self.donors = donors
        self.seed_name = seed_name
        self.part_name = part_name  # a companion file beside the mutant, for include bombs
        self.companions = []  # (file name, bytes) to write beside the mutant

    def mutate(self, data):
        applied = []
        for name, op in growth_last([self.rng.choice(self.OPS)
                                     for _ in range(self.rng.choice([1, 1, 1, 2, 2, 3]))]):
            data = op(self, data)
            applied.append(name)
        return data, applied

    def lines(self, data):
        return data.split(b"\n")

    def frame_lines(self, lines):
        return [i for i, l in enumerate(lines) if b"(" in l and b"{" in l and not l.lstrip().startswith(b"#")]

    def delete_line(self, data):
        ls = self.lines(data)
        if ls:
            del ls[self.rng.randrange(len(ls))]
        return b"\n".join(ls)

    def duplicate_line(self, data):
        ls = self.lines(data)
        if ls:
            i = self.rng.randrange(len(ls))
            ls[i:i] = [ls[i]] * self.rng.choice([1, 2, 100, 5000])
        return b"\n".join(ls)

    def edit_frame(self, data, edit):
        """`edit(lines, i, frame_lines)` on a frame line i drawn at random; it returns the new
        lines, or None to leave the text as it was (also when the text has no frame line)."""
        ls = self.lines(data)
        fl = self.frame_lines(ls)
        if not fl:
            return data
        result = edit(ls, self.rng.choice(fl), fl)
        return data if result is None else b"\n".join(result)

    def copy_frames(self, data):
        """Many renamed copies of one frame: frame counts at and over the caps."""
        def edit(ls, i, fl):
            name_end = ls[i].find(b"(")
            name = ls[i][:name_end].strip()
            n = self.rng.choice([10, 64, 65, 1000, 10001, 50001])
            return ls + [name + b"_c%d" % k + ls[i][name_end:] for k in range(n)]
        return self.edit_frame(data, edit)

    def swap_lines(self, data):
        ls = self.lines(data)
        if len(ls) > 1:
            i, j = self.rng.sample(range(len(ls)), 2)
            ls[i], ls[j] = ls[j], ls[i]
        return b"\n".join(ls)

    def number_tokens(self, data):
        spans = []
        i = 0
        while i < len(data):
            c = data[i:i + 1]
            if c in b"-+.0123456789" and c != b"" and (i == 0 or data[i - 1:i] in b" [:,(\t"):
                j = i
                while j < len(data) and data[j:j + 1] not in (b" ", b"]", b",", b")", b"\n", b"\t",
                                                               b"}", b""):
                    j += 1
                spans.append((i, j))
                i = j
            else:
                i += 1
        return spans

    def replace_number(self, data):
        spans = self.number_tokens(data)
        if not spans:
            return data
        for _ in range(self.rng.choice([1, 1, 3])):
            a, b = self.rng.choice(spans)
            token = data[a:b]
            try:
                x = float(token)
                candidates = RAI_NUMBERS + [repr(-x).encode(), repr(x * 1e6).encode(),
                                            repr(x + self.rng.uniform(-0.3, 0.3)).encode()]
            except ValueError:
                candidates = RAI_NUMBERS
            new = self.rng.choice(candidates)
            data = data[:a] + new + data[b:]
            spans = self.number_tokens(data)
            if not spans:
                break
        return data

    def tweak_geometry(self, data):
        """Small shifts of several numbers: files that still import, with overlaps or not."""
        spans = self.number_tokens(data)
        scale = self.rng.choice([1e-6, 1e-3, 0.05, 0.3])
        for a, b in sorted(self.rng.sample(spans, min(len(spans), self.rng.randint(1, 12))), reverse=True):
            try:
                x = float(data[a:b])
            except ValueError:
                continue
            data = data[:a] + ("%.6g" % (x + self.rng.uniform(-scale, scale))).encode() + data[b:]
        return data

    def bracket(self, data):
        at = self.rng.randrange(len(data) + 1)
        r = self.rng.random()
        if r < 0.5:
            return data[:at] + self.rng.choice([b"{", b"}", b"[", b"]", b"(", b")", b'"', b"'",
                                                b"<", b">", b":", b"=", b",", b";", b"!"]) + data[at:]
        # delete one bracket character
        idx = [i for i in range(len(data)) if data[i:i + 1] in b"{}[]()\"'<>"]
        if idx:
            i = self.rng.choice(idx)
            return data[:i] + data[i + 1:]
        return data

    def deep_braces(self, data):
        depth = self.rng.choice([63, 64, 65, 1000, 100000])
        kind = self.rng.choice(["brace", "paren", "bracket", "brace-open"])
        if kind == "brace":
            text = b"deep { " + b"a { " * depth + b"}" * depth + b" }\n"
        elif kind == "paren":
            text = b"deep (" + b"(" * depth + b") { shape:ssBox }\n"
        elif kind == "bracket":
            text = b"deep { size:" + b"[" * depth + b"1" + b"]" * depth + b" }\n"
        else:
            text = b"deep { " + b"a:{ " * depth + b"\n"
        at = self.rng.choice([0, len(data)])
        return data[:at] + text + data[at:]

    def include(self, data):
        target = self.rng.choice([
            b"<" + self.seed_name + b">", b"<missing.g>", b"<.>", b"<..>", b"</dev/null>",
            b"</dev/zero>", b"</proc/self/status>", b"<>", b"''", b'"' + self.seed_name + b'"',
            b"<../base-walls-min.g>", b"<base.g>", b"<a\nb.g>", b"<\xff.g>", b"<" + b"x" * 5000 + b">",
            b"<../../../../../../../../etc/hostname>", b"1", b"[1 2]", b"{ a }", b"!",
            b"<rai-bomb-0.g>", b"<rai-base.g>"])
        line = b"Include: " + target + b"\n"
        n = self.rng.choice([1, 1, 2, 300])
        at = self.rng.choice([0, len(data)])
        return data[:at] + line * n + data[at:]

    def many_attributes(self, data):
        """One frame with a great many attributes or a deeply filled logical subgraph."""
        def edit(ls, i, fl):
            n = self.rng.choice([100, 10000, 500001, 1000000])
            kind = self.rng.choice([b"k%d:1 ", b"k%d ", b"logical:{ m%d } "])
            extra = b"".join(kind % k for k in range(n))
            at = ls[i].find(b"{") + 1
            ls[i] = ls[i][:at] + b" " + extra + ls[i][at:]
            return ls
        return self.edit_frame(data, edit)

    def include_bomb(self, data):
        """A companion file of up to a few megabytes, included many times: each file is small
        enough for the byte cap, all of them together are not."""
        body = self.rng.choice(self.donors) if self.donors else data
        copies = self.rng.choice([1, 10, 100])
        if self.rng.random() < 0.5:
            part = b"".join(b"p%d_%d (world){ shape:ssBox, Q:[0 0 0], size:[.1 .1 .1 .01], contact: 1 }\n"
                            % (self.rng.randrange(10**6), k) for k in range(copies * 1000))
        else:
            part = b"big (world){ size:[" + b" 1.5" * (copies * 20000) + b"] }\n"
        if self.rng.random() < 0.2:
            part = body + b"\n" + part
        self.companions.append((self.part_name, part))
        lines = b"Include: <" + self.part_name + b">\n"
        return lines * self.rng.choice([2, 10, 100, 256, 300]) + data

    def reparent(self, data):
        def edit(ls, i, fl):
            line = ls[i]
            a, b = line.find(b"("), line.find(b")")
            if a < 0 or b < a:
                return None
            other = ls[self.rng.choice(fl)]
            parent = self.rng.choice([b"", line[:a].strip(), b"nowhere", other[: other.find(b"(")].strip(),
                                      b"world floor", b"world,world", b"\xff", b"a\nb"])
            ls[i] = line[: a + 1] + parent + line[b:]
            return ls
        return self.edit_frame(data, edit)

    def attribute(self, data):
        def edit(ls, i, fl):
            at = ls[i].find(b"{") + 1
            if self.rng.random() < 0.3:
                add = b" shape:" + self.rng.choice(RAI_SHAPES) + b","
            else:
                add = b" " + self.rng.choice(RAI_LOGICAL) + b","
            ls[i] = ls[i][:at] + add + ls[i][at:]
            return ls
        return self.edit_frame(data, edit)

    def rename_frame(self, data):
        def edit(ls, i, fl):
            ls[i] = self.rng.choice(RAI_ODD_NAMES) + ls[i][ls[i].find(b"("):]
            return ls
        return self.edit_frame(data, edit)

    def odd_bytes(self, data):
        at = self.rng.randrange(len(data) + 1)
        junk = self.rng.choice([b"\x00", b"\xff", b"\r", b"\n", b"\x1b[2J", b"\xef\xbb\xbf",
                                b"\xc3", b"\t", b"\x7f", b"\\", b"#"])
        return data[:at] + junk + data[at:]

    def splice(self, data):
        if not self.donors:
            return data
        donor = self.rng.choice(self.donors).split(b"\n")
        ls = self.lines(data)
        a = self.rng.randrange(len(donor))
        chunk = donor[a: a + self.rng.randint(1, 10)]
        at = self.rng.randrange(len(ls) + 1)
        return b"\n".join(ls[:at] + chunk + ls[at:])

    OPS = [("delete-line", delete_line), ("duplicate-line", duplicate_line),
           ("copy-frames", copy_frames), ("swap-lines", swap_lines),
           ("replace-number", replace_number), ("replace-number", replace_number),
           ("tweak-geometry", tweak_geometry), ("tweak-geometry", tweak_geometry),
           ("bracket", bracket), ("deep-braces", deep_braces), ("include", include),
           ("reparent", reparent), ("attribute", attribute), ("attribute", attribute),
           ("many-attributes", many_attributes), ("include-bomb", include_bomb),
           ("rename-frame", rename_frame), ("odd-bytes", odd_bytes), ("flip-bytes", ByteOps.flip_bytes),
           ("truncate", ByteOps.truncate), ("splice", splice)]


RAI_OPTION_VALUES = ["ego", "obj", "goal", "floor", "world", "a\nb", "\x1b[31m", "", "nowhere",
                     "obj,obj", "ego,obj", ",,,", "x" * 500, "outwall_right", "goal_visible"]


def rai_options(rng):
    """Now and then a command-line option of import-rai with a hostile value."""
    if rng.random() > 0.15:
        return []
    option = rng.choice(["--agent", "--object", "--goal", "--obstacles", "--task", "--paper-name",
                         "--category"])
    value = rng.choice(RAI_OPTION_VALUES + ["no-obstacle", "with-obstacle", "caf\udce9"])
    return [option, value]


# ----------------------------------------------------------------------------------------------
# Seeds


def task_scene_argument(task):
    """The --scene argument for a plan of `task`: its name for a Table I task, else the file."""
    index = json.loads((REPO / "scenes" / "index.json").read_text())["tasks"]
    if task in index:
        return task
    generated = REPO / "scenes" / "generated" / (task + ".json")
    return str(generated) if generated.is_file() else None


def load_seeds(kind):
    if kind == "scene":
        paths = (sorted((REPO / "scenes").glob("*.json"))
                 + sorted((REPO / "scenes" / "generated").glob("*.json")))
        paths = [p for p in paths if p.name not in ("index.json",)]
        paths += sorted((REPO / "tests" / "fuzz" / "corpus" / "scene").glob("*.json"))
        return [(p, p.read_bytes(), None) for p in paths]
    if kind == "plan":
        seeds = []
        scene_of = {}
        paths = (sorted(REPO.glob("results/*/plans/*.json"))
                 + sorted((REPO / "tests" / "fuzz" / "corpus" / "plan").glob("*.json")))
        for p in paths:
            text = p.read_bytes()
            try:
                task = json.loads(text).get("task")
            except (ValueError, AttributeError):
                task = None
            if task not in scene_of:
                scene_of[task] = task_scene_argument(task) if isinstance(task, str) else None
            seeds.append((p, text, scene_of[task] or "corner"))
        return seeds
    if kind == "rai":
        paths = sorted((REPO / "tests" / "data" / "rai-reference").rglob("*.g"))
        paths += sorted((REPO / "tests" / "data" / "rai").rglob("*.g"))
        paths += sorted((REPO / "tests" / "fuzz" / "corpus" / "rai").glob("*.g"))
        paths += sorted((REPO / "tests" / "data" / "hostile").glob("rai-*.g"))
        return [(p, p.read_bytes(), None) for p in paths]
    raise ValueError(kind)


# Folders whose .g files include each other by relative path: copied once into the work tree so
# that a mutant written beside its seed's copy resolves the same includes.
RAI_TREES = ["tests/data/rai-reference", "tests/data/rai", "tests/fuzz/corpus/rai", "tests/data/hostile"]


# ----------------------------------------------------------------------------------------------
# Running and classifying

CLASSES = ["exit 0", "exit 1 one-line", "exit 2 one-line", "crash", "hang", "multi-line error",
           "sanitizer report", "exit 2 not naming the file", "exit 2 silent",
           "exit 1 multi-line stdout", "stdout multi-line"]
FAILING = {"crash", "hang", "multi-line error", "sanitizer report", "exit 2 not naming the file",
           "exit 2 silent", "exit 1 multi-line stdout", "stdout multi-line"}
SANITIZER_EXIT = 86


def count_lines(data):
    return data.count(b"\n") + (1 if data and not data.endswith(b"\n") else 0)


def run_one(binary, args, cwd, timeout, report_prefix):
    env = dict(os.environ)
    # One log_path for all three sanitizers (they share it); each gets its own exit code.
    for name, extra in [("ASAN_OPTIONS", [f"log_path={report_prefix}"]), ("UBSAN_OPTIONS", []),
                        ("LSAN_OPTIONS", [])]:
        env[name] = ":".join(filter(None, [env.get(name, "")] + extra + [f"exitcode={SANITIZER_EXIT}"]))
    started = time.monotonic()
    proc = subprocess.Popen([str(binary)] + args, cwd=cwd, stdin=subprocess.DEVNULL,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env,
                            start_new_session=True)
    try:
        out, err = proc.communicate(timeout=timeout)
        code = proc.returncode
        timed_out = False
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, err = proc.communicate()
        code = None
        timed_out = True
    elapsed = time.monotonic() - started
    reports = sorted(Path(report_prefix).parent.glob(Path(report_prefix).name + ".*"))
    report_text = b"".join(r.read_bytes() for r in reports)
    for r in reports:
        r.unlink()
    return code, timed_out, out, err, report_text, elapsed


INSPECT_PREFIXES = (b"  arena ", b"  agent ", b"  body ", b"  goal ", b"  initial state: ",
                    b"  goal object fits at the goal: ")


def stdout_is_well_formed(step, out):
    """A result line per run (planning, validate, import-rai); inspect's summary, whose lines
    after the first each start with its own prefix: user text cannot have split a line."""
    if step.endswith("inspect") or step.endswith("inspect output"):
        lines = out.split(b"\n")
        if lines and lines[-1] == b"":
            lines.pop()
        return all(l.startswith(INSPECT_PREFIXES) for l in lines[1:])
    return count_lines(out) <= 1


def names_a_file(err, input_name):
    """The line names the mutant, or (an error inside an included file) another file there is."""
    if input_name.encode() in err:
        return True
    named = err[len(b"segman_bench: "):].split(b": ", 1)[0]
    return b"\\" not in named and os.path.isfile(named)


def classify(step, code, timed_out, out, err, report, input_name):
    if report:
        return "sanitizer report"
    if timed_out:
        return "hang"
    if code is None or code < 0 or code not in (0, 1, 2):
        return "crash"
    if code == 2:
        n = count_lines(err)
        if n == 0:
            return "exit 2 silent"
        if n > 1:
            return "multi-line error"
        if not err.startswith(b"segman_bench: ") or not names_a_file(err, input_name):
            return "exit 2 not naming the file"
        return "exit 2 one-line" if count_lines(out) == 0 else "stdout multi-line"
    if code == 1:
        return "exit 1 one-line" if count_lines(out) == 1 else "exit 1 multi-line stdout"
    return "exit 0" if stdout_is_well_formed(step, out) else "stdout multi-line"


class Campaign:
    def __init__(self, args):
        self.args = args
        self.binary = Path(args.binary).resolve()
        self.out = Path(args.out).resolve()
        self.work = self.out / "work"
        self.failures = self.out / "failures"
        self.lock = threading.Lock()
        self.counts = {}  # (step, class) -> n
        self.ops = {}  # (step, class, op) -> n, for failing classes
        self.slowest = {}
        self.seeds = {k: load_seeds(k) for k in args.kinds}
        self.done = 0
        self.log = []  # one JSON line per run, written to OUT/runs.jsonl at the end
        self.total = 0
        self.started = time.monotonic()

    def prepare(self):
        self.work.mkdir(parents=True, exist_ok=True)
        self.failures.mkdir(parents=True, exist_ok=True)
        if "rai" in self.args.kinds:
            for tree in RAI_TREES:
                dest = self.work / "rai" / tree
                if dest.exists():
                    shutil.rmtree(dest)
                shutil.copytree(REPO / tree, dest, ignore=lambda d, names: [
                    n for n in names if not (n.endswith(".g") or (Path(d) / n).is_dir())])

    def make_mutant(self, kind, index):
        rng = random.Random(f"{self.args.seed}:{kind}:{index}")
        seeds = self.seeds[kind]
        # Half the scene mutants come from the 15 tasks of Table I, half from all seeds (the
        # generated suite alone has 171 scenes).
        pool = seeds
        if kind == "scene" and rng.random() < 0.5:
            pool = [s for s in seeds if s[0].parent == REPO / "scenes"]
        seed_path, text, extra = rng.choice(pool)
        donors = [rng.choice(seeds)[1] for _ in range(2)]
        companions = []
        if kind == "rai":
            mutator = RaiMutator(rng, donors, seed_path.name.encode(),
                                 f"rai-mutant-{index:06d}-part.g".encode())
            data, applied = mutator.mutate(text)
            companions = mutator.companions
            options = rai_options(rng)
        else:
            data, applied = JsonMutator(rng, donors).mutate(text)
            options = ["--allow-task-mismatch"] if kind == "plan" and rng.random() < 0.05 else []
        return seed_path, data, applied, extra, options, companions

    def mutant_path(self, kind, index, seed_path):
        if kind == "rai":
            rel = seed_path.parent.relative_to(REPO)
            return self.work / "rai" / rel / f"rai-mutant-{index:06d}.g"
        return self.work / kind / f"{kind}-mutant-{index:06d}.json"

    def steps(self, kind, path, extra, options, index):
        """(step name, argument list) of each run of one mutant."""
        if kind == "scene":
            return [("scene inspect", ["inspect", "--scene", str(path)]),
                    ("scene planning", ["--scene", str(path), "--seed", "1",
                                        "--timeout", str(self.args.plan_timeout)])]
        if kind == "plan":
            return [("plan validate", ["validate", "--scene", extra, "--plan", str(path)] + options)]
        out_json = path.with_suffix(".out.json")
        return [("rai import-rai", ["import-rai", str(path), "--out", str(out_json)] + options),
                ("rai inspect output", ["inspect", "--scene", str(out_json)])]

    def run_mutant(self, kind, index):
        seed_path, data, applied, extra, options, companions = self.make_mutant(kind, index)
        path = self.mutant_path(kind, index, seed_path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(data)
        companion_paths = []
        for name, content in companions:
            companion_paths.append(path.parent / name.decode())
            companion_paths[-1].write_bytes(content)
        results = []
        for step, argv in self.steps(kind, path, extra, options, index):
            report_prefix = self.work / "reports" / f"{kind}-{index:06d}"
            report_prefix.parent.mkdir(parents=True, exist_ok=True)
            code, timed_out, out, err, report, elapsed = run_one(
                self.binary, argv, path.parent, self.args.timeout, report_prefix)
            cls = classify(step, code, timed_out, out, err, report, path.name)
            results.append((step, cls, elapsed))
            self.log.append(json.dumps({
                "kind": kind, "index": index, "step": step, "class": cls, "code": code,
                "elapsed_s": round(elapsed, 3), "mutations": applied,
                "seed_file": seed_path.name,
                "stderr": err[:300].decode("utf-8", "backslashreplace")}))
            if cls in FAILING:
                self.keep_failure(kind, index, step, cls, path, data, argv, code, out, err, report,
                                  seed_path, applied, elapsed)
            # A scene that does not load is not planned, an import that failed wrote nothing to
            # inspect: the second step runs only after a first that exited 0.
            if cls != "exit 0":
                break
        if self.args.keep:
            kept = self.out / "kept"
            kept.mkdir(parents=True, exist_ok=True)
            (kept / f"{kind}-{index:06d}{path.suffix}").write_bytes(data)
        if any(cls in FAILING for _, cls, _ in results):
            companion_paths = []  # a failure's replay copy includes them: they stay
        for leftover in [path, path.with_suffix(".out.json")] + companion_paths:
            if leftover.exists():
                leftover.unlink()
        with self.lock:
            for step, cls, elapsed in results:
                self.counts[(step, cls)] = self.counts.get((step, cls), 0) + 1
                if cls in FAILING:
                    for op in set(applied):
                        self.ops[(step, cls, op)] = self.ops.get((step, cls, op), 0) + 1
                if elapsed > self.slowest.get(step, (0, None))[0]:
                    self.slowest[step] = (elapsed, f"{kind} {index}")
            self.done += 1
            if self.args.progress and self.done % self.args.progress == 0:
                rate = self.done / max(1e-9, time.monotonic() - self.started)
                fails = sum(n for (s, c), n in self.counts.items() if c in FAILING)
                print(f"  {self.done}/{self.total} mutants, {rate:.1f}/s, {fails} failing runs",
                      file=sys.stderr, flush=True)

    def keep_failure(self, kind, index, step, cls, path, data, argv, code, out, err, report,
                     seed_path, applied, elapsed):
        folder = self.failures / cls.replace(" ", "-")
        folder.mkdir(parents=True, exist_ok=True)
        stem = f"{kind}-{index:06d}"
        kept = folder / (stem + path.suffix)
        kept.write_bytes(data)
        if kind == "rai":
            # A .g file's includes are relative to it: the replay copy stays beside the seed's.
            kept = path.with_name("kept-" + path.name)
            kept.write_bytes(data)
        replay = [str(kept) if a == str(path) else a for a in argv]
        info = {
            "kind": kind, "index": index, "step": step, "class": cls,
            "seed_file": str(seed_path.relative_to(REPO)),
            "mutations": applied, "exit_code": code, "elapsed_s": round(elapsed, 3),
            "argv": [str(self.binary)] + argv,
            "replay": " ".join([str(self.binary)]
                               + [repr(a) if " " in a or "\n" in a else a for a in replay]),
            "regenerate": f"{sys.argv[0]} --binary {self.args.binary} --seed {self.args.seed} "
                          f"--kinds {kind} --first {index} --count 1 --out OUT",
            "stdout": out[-4000:].decode("utf-8", "backslashreplace"),
            "stderr": err[-4000:].decode("utf-8", "backslashreplace"),
            "sanitizer_report": report[-8000:].decode("utf-8", "backslashreplace"),
        }
        (folder / (stem + ".txt")).write_text(json.dumps(info, indent=2) + "\n")

    def run(self):
        self.prepare()
        jobs = [(k, i) for k in self.args.kinds
                for i in range(self.args.first, self.args.first + self.args.count)]
        self.total = len(jobs)
        with concurrent.futures.ThreadPoolExecutor(max_workers=self.args.jobs) as pool:
            futures = [pool.submit(self.run_mutant, k, i) for k, i in jobs]
            for f in concurrent.futures.as_completed(futures):
                f.result()
        return self.summary(time.monotonic() - self.started)

    def summary(self, elapsed):
        steps = sorted({s for s, _ in self.counts})
        lines = [f"segman_bench CLI mutants: seed {self.args.seed}, mutants {self.args.first}.."
                 f"{self.args.first + self.args.count - 1} per kind, binary {self.args.binary}, "
                 f"timeout {self.args.timeout} s, jobs {self.args.jobs}, {elapsed:.0f} s", "",
                 "| run | total | " + " | ".join(CLASSES) + " |",
                 "|---|---:|" + "---:|" * len(CLASSES)]
        failing = 0
        for s in steps:
            row = [self.counts.get((s, c), 0) for c in CLASSES]
            failing += sum(n for c, n in zip(CLASSES, row) if c in FAILING)
            lines.append(f"| {s} | {sum(row)} | " + " | ".join(str(n) for n in row) + " |")
        lines.append("")
        for s in steps:
            t, which = self.slowest.get(s, (0, None))
            lines.append(f"slowest {s}: {t:.2f} s ({which})")
        if self.ops:
            lines.append("")
            lines.append("failing runs by mutation (a mutant may have several):")
            for (s, c, op), n in sorted(self.ops.items()):
                lines.append(f"  {s} / {c} / {op}: {n}")
        lines.append("")
        lines.append(f"failing runs: {failing}" + (f" (inputs under {self.failures})" if failing else ""))
        text = "\n".join(lines) + "\n"
        (self.out / "summary.md").write_text(text)
        with self.lock:
            (self.out / "runs.jsonl").write_text("".join(l + "\n" for l in sorted(self.log)))
        (self.out / "summary.json").write_text(json.dumps(
            {"seed": self.args.seed, "first": self.args.first, "count": self.args.count,
             "elapsed_s": round(elapsed, 1),
             "counts": {s: {c: self.counts.get((s, c), 0) for c in CLASSES} for s in steps}},
            indent=2) + "\n")
        print(text, end="")
        return 1 if failing else 0


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--binary", default=str(REPO / "build-asan" / "segman_bench"))
    p.add_argument("--kinds", default="scene,plan,rai", help="comma-separated: scene, plan, rai")
    p.add_argument("--count", type=int, default=1000, help="mutants per kind")
    p.add_argument("--first", type=int, default=0, help="index of the first mutant")
    p.add_argument("--seed", type=int, default=1, help="campaign seed")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--timeout", type=float, default=10.0, help="seconds per run before it is a hang")
    p.add_argument("--plan-timeout", type=float, default=2.0,
                   help="--timeout of the planning run of a scene mutant (the planner's own cutoff)")
    p.add_argument("--out", default="fuzz-work/cli", help="folder for work files, failures, summary")
    p.add_argument("--keep", action="store_true",
                   help="keep every mutant under OUT/kept/ (with --first/--count: to look at one)")
    p.add_argument("--progress", type=int, default=500, help="report progress every N mutants (0: never)")
    args = p.parse_args()
    args.kinds = [k.strip() for k in args.kinds.split(",") if k.strip()]
    for k in args.kinds:
        if k not in ("scene", "plan", "rai"):
            p.error(f"unknown kind {k!r}")
    if not Path(args.binary).is_file():
        p.error(f"no binary at {args.binary} (build it first)")
    return Campaign(args).run()


if __name__ == "__main__":
    sys.exit(main())
