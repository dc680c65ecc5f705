"""Depth sorting (painter's algorithm, Newell, Newell & Sancha): exact answers worked out by hand.

Conventions (course/NOTES.md): the viewer looks along +z, smaller z is nearer, painter order
is far to near (decreasing z); key = average z (default) or largest z (sort_key = "max").
For a pair (P, Q), P earlier in the list, the tests showing P cannot hide Q are:
(1) x-extents disjoint, (2) y-extents disjoint, (3) P wholly behind Q's plane,
(4) Q wholly in front of P's plane, (5) projections disjoint; no test at all when
z_max(Q) ≤ z_min(P). Planes A x + B y + C z + D = 0 are scaled so that C > 0, so
s = A x + B y + C z + D > 0 means behind the plane. Part shapes:
    key.<S>      number          sorted, draw_order   list of names (far to near)
    tests        list of "P,Q: <how settled>"          splits   list of "U split by plane of V: U.1 = [...]; U.2 = [...]"
    acceptable   list of "a < b" (a drawn before b), transitively closed
"""

from __future__ import annotations

from fractions import Fraction

import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from support import _toml
from solver import ProblemError, parse_problem, solve
from solver.topics import depthsort as ds

R = sp.Rational


# --- helpers -------------------------------------------------------------------------------

def make(polygons: dict, conventions: dict | None = None):
    lines = ['id = "t"', 'topic = "depthsort"', 'title = { vi = "t", en = "t" }', "[given]",
             f"polygons = {_toml(polygons)}"]
    if conventions:
        lines.append("[conventions]")
        lines += [f"{k} = {_toml(v)}" for k, v in conventions.items()]
    return parse_problem("\n".join(lines) + "\n")


SQUARE = lambda z: [[0, 0, z], [2, 0, z], [2, 2, z], [0, 2, z]]  # noqa: E731

# --- the table: (id, polygons, conventions, expected parts, expected warning codes) ---------------

CASES = [
    # Disjoint depth: A at z = 5, B at z = 1 over the same square. key A = 5, key B = 1 → A, B.
    # z_max(B) = 1 ≤ z_min(A) = 5: no test at all. They overlap fully and A is behind: A < B.
    ("disjoint-z", {"A": SQUARE(5), "B": SQUARE(1)}, None,
     {"key.A": 5, "key.B": 1, "sorted": ["A", "B"], "tests": [], "splits": [], "draw_order": ["A", "B"],
      "acceptable": ["A < B"]}, []),
    # Test 1: P z from 4 to 2 (key (4+4+2+2)/4 = 3), Q z from 1 to 4 (key 5/2) → P, Q.
    # z_max(Q) = 4 > z_min(P) = 2: test. x(P) = [0, 1], x(Q) = [2, 3]: 1 ≤ 2, disjoint.
    # No overlap on screen: no constraint.
    ("test1-x", {"P": [[0, 0, 4], [1, 0, 4], [1, 1, 2], [0, 1, 2]], "Q": [[2, 0, 1], [3, 0, 1], [3, 1, 4], [2, 1, 4]]},
     None, {"key.P": 3, "key.Q": R(5, 2), "sorted": ["P", "Q"], "tests": ["P,Q: x-extents disjoint"],
            "draw_order": ["P", "Q"], "acceptable": []}, []),
    # Test 2: the same in y. x(P) = x(Q) = [0, 1] overlap; y(P) = [0, 1], y(Q) = [2, 3] disjoint.
    ("test2-y", {"P": [[0, 0, 4], [1, 0, 4], [1, 1, 2], [0, 1, 2]], "Q": [[0, 2, 1], [1, 2, 1], [1, 3, 4], [0, 3, 4]]},
     None, {"sorted": ["P", "Q"], "tests": ["P,Q: y-extents disjoint"], "draw_order": ["P", "Q"], "acceptable": []}, []),
    # Test 3: P flat at z = 7 over x ∈ [−3, 1] (key 7); Q tilted z = 4 + 2x over x ∈ [0, 2] (key 6) → P, Q.
    # z: [7, 7] vs [4, 8] overlap; x [−3, 1] vs [0, 2], y [0, 2] vs [0, 2] overlap.
    # Q's plane: (2,0,4)×(2,2,4) = (−8, 0, 4), D = −16 → /4: −2x + z − 4. At P: s = 3 − 2x = 9, 1, 1, 9 ≥ 0.
    # On screen they overlap for x ∈ [0, 1], where z_P = 7 > z_Q = 4 + 2x: P < Q.
    ("test3-behind", {"P": [[-3, 0, 7], [1, 0, 7], [1, 2, 7], [-3, 2, 7]], "Q": [[0, 0, 4], [2, 0, 8], [2, 2, 8], [0, 2, 4]]},
     None, {"key.P": 7, "key.Q": 6, "sorted": ["P", "Q"], "tests": ["P,Q: P behind plane of Q"],
            "draw_order": ["P", "Q"], "acceptable": ["P < Q"]}, []),
    # Test 4: P tilted z = 2 + x over x ∈ [0, 4] (key 4), Q flat z = 3 over x ∈ [2, 4] (key 3) → P, Q.
    # Test 3: s = z − 3 at P = −1, 3, 3, −1: P straddles Q's plane, no.
    # P's plane: (4,0,4)×(4,2,4) = (−8, 0, 8), D = −16 → /8: −x + z − 2. At Q: −1, −3, −3, −1 ≤ 0: test 4.
    ("test4-front", {"P": [[0, 0, 2], [4, 0, 6], [4, 2, 6], [0, 2, 2]], "Q": [[2, 0, 3], [4, 0, 3], [4, 2, 3], [2, 2, 3]]},
     None, {"key.P": 4, "key.Q": 3, "sorted": ["P", "Q"], "tests": ["P,Q: Q in front of plane of P"],
            "draw_order": ["P", "Q"], "acceptable": ["P < Q"]}, []),
    # Test 5: P (z = x) on x + y ≤ 4, key 4/3; Q (z = y) on x + y ≥ 5, key 3 → Q, P.
    # Boxes overlap ([1,4] vs [0,4] in x and y). P's plane −x + z: at Q 0, −3, 3 (mixed);
    # Q's plane −y + z: at P 0, 4, −4 (mixed). The projections are separated by x + y = 4..5: test 5.
    ("test5-projection", {"P": [[0, 0, 0], [4, 0, 4], [0, 4, 0]], "Q": [[4, 4, 4], [4, 1, 1], [1, 4, 4]]},
     None, {"key.P": R(4, 3), "key.Q": 3, "sorted": ["Q", "P"], "tests": ["Q,P: projections disjoint"],
            "draw_order": ["Q", "P"], "acceptable": []}, []),
    # Test 5 with a non-convex L (triangulated) and a triangle T in its notch. key L = (0+4+4+1+1+0)/6 = 5/3,
    # key T = (1+1+5)/3 = 7/3 → T, L. L's plane z = x: s(T) = −1, −3, 1 (mixed); T's plane
    # (2,0,0)×(2,2,4) = (0, −8, 4) → −2y + z + 3: s(L) = 3, 7, 5, 2, −4, −5 (mixed). T′ lies in x, y ≥ 2,
    # outside the L (x ≤ 1 or y ≤ 1): projections disjoint.
    ("test5-nonconvex", {"L": [[0, 0, 0], [4, 0, 4], [4, 1, 4], [1, 1, 1], [1, 4, 1], [0, 4, 0]],
                         "T": [[2, 2, 1], [4, 2, 1], [4, 4, 5]]},
     None, {"key.L": R(5, 3), "key.T": R(7, 3), "sorted": ["T", "L"], "tests": ["T,L: projections disjoint"],
            "draw_order": ["T", "L"], "acceptable": []}, []),
    # Average-z failure: P rises z = 1 + x/2 over x ∈ [0, 10] (key 7/2), Q flat z = 4 over x ∈ [8, 10]
    # (key 4) → sorted Q, P: P would be painted over Q although P is behind it there (z_P ∈ [5, 6]).
    # (Q, P): tests 1, 2 fail; P's plane (10,0,5)×(10,2,5) = (−10, 0, 20), D = −20 → /10: −x + 2z − 2;
    # test 3: s(Q) = −2, −4, −4, −2, no; test 4: s(P) wrt z − 4 = −3, 2, 2, −3, no; test 5: overlap.
    # 3′ (P behind Q's plane): no; 4′ (Q in front of P's plane): yes → P moved before Q.
    # (P, Q): test 3 no, test 4 yes. Draw P, Q.
    ("average-z-failure", {"P": [[0, 0, 1], [10, 0, 6], [10, 2, 6], [0, 2, 1]], "Q": [[8, 0, 4], [10, 0, 4], [10, 2, 4], [8, 2, 4]]},
     None, {"key.P": R(7, 2), "key.Q": 4, "sorted": ["Q", "P"],
            "tests": ["Q,P: P moved before Q", "P,Q: Q in front of plane of P"], "splits": [],
            "draw_order": ["P", "Q"], "acceptable": ["P < Q"]}, ["ds_key_order_wrong.average"]),
    # max vs average. P: z = 2x over x ∈ [0, 4] (avg 4, max 8); Q flat z = 6 over x ∈ [2, 3] (avg 6, max 6).
    # Average: Q, P. (Q, P): P's plane (4,0,8)×(4,2,8) = (−16, 0, 8) → −2x + z; s(Q) = 2, 0, 0, 2 ≥ 0: test 3.
    ("key-average", {"P": [[0, 0, 0], [4, 0, 8], [4, 2, 8], [0, 2, 0]], "Q": [[2, 0, 6], [3, 0, 6], [3, 2, 6], [2, 2, 6]]},
     None, {"key.P": 4, "key.Q": 6, "sorted": ["Q", "P"], "tests": ["Q,P: Q behind plane of P"],
            "draw_order": ["Q", "P"], "acceptable": ["Q < P"]}, []),
    # Max: P, Q. (P, Q): test 3 s(P) wrt z − 6 = −6, 2, 2, −6 no; test 4 s(Q) = 2, 0, 0, 2 not ≤ 0; test 5
    # overlap; 3′: Q behind P's plane, yes → Q moved before P; (Q, P): test 3 yes. Same draw order.
    ("key-max", {"P": [[0, 0, 0], [4, 0, 8], [4, 2, 8], [0, 2, 0]], "Q": [[2, 0, 6], [3, 0, 6], [3, 2, 6], [2, 2, 6]]},
     {"sort_key": "max"}, {"key.P": 8, "key.Q": 6, "sorted": ["P", "Q"],
                           "tests": ["P,Q: Q moved before P", "Q,P: Q behind plane of P"],
                           "draw_order": ["Q", "P"], "acceptable": ["Q < P"]}, ["ds_key_order_wrong.max"]),
    # Ties keep the listed order: both keys are 3 (A: 2, 2, 4, 4; B: 3, 3, 3, 3), A listed first.
    # x(A) = [0, 1], x(B) = [5, 6]: test 1.
    ("tie", {"A": [[0, 0, 2], [1, 0, 2], [1, 1, 4], [0, 1, 4]], "B": [[5, 0, 3], [6, 0, 3], [6, 1, 3], [5, 1, 3]]},
     None, {"key.A": 3, "key.B": 3, "sorted": ["A", "B"], "tests": ["A,B: x-extents disjoint"],
            "draw_order": ["A", "B"], "acceptable": []}, []),
    # Piercing: P rises z = 2y − 1 (key 3) through Q at z = 2 (key 2) along y = 3/2 → P, Q.
    # (P, Q): tests 1, 2 fail; s(P) wrt z − 2 = −1, −1, 3, 3 (test 3 no); P's plane (2,0,0)×(2,2,4) = (0, −8, 4)
    # → −2y + z + 1, s(Q) = 1 + 2 = 3, 3, −5, −5 (test 4 no); overlap; 3′, 4′ no: split P by Q's plane.
    # Edge (3,1,1)→(3,3,5): t = −1/(−1 − 3) = 1/4 → (3, 3/2, 2); edge (1,3,5)→(1,1,1): t = 3/4 → (1, 3/2, 2).
    # P.1 (s ≥ 0) = (3,3/2,2), (3,3,5), (1,3,5), (1,3/2,2); P.2 = (1,1,1), (3,1,1), (3,3/2,2), (1,3/2,2).
    # (P.1, P.2), (P.1, Q): z_max ≤ z_min(P.1) = 2, draw P.1. (P.2, Q): z(P.2) = [1, 2], z(Q) = [2, 2];
    # tests 1–5 fail, 4′ (P.2 wholly in front of z = 2) → Q moved before P.2; (Q, P.2): z_max(P.2) = 2 ≤ 2.
    # Constraints: P.1 < Q (behind), Q < P.2 (in front), P.1 < P.2 by transitivity (they only touch).
    ("piercing", {"P": [[1, 1, 1], [3, 1, 1], [3, 3, 5], [1, 3, 5]], "Q": [[0, 0, 2], [4, 0, 2], [4, 4, 2], [0, 4, 2]]},
     None, {"key.P": 3, "key.Q": 2, "sorted": ["P", "Q"], "tests": ["P,Q: split", "P.2,Q: Q moved before P.2"],
            "splits": ["P split by plane of Q: P.1 = [(3, 3/2, 2), (3, 3, 5), (1, 3, 5), (1, 3/2, 2)]; "
                       "P.2 = [(1, 1, 1), (3, 1, 1), (3, 3/2, 2), (1, 3/2, 2)]"],
            "draw_order": ["P.1", "Q", "P.2"], "acceptable": ["P.1 < Q", "P.1 < P.2", "Q < P.2"]}, ["ds_no_order"]),
    # Cycle: strips A (z = 12, bottom), B (z = 17 − 2y, right), C (z = 4 + 2x − y, left); keys 12, 9, 6.
    # Planes: A: z − 12; B: (2,0,0)×(−2,8,−16) = (0, 32, 16) → 2y + z − 17; C: (2,0,4)×(6,8,4) = (−32, 16, 16) → −2x + y + z − 4.
    # (A,B): 4′ (A: 2y − 5 = −5, −5, −1, −1 ≤ 0) → B front, marked. (B,A): test 4. (B,C): 4′ (B wrt C:
    # −1, −5, −5, −1) → C front. (C,B): test 4. (C,A): 4′ (C wrt A: z − 12 < 0) → A front. (A,C): z.
    # (A,B) again: B is marked → cycle [A, C, B]. A does not straddle B's plane; B does straddle A's
    # (s = 5, 5, −11, −11): split B. Edge (9,0,17)→(5,8,1): t = 5/16 → (31/4, 5/2, 12);
    # edge (3,8,1)→(7,0,17): t = 11/16 → (23/4, 5/2, 12). (A, B.1): 3′ (B.1 at z ≥ 12) → B.1 first.
    # Then B.1, A, C (test 4 against B.2: s = −5, −1, −5, −1), B.2.
    ("cycle", {"A": [[0, 0, 12], [9, 0, 12], [9, 2, 12], [0, 2, 12]], "B": [[7, 0, 17], [9, 0, 17], [5, 8, 1], [3, 8, 1]],
               "C": [[0, 0, 4], [2, 0, 8], [6, 8, 8], [4, 8, 4]]},
     None, {"key.A": 12, "key.B": 9, "key.C": 6, "sorted": ["A", "B", "C"],
            "tests": ["A,B: B moved before A", "B,A: A in front of plane of B", "B,C: C moved before B",
                      "C,B: B in front of plane of C", "C,A: A moved before C", "A,B: split", "A,B.1: B.1 moved before A",
                      "C,B.2: B.2 in front of plane of C"],
            "splits": ["B split by plane of A: B.1 = [(7, 0, 17), (9, 0, 17), (31/4, 5/2, 12), (23/4, 5/2, 12)]; "
                       "B.2 = [(31/4, 5/2, 12), (5, 8, 1), (3, 8, 1), (23/4, 5/2, 12)]"],
            "draw_order": ["B.1", "A", "C", "B.2"],
            "acceptable": ["B.1 < A", "B.1 < C", "B.1 < B.2", "A < C", "A < B.2", "C < B.2"]}, ["ds_no_order"]),
]


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
@pytest.mark.parametrize("exact", [True, False], ids=["exact", "float"])
def test_table(case, exact):
    _, polygons, conventions, expected, warnings = case
    sol = solve(make(polygons, conventions), exact=exact)
    for part, want in expected.items():
        got = sol.value(part)
        if part.startswith("key.") and not exact:
            assert got == pytest.approx(float(want)), part
        else:
            assert got == want, part
    assert [code for code, _ in sol.warnings] == warnings


def test_tie_is_noted():
    sol = solve(make(CASES[10][1]))
    assert sol.step("sorted").note == "ds_key_ties"


def test_cycle_steps_name_the_split():
    sol = solve(make(CASES[-1][1]))
    names = [s.name for s in sol.steps]
    assert any(n.startswith("cycle.") for n in names)
    assert sol.step("straddle.A|B").value == "ds.no" and sol.step("straddle.B|A").value == "ds.yes"
    assert sol.step("piece.B.1").value == ((7, 0, 17), (9, 0, 17), (R(31, 4), R(5, 2), 12), (R(23, 4), R(5, 2), 12))


def test_test5_reports_a_witness_and_a_separating_line():
    # (Q, P) of test5-projection: Q′ = (4,4), (4,1), (1,4) is clockwise (twice its area: −9), so
    # counter-clockwise it is (1,4), (4,1), (4,4); its edge (1,4)→(4,1), the line x + y = 5, has all of
    # P′ (x + y ≤ 4) on its outer side.
    sol = solve(make(CASES[5][1]))
    step = sol.step("t5.Q|P")
    assert step.note == "ds_separating_edge" and step.note_params[:3] == ("(1, 4)", "(4, 1)", "Q")
    # The average-z failure: overlap, witness at the centroid of the overlap square (9, 1).
    sol = solve(make(CASES[7][1]))
    assert sol.step("t5.Q|P").note_params == ("(9, 1)",)


def test_acceptable_api():
    # Slides scene: background G behind T and S; T and S apart on screen: 2 orders.
    sol = solve(make({"G": [[0, 0, 10], [8, 0, 10], [8, 6, 10], [0, 6, 10]], "T": [[1, 1, 5], [4, 1, 7], [2, 4, 6]],
                      "S": [[5, 1, 6], [7, 1, 6], [7, 3, 4], [5, 3, 4]]}))
    assert sol.value("acceptable") == ["G < T", "G < S"]
    assert ds.constraints(sol) == [("G", "T"), ("G", "S")]
    assert ds.is_acceptable(["G", "S", "T"], sol) and ds.is_acceptable(["G", "T", "S"], sol)
    assert not ds.is_acceptable(["T", "G", "S"], sol)
    assert not ds.is_acceptable(["G", "T"], sol) and not ds.is_acceptable(["G", "T", "S", "S"], sol)
    assert sorted(ds.acceptable_orders(sol)) == [["G", "S", "T"], ["G", "T", "S"]]
    # Asked without the parts: the API solves again.
    only_keys = solve(sol.problem, ask=["key.G"])
    assert ds.is_acceptable(["G", "S", "T"], only_keys)
    # After a split the pieces are what must be ordered.
    cyc = solve(make(CASES[-1][1]))
    assert list(ds.acceptable_orders(cyc)) == [["B.1", "A", "C", "B.2"]]
    assert not ds.is_acceptable(["A", "B", "C"], cyc)
    assert set(ds.pieces(cyc)) == {"A", "B.1", "B.2", "C"}


@pytest.mark.parametrize("polygons, field, reason", [
    ({"P": [[0, 0, 0], [1, 0, 0]]}, "given.polygons.P", "at least 3 vertices"),
    ({"P": [[0, 0, 0], [1, 1, 1], [2, 2, 2]]}, "given.polygons.P", "collinear"),
    ({"P": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 1]]}, "given.polygons.P", "not planar"),
    ({"P": [[0, 0, 0], [2, 2, 0], [2, 0, 0], [0, 2, 0]]}, "given.polygons.P", "not simple"),
    ({"P.1": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}, "given.polygons.P.1", "pieces"),
    ({"A,B": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}, "given.polygons.A,B", "must not contain"),
])
def test_invalid_polygons(polygons, field, reason):
    with pytest.raises(ProblemError) as err:
        make(polygons)
    assert err.value.field == field and reason in err.value.reason


def test_edge_on_polygon_is_warned_and_drawn():
    # V stands in the plane x = 1 (C = 0): no area on screen; test 5 settles it against the square.
    sol = solve(make({"S": SQUARE(5), "V": [[1, 0, 1], [1, 2, 1], [1, 2, 9], [1, 0, 9]]}))
    assert ("ds_edge_on", ("V",)) in sol.warnings
    assert sorted(sol.value("draw_order")) == ["S", "V"] and sol.value("acceptable") == []


def test_nonconvex_split():
    # A flat square Q (z = 2) pierced by the non-convex L (z = x, key 5/3 < key Q = 2): Q, L.
    # Both straddle the other's plane; the convex Q is split (along x = 2), never the L.
    sol = solve(make({"L": [[0, 0, 0], [4, 0, 4], [4, 1, 4], [1, 1, 1], [1, 4, 1], [0, 4, 0]],
                      "Q": [[0, 0, 2], [4, 0, 2], [4, 4, 2], [0, 4, 2]]}))
    assert sol.value("splits")[0].startswith("Q split by plane of L")
    assert sol.value("draw_order") == ["Q.1", "L", "Q.2"]
    # Two non-convex L-shapes piercing each other: a split is needed and not supported, and the
    # answer says so instead of guessing.
    from solver import Undefined
    sol = solve(make({"L": [[0, 0, 0], [4, 0, 4], [4, 1, 4], [1, 1, 1], [1, 4, 1], [0, 4, 0]],
                      "M": [[0, 0, 2], [4, 0, 2], [4, 4, 2], [3, 4, 2], [3, 1, 2], [0, 1, 2]]}))
    assert isinstance(sol.value("draw_order"), Undefined)
    assert sol.step("draw_order").value.code == "ds_split_nonconvex"
    assert isinstance(sol.value("acceptable"), Undefined)
    assert ds.is_acceptable(["L", "M"], sol) is False and list(ds.acceptable_orders(sol)) == []


# --- painting check on random scenes ---------------------------------------------------------

def _orient(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _on_edge(p, a, b) -> bool:
    return (_orient(a, b, p) == 0 and min(a[0], b[0]) <= p[0] <= max(a[0], b[0])
            and min(a[1], b[1]) <= p[1] <= max(a[1], b[1]))


def _inside(p, poly, strict: bool) -> bool:
    """p inside a convex polygon (either orientation); strict excludes the boundary."""
    signs = [_orient(poly[i], poly[(i + 1) % len(poly)], p) for i in range(len(poly))]
    if strict:
        return all(s > 0 for s in signs) or all(s < 0 for s in signs)
    return all(s >= 0 for s in signs) or all(s <= 0 for s in signs)


def _depth(tri, p):
    """z of the triangle's plane at p (Fractions), independent of the solver."""
    (ax, ay, az), (bx, by, bz), (cx, cy, cz) = tri
    ux, uy, uz, vx, vy, vz = bx - ax, by - ay, bz - az, cx - ax, cy - ay, cz - az
    nx, ny, nz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
    return az - Fraction(nx * (p[0] - ax) + ny * (p[1] - ay), nz)


def _frac(x) -> Fraction:
    x = sp.Rational(x)
    return Fraction(int(x.p), int(x.q))


def _painting_errors(tris: dict, order: list, geometry: dict) -> list:
    """Sample points where painting ``order`` back to front leaves the wrong polygon on top."""
    bad = []
    for i in range(8):
        for j in range(8):
            p = (Fraction(2 * i + 1, 4), Fraction(2 * j + 1, 4))     # centres of a raster of step 1/2
            if any(_on_edge(p, t[k][:2], t[(k + 1) % 3][:2]) for t in tris.values() for k in range(3)):
                continue
            depths = sorted((_depth(t, p), name) for name, t in tris.items() if _inside(p, [v[:2] for v in t], True))
            if not depths or (len(depths) > 1 and depths[0][0] == depths[1][0]):
                continue                                               # nothing there, or an exact tie
            owner = None
            for name in order:
                poly = [(_frac(v[0]), _frac(v[1])) for v in geometry[name]]
                if _inside(p, poly, False):
                    owner = name
            if owner is None or owner.split(".")[0] != depths[0][1]:
                bad.append((p, owner, depths[0][1]))
    return bad


def _area2(t):
    return _orient(t[0][:2], t[1][:2], t[2][:2])


_coord = st.integers(0, 4)
_triangle = st.tuples(*[st.tuples(_coord, _coord, st.integers(0, 6))] * 3).filter(lambda t: _area2(t) != 0)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(_triangle, min_size=2, max_size=4))
def test_random_triangles_paint_correctly(scene):
    tris = {f"T{i}": [tuple(Fraction(c) for c in v) for v in t] for i, t in enumerate(scene)}
    problem = make({name: [list(v) for v in t] for name, t in zip(tris, scene)})
    exact = solve(problem)
    order = exact.value("draw_order")
    geometry = ds.pieces(exact)
    assert _painting_errors(tris, order, geometry) == []
    assert ds.is_acceptable(order, exact)
    for other in ds.acceptable_orders(exact, limit=4):          # every acceptable order paints correctly too
        assert _painting_errors(tris, other, geometry) == []
    floats = solve(problem, exact=False)
    assert floats.value("draw_order") == order
    assert floats.value("tests") == exact.value("tests")
    assert floats.value("acceptable") == exact.value("acceptable")


# --- scale (issue 12): no recursion on the number of polygons, exact per decision -----------------

def test_orders_and_cycles_of_thousands_of_names_need_no_recursion():
    names = [f"n{i}" for i in range(3000)]
    # no constraints: the first orders in lexicographic order of the listed names permute the last three
    first = list(ds._orders(names, [], limit=3))
    assert first[0] == names
    assert first[1] == names[:-2] + ["n2999", "n2998"]
    assert first[2] == names[:-3] + ["n2998", "n2997", "n2999"]
    chain = [(a, b) for a, b in zip(names, names[1:])]          # n0 < n1 < … < n2999: one order
    assert list(ds._orders(names, chain)) == [names]
    before = {b: {a} for a, b in chain}
    before["n0"] = set()
    assert ds._find_cycle(names, before) is None
    before["n0"] = {"n2999"}                                      # n2999 before n0 closes the loop
    assert ds._find_cycle(names, before) == names + ["n0"]


def test_the_most_polygons_a_file_may_hold_solve_without_recursion_error():
    # A row of 300 tilted triangles (the limit), T_i over x ∈ [3i, 3i + 2] (no two overlap), z = 300 − i
    # at two vertices and 301 − i at the third: keys decrease with i, so the key order T0, T1, … is
    # drawn as it is, every pair settled by depth alone, and any order paints correctly (no
    # constraints; the listing of orders once recursed 1000 deep and died after 107 s).
    import time
    from solver.problem import SIZE_LIMITS
    n = SIZE_LIMITS["depthsort"]["polygons"][0]
    assert n == 300
    tris = {f"T{i}": [[3 * i, 0, n - i], [3 * i + 2, 0, n - i], [3 * i, 2, n - i + 1]] for i in range(n)}
    t0 = time.perf_counter()
    s = solve(make(tris), exact=False)
    assert time.perf_counter() - t0 < 300            # a guard against a hang, not a speed check (bench/)
    names = [f"T{i}" for i in range(n)]
    assert s.value("draw_order") == names
    assert s.value("acceptable") == [] and s.step("acceptable").note_params[0] == "many"


def test_float_tie_is_decided_exactly_for_that_step_only():
    # Keys (1 + 1 + 2)/3 = 4/3 and (0 + 2 + 2)/3 = 4/3: a tie floats cannot tell (4/3 is rounded),
    # so the step "sorted" is decided exactly (ties keep the listed order: P, Q), and no exact run
    # of the whole problem is made.
    from solver.solve import derive
    p = make({"P": [[0, 0, 1], [4, 0, 1], [0, 4, 2]], "Q": [[10, 0, 0], [14, 0, 2], [10, 4, 2]]})
    d = derive(p)
    assert d.steps["sorted"].value == ["P", "Q"] and d.steps["sorted"].note == "ds_key_ties"
    assert d._twin is None
    assert d.steps["draw_order"].value == ["P", "Q"]
