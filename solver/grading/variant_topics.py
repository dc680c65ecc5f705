"""What a variant may change, and what it must keep, for the depth buffer, depth sort and back-face culling.

Movers (``move(problem, raw_given, rng) → new raw given``) change only what keeps the figure
valid; checks (``same(original, candidate) → bool``) compare the two exact solutions and keep a
candidate only if the exercise has the same structure (the same difficulty, the same special
cases). :mod:`solver.grading.variants` calls them for the topics listed in :data:`MOVERS` and
:data:`CHECKS`.

Depth buffer (``zbuffer``):
  * plane coefficients A, B, C, D move by up to ±2 (their last written place for decimals); a
    coefficient keeps its sign and a zero stays zero, so C = 0 (edge-on) appears only where the
    original has it;
  * a vertex depth z moves: freely for a vertex used only by triangles, by one offset shared by
    every vertex of a polygon of 4 or more vertices (and of the polygons sharing a vertex with it),
    so every polygon stays planar; x and y never move (the covered pixels stay those of the figure);
  * the probed pixels move together by one shift (dx, dy), so their layout (neighbours for the
    incremental form, pixels along a shared edge) is kept, and a pixel inside the raster stays inside.
  Kept: every probed pixel covered by as many surfaces as in the original and shown the background
  only if it was; as many different surfaces seen at the probed pixels; no negative depth the
  original does not have; the same warnings (an exact depth tie only if the original has one, and then
  one too); the same remarks (the incremental check from a neighbour); the same set of surfaces
  seen in the frame buffer.

Depth sort (``depthsort``): every polygon given by its vertices moves as a whole along z by an
integer offset of up to ±3 (a polygon given by point names is kept: its points may be shared).
Kept: the same sequence of steps (the same test of Newell's sequence deciding each pair, the same
moves, splits and cycles), the same record of tests, the same number of splits, a drawing order of
the same length, and the same warnings (no order by key, a cycle).

Back-face culling: the eye or view direction moves (see ``PERTURBED``); kept: the same number of
visible faces (and, by the generic check, no edge-on face the original lacks).

Gouraud shading (numbers moved as ``PERTURBED`` says): kept: the asked points distinct (when they
are), and for a problem of one point, its scan line meets as many vertices of the polygon (a scan
line through a vertex, the case the slides' formulas need care for).
"""

from __future__ import annotations

import random

import sympy as sp

from ..derivation import Undefined

SHIFT = 2          # the largest move of a number, in units of its last written place
# Candidates drawn before giving up: a depth buffer or depth sort keeps more of its structure
# than a shading problem (ties, coverage, Newell's decisions), so fewer candidates pass; each
# solve is cheap.
TRIES = {"zbuffer": 200, "depthsort": 200}
# A depth sort of many polygons rarely keeps every decision of Newell's sequence, and each try
# solves the whole scene: beyond a few polygons the tries shrink (32 polygons: 30 tries), so a
# large scene is refused in a second or two rather than ten.
FEW_POLYGONS = 4
# An exact solve grows faster than the square of the polygons (200: 0.6 s, 300: 1.7 s), so past
# 100 polygons the tries fall with that square: 30 at 100, 7 at 200, 3 at 300, the most a file
# may hold (a seed of the largest scene costs a few solves, not thirty).
POLYGON_BUDGET = 30 * 100**2


def tries(problem, default: int) -> int:
    n = TRIES.get(problem.topic, default)
    if problem.topic == "depthsort":
        polygons = len(problem.given["polygons"])
        n = max(default // 2, n * FEW_POLYGONS // max(polygons, FEW_POLYGONS))
        n = max(1, min(n, POLYGON_BUDGET // polygons**2))
    return n
# A depth sort moves only whole polygons, and most offsets change which test decides a pair:
# a wider offset gives more variants that keep the structure.
DEPTH_OFFSET = 3


# --- small moves ------------------------------------------------------------------------------

def last_place(r: sp.Rational) -> sp.Rational:
    """The unit of the last decimal place of a TOML float read exactly (0.25 → 1/100)."""
    k = 1
    while (r * 10 ** k).q != 1 and k < 12:
        k += 1
    return sp.Rational(1, 10 ** k)


def _is_number(value) -> bool:
    return (isinstance(value, int) and not isinstance(value, bool)) or isinstance(value, sp.Rational)


def _moved(value, step: int):
    """``value`` moved by ``step`` units of its last written place (an integer stays an int)."""
    if isinstance(value, int):
        return value + step
    return value + last_place(value) * step


def _shift_keeping_sign(value, rng: random.Random):
    """A coefficient moved by up to ±SHIFT units, with the same sign (zero stays zero)."""
    if not _is_number(value):
        return value        # a number string such as "sqrt(2)" is kept as written
    new = _moved(value, rng.randint(-SHIFT, SHIFT))
    return new if (new > 0) == (value > 0) and (new < 0) == (value < 0) else value


# --- depth buffer ------------------------------------------------------------------------------

def move_zbuffer(problem, given: dict, rng: random.Random) -> dict:
    out = dict(given)
    if "planes" in given:
        out["planes"] = {S: ({k: _shift_keeping_sign(c, rng) for k, c in plane.items()}
                             if isinstance(plane, dict) else plane) for S, plane in given["planes"].items()}
    if "surfaces" in given:
        out["points"], out["surfaces"] = _moved_depths(problem, given, rng)
        if "points" not in given:
            del out["points"]
    if given.get("pixels"):
        out["pixels"] = _shifted_pixels(given["pixels"], given.get("raster"), rng)
    return out


def _moved_depths(problem, given: dict, rng: random.Random) -> tuple[dict, dict]:
    """New depths for the points and the inline polygons, every polygon kept planar."""
    surfaces = problem.given["surfaces"]
    named = {S: s["labels"] for S, s in surfaces.items()
             if s["verts"] is not None and not _inline(given["surfaces"].get(S))}
    offsets = _group_offsets(named, given.get("points", {}), rng)
    points = {}
    for name, p in given.get("points", {}).items():
        if name in offsets:
            dz = offsets[name]
        elif any(name in labels for labels in named.values()):
            dz = rng.randint(-SHIFT, SHIFT)           # used only by triangles: moves freely
        else:
            dz = 0                                    # used by no surface: nothing to vary
        points[name] = _with_z(p, dz)
    out_surfaces = {}
    for S, spec in given["surfaces"].items():
        if _inline(spec):
            if len(spec) == 3:
                spec = [_with_z(v, rng.randint(-SHIFT, SHIFT)) for v in spec]
            else:
                dz = _rigid_offset(spec, rng, SHIFT)
                spec = [_with_z(v, dz) for v in spec]
        out_surfaces[S] = spec
    return points, out_surfaces


def _inline(spec) -> bool:
    """A polygon written as its vertices [[x, y, z], …] (not as point names "ABC" or ["A", "B", "C"])."""
    return isinstance(spec, list) and bool(spec) and all(isinstance(v, list) for v in spec)


def _group_offsets(named: dict, points: dict, rng: random.Random) -> dict:
    """Point name → the depth offset of its group: the points of polygons of 4+ vertices,
    polygons sharing a point joined (one offset keeps all of them planar)."""
    parent: dict = {}

    def root(x):
        while parent.setdefault(x, x) != x:
            x = parent[x]
        return x

    for labels in named.values():
        if len(labels) >= 4:
            for other in labels[1:]:
                parent[root(other)] = root(labels[0])
    members: dict = {}
    for name in sorted(parent, key=str):           # sorted: the same draws whatever the hash seed
        members.setdefault(root(name), []).append(points.get(name))
    by_root = {r: _rigid_offset(group, rng, SHIFT) for r, group in members.items()}
    return {name: by_root[root(name)] for name in parent}


def _rigid_offset(vertices, rng: random.Random, largest: int) -> int:
    """One depth offset for a whole polygon (or group), drawn among those that take no vertex
    at z ≥ 0 below 0 (a polygon moved only in part would no longer be planar)."""
    zs = [v[2] for v in vertices if isinstance(v, list) and len(v) == 3 and _is_number(v[2])]
    allowed = [d for d in range(-largest, largest + 1) if not any(z >= 0 > z + d for z in zs)]
    return rng.choice(allowed)                     # 0 is always allowed


def _with_z(point, dz: int):
    """The point moved by dz along z; a point at z ≥ 0 is not moved below 0 (no negative depth
    appears where the original has none)."""
    if not isinstance(point, list) or len(point) != 3 or not _is_number(point[2]) or dz == 0:
        return point
    z = point[2] + dz
    return point if point[2] >= 0 > z else [point[0], point[1], z]


def _shifted_pixels(pixels, raster, rng: random.Random):
    """Every probed pixel moved by the same (dx, dy), drawn among the shifts that keep a pixel
    inside the raster inside it and a pixel of non-negative coordinates non-negative."""
    shifts = [(dx, dy) for dx in range(-SHIFT, SHIFT + 1) for dy in range(-SHIFT, SHIFT + 1)
              if _shift_allowed(pixels, raster, dx, dy)]
    dx, dy = rng.choice(shifts)             # (0, 0) is always allowed
    return [[p[0] + dx, p[1] + dy] if _movable(p) else p for p in pixels]


def _movable(p) -> bool:
    return isinstance(p, list) and len(p) == 2 and all(_is_number(c) for c in p)


def _shift_allowed(pixels, raster, dx: int, dy: int) -> bool:
    for p in filter(_movable, pixels):
        new = [p[0] + dx, p[1] + dy]
        if _inside(p, raster) and not _inside(new, raster):
            return False
        if all(c >= 0 for c in p) and any(c < 0 for c in new):
            return False
    return True


def _inside(p, raster) -> bool:
    if not isinstance(raster, dict):
        return False
    try:
        (x0, x1), (y0, y1) = raster["x"], raster["y"]
        return x0 <= p[0] <= x1 and y0 <= p[1] <= y1
    except (KeyError, TypeError, ValueError):
        return False


def _pixel_index(problem) -> dict[str, str]:
    return {key: f"#{i}" for i, key in enumerate(problem.given["pixels"])}


def zbuffer_part_name(sol):
    """Part names with the pixel written as its place in the list (``z.P1.#0``): the pixels of a
    variant are other pixels, the parts are the same."""
    return zbuffer_problem_part_name(sol.problem)


def zbuffer_problem_part_name(problem):
    """:func:`zbuffer_part_name` for a problem (the class report groups every student's variant
    of one exercise by these names)."""
    index = _pixel_index(problem)
    surfaces = problem.given["surfaces"]

    def rename(part: str) -> str:
        head, _, rest = part.partition(".")
        if head == "visible" and rest in index:
            return f"visible.{index[rest]}"
        if head == "z":
            for S in surfaces:
                key = rest[len(S) + 1:]
                if rest.startswith(S + ".") and key in index:
                    return f"z.{S}.{index[key]}"
        return part
    return rename


def _coverage(sol) -> list[tuple[int, bool]]:
    """Per probed pixel (in order): how many surfaces cover it, and whether the background shows."""
    out = []
    gv = sol.problem.given
    for key in gv["pixels"]:
        covered = sum(1 for S in gv["surfaces"]
                      if not (isinstance(sol.answers.get(f"z.{S}.{key}"), Undefined)
                              and sol.answers[f"z.{S}.{key}"].code == "zb.outside_surface"))
        out.append((covered, sol.answers.get(f"visible.{key}") == gv["background"]))
    return out


def _seen_in_frame(sol) -> set:
    frame = sol.answers.get("frame")
    if frame is None or isinstance(frame, Undefined):
        return set()
    return {cell for row in frame for cell in row}


def _seen_at_pixels(sol) -> int:
    """How many different surfaces the probed pixels show (one question about two planes seen
    at two pixels stays that question, not one plane seen at both)."""
    return len({sol.answers[f"visible.{key}"] for key in sol.problem.given["pixels"]})


def _negative_depths(sol) -> set:
    """Where a depth is negative: the probed pixels (by place) and the depth buffer as a whole."""
    name = zbuffer_part_name(sol)
    out = {name(p) for p, v in sol.answers.items()
           if p.startswith("z.") and isinstance(v, sp.Basic) and v.is_negative}
    table = sol.answers.get("depth")
    if table is not None and not isinstance(table, Undefined):
        if any(isinstance(c, sp.Basic) and c.is_negative for row in table for c in row):
            out.add("depth")
    return out


def _whole(sol):
    """The solution of every part: a problem that asks only some parts (``ask = ["dzdx.S"]``)
    is still compared by its coverage and its surfaces seen, which other parts hold."""
    if not sol.problem.ask:
        return sol
    from ..solve import solve      # solve imports the topics, which import this module
    return solve(sol.problem, ask=())


def same_zbuffer(original, candidate) -> bool:
    original, candidate = _whole(original), _whole(candidate)
    return (_coverage(candidate) == _coverage(original)
            and _seen_at_pixels(candidate) == _seen_at_pixels(original)
            and _negative_depths(candidate) <= _negative_depths(original)
            and _warning_codes(candidate) == _warning_codes(original)
            and _notes(candidate) == _notes(original)
            and _seen_in_frame(candidate) == _seen_in_frame(original))


# --- depth sort ------------------------------------------------------------------------------

def move_depthsort(problem, given: dict, rng: random.Random) -> dict:
    out = dict(given)
    polygons = {}
    for name, spec in given["polygons"].items():
        if _inline(spec):
            dz = _rigid_offset(spec, rng, DEPTH_OFFSET)     # the whole polygon along z: it stays planar
            spec = [_with_z(v, dz) for v in spec]
        polygons[name] = spec
    out["polygons"] = polygons
    return out


def same_depthsort(original, candidate) -> bool:
    a, b = original.answers, candidate.answers
    return ([s.name for s in candidate.steps] == [s.name for s in original.steps]
            and b.get("tests") == a.get("tests")
            and _length(b.get("splits")) == _length(a.get("splits"))
            and _length(b.get("draw_order")) == _length(a.get("draw_order"))
            and _warning_codes(candidate) == _warning_codes(original))


def _length(value) -> int | None:
    return None if isinstance(value, Undefined) or value is None else len(value)


# --- back-face culling -------------------------------------------------------------------------

def same_backface(original, candidate) -> bool:
    """As many faces visible (and hidden, edge-on) as in the original."""
    return all(_length(candidate.answers.get(k)) == _length(original.answers.get(k))
               for k in ("visible", "hidden", "edge_on"))


# --- Gouraud shading ---------------------------------------------------------------------------

def _vertices_on_scan_lines(sol) -> dict:
    """Per asked point: how many vertices of the polygon lie on its scan line (y = y_P). A scan
    line through a vertex is an exercise of its own (one end of the span is that vertex)."""
    given = sol.problem.given
    ys = [v[1] for v in (given.get("polygon") or {}).values()]
    return {name: sum(1 for y in ys if y == p[1]) for name, p in (given.get("points") or {}).items()}


def same_gouraud(original, candidate) -> bool:
    """The point's scan line meets as many vertices as in the original (a scan line through a
    vertex stays so, and none appears where the original has none). Only for one point: the
    points of a problem of several move one by one, and asking it of each leaves too few
    candidates (a seed of gouraud-quad-several-points then finds none)."""
    before = _vertices_on_scan_lines(original)
    if _distinct_points(original) and not _distinct_points(candidate):
        return False                 # two asked points moved onto one: the same question twice
    return len(before) != 1 or _vertices_on_scan_lines(candidate) == before


def _distinct_points(sol) -> bool:
    points = [tuple(p) for p in (sol.problem.given.get("points") or {}).values()]
    return len(set(points)) == len(points)


# --- shared ------------------------------------------------------------------------------------

def _warning_codes(sol) -> set:
    return {code for code, _ in sol.warnings}


def _notes(sol) -> set:
    return {s.note for s in sol.steps if s.note}


MOVERS = {"zbuffer": move_zbuffer, "depthsort": move_depthsort}
CHECKS = {"zbuffer": same_zbuffer, "depthsort": same_depthsort, "backface": same_backface,
          "gouraud": same_gouraud}
PART_NAMES = {"zbuffer": zbuffer_part_name}
# The same renaming from a problem: a class of variants has one item per place, not per pixel.
PROBLEM_PART_NAMES = {"zbuffer": zbuffer_problem_part_name}
