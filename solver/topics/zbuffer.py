"""Depth buffer (the slides' "Deep buffer", Catmull 1974): planes, depths, the buffer algorithm.

Each surface lies in a plane Ax + By + Cz + D = 0: given directly (``planes``), or through
the first three non-collinear vertices v₁, v_j, v_k of its polygon with (A, B, C) = N =
(v_j − v₁) × (v_k − v₁) and D = −N · v₁ (``surfaces``). The depth at pixel (x, y) is

    z = −(Ax + By + D)/C,   and incrementally  z(x + 1, y) = z − A/C,  z(x, y + 1) = z − B/C.

The viewer looks along +z: smaller z is nearer. The algorithm is the slides' loop: Depth(x, y)
= max (+∞) and Fresh(x, y) = background everywhere, then for each surface in drawing order,
each scan line, each pixel it covers: if z < Depth(x, y) (``depth_test = "<="``: z ≤ Depth),
Depth(x, y) = z and Fresh(x, y) = the surface.

Coverage is decided on the exact given coordinates (a pixel (x, y) is sampled at the point
(x, y); a point on a polygon's boundary belongs to it; even-odd rule in the xy projection), so
the float path covers the same pixels by construction. A plane with C = 0 is seen edge-on: z
is not a function of (x, y), the surface draws nothing, and the solution says so.

Depths along a scan line start from the direct formula at the span's first pixel (so no
error is carried from one line to the next); exactly, the walk adds Δz/Δx = −A/C pixel by
pixel (the slides' incremental form, identical to the direct values); in floats it takes
z₀ + k·Δz/Δx, so rounding does not accumulate along a line either.

Steps (the unit an ``Uncertain`` float comparison hands over to the exact run): on rasters up
to 16 × 16, two per surface per scan line it covers — ``scan.<S>.<y>`` (the depths along
the span) and ``test.<S>.<y>`` (the depth test: the row of Fresh after it); the tables
``depth`` and ``frame`` are then assembled from those values. Larger rasters are computed in
one step (``frame``) and summarized.
"""

from __future__ import annotations

import dataclasses
import math
import re
from fractions import Fraction
from functools import cmp_to_key

import sympy as sp

from .. import formulas, geometry as g
from ..arith import BoundedFloat
from ..derivation import Noted, Table, Undefined
from ..errors import DegenerateGeometry
from ..problem import split_names, vector
from ..parts import Kind, Part

# How an answer to each part is read and named (the grader reads this; see solver/parts.py).
ANSWER_PARTS = (
    Part("plane.*", Kind.PLANE, "mặt phẳng (A; B; C; D) của {0}", "the plane (A, B, C, D) of {0}"),
    Part("dzdx.*", Kind.NUMBER, "số gia −A/C của {0}", "the increment −A/C of {0}", symbols=("−A/C", "-A/C", "dz/dx")),
    Part("dzdy.*", Kind.NUMBER, "số gia −B/C của {0}", "the increment −B/C of {0}", symbols=("−B/C", "-B/C", "dz/dy")),
    Part("z.*.*", Kind.NUMBER, "z của {0} tại ({1})", "z of {0} at ({1})", symbols=("z",)),
    Part("visible.*", Kind.LABEL, "mặt nhìn thấy tại ({0})", "the surface seen at ({0})"),
    Part("depth", Kind.TABLE, "bộ đệm độ sâu", "the depth buffer"),
    Part("frame", Kind.TABLE, "bộ đệm khung", "the frame buffer"),
)

# Words for a pixel no surface covers (its z does not exist; the pixel shows the background)
# and for the background itself.
WORDS = {
    "undefined": ("không phủ", "không phủ tới", "không phủ pixel", "không phủ điểm ảnh", "không che", "không che phủ",
                  "không chứa", "ở ngoài", "nằm ngoài", "ngoài đa giác", "ngoài tam giác", "ngoài mặt", "không thuộc",
                  "not covered", "outside", "does not cover", "không cắt", "không chiếu tới", "không tới", "ngoài",
                  "is outside", "lies outside"),
    "background": ("background", "nền", "phông nền", "màu nền", "nền ảnh"),
}

SMALL = 16                  # rasters up to SMALL x SMALL get per-scan-line steps and full grids
MAX_PIXELS = 1_000_000      # refuse larger rasters (the exact run would take minutes)
_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


class _Max(str):
    """The depth buffer's initial value "max" (+∞).

    A string (the output contract prints "max"), whose float is +inf so that generic
    number printing (the ≈ decimals of a table) does not fail on it.
    """

    __slots__ = ()

    def __float__(self) -> float:
        return math.inf


MAX = _Max("max")


# --------------------------------------------------------------------------- reading
def read_given(f) -> dict:
    points = f.points("points") if f.has("points") else {}
    if not f.has("surfaces") and not f.has("planes"):
        f.fail("surfaces", "give surfaces (name → polygon) or planes (name → {A, B, C, D})")
    surfaces: dict[str, dict] = {}
    if f.has("surfaces"):
        sf = f.sub("surfaces")
        if not sf.table:
            f.fail("surfaces", "no surfaces")
        for name, spec in sf.table.items():
            surfaces[_surface_name(f, "surfaces", name)] = _read_polygon(f, sf, str(name), spec, points)
    if f.has("planes"):
        pf = f.sub("planes")
        if not pf.table:
            f.fail("planes", "no planes")
        for name in pf.table:
            key = _surface_name(f, "planes", name)
            if key in surfaces:
                f.fail(f"planes.{name}", f"surface {key!r} is also listed in surfaces")
            surfaces[key] = _read_plane(pf, str(name))
    background = f.string("background", "background")
    if not background or background in surfaces:
        f.fail("background", f"the background needs a name different from every surface's (got {background!r})")
    order = _read_order(f, surfaces)
    pixels = _read_pixels(f)
    raster = _read_raster(f)
    if not pixels and raster is None:
        f.fail("pixels", "give pixels (a list of [x, y]) and/or raster = { x = [x0, x1], y = [y0, y1] }")
    return {"surfaces": surfaces, "order": order, "pixels": pixels, "raster": raster, "background": background}


def _surface_name(f, table: str, name) -> str:
    name = str(name)
    if not name or "." in name or any(c.isspace() for c in name):
        f.fail(f"{table}.{name}", "a surface name must be non-empty, without dots or spaces (it is part of answer names)")
    return name


def _read_polygon(f, sf, name: str, spec, points) -> dict:
    where = sf.where(name)
    if isinstance(spec, list) and spec and all(isinstance(v, list) for v in spec):
        verts = [vector(v, f.file, f"{where}[{i}]", (3,)) for i, v in enumerate(spec)]
        labels = [f"v{str(i + 1).translate(_SUB)}" for i in range(len(verts))]
    else:
        if not points:
            sf.fail(name, "polygons given by point names need a points table")
        labels = split_names(spec, points, f.file, where)
        verts = [points[n] for n in labels]
    if len(verts) < 3:
        sf.fail(name, f"polygon {name} needs at least 3 vertices, got {len(verts)}")
    tri = g.first_noncollinear(verts)
    if tri is None:
        sf.fail(name, f"all vertices of polygon {name} are collinear: it spans no plane")
    i, j, k = tri
    plane = g.plane_through(verts[i], verts[j], verts[k])
    for label, v in zip(labels, verts):
        off = g.plane_value(plane, v)
        if not g.is_zero(off):
            sf.fail(name, f"polygon {name} is not planar: vertex {label} is off the plane through "
                          f"{labels[i]}, {labels[j]}, {labels[k]} (Ax + By + Cz + D = {sp.sstr(off)} there)")
    return {"labels": labels, "verts": tuple(verts), "tri": tri, "plane": plane}


def _read_plane(pf, name: str) -> dict:
    t = pf.sub(name)
    extra = [k for k in t.table if k not in ("A", "B", "C", "D")]
    if extra:
        t.fail(extra[0], "a plane is { A, B, C, D } (Ax + By + Cz + D = 0)")
    plane = tuple(t.number(k) for k in ("A", "B", "C", "D"))
    if g.is_zero_vector(plane[:3]):
        pf.fail(name, f"A = B = C = 0: {name} is not a plane")
    return {"labels": None, "verts": None, "tri": None, "plane": plane}


def _read_order(f, surfaces) -> list[str]:
    if not f.has("draw_order"):
        return list(surfaces)
    order = f.raw("draw_order")
    if not isinstance(order, list) or not all(isinstance(s, str) for s in order):
        f.fail("draw_order", "expected a list of surface names")
    for s in order:
        if s not in surfaces:
            f.fail("draw_order", f"unknown surface {s!r}")
    if len(set(order)) != len(order):
        f.fail("draw_order", "a surface is listed twice")
    missing = [s for s in surfaces if s not in order]
    if missing:
        f.fail("draw_order", f"every surface must be drawn: missing {', '.join(missing)}")
    return list(order)


def _read_pixels(f) -> dict[str, tuple]:
    spec = f.raw("pixels", [])
    if not isinstance(spec, list):
        f.fail("pixels", "expected a list of [x, y]")
    out: dict[str, tuple] = {}
    seen: dict[tuple, str] = {}
    for i, v in enumerate(spec):
        x, y = vector(v, f.file, f"{f.where('pixels')}[{i}]", (2,))
        key = pixel_key(v[0], v[1])
        if (x, y) in seen or key in out:
            f.fail(f"pixels[{i}]", f"pixel ({key}) is listed twice")
        seen[(x, y)] = key
        out[key] = (x, y)
    return out


def pixel_key(x, y) -> str:
    """The pixel's part of an answer name, as the problem wrote its coordinates:
    ``z.S1.1,2``, ``visible.0.25,3`` (a TOML float), ``visible.1/4,3`` (a string)."""
    return f"{_written(x)},{_written(y)}"


def _written(c) -> str:
    """A coordinate as written in the problem file: an integer, a TOML float (read exactly,
    so a terminating decimal: shown in decimal notation) or a string in the safe syntax."""
    if isinstance(c, str):
        return c.strip()
    if isinstance(c, sp.Rational) and not c.is_Integer:
        return _decimal(c)
    return sp.sstr(c)


def _decimal(r: sp.Rational) -> str:
    """A rational whose denominator is 2^a·5^b in decimal notation, as a TOML float is
    written (1/4 → "0.25", 10^-300 → "1e-300")."""
    from decimal import Decimal, localcontext
    with localcontext() as ctx:
        ctx.prec = len(str(r.p)) + len(str(r.q)) + 2     # enough digits: the quotient terminates
        return str((Decimal(int(r.p)) / Decimal(int(r.q))).normalize()).lower()


def _read_raster(f):
    if not f.has("raster"):
        return None
    r = f.sub("raster")
    ranges = []
    for axis in ("x", "y"):
        v = vector(r.raw(axis), f.file, r.where(axis), (2,))
        if not all(c.is_Integer for c in v):
            r.fail(axis, "pixel ranges are integers (inclusive): [first, last]")
        lo, hi = int(v[0]), int(v[1])
        if lo > hi:
            r.fail(axis, f"empty range: {lo} > {hi}")
        ranges.append((lo, hi))
    (x0, x1), (y0, y1) = ranges
    n = (x1 - x0 + 1) * (y1 - y0 + 1)
    if n > MAX_PIXELS:
        f.fail("raster", f"{n} pixels: at most {MAX_PIXELS} are solved")
    return tuple(ranges)


# --------------------------------------------------------------------------- parts
def parts(problem) -> list[str]:
    gv = problem.given
    out = []
    for S in gv["surfaces"]:
        out += [f"plane.{S}", f"dzdx.{S}", f"dzdy.{S}"]
    for key in gv["pixels"]:
        out += [f"z.{S}.{key}" for S in gv["surfaces"]]
        out.append(f"visible.{key}")
    if gv["raster"] is not None:
        out += ["depth", "frame"]
    return out


def part_path(problem, part) -> tuple[str, ...]:
    """``z.<S>.<pixel>`` → ("z", S, pixel), ``visible.<pixel>``, ``plane.<S>`` …: surface
    names and pixels kept whole (a pixel "0.25,3" holds a dot, a surface name may)."""
    head, _, rest = part.partition(".")
    if head == "z":
        gv = problem.given
        for S in gv["surfaces"]:
            if rest.startswith(S + ".") and rest[len(S) + 1:] in gv["pixels"]:
                return ("z", S, rest[len(S) + 1:])
    return (head, rest) if rest else (head,)


_RASTER_KEY = re.compile(r"(-?\d{1,7}),(-?\d{1,7})")


def with_parts(problem, names):
    """The problem asked also at the raster's pixels that these part names probe beyond its
    listed ``pixels`` (``z.S.x,y``, ``visible.x,y``: any pixel of the raster can be asked);
    the problem itself when none does. A grader asks this for a part it does not know."""
    gv = problem.given
    if gv["raster"] is None:
        return problem
    (x0, x1), (y0, y1) = gv["raster"]
    extra: dict[str, tuple] = {}
    for name in names:
        head, _, rest = name.partition(".")
        if head == "z":
            S = next((S for S in gv["surfaces"] if rest.startswith(S + ".")), None)
            rest = rest[len(S) + 1:] if S is not None else ""
        elif head != "visible":
            continue
        m = _RASTER_KEY.fullmatch(rest)
        if not m or rest in gv["pixels"]:
            continue
        x, y = int(m[1]), int(m[2])
        if x0 <= x <= x1 and y0 <= y <= y1 and rest == pixel_key(x, y):
            extra[rest] = (sp.Integer(x), sp.Integer(y))
    if not extra:
        return problem
    given = {**gv, "pixels": {**gv["pixels"], **extra}}
    asked = problem.ask + tuple(n for n in names if n not in problem.ask) if problem.ask else problem.ask
    return dataclasses.replace(problem, given=given, ask=asked)


# --------------------------------------------------------------------------- exact coverage
def _esign(x) -> int:
    """Exact sign of a given-coordinate expression (Fraction, int or sympy)."""
    if isinstance(x, (int, Fraction)):
        return (x > 0) - (x < 0)
    if isinstance(x, sp.Rational):
        return (x.p > 0) - (x.p < 0)
    if g.is_zero(x):
        return 0
    return 1 if bool(x > 0) else -1


def _exact_kind(vs):
    """Rational coordinates as Fractions (fast exact arithmetic); anything else stays sympy."""
    if all(isinstance(c, sp.Rational) for v in vs for c in v):
        return [tuple(Fraction(int(c.p), int(c.q)) for c in v) for v in vs]
    return [tuple(v) for v in vs]


def _ceil(x) -> int:
    return math.ceil(x) if isinstance(x, (int, Fraction)) else int(sp.ceiling(x))


def _floor(x) -> int:
    return math.floor(x) if isinstance(x, (int, Fraction)) else int(sp.floor(x))


_ORDER = cmp_to_key(lambda a, b: _esign(a - b))


def real_spans(poly, y) -> list[tuple]:
    """The closed polygon (xy projection, even-odd rule) cut by the line at height y.

    Interior: pairs of crossings of the non-horizontal edges, with the half-open rule
    ymin <= y < ymax so a vertex on the line counts once. Boundary: where each closed edge
    meets the line (a point, or the whole edge if it lies on the line). The union, merged,
    as closed intervals [l, r]. Exact: Fractions (rational coordinates, native comparisons)
    or sympy numbers (radicals, compared through their exact sign).
    """
    if isinstance(poly[0][0], Fraction) and isinstance(y, (int, Fraction)):
        return _spans(poly, y, lambda a, b: (a > b) - (a < b), sorted)
    return _spans(poly, y, lambda a, b: _esign(a - b), lambda xs: sorted(xs, key=_ORDER))


def _spans(poly, y, cmp, sort) -> list[tuple]:
    n = len(poly)
    crossings, pieces = [], []
    for i in range(n):
        (xa, ya), (xb, yb) = poly[i][:2], poly[(i + 1) % n][:2]
        dy = cmp(yb, ya)
        if dy == 0:
            if cmp(ya, y) == 0:
                pieces.append((xa, xb) if cmp(xb, xa) >= 0 else (xb, xa))
            continue
        lo, hi = (ya, yb) if dy > 0 else (yb, ya)
        if cmp(y, lo) < 0 or cmp(y, hi) > 0:
            continue
        x = formulas.edge_x((xa, ya), (xb, yb), y)
        pieces.append((x, x))
        if cmp(y, hi) < 0:
            crossings.append(x)
    crossings = sort(crossings)
    pieces += [(crossings[i], crossings[i + 1]) for i in range(0, len(crossings) - 1, 2)]
    pieces.sort(key=cmp_to_key(lambda a, b: cmp(a[0], b[0]) or cmp(a[1], b[1])))
    merged: list[list] = []
    for l, r in pieces:
        if merged and cmp(l, merged[-1][1]) <= 0:
            if cmp(r, merged[-1][1]) > 0:
                merged[-1][1] = r
        else:
            merged.append([l, r])
    return [tuple(m) for m in merged]


def _covers_point(poly, x, y) -> bool:
    return any(_esign(x - l) >= 0 and _esign(r - x) >= 0 for l, r in real_spans(poly, y))


# --------------------------------------------------------------------------- text pieces
def _txt(x) -> str:
    """A cell or number as short text (language-neutral: integers, fractions, max, names)."""
    if isinstance(x, str):
        return "+∞" if isinstance(x, _Max) else x        # the slides' max: nothing drawn yet
    if isinstance(x, BoundedFloat):
        x = x.v
    if isinstance(x, sp.Integer):
        return str(x.p)
    if isinstance(x, sp.Rational):
        return f"{x.p}/{x.q}"
    if isinstance(x, float):
        return "0" if x == 0 else f"{x:.6g}"
    if isinstance(x, (int, Fraction)):
        return str(x)
    from ..report import format as fmt     # radicals: the report's √ notation
    return fmt.exact(x, "en")


def _factor(x) -> str:
    """A number as a factor of a product: negatives and fractions in parentheses."""
    s = _txt(x)
    return f"({s})" if s.startswith(("-", "−")) or any(c in s for c in "/ ·+") else s


def _tuple_txt(xs, sep=", ") -> str:
    return "(" + sep.join(_txt(c) for c in xs) + ")"


def _negative(x) -> bool:
    if isinstance(x, BoundedFloat):
        return x.v < 0
    if isinstance(x, sp.Rational):
        return x.p < 0
    if isinstance(x, sp.Basic):
        return x.could_extract_minus_sign()
    return x < 0


def _is_zero_display(x) -> bool:
    if isinstance(x, BoundedFloat):
        return x.v == 0.0 and x.e == 0.0
    return g.is_zero(x)


def _equation(P) -> str:
    """Ax + By + Cz + D = 0 written out: 2x − y + 3z − 6 = 0."""
    out = []
    for c, var in zip(P, ("x", "y", "z", "")):
        if _is_zero_display(c):
            continue
        neg = _negative(c)
        mag = _txt(-c if neg else c)
        if var:
            mag = "" if mag == "1" else (f"({mag})" if any(ch in mag for ch in "/ ·+") else mag)
        term = mag + var
        if not out:
            out.append(("−" if neg else "") + term)
        else:
            out.append(("− " if neg else "+ ") + term)
    return (" ".join(out) or "0") + " = 0"


class _Lazy:
    """Text made when it is printed (``str``), not when the step is computed: the float path and
    the grader never pay for the wording of a worked solution."""

    __slots__ = ("fn", "args")

    def __init__(self, fn, *args):
        self.fn, self.args = fn, args

    def __str__(self) -> str:
        return self.fn(*self.args)


def _marks_txt(marks) -> str:
    return "; ".join(f"x = {x}: {_txt(z)} {rel} {_txt(cur)} {'✓' if win else '✗'}" for x, z, rel, cur, win in marks)


def _trace_txt(trace) -> str:
    return "; ".join(f"{S}: —" if z is None else f"{S}: z = {_txt(z)} {rel} {_txt(cur)} {'✓' if win else '✗'}"
                     for S, z, rel, cur, win in trace)


def _ranges_txt(ivs) -> str:
    return ", ".join(f"{a}" if a == b else f"{a}…{b}" for a, b in ivs)


def _pixels_txt(pixels, sep) -> str:
    shown = [f"({_txt(x)}{sep}{_txt(y)})" for x, y in pixels[:10]]
    return ", ".join(shown) + (", …" if len(pixels) > 10 else "")


def _grid(rows, x0, y0, indent=7) -> str:
    """Rows (by y) of cell texts as an aligned grid, one line per y, with x across the top."""
    cells = [[_txt(c) for c in row] for row in rows]
    width = max([len(c) for row in cells for c in row] + [len(str(x0 + len(rows[0]) - 1)), len(str(x0))])
    head = max(len("y \\ x"), len(str(y0 + len(rows) - 1)), len(str(y0)))
    pad = " " * indent
    lines = [pad + "y \\ x".rjust(head) + " | " + " ".join(str(x0 + i).rjust(width) for i in range(len(rows[0])))]
    lines.append(pad + "-" * head + "-+-" + "-" * ((width + 1) * len(rows[0]) - 1))
    for j, row in enumerate(cells):
        lines.append(pad + str(y0 + j).rjust(head) + " | " + " ".join(c.rjust(width) for c in row))
    return "\n" + "\n".join(lines)


# --------------------------------------------------------------------------- the solver
def _sign(x) -> int:
    """Sign in the run's arithmetic: exact, or a bounded float (Uncertain when too close)."""
    if isinstance(x, sp.Rational):
        return (x.p > 0) - (x.p < 0)
    if isinstance(x, sp.Basic):
        return _esign(x)
    return 1 if x > 0 else (-1 if x < 0 else 0)


class _ZBuffer:
    def __init__(self, problem, d):
        self.p, self.d, self.ar = problem, d, d.arith
        gv = problem.given
        self.surf = gv["surfaces"]
        self.order = gv["order"]
        self.bg = gv["background"]
        self.pixels = gv["pixels"]
        self.key_at = {xy: key for key, xy in self.pixels.items()}     # a listed neighbour's key
        self.raster = gv["raster"]
        self.test = problem.conventions["depth_test"]
        self.le = self.test == "<="
        self._poly: dict[str, list] = {}
        self._cover: dict[str, dict] = {}
        self._drawn = None
        self._large_depth = None
        self.ties: dict[tuple[str, str], list] = {}

    # planes and increments ---------------------------------------------------------
    def plane(self, S):
        name = f"plane.{S}"
        if self.d.has(name):
            return self.d.value(name)
        s, num = self.surf[S], self.ar.num
        if s["verts"] is None:
            P = tuple(num(c) for c in s["plane"])
            return self.d.step(name, "zb.plane_given", lambda: Noted(P, "zb.plane_equation", (_Lazy(_equation, P),)),
                               inputs={}, params={"surface": S})
        lab, (i, j, k) = s["labels"], s["tri"]
        vs = [tuple(num(c) for c in v) for v in s["verts"]]
        e1 = self.d.step(f"plane.{S}.e1", "edge_vector", lambda: g.sub(vs[j], vs[i]),
                         inputs={lab[j]: vs[j], lab[i]: vs[i]}, params={"from": lab[i], "to": lab[j]})
        e2 = self.d.step(f"plane.{S}.e2", "edge_vector", lambda: g.sub(vs[k], vs[i]),
                         inputs={lab[k]: vs[k], lab[i]: vs[i]}, params={"from": lab[i], "to": lab[k]})
        skipped = (j, k) != (1, 2)
        N = self.d.step(f"plane.{S}.N", "face_normal_cross",
                        lambda: Noted(g.cross(e1, e2), "skipped_collinear") if skipped else g.cross(e1, e2),
                        inputs={"a": e1, "b": e2},
                        params={"face": S, "a": f"{lab[i]}{lab[j]}", "b": f"{lab[i]}{lab[k]}"})
        v1 = vs[i]
        sub = "" if isinstance(N, Undefined) else _Lazy(
            lambda: f"(A, B, C) = {_tuple_txt(N)}, D = −({_factor(N[0])}·{_factor(v1[0])} + "
                    f"{_factor(N[1])}·{_factor(v1[1])} + {_factor(N[2])}·{_factor(v1[2])})")

        def compute():
            P = (*N, -g.dot(N, v1))
            return Noted(P, "zb.plane_equation", (_Lazy(_equation, P),))
        return self.d.step(name, "zb.plane_through", compute, inputs={"N": N, lab[i]: v1},
                           params={"surface": S, "p1": lab[i], "p2": lab[j], "p3": lab[k], "sub": sub})

    def _coeffs(self, S):
        P = self.plane(S)
        return (P,) * 4 if isinstance(P, Undefined) else P

    def _increment(self, S, axis):
        A, B, C, D = self._coeffs(S)
        top = A if axis == "x" else B

        def compute():
            if _sign(C) == 0:
                raise DegenerateGeometry("zb.edge_on_plane", S)
            step = formulas.depth_steps((A, B, C, D))[0 if axis == "x" else 1]
            return -step if self.p.conventions.get("mistake") == "increment_sign" else step
        label = "A" if axis == "x" else "B"
        v = self.d.step(f"dzd{axis}.{S}", f"zb.dzd{axis}", compute, inputs={label: top, "C": C},
                        params={"surface": S, "sub": _Lazy(lambda: f"−{_factor(top)}/{_factor(C)}")})
        self._note_edge_on(S, v)
        return v

    def dzdx(self, S):
        return self._increment(S, "x")

    def dzdy(self, S):
        return self._increment(S, "y")

    def _note_edge_on(self, S, v):
        if isinstance(v, Undefined) and v.code == "zb.edge_on_plane":
            self.d.warn("zb.edge_on_surface", S)

    # coverage (exact, on the given coordinates) ----------------------------------------
    def poly(self, S):
        if S not in self._poly:
            vs = self.surf[S]["verts"]
            self._poly[S] = None if vs is None else _exact_kind([v[:2] for v in vs])
        return self._poly[S]

    def covers(self, S, x, y) -> bool:
        poly = self.poly(S)
        if poly is None:
            return True
        if isinstance(poly[0][0], Fraction):
            x, y = (Fraction(int(c.p), int(c.q)) if isinstance(c, sp.Rational) else c for c in (x, y))
        return _covers_point(poly, x, y)

    def cover(self, S) -> dict[int, tuple]:
        """Scan line y → the integer x ranges [a, b] of the raster that S covers (non-empty rows only)."""
        if S in self._cover:
            return self._cover[S]
        (x0, x1), (y0, y1) = self.raster
        poly = self.poly(S)
        rows: dict[int, tuple] = {}
        if poly is None:
            rows = {y: ((x0, x1),) for y in range(y0, y1 + 1)}
        else:
            lo = max(y0, _ceil(min((v[1] for v in poly), key=_ORDER)))
            hi = min(y1, _floor(max((v[1] for v in poly), key=_ORDER)))
            for y in range(lo, hi + 1):
                ivs = []
                for l, r in real_spans(poly, y):
                    a, b = max(x0, _ceil(l)), min(x1, _floor(r))
                    if a <= b:
                        ivs.append((a, b))
                if ivs:
                    rows[y] = tuple(ivs)
        self._cover[S] = rows
        return rows

    # depth at listed pixels ----------------------------------------------------------
    def z_at(self, S, key):
        name = f"z.{S}.{key}"
        if self.d.has(name):
            return self.d.value(name)
        xe, ye = self.pixels[key]
        inside = self.covers(S, xe, ye)
        A, B, C, D = self._coeffs(S)
        x, y = self.ar.num(xe), self.ar.num(ye)

        def compute():
            if _sign(C) == 0:
                raise DegenerateGeometry("zb.edge_on_plane", S)
            if not inside:
                raise DegenerateGeometry("zb.outside_surface", S, _txt(xe), _txt(ye))
            z = formulas.plane_depth((A, B, C, D), x, y)
            return self._incremental_check(S, xe, ye, z)
        sub = _Lazy(lambda: f"−({_factor(A)}·{_factor(x)} + {_factor(B)}·{_factor(y)} + {_factor(D)})/{_factor(C)}")
        v = self.d.step(name, "zb.depth_at_pixel" if inside else "zb.depth_outside", compute,
                        inputs={"A": A, "B": B, "C": C, "D": D, "x": x, "y": y},
                        params={"surface": S, "x": _txt(xe), "y": _txt(ye), "sub": sub})
        self._note_edge_on(S, v)
        return v

    def _incremental_check(self, S, xe, ye, z):
        """The slides' incremental form from a listed neighbour (x − 1, y) or (x, y − 1), as a note."""
        for axis, (xn, yn) in (("x", (xe - 1, ye)), ("y", (xe, ye - 1))):
            key = self.key_at.get((xn, yn))
            name, inc = f"z.{S}.{key}", f"dzd{axis}.{S}"
            if key is None or not (self.d.has(name) and self.d.has(inc)):
                continue
            zn, dz = self.d.value(name), self.d.value(inc)
            if isinstance(zn, Undefined) or isinstance(dz, Undefined):
                continue
            return Noted(z, "zb.incremental",
                         (_txt(xn), _txt(yn), f"Δz/Δ{axis}", _Lazy(_txt, zn), _Lazy(_factor, dz), _Lazy(_txt, zn + dz)))
        return z

    def visible(self, key):
        name = f"visible.{key}"
        if self.d.has(name):
            return self.d.value(name)
        zs = {S: self.z_at(S, key) for S in self.order}
        xe, ye = self.pixels[key]

        def compute():
            owner, depth, trace, ties = self.bg, MAX, [], []
            for S in self.order:
                z = zs[S]
                if isinstance(z, Undefined):
                    trace.append((S, None, None, None, None))
                    continue
                win, rel = self._wins(z, depth)
                if rel == "=":
                    ties.append((S, owner))
                trace.append((S, z, rel, depth, win))
                if win:
                    owner, depth = S, z
            return Noted(owner, "zb.pixel_trace", (_Lazy(_trace_txt, tuple(trace)), tuple(ties)))
        v = self.d.step(name, f"zb.visible_at_pixel.{self.test}", compute,
                        inputs={f"z({S})": zs[S] for S in self.order},
                        params={"x": _txt(xe), "y": _txt(ye)}, allow_undefined=True)
        step = self.d.steps[name]
        if step.note == "zb.pixel_trace":
            for new, old in step.note_params[1]:
                self._tie(new, old, (xe, ye))
        return v

    def _wins(self, z, depth):
        """(does z replace the stored depth, the relation shown): the slides' test."""
        if isinstance(depth, _Max):
            return True, "<"
        mistake = self.p.conventions.get("mistake")
        if mistake == "no_depth_test":           # misconception: the last surface drawn wins
            return True, "<"
        s = _sign(z - depth)
        if mistake == "larger_z_nearer":         # misconception: larger z taken as nearer
            s = -s
        if s == 0:
            return self.le, "="
        return s < 0, "<" if s < 0 else ">"

    def _tie(self, new, old, pixel):
        seen = self.ties.setdefault((new, old), [])
        if pixel not in seen:
            seen.append(pixel)

    # the raster -----------------------------------------------------------------------
    def _row_z(self, P, dz, y, ivs):
        """Depths along the covered ranges of scan line y: anchored at each range's first pixel."""
        A, B, C, D = P
        out = []
        for a, b in ivs:
            z0 = formulas.plane_depth((A, B, C, D), a, y)
            out.append(z0)
            if self.ar.exact:
                z = z0
                for _ in range(a + 1, b + 1):
                    z = z + dz          # the slides' z(x + 1, y) = z(x, y) − A/C
                    out.append(z)
            else:
                out.extend(z0 + dz * k for k in range(1, b - a + 1))   # no rounding carried along
        return tuple(out)

    def _row_test(self, S, y, ivs, zs, depth_row, frame_row, marks=None):
        """The depth test of S along scan line y: new rows of Depth and Fresh, and the ties met."""
        x0 = self.raster[0][0]
        depth, frame, ties = list(depth_row), list(frame_row), []
        k = 0
        for a, b in ivs:
            for x in range(a, b + 1):
                z, i = zs[k], x - x0
                k += 1
                win, rel = self._wins(z, depth[i])
                if rel == "=":
                    ties.append((x, y, frame[i]))
                if marks is not None:
                    marks.append((x, z, rel, depth[i], win))
                if win:
                    depth[i], frame[i] = z, S
        return depth, frame, ties

    def _draw(self):
        """Run the algorithm once: Depth and Fresh, as dicts y → list of cells."""
        if self._drawn is not None:
            return self._drawn
        (x0, x1), (y0, y1) = self.raster
        W, H = x1 - x0 + 1, y1 - y0 + 1
        self.d.step("buffers.init", "zb.buffers_init", lambda: (MAX, self.bg), inputs={},
                    params={"xs": _ranges_txt([(x0, x1)]), "ys": _ranges_txt([(y0, y1)]), "background": self.bg})
        drawn = []
        for S in self.order:
            dz = self.dzdx(S)
            if isinstance(dz, Undefined):
                continue
            if not self.cover(S):
                self.d.warn("zb.no_pixels", S)
                continue
            drawn.append((S, dz))
        depth = {y: [MAX] * W for y in range(y0, y1 + 1)}
        frame = {y: [self.bg] * W for y in range(y0, y1 + 1)}
        if W <= SMALL and H <= SMALL:
            for S, dz in drawn:
                P = self.plane(S)
                for y, ivs in self.cover(S).items():
                    self._scan_line(S, P, dz, y, ivs, depth, frame)
        else:
            depth, frame = self._run_large(drawn, depth, frame)
        self._drawn = (depth, frame)
        return self._drawn

    def _scan_line(self, S, P, dz, y, ivs, depth, frame):
        A, B, C, D = P
        anchors = _Lazy(lambda: "; ".join(
            f"z({a}, {y}) = −({_factor(A)}·{a} + {_factor(B)}·{y} + {_factor(D)})/{_factor(C)}" for a, _ in ivs)
            + f"; Δz/Δx = {_txt(dz)}")
        zs = self.d.step(f"scan.{S}.{y}", "zb.scan_line", lambda: self._row_z(P, dz, y, ivs),
                         inputs={"A": A, "B": B, "C": C, "D": D, "Δz/Δx": dz},
                         params={"surface": S, "y": y, "xs": _ranges_txt(ivs),
                                 "sub": anchors})
        if isinstance(zs, Undefined):
            return
        before_d, before_f = tuple(depth[y]), tuple(frame[y])

        def compute():
            marks = []
            nd, nf, ties = self._row_test(S, y, ivs, zs, before_d, before_f, marks)
            nd = tuple(nd)
            return Noted(tuple(nf), "zb.row_test", (_Lazy(_marks_txt, tuple(marks)), y, _Lazy(_tuple_txt, nd),
                                                    _Lazy(_tuple_txt, nd, "; "), tuple(ties)))
        name = f"test.{S}.{y}"
        after = self.d.step(name, f"zb.depth_test_row.{self.test}", compute,
                            inputs={"z": zs, "Depth": before_d, "Fresh": before_f},
                            params={"surface": S, "y": y})
        if isinstance(after, Undefined):
            return
        k = 0
        x0 = self.raster[0][0]
        for a, b in ivs:
            for x in range(a, b + 1):
                if after[x - x0] == S:
                    depth[y][x - x0] = zs[k]
                frame[y][x - x0] = after[x - x0]
                k += 1
        step = self.d.steps[name]
        if step.note == "zb.row_test":
            for x, yy, old in step.note_params[4]:
                self._tie(S, old, (sp.Integer(x), sp.Integer(yy)))

    def _run_large(self, drawn, depth0, frame0):
        (x0, x1), (y0, y1) = self.raster
        inputs = {f"Δz/Δx({S})": dz for S, dz in drawn}

        def compute():
            depth = {y: list(r) for y, r in depth0.items()}
            frame = {y: list(r) for y, r in frame0.items()}
            stats, ties = [], []
            for S, dz in drawn:
                P = self.plane(S)
                covered = 0
                for y, ivs in self.cover(S).items():
                    zs = self._row_z(P, dz, y, ivs)
                    depth[y], frame[y], row_ties = self._row_test(S, y, ivs, zs, depth[y], frame[y])
                    covered += len(zs)
                    ties += [(S, old, x, yy) for x, yy, old in row_ties]
                stats.append((S, covered))
            owned = {}
            for row in frame.values():
                for c in row:
                    owned[c] = owned.get(c, 0) + 1
            self._large_depth = depth
            table = tuple(tuple(frame[y]) for y in range(y0, y1 + 1))
            drawn_txt = ", ".join(f"{S} {n}" for S, n in stats)
            owned_txt = ", ".join(f"{S} {owned.get(S, 0)}" for S in self.order + [self.bg])
            return Noted(table, "zb.run_summary", (drawn_txt, owned_txt, tuple(ties)))
        frame_table = self.d.step("frame", f"zb.run.{self.test}", compute, inputs=inputs,
                                  params={**self._range_params(), "n": (x1 - x0 + 1) * (y1 - y0 + 1)})
        step = self.d.steps["frame"]
        if step.note == "zb.run_summary":
            for S, old, x, yy in step.note_params[2]:
                self._tie(S, old, (sp.Integer(x), sp.Integer(yy)))
        frame = {y0 + j: list(row) for j, row in enumerate(frame_table)}
        return self._large_depth, frame      # no depths if the frame came from the exact run

    def _owner_depths(self, frame):
        """Depth from the owners of a frame taken from the exact run: the direct formula per pixel."""
        x0 = self.raster[0][0]
        planes = {S: self.plane(S) for S in self.order}
        depth = {}
        for y, row in frame.items():
            cells = []
            for i, owner in enumerate(row):
                if owner in planes:
                    A, B, C, D = planes[owner]
                    cells.append(formulas.plane_depth((A, B, C, D), x0 + i, y))
                else:
                    cells.append(MAX)
            depth[y] = cells
        return depth

    def _small(self) -> bool:
        (x0, x1), (y0, y1) = self.raster
        return x1 - x0 + 1 <= SMALL and y1 - y0 + 1 <= SMALL

    def depth(self):
        depth, frame = self._draw()
        (x0, x1), (y0, y1) = self.raster

        def compute():
            rows = depth if depth is not None else self._owner_depths(frame)
            return self._table_note(tuple(tuple(rows[y]) for y in range(y0, y1 + 1)), "depth")
        return self.d.step("depth", "zb.depth_table", compute, inputs={}, params=self._range_params())

    def frame(self):
        _, frame = self._draw()
        if self.d.has("frame"):
            return self.d.value("frame")
        (x0, x1), (y0, y1) = self.raster
        table = tuple(tuple(frame[y]) for y in range(y0, y1 + 1))
        return self.d.step("frame", "zb.frame_table", lambda: self._table_note(table, "frame"), inputs={},
                           params=self._range_params())

    def _range_params(self):
        (x0, x1), (y0, y1) = self.raster
        return {"xs": _ranges_txt([(x0, x1)]), "ys": _ranges_txt([(y0, y1)])}

    def _table_note(self, table, which):
        """The buffer as a Table (printed as a grid up to 16 x 16, summarized beyond)."""
        (x0, x1), (y0, y1) = self.raster
        t = Table(table, x0, y0)
        return t if self._small() else Noted(t, "zb.table_summary", (x1 - x0 + 1, y1 - y0 + 1))

    # warnings ----------------------------------------------------------------------------
    def finish(self):
        sep = {"<": "tie_kept", "<=": "tie_replaced"}[self.test]
        for (new, old), pixels in self.ties.items():
            pixels = sorted(pixels, key=lambda p: (float(p[1]), float(p[0])))
            self.d.warn(f"zb.{sep}", _pixels_txt(pixels, ", "), new, old, _pixels_txt(pixels, "; "), len(pixels))


def solve_parts(problem, d, wanted) -> None:
    z = _ZBuffer(problem, d)
    for part in wanted:
        head, _, rest = part.partition(".")
        if head == "plane":
            z.plane(rest)
        elif head == "dzdx":
            z.dzdx(rest)
        elif head == "dzdy":
            z.dzdy(rest)
        elif head == "z":
            S, key = rest.split(".", 1)
            z.z_at(S, key)
        elif head == "visible":
            z.visible(rest)
        elif part == "depth":
            z.depth()
        elif part == "frame":
            z.frame()
    z.finish()
