"""Depth sorting: the painter's algorithm of Newell, Newell & Sancha (1972).

The viewer looks along +z (parallel projection onto the xy-plane), smaller z is nearer,
and polygons are painted far to near (decreasing z).

1. Depth key of every polygon: the average z of its vertices (the slides) or the largest
   z (``sort_key = "max"``: Newell, Newell & Sancha; Hearn & Baker). Sort by key, far to
   near; equal keys keep the listed order.
2. Take the first polygon P of the list. For every later Q that is not wholly nearer
   (z_max(Q) ≤ z_min(P) needs no test) try, in order, the tests showing that P cannot
   hide Q: (1) x-extents disjoint, (2) y-extents disjoint, (3) P wholly behind the plane
   of Q, (4) Q wholly in front of the plane of P, (5) projections disjoint. When every Q
   passes, draw P and remove it from the list.
3. A Q that fails all five may be hidden by P. Reverse plane tests: Q wholly behind the
   plane of P, or P wholly in front of the plane of Q. If one holds and Q is not marked,
   move Q to the front of the list and mark it. Otherwise (each polygon straddles the
   other's plane, or Q is marked: a cycle) split a polygon along the plane of another and
   put the pieces in its place: ``U.1`` behind the plane, ``U.2`` in front of it.

Planes are A x + B y + C z + D = 0 with signs chosen so that C ≥ 0, so
s(v) = A x + B y + C z + D > 0 means v is behind the plane (farther from the viewer).
Boundary cases all count as "cannot hide": touching extents, vertices on the plane, and
projections that only touch along an edge or at a vertex (they share no interior point,
so the order between them changes no pixel's interior).

Supported: planar simple polygons, convex or not (test 5 triangulates a non-convex
projection). Splitting is implemented for convex polygons; a split of a non-convex polygon
is reported as undefined. A polygon whose plane contains the viewing direction (C = 0)
covers no area on screen; it is sorted, tested and drawn like the others.

For graders: :func:`constraints`, :func:`is_acceptable` and :func:`acceptable_orders` read the
part ``acceptable``: pairs ``"a < b"`` (a must be drawn before b), transitively closed, over
the names of ``draw_order``; every order of those names respecting them paints correctly.
"""

from __future__ import annotations

import re
from fractions import Fraction
from typing import Iterator

import sympy as sp

from .. import geometry as g
from ..arith import BoundedFloat
from ..derivation import Noted, Undefined
from ..errors import DegenerateGeometry
from ..problem import split_names, vector
from . import _polygon2d as p2
from ..parts import Kind, Part

# How an answer to each part is read and named (the grader reads this; see solver/parts.py).
ANSWER_PARTS = (
    Part("key.*", Kind.NUMBER, "khoá độ sâu của {0}", "the depth key of {0}", symbols=("z tb", "key", "khoá", "z̄", "z_tb", "ztb", "z trung bình", "z max", "zmax", "z")),
    Part("sorted", Kind.ORDER, "thứ tự theo khoá (xa đến gần)", "the order by key (far to near)"),
    Part("draw_order", Kind.ORDER, "thứ tự vẽ", "the painting order", painting=True),
    Part("tests", Kind.RECORD, "các phép kiểm tra", "the tests"),
    Part("splits", Kind.RECORD, "các lần chia cắt", "the splits"),
    Part("acceptable", Kind.RECORD, "các thứ tự chấp nhận được", "the acceptable orders"),
)

LISTED_MAX = 24          # wording rules are spelled out for polygons of up to this many vertices
LOOP_LIMIT = 5000        # list operations (draw, move, split) before giving up
SPLIT_LIMIT = 500
LIST_PARTS = ("sorted", "tests", "splits", "draw_order", "acceptable")
_BAD_NAME = re.compile(r"[\s,|<]")
_PIECE_NAME = re.compile(r".*\.\d+")


# --- reading the problem -----------------------------------------------------------------

def read_given(f) -> dict:
    spec = f.raw("polygons")
    if not isinstance(spec, dict) or not spec:
        f.fail("polygons", "expected a table name → list of vertices [x, y, z], "
                           "e.g. { P = [[0, 0, 1], [2, 0, 1], [0, 2, 1]] }")
    points = f.points("points") if f.has("points") else None
    polygons, convex, edge_on = {}, {}, []
    for name, spec_v in spec.items():
        name = str(name)
        key = f"polygons.{name}"
        if not name or _BAD_NAME.search(name) or _PIECE_NAME.fullmatch(name):
            f.fail(key, "a polygon name must not contain spaces, ',', '|' or '<', nor end in "
                        "'.<digits>' (that is how the pieces of a split are named)")
        verts = _read_vertices(f, key, spec_v, points)
        problem = _polygon_problem(verts)
        if problem:
            f.fail(key, problem)
        polygons[name] = verts
        convex[name] = p2.is_convex(_dominant_projection(verts))
        if g.is_zero(_normal(verts)[2]):
            edge_on.append(name)
    return {"polygons": polygons, "convex": convex, "edge_on": edge_on}


def _read_vertices(f, key, spec, points) -> tuple:
    where = f.where(key)
    if isinstance(spec, str) or (isinstance(spec, list) and spec and all(isinstance(c, str) for c in spec)):
        if points is None:
            f.fail(key, "point names need a table [given] points = { A = [x, y, z], … }")
        return tuple(points[n] for n in split_names(spec, points, f.file, where))
    if not isinstance(spec, list):
        f.fail(key, "expected a list of vertices [x, y, z] (or point names)")
    return tuple(vector(v, f.file, f"{where}[{i}]", (3,)) for i, v in enumerate(spec))


def _normal(verts) -> tuple:
    i, j, k = g.first_noncollinear(verts)
    return g.face_normal(verts[i], verts[j], verts[k])


def _dominant_projection(verts) -> list:
    """The polygon in 2D, dropping the coordinate along which its normal is largest."""
    n = [abs(c) for c in _normal(verts)]
    drop = max(range(3), key=lambda i: (n[i], -i))
    keep = [i for i in range(3) if i != drop]
    return [(v[keep[0]], v[keep[1]]) for v in verts]


def _polygon_problem(verts) -> str | None:
    """Why these vertices are not a planar simple polygon (exact), or None."""
    if len(verts) < 3:
        return f"a polygon needs at least 3 vertices, got {len(verts)}"
    tri = g.first_noncollinear(verts)
    if tri is None:
        return "all vertices are collinear: the polygon spans no plane"
    plane = g.plane_through(*(verts[i] for i in tri))
    for m, v in enumerate(verts):
        if not g.is_zero(g.plane_value(plane, v)):
            return f"vertex {m + 1} is not in the plane of the others: the polygon is not planar"
    if not p2.is_simple(_dominant_projection(verts)):
        return "the polygon is not simple (a vertex repeats or two edges cross)"
    return None


def parts(problem) -> list[str]:
    return [f"key.{S}" for S in problem.given["polygons"]] + list(LIST_PARTS)


def part_path(problem, part) -> tuple[str, ...]:
    """``key.<S>`` → ("key", S), the polygon name whole."""
    head, _, rest = part.partition(".")
    return (head, rest) if rest else (head,)


# --- numbers as text (for notes and the list-valued parts) -------------------------------

def _num_text(x) -> str:
    if isinstance(x, BoundedFloat):
        x = x.v
    if isinstance(x, float):
        return str(int(x)) if x.is_integer() and abs(x) < 2 ** 53 else repr(x)
    return sp.sstr(x)


def _point_text(p) -> str:
    return "(" + ", ".join(_num_text(c) for c in p) + ")"


def _verts_text(vs) -> str:
    return "[" + ", ".join(_point_text(v) for v in vs) + "]"


def _plane_text(pl) -> str:
    """A·x + B·y + C·z + D with the plane's numbers, e.g. "x + z − 10"."""
    if isinstance(pl, Undefined):
        return "A·x + B·y + C·z + D"
    out = ""
    for c, var in zip(pl, ("x", "y", "z", "")):
        t = _num_text(c)
        if t == "0":
            continue
        neg = t.startswith("-")
        t = t[1:] if neg else t
        if var:
            t = var if t == "1" else (f"({t})·{var}" if any(ch in t for ch in "/+-*") else f"{t}·{var}")
        out += (" − " if neg else " + ") + t if out else ("−" if neg else "") + t
    return out or "0"


def _least(xs):
    """min, without a decision for error-bounded floats: min is 1-Lipschitz, so the bound is the largest bound."""
    if all(isinstance(x, BoundedFloat) for x in xs):
        return BoundedFloat(min(x.v for x in xs), max(x.e for x in xs))
    return min(xs)


def _greatest(xs):
    if all(isinstance(x, BoundedFloat) for x in xs):
        return BoundedFloat(max(x.v for x in xs), max(x.e for x in xs))
    return max(xs)


def _plane_factor(raw):
    """A positive or negative number making C > 0 (or the first nonzero coefficient > 0 when C = 0)
    and, for rational coefficients, the smallest whole numbers."""
    lead = next((c for c in (raw[2], raw[0], raw[1]) if not g.is_zero(c)), 1)
    sgn = 1 if lead > 0 else -1
    if all(isinstance(c, sp.Rational) for c in raw):
        den = sp.ilcm(*[int(c.q) for c in raw])
        nums = [int(c * den) for c in raw]
        common = sp.igcd(*nums) or 1
        return sp.Rational(sgn * den, common)
    return sp.Integer(sgn)


_YES, _NO = "ds.yes", "ds.no"


class _DepthSort:
    def __init__(self, problem, d):
        self.p, self.d, self.ar = problem, d, d.arith
        gv = problem.given
        self.names = list(gv["polygons"])
        self.exact_verts = dict(gv["polygons"])
        self.verts = {S: tuple(tuple(self.ar.num(c) for c in v) for v in vs) for S, vs in gv["polygons"].items()}
        self.convex = dict(gv["convex"])
        self.root = {S: S for S in self.names}
        # on[S][i]: the original polygons whose plane vertex i of S is known to lie on (exactly):
        # a cut point lies on the cutting plane, every vertex on its own polygon's plane
        self.on = {S: tuple(frozenset((S,)) for _ in vs) for S, vs in gv["polygons"].items()}
        self.kind = problem.conventions["sort_key"]
        self.records: list[str] = []
        self._recorded: set[str] = set()
        self.split_records: list[str] = []
        self.start: list[str] | None = None
        self.drawn: list[str] | None = None
        self.failure: tuple | None = None
        self._count = 0
        self._cuts: dict = {}
        self._planes: dict = {}
        self._gaps: dict = {}
        self._boxes: dict = {}

    def _n(self) -> int:
        self._count += 1
        return self._count

    # per polygon ------------------------------------------------------------------
    def ext(self, S):
        if self.d.has(f"ext.{S}"):          # asked for at every pair: skip building its inputs
            return self.d.value(f"ext.{S}")
        vs = self.verts[S]
        k = len(vs)

        def compute():
            return tuple((_least([v[i] for v in vs]), _greatest([v[i] for v in vs])) for i in range(3))
        return self.d.step(f"ext.{S}", f"ds_extents.{k}" if k <= LISTED_MAX else "ds_extents", compute,
                           inputs={f"v{i + 1}": v for i, v in enumerate(vs)}, params={"poly": S})

    def key(self, S):
        zs = [v[2] for v in self.verts[S]]
        k = len(zs)
        if self.kind == "max":
            compute = lambda: _greatest(zs)  # noqa: E731
        else:
            compute = lambda: sum(zs[1:], zs[0]) / k  # noqa: E731
        rule = f"ds_key.{self.kind}" + (f".{k}" if k <= LISTED_MAX else "")
        return self.d.step(f"key.{S}", rule, compute, inputs={f"z{i + 1}": z for i, z in enumerate(zs)},
                           params={"poly": S, "k": k})

    def sorted(self):
        keys = {S: self.key(S) for S in self.names}

        def compute():
            order = sorted(self.names, key=lambda S: keys[S], reverse=True)   # stable: ties keep the listed order
            groups, run = [], [order[0]]
            for a, b in zip(order, order[1:]):
                if keys[a] == keys[b]:
                    run.append(b)
                else:
                    groups.append(run)
                    run = [b]
            groups.append(run)
            ties = [grp for grp in groups if len(grp) > 1]
            if ties:
                return Noted(order, "ds_key_ties", ("; ".join(" = ".join(grp) for grp in ties),))
            return order
        return self.d.step("sorted", "ds_sorted", compute, inputs=keys)

    def _plane_of(self, R):
        """(raw cross-product plane, factor, plane in this arithmetic) of an original polygon R.

        The plane depends on the given (exact) vertices only, so it is computed exactly and
        the float path gets its coefficients as tightly bounded floats.
        """
        if R not in self._planes:
            vx = self.exact_verts[R]
            i, j, k = g.first_noncollinear(vx)
            raw = g.plane_through(vx[i], vx[j], vx[k])
            factor = _plane_factor(raw)
            self._planes[R] = ((i, j, k), raw, factor, tuple(self.ar.num(c * factor) for c in raw))
        return self._planes[R]

    def plane(self, S):
        """The step: the plane of S's original polygon, scaled so that C ≥ 0 (small whole numbers when rational)."""
        R = self.root[S]
        name = f"plane.{R}"
        if self.d.has(name):
            return self.d.value(name)
        (i, j, k), raw, factor, plane = self._plane_of(R)
        vs = self.verts[R]

        def compute():
            if g.is_zero(raw[2]):
                return Noted(plane, "ds_plane_edge_on", (R,))
            if factor != 1:
                return Noted(plane, "ds_plane_scaled", (_point_text(raw), _num_text(factor)))
            return plane
        return self.d.step(name, "ds_plane", compute, inputs={"v1": vs[i], "v2": vs[j], "v3": vs[k]},
                           params={"poly": R})

    def side(self, U, V):
        pl = self.plane(V)
        vs, on, R = self.verts[U], self.on[U], self.root[V]
        zero = self.ar.num(sp.Integer(0))

        def compute():   # a vertex known to lie on the plane gets an exact 0 (what exact arithmetic gives)
            return tuple(zero if R in on[i] else g.plane_value(pl, v) for i, v in enumerate(vs))
        return self.d.step(f"side.{U}|{V}", "ds_side", compute,
                           inputs={"plane": pl}, params={"U": U, "V": V, "eq": _plane_text(pl)})

    def proj(self, S):
        return tuple((v[0], v[1]) for v in self.verts[S])

    # the tests for one pair -------------------------------------------------------
    def z_check(self, P, Q):
        eP, eQ = self.ext(P), self.ext(Q)

        def compute():
            if eQ[2][1] <= eP[2][0]:
                return Noted("ds.z_nearer", "ds_z_nearer", (Q, P))
            return "ds.z_test"
        return self.d.step(f"z.{P}|{Q}", "ds_z", compute,
                           inputs={"zmin_P": eP[2][0], "zmax_P": eP[2][1], "zmin_Q": eQ[2][0], "zmax_Q": eQ[2][1]},
                           params={"P": P, "Q": Q})

    def _extent_test(self, P, Q, axis: int, number: str):
        eP, eQ = self.ext(P), self.ext(Q)

        def compute():
            if eP[axis][1] <= eQ[axis][0] or eQ[axis][1] <= eP[axis][0]:
                return Noted(_YES, "ds_settled", (number, P, Q))
            return _NO
        return self.d.step(f"t{number}.{P}|{Q}", f"ds_test{number}", compute,
                           inputs={"min_P": eP[axis][0], "max_P": eP[axis][1], "min_Q": eQ[axis][0], "max_Q": eQ[axis][1]},
                           params={"P": P, "Q": Q})

    def _plane_test(self, P, Q, number: str, U, V, want: int):
        """Test ``number`` of the pair (P, Q): every vertex of U on the side ``want`` of V's plane
        (+1 behind, −1 in front) or on it. Tests 3 and 4 show P cannot hide Q; 3′ and 4′ that Q cannot hide P."""
        s = self.side(U, V)
        pl = self.plane(V)
        note = "ds_reverse" if number.endswith("′") else "ds_settled"

        def compute():
            if g.is_zero(pl[2]):
                return Noted(_NO, "ds_plane_vertical", (self.root[V],))
            if all(p2.sign(x) * want >= 0 for x in s):
                return Noted(_YES, note, (number, P, Q))
            return _NO
        tag = {"3": "3", "4": "4", "3′": "3r", "4′": "4r"}[number]
        return self.d.step(f"t{tag}.{P}|{Q}", f"ds_test{tag}", compute, inputs={"s": s}, params={"P": P, "Q": Q})

    def test3(self, P, Q):
        return self._plane_test(P, Q, "3", P, Q, +1)      # P wholly behind Q's plane

    def test4(self, P, Q):
        return self._plane_test(P, Q, "4", Q, P, -1)      # Q wholly in front of P's plane

    def test3r(self, P, Q):
        return self._plane_test(P, Q, "3′", Q, P, +1)     # Q wholly behind P's plane

    def test4r(self, P, Q):
        return self._plane_test(P, Q, "4′", P, Q, -1)     # P wholly in front of Q's plane

    def test5(self, P, Q):
        a, b = self.proj(P), self.proj(Q)
        ca, cb = self.convex[P], self.convex[Q]

        def compute():
            sep = p2.separation(a, b, ca, cb)
            if sep is None:
                region = p2.overlap_regions(a, b, ca, cb)[0]
                return Noted(_NO, "ds_overlap_point", (_point_text(p2.centroid(region)),))
            if sep[0] == "no_area":
                return Noted(_YES, "ds_no_area", ((P, Q)[sep[1]], P, Q))
            if sep[0] == "edge":
                which, i = sep[1], sep[2]
                poly = p2.ccw((a, b)[which])
                u, v = poly[i], poly[(i + 1) % len(poly)]
                return Noted(_YES, "ds_separating_edge", (_point_text(u), _point_text(v), (P, Q)[which], P, Q))
            return Noted(_YES, "ds_triangles_apart", (P, Q))
        return self.d.step(f"t5.{P}|{Q}", "ds_test5", compute, inputs={f"{P}′": a, f"{Q}′": b},
                           params={"P": P, "Q": Q})

    def pair(self, P, Q):
        """The code of the test showing that P cannot hide Q ("z" for depth alone), or None."""
        if self.z_check(P, Q) == "ds.z_nearer":
            return "z"
        tests = (("x", lambda: self._extent_test(P, Q, 0, "1")), ("y", lambda: self._extent_test(P, Q, 1, "2")),
                 ("behind", lambda: self.test3(P, Q)), ("front", lambda: self.test4(P, Q)),
                 ("projection", lambda: self.test5(P, Q)))
        for code, run in tests:
            if run() == _YES:
                return code
        return None

    def reverse(self, P, Q):
        """Can Q be drawn before P? "behind" / "front" (which reverse test), or None."""
        if self.test3r(P, Q) == _YES:
            return "behind"
        if self.test4r(P, Q) == _YES:
            return "front"
        return None

    def _record(self, P, Q, code):
        phrase = {"x": "x-extents disjoint", "y": "y-extents disjoint", "behind": f"{P} behind plane of {Q}",
                  "front": f"{Q} in front of plane of {P}", "projection": "projections disjoint",
                  "reorder": f"{Q} moved before {P}", "split": "split"}[code]
        rec = f"{P},{Q}: {phrase}"
        if rec not in self._recorded:
            self._recorded.add(rec)
            self.records.append(rec)

    # splitting -----------------------------------------------------------------------
    def _cut(self, U, V):
        """(far piece, near piece, points on the plane, on-plane sets) of U cut by V's plane.

        Far is s ≥ 0, near is s ≤ 0. Computed exactly from the given vertices whatever the
        arithmetic (a few rational operations), so the pieces of the float path are the
        exact pieces correctly rounded.
        """
        key = (U, V)
        if key not in self._cuts:
            if not self.convex[U]:
                raise DegenerateGeometry("ds_split_nonconvex", U)
            R = self.root[V]
            pl = tuple(c * self._plane_of(R)[2] for c in self._plane_of(R)[1])
            vs, known = self.exact_verts[U], self.on[U]
            s = [sp.Integer(0) if R in known[i] else g.plane_value(pl, v) for i, v in enumerate(vs)]
            far, near, on, far_on, near_on = [], [], [], [], []
            n = len(vs)
            for i in range(n):
                a, b, sa, sb = vs[i], vs[(i + 1) % n], s[i], s[(i + 1) % n]
                ga, gb = p2.sign(sa), p2.sign(sb)
                ka = known[i] | {R} if ga == 0 else known[i]
                if ga >= 0:
                    far.append(a)
                    far_on.append(ka)
                if ga <= 0:
                    near.append(a)
                    near_on.append(ka)
                if ga == 0:
                    on.append(a)
                if ga * gb < 0:
                    t = sa / (sa - sb)
                    p = tuple(a[m] + t * (b[m] - a[m]) for m in range(3))
                    kp = (known[i] & known[(i + 1) % n]) | {R}
                    for lst, onl in ((far, far_on), (near, near_on)):
                        lst.append(p)
                        onl.append(kp)
                    on.append(p)
            if len(far) < 3 or len(near) < 3:
                raise DegenerateGeometry("ds_no_straddle", U, V)
            self._cuts[key] = (tuple(far), tuple(near), tuple(on), (tuple(far_on), tuple(near_on)))
        return self._cuts[key]

    def _live(self, pts):
        return tuple(tuple(self.ar.num(c) for c in p) for p in pts)

    def split(self, U, V):
        """Split U along V's plane; return the two piece names, or an Undefined."""
        s = self.side(U, V)
        on = self.d.step(f"split.{U}|{V}", "ds_split", lambda: self._live(self._cut(U, V)[2]), inputs={"s": s},
                         params={"U": U, "V": V})
        if isinstance(on, Undefined):
            return on
        far, near, _, (far_on, near_on) = self._cut(U, V)
        names = []
        for idx, rule, exact, known in ((0, "ds_piece_far", far, far_on), (1, "ds_piece_near", near, near_on)):
            piece = f"{U}.{idx + 1}"
            vs = self.d.step(f"piece.{piece}", rule, lambda exact=exact: self._live(exact),
                             params={"piece": piece, "U": U, "V": V})
            self.verts[piece], self.exact_verts[piece] = vs, exact
            self.convex[piece], self.root[piece], self.on[piece] = True, self.root[U], known
            names.append(piece)
        self.split_records.append(f"{U} split by plane of {V}: {names[0]} = {_verts_text(far)}; "
                                  f"{names[1]} = {_verts_text(near)}")
        return names

    def choose_split(self, P, Q, members):
        """A cycle: the first (U, V) of the cycle with U straddling V's plane, or None."""
        self.d.step(f"cycle.{self._n()}", "ds_cycle", lambda: list(members), params={"P": P, "Q": Q})
        candidates = [(P, Q), (Q, P)] + [(U, V) for U in members for V in members
                                         if U != V and (U, V) not in ((P, Q), (Q, P))]
        candidates.sort(key=lambda uv: not self.convex[uv[0]])      # convex polygons first (stable)
        for U, V in candidates:
            if self.straddle(U, V) == _YES:
                return (U, V)
        return None

    def straddle(self, U, V):
        """Does U have vertices on both sides of V's plane?"""
        s = self.side(U, V)

        def compute():
            signs = [p2.sign(x) for x in s]
            return _YES if (1 in signs and -1 in signs) else _NO
        return self.d.step(f"straddle.{U}|{V}", "ds_straddle", compute, inputs={"s": s},
                           params={"U": U, "V": V})

    # the float path's exact decisions --------------------------------------------------
    def exact_companion(self) -> "_DepthSort":
        """An exact twin of this float run sharing its list state (pieces, roots, on-plane
        sets, exact cuts), so a float decision too close to call is made exactly for that
        one step, not by solving the whole problem again."""
        from ..arith import Exact
        from ..derivation import Derivation
        twin = _DepthSort(self.p, Derivation(Exact, trace=self.d.trace))
        twin.verts = twin.exact_verts = self.exact_verts
        twin.convex, twin.root, twin.on = self.convex, self.root, self.on
        twin._cuts, twin._gaps, twin._boxes = self._cuts, self._gaps, self._boxes
        return twin

    def exact_step(self, name: str):
        """Compute the step ``name`` in this (exact) run; its derivation, or None for a step
        that is not a single comparison (the whole exact run decides those)."""
        head, _, rest = name.partition(".")
        P, _, Q = rest.partition("|")
        pair_steps = {"z": self.z_check, "t1": lambda P, Q: self._extent_test(P, Q, 0, "1"),
                      "t2": lambda P, Q: self._extent_test(P, Q, 1, "2"), "t3": self.test3, "t4": self.test4,
                      "t3r": self.test3r, "t4r": self.test4r, "t5": self.test5, "side": self.side,
                      "straddle": self.straddle}
        if head == "sorted" and not rest:
            self.sorted()
        elif head in ("key", "ext", "plane") and rest and not Q:
            {"key": self.key, "ext": self.ext, "plane": self.plane}[head](rest)
        elif head in pair_steps and Q:
            pair_steps[head](P, Q)
        else:
            return None
        return self.d

    # the list ------------------------------------------------------------------------
    def run(self):
        if self.start is not None:
            return
        for S in self.names:
            self.ext(S)
        self.start = list(self.sorted())
        order, marked, drawn = list(self.start), set(), []
        splits = 0
        for _ in range(LOOP_LIMIT):
            if not order:
                break
            P = order[0]
            action = None
            for Q in order[1:]:
                verdict = self.pair(P, Q)
                if verdict is not None:
                    if verdict != "z":
                        self._record(P, Q, verdict)
                    continue
                rev = self.reverse(P, Q)
                if rev is not None and Q not in marked:
                    self._record(P, Q, "reorder")
                    action = ("move", Q)
                else:
                    self._record(P, Q, "split")
                    action = ("split", Q, rev is not None)
                break
            if action is None:
                drawn.append(P)
                order.pop(0)
                self.d.step(f"draw.{P}", "ds_draw", lambda drawn=list(drawn): drawn, params={"P": P})
            elif action[0] == "move":
                Q = action[1]
                order.remove(Q)
                order.insert(0, Q)
                marked.add(Q)
                self.d.step(f"move.{self._n()}", "ds_move", lambda o=list(order): o, params={"P": P, "Q": Q})
            else:
                Q, cycle = action[1], action[2]
                if cycle:
                    choice = self.choose_split(P, Q, order[:order.index(Q) + 1])
                else:   # each straddles the other's plane: split P, or Q when only Q is convex
                    choice = (Q, P) if not self.convex[P] and self.convex[Q] else (P, Q)
                splits += 1
                if choice is None:
                    self.failure = ("ds_cycle_unsplittable", ", ".join(order[:order.index(Q) + 1]))
                    break
                if splits > SPLIT_LIMIT:
                    self.failure = ("ds_loop_limit",)
                    break
                U, V = choice
                pieces = self.split(U, V)
                if isinstance(pieces, Undefined):
                    self.failure = (pieces.code, *pieces.params)
                    break
                i = order.index(U)
                order[i:i + 1] = pieces
                marked.clear()
                self.d.step(f"order.{self._n()}", "ds_order", lambda o=list(order): o, params={"U": U, "V": V})
        if order and not self.failure:
            self.failure = ("ds_loop_limit",)
        self.drawn = drawn

    # answers ------------------------------------------------------------------------
    def draw_order(self):
        self.run()

        mistake = self.p.conventions.get("mistake")

        def compute():
            if mistake == "key_order_only":      # misconception: the key order, no tests
                return list(self.start)
            if mistake == "nearest_first":       # misconception: painted near to far
                return list(reversed(self.drawn))
            if self.failure:
                raise DegenerateGeometry(*self.failure)
            if self.drawn == self.start:
                return Noted(list(self.drawn), "ds_order_same")
            return Noted(list(self.drawn), "ds_order_changed")
        return self.d.step("draw_order", "ds_draw_order", compute, inputs={"sorted": self.start})

    def tests(self):
        self.run()
        return self.d.step("tests", "ds_tests", lambda: list(self.records))

    def splits(self):
        self.run()
        return self.d.step("splits", "ds_splits", lambda: list(self.split_records))

    def _depth_gap(self, A, B):
        """Witnesses (A nearer than B somewhere, A farther somewhere) over the overlap of the projections.

        Computed exactly from the given vertices in either arithmetic (a check of the result,
        a few rational operations per pair, never a float decision too close to call).

        Each witness is (point, z_A, z_B) at an interior point of both projections, or None.
        Δ = z_A − z_B is linear on each convex region of the overlap, so its sign pattern
        is decided at the region's vertices; a witness is moved off the boundary toward the
        region's centroid.
        """
        if (A, B) in self._gaps:
            return self._gaps[(A, B)]
        if self._boxes_apart(A, B):
            self._gaps[(A, B)] = (None, None)
            return None, None
        pa, pb = (tuple(c * pl[2] for c in pl[1]) for pl in (self._plane_of(self.root[A]), self._plane_of(self.root[B])))
        projections = [tuple((v[0], v[1]) for v in self.exact_verts[S]) for S in (A, B)]
        rational = _as_fractions([projections, pa, pb])    # the same exact numbers, ~20x faster
        if rational is not None:
            projections, pa, pb = rational
        regions = p2.overlap_regions(*projections, self.convex[A], self.convex[B])
        if not regions:
            self._gaps[(A, B)] = (None, None)
            return None, None

        def z(pl, q):
            return -(pl[0] * q[0] + pl[1] * q[1] + pl[3]) / pl[2]

        def gap(q):
            return z(pa, q) - z(pb, q)
        found = [None, None]
        for r in regions:
            c = p2.centroid(r)
            dc = gap(c)
            for q in r:
                dq = gap(q)
                for slot, want in ((0, -1), (1, 1)):
                    if found[slot] is None and p2.sign(dq) == want:
                        if p2.sign(dc) == want:
                            w = c
                        else:                      # halfway to where Δ = 0 on the way to the centroid
                            t = dq / (2 * (dq - dc))
                            w = (q[0] + t * (c[0] - q[0]), q[1] + t * (c[1] - q[1]))
                        found[slot] = (w, z(pa, w), z(pb, w))
            if found[0] is not None and found[1] is not None:
                break
        found = [_as_sympy(f) for f in found]
        self._gaps[(A, B)] = (found[0], found[1])
        return found[0], found[1]

    def _box(self, S):
        """The x and y ranges of S's projection in floats, widened by far more than their
        rounding (a filter: boxes apart by this margin are apart exactly)."""
        if S not in self._boxes:
            xs = [float(v[0]) for v in self.exact_verts[S]]
            ys = [float(v[1]) for v in self.exact_verts[S]]
            pad = 1e-9 * max(1.0, *map(abs, xs), *map(abs, ys))
            self._boxes[S] = (min(xs) - pad, max(xs) + pad, min(ys) - pad, max(ys) + pad)
        return self._boxes[S]

    def _overlapping_pairs(self, names) -> list[tuple[str, str]]:
        """The pairs (names[i], names[j]), i < j, in that order, whose projections' bounding
        boxes meet: the only pairs whose interiors can overlap (a sweep along x, so a scene
        of many small polygons costs far less than every pair)."""
        at = {name: i for i, name in enumerate(names)}
        by_left = sorted(names, key=lambda S: self._box(S)[0])
        later: dict[str, list[str]] = {S: [] for S in names}
        open_boxes: list[str] = []
        for S in by_left:
            left = self._box(S)[0]
            open_boxes = [T for T in open_boxes if self._box(T)[1] >= left]
            for T in open_boxes:
                if not self._boxes_apart(S, T):
                    A, B = (S, T) if at[S] < at[T] else (T, S)
                    later[A].append(B)
            open_boxes.append(S)
        return [(A, B) for A in names for B in sorted(later[A], key=at.__getitem__)]

    def _boxes_apart(self, A, B) -> bool:
        """The projections' bounding boxes are disjoint (so the interiors cannot overlap)."""
        a, b = self._box(A), self._box(B)
        return a[1] < b[0] or b[1] < a[0] or a[3] < b[2] or b[3] < a[2]

    def key_check(self):
        """Is the key order a correct painting order? If not, is any order of the given polygons correct?"""
        start = self.start

        def compute():
            for A, B in self._overlapping_pairs(start):
                nearer, _ = self._depth_gap(A, B)
                if nearer is not None:
                    w, za, zb = nearer
                    return Noted(_NO, "ds_key_wrong", (A, B, _point_text(w), _num_text(za), _num_text(zb)))
            return Noted(_YES, "ds_key_right")
        verdict = self.d.step("key_order", "ds_key_check", compute, inputs={"sorted": start})
        if verdict != _NO:
            return

        def any_order():
            before = {A: set() for A in start}       # before[A]: the polygons that must be drawn before A
            for A, B in self._overlapping_pairs(start):
                nearer, farther = self._depth_gap(A, B)
                if nearer is not None:
                    before[A].add(B)
                if farther is not None:
                    before[B].add(A)
            cycle = _find_cycle(start, before)
            if cycle:
                return Noted(_NO, "ds_no_order", (" → ".join(cycle),))
            return Noted(_YES, "ds_some_order")
        exists = self.d.step("some_order", "ds_some_order_check", any_order, inputs={"sorted": start})
        if exists == _NO:
            self.d.warn("ds_no_order", *self.d.steps["some_order"].note_params)
        else:
            self.d.warn(f"ds_key_order_wrong.{self.kind}", *self.d.steps["key_order"].note_params)

    def acceptable(self):
        drawn = self.draw_order()

        def compute():
            n = len(drawn)
            after = [0] * n        # bit j of after[i]: drawn[i] must be drawn before drawn[j]
            at = {name: i for i, name in enumerate(drawn)}
            for A, B in self._overlapping_pairs(drawn):
                i, j = at[A], at[B]
                nearer, farther = self._depth_gap(A, B)
                if nearer is not None:
                    if self.p.conventions.get("mistake"):   # a wrong rule's order may be wrong
                        raise DegenerateGeometry("ds_wrong_rule_order")
                    raise RuntimeError(f"depth sort: {drawn[i]} is drawn before {drawn[j]} but hides it")
                if farther is not None:
                    after[i] |= 1 << j
            for i in reversed(range(n)):   # transitive closure: edges go forward, so later rows are closed first
                row, closed = after[i], after[i]
                while row:
                    j = row.bit_length() - 1
                    row &= ~(1 << j)
                    closed |= after[j]
                after[i] = closed
            order_pairs = [(drawn[i], drawn[j]) for i in range(n) for j in _bits(after[i])]
            pairs = [f"{a} < {b}" for a, b in order_pairs]
            count = _count_orders(drawn, order_pairs)
            if count == 1:
                return Noted(pairs, "ds_unique_order")
            shown = list(_orders(drawn, order_pairs, limit=7))
            listing = " | ".join(", ".join(o) for o in shown[:6]) + (" | …" if len(shown) > 6 else "")
            return Noted(pairs, "ds_orders", (str(count) if count is not None else "many", listing))
        return self.d.step("acceptable", "ds_acceptable", compute, inputs={"draw_order": drawn})


def solve_parts(problem, d, wanted) -> None:
    s = _DepthSort(problem, d)
    if not d.arith.exact:
        companion = []          # made at the first float decision too close to call

        def exact_source(name):
            if not companion:
                companion.append(s.exact_companion())
            return companion[0].exact_step(name)
        d.exact_source = exact_source
    for S in problem.given["edge_on"]:
        d.warn("ds_edge_on", S)
    wanted = list(wanted)
    if any(w in LIST_PARTS for w in wanted):
        for S in s.names:          # the vertices and extents come first in the worked solution
            s.ext(S)
    for part in wanted:
        if part.startswith("key."):
            s.ext(part[len("key."):])
            s.key(part[len("key."):])
        elif part == "sorted":
            s.sorted()
    later = [w for w in wanted if w in ("tests", "splits", "draw_order", "acceptable")]
    if not later:
        return
    s.run()
    if "tests" in later:
        s.tests()
    if "splits" in later:
        s.splits()
    s.draw_order()
    if not s.failure:
        s.key_check()
    if "acceptable" in later:
        s.acceptable()


def _as_fractions(x):
    """``x`` (nested tuples and lists of sympy numbers) with every number a Fraction, or None
    when one is not rational."""
    if isinstance(x, (tuple, list)):
        out = [_as_fractions(c) for c in x]
        return None if any(c is None for c in out) else type(x)(out)
    if isinstance(x, sp.Rational):
        return Fraction(int(x.p), int(x.q))
    return None


def _as_sympy(x):
    """Fractions (in nested tuples) back to sympy Rationals; anything else unchanged."""
    if isinstance(x, tuple):
        return tuple(_as_sympy(c) for c in x)
    if isinstance(x, Fraction):
        return sp.Rational(x.numerator, x.denominator)
    return x


def _find_cycle(names, before) -> list[str] | None:
    """A cycle a → b → … → a where each must be drawn before the next, or None.

    Depth-first search with an explicit stack (no recursion: any number of polygons)."""
    after = {n: [] for n in names}
    for m in names:
        for n in before[m]:
            after[n].append(m)
    state: dict[str, int] = {}            # 1 on the current path, 2 done
    for root in names:
        if root in state:
            continue
        path, stack = [root], [iter(after[root])]
        state[root] = 1
        while stack:
            m = next(stack[-1], None)
            if m is None:
                stack.pop()
                state[path.pop()] = 2
            elif state.get(m) == 1:
                return path[path.index(m):] + [m]
            elif m not in state:
                state[m] = 1
                path.append(m)
                stack.append(iter(after[m]))
    return None


def _bits(mask: int):
    """The positions of the set bits of ``mask``, lowest first."""
    while mask:
        low = mask & -mask
        yield low.bit_length() - 1
        mask ^= low


# --- for graders: the acceptable orders ----------------------------------------------------

def _parse_pairs(pairs) -> list[tuple[str, str]]:
    out = []
    for p in pairs:
        a, sep, b = p.partition(" < ")
        if not sep:
            raise ValueError(f"not a constraint 'a < b': {p!r}")
        out.append((a, b))
    return out


def _answers(solution):
    if "acceptable" in solution.answers and "draw_order" in solution.answers:
        return solution.answers["draw_order"], solution.answers["acceptable"]
    from ..solve import solve
    again = solve(solution.problem, exact=True, ask=["draw_order", "acceptable"])
    return again.answers["draw_order"], again.answers["acceptable"]


def constraints(solution) -> list[tuple[str, str]]:
    """The pairs (a, b): a must be drawn before b (a is behind b where they overlap), closed transitively.

    An empty list means that any order of ``draw_order``'s names is correct.
    """
    drawn, pairs = _answers(solution)
    if isinstance(drawn, Undefined) or isinstance(pairs, Undefined):
        return []
    return _parse_pairs(pairs)


def is_acceptable(order, solution) -> bool:
    """True when ``order`` (a list of names) paints the scene correctly.

    It must hold exactly the names of the solution's ``draw_order`` (the polygons and the
    pieces of any split), each once, in an order respecting every constraint.
    """
    drawn, pairs = _answers(solution)
    if isinstance(drawn, Undefined) or isinstance(pairs, Undefined):
        return False   # no constraints known (a wrong rule's run): only its own order is its answer
    order = [str(x) for x in order]
    if sorted(order) != sorted(drawn):
        return False
    pos = {n: i for i, n in enumerate(order)}
    return all(pos[a] < pos[b] for a, b in constraints(solution))


def order_rules(part: str, solution):
    """For graders: (is this order right?, the pairs (a, b) a must be painted before b) for an
    order part of the exact ``solution``; None where a part has no such rule.

    ``draw_order``: the painting orders; ``sorted``: any order of non-increasing keys (ties in
    any order)."""
    if part == "draw_order":
        return (lambda order: is_acceptable(order, solution)), tuple(constraints(solution))
    if part == "sorted":
        names = solution.answers["sorted"]
        keys = {n: solution.answers[f"key.{n}"] for n in names if f"key.{n}" in solution.answers}
        keys = {n: float(k) for n, k in keys.items() if not isinstance(k, Undefined)}
        if len(keys) == len(names):
            return (lambda order: all(keys[a] >= keys[b] for a, b in zip(order, order[1:]))), None
    return None, None


def acceptable_orders(solution, limit: int | None = None) -> Iterator[list[str]]:
    """Every correct painting order (the topological orders of :func:`constraints`), up to ``limit``."""
    drawn, _ = _answers(solution)
    if isinstance(drawn, Undefined):
        return iter(())
    return _orders(list(drawn), constraints(solution), limit)


def pieces(solution) -> dict[str, tuple]:
    """The vertices of every name of ``draw_order``: a given polygon or a piece of a split (``piece.<name>`` steps)."""
    drawn, _ = _answers(solution)
    if isinstance(drawn, Undefined):
        return {}
    given = solution.problem.given["polygons"]
    steps = {s.name: s.value for s in solution.steps}
    if any(n not in given and f"piece.{n}" not in steps for n in drawn):
        from ..solve import solve
        steps = {s.name: s.value for s in solve(solution.problem, exact=solution.exact, ask=["draw_order"]).steps}
    return {n: tuple(given[n]) if n in given else steps[f"piece.{n}"] for n in drawn}


def _orders(names, pairs, limit=None) -> Iterator[list[str]]:
    """The topological orders of ``names`` under ``pairs`` (a before b), in lexicographic
    order of the listed names. Depth-first with an explicit stack: no recursion on the
    number of names."""
    names = list(names)
    index = {n: i for i, n in enumerate(names)}
    missing = [0] * len(names)           # how many predecessors of each name are not placed yet
    succs: list[list[int]] = [[] for _ in names]
    for a, b in set(pairs):
        missing[index[b]] += 1
        succs[index[a]].append(index[b])
    out: list[int] = []
    placed = [False] * len(names)
    choices = [0]                        # choices[k]: the next candidate index for position k
    emitted = 0
    while choices and (limit is None or emitted < limit):
        k = len(out)
        if k == len(names):
            emitted += 1
            yield [names[i] for i in out]
            choices.pop()
            _unplace(out, placed, missing, succs)
            continue
        i = choices[-1]
        while i < len(names) and (placed[i] or missing[i]):
            i += 1
        if i == len(names):              # no candidate left here: undo the previous position
            choices.pop()
            if out:
                _unplace(out, placed, missing, succs)
            continue
        choices[-1] = i + 1
        out.append(i)
        placed[i] = True
        for j in succs[i]:
            missing[j] -= 1
        choices.append(0)


def _unplace(out, placed, missing, succs) -> None:
    i = out.pop()
    placed[i] = False
    for j in succs[i]:
        missing[j] += 1


def _count_orders(names, pairs) -> int | None:
    """How many topological orders (dynamic programming over subsets; None when too many names)."""
    n = len(names)
    if n > 16:
        return None
    idx = {m: i for i, m in enumerate(names)}
    need = [0] * n
    for a, b in pairs:
        need[idx[b]] |= 1 << idx[a]
    ways = [0] * (1 << n)
    ways[0] = 1
    for mask in range(1 << n):
        if ways[mask]:
            for i in range(n):
                if not mask >> i & 1 and need[i] & mask == need[i]:
                    ways[mask | 1 << i] += ways[mask]
    return ways[(1 << n) - 1]
