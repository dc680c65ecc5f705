"""Issue 19: the survivors of `python -m bench.mutation --sample 60` (seed 19) that could change a
result, each killed by a value worked out by hand (the README's mutation section lists the
equivalent ones, which cannot)."""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp

from solver import load_problem, parse_problem, solve
from solver.errors import ProblemError

ROOT = Path(__file__).resolve().parents[1]
PYRAMID = load_problem(ROOT / "problems" / "backface-pyramid-p555.toml")


def backface(points: str, faces: str, eye: str = "[5, 5, 5]"):
    return parse_problem(f'id = "b"\ntopic = "backface"\ntitle = {{ vi = "t", en = "t" }}\n[given]\n'
                         f"points = {{ {points} }}\nfaces = {faces}\neye = {eye}\n")


def codes(sol) -> list[str]:
    return [c for c, _ in sol.warnings]


TETRA = "O = [0, 0, 0], X = [1, 0, 0], Y = [0, 1, 0], Z = [0, 0, 1]"


# --- back-face removal -------------------------------------------------------------------------

def test_a_face_of_four_collinear_vertices_loads_as_degenerate():
    # A, B, C, D on the x axis: no normal, the face is degenerate (not a load error)
    p = backface("A = [0, 0, 0], B = [1, 0, 0], C = [2, 0, 0], D = [3, 0, 0], E = [0, 1, 0]", '["ABCD", "ABE"]')
    assert solve(p).value("faces.ABCD.status") == "degenerate"


def test_a_quad_off_its_plane_is_refused():
    # A, B, C span z = 0; D = (0, 1, 1) has z = 1
    with pytest.raises(ProblemError, match="face ABCD is not planar: vertex D is off the plane through A, B, C"):
        backface("A = [0, 0, 0], B = [1, 0, 0], C = [1, 1, 0], D = [0, 1, 1]", '["ABCD"]')


def test_outward_normals_look_from_the_solid_not_from_a_point_no_face_uses():
    # the tetrahedron OXYZ and a point F = (100, 100, 100) of no face: the interior point is the
    # centroid of O, X, Y, Z = (¼, ¼, ¼). N(XYZ) = (Y − X) × (Z − X) = (−1, 1, 0) × (−1, 0, 1) = (1, 1, 1),
    # and N · (X − c) = (1, 1, 1) · (¾, −¼, −¼) = ¼ > 0: outward already, not flipped (from the centroid
    # of all five points, (20.2, 20.2, 20.2), it would look inward)
    p = backface(TETRA + ", F = [100, 100, 100]", '["XYZ", "OYX", "OXZ", "OZY"]')
    sol = solve(p, conventions={"orientation": "outward"})
    assert sol.value("faces.XYZ.N") == (1, 1, 1) and "XYZ" not in sol.value("flipped")
    assert "orientation_unknown" not in codes(sol)          # ¼ > 0 is a side, small as it is
    assert sol.step("interior").value == (sp.Rational(1, 4),) * 3


def test_the_listed_normals_make_no_interior_step():
    # with the normals as listed, the interior point is for a warning only: not a step of the solution
    sol = solve(PYRAMID)
    assert "interior" not in [s.name for s in sol.steps]


def test_only_the_visible_set_asked():
    # P = (5, 5, 5), V = P − v₁: AED (1, 1, 1)·(4, 5, 5) = 14, CDE (−1, 1, 1)·(6, 5, 5) = 4,
    # ABE (1, 1, −1)·(4, 5, 5) = 4 visible; BCE (−1, 1, −1)·(5, 5, 6) = −6, ADCB (0, −2, 0)·(4, 5, 5) = −10 hidden
    sol = solve(PYRAMID, ask=["visible"])
    assert sol.value("visible") == ["AED", "CDE", "ABE"]
    assert solve(PYRAMID, ask=["hidden"]).value("hidden") == ["BCE", "ADCB"]


def test_a_single_face_is_not_called_inward():
    # one triangle: the centroid of its points lies in its plane, so no side is inward;
    # N = (1, 0, 0) × (0, 1, 0) = (0, 0, 1), V = (0, 0, 5): V · N = 5, visible
    sol = solve(backface("A = [0, 0, 0], B = [1, 0, 0], C = [0, 1, 0]", '["ABC"]', "[0, 0, 5]"))
    assert sol.value("faces.ABC.VdotN") == 5 and sol.value("faces.ABC.status") == "visible"
    assert "normal_inward" not in codes(sol)


def test_three_faces_do_not_enclose_the_eye():
    # the eye (0.1, 0.1, 0.1) is on the inner side of the three faces through O (planes x, y, z = 0,
    # outward −x, −y, −z: e.g. (P − O)·(0, 0, −1) = −0.1 < 0), but three planes enclose no solid;
    # with XYZ too ((P − X)·(1, 1, 1) = −0.9 + 0.1 + 0.1 = −0.7 < 0) the eye is inside
    three = solve(backface(TETRA, '["OYX", "OXZ", "OZY"]', "[0.1, 0.1, 0.1]"))
    assert "eye_inside" not in codes(three)
    four = solve(backface(TETRA, '["OYX", "OXZ", "OZY", "XYZ"]', "[0.1, 0.1, 0.1]"))
    assert "eye_inside" in codes(four)


def test_one_face_asked_says_nothing_of_the_whole_solid():
    # the eye inside the tetrahedron, but only N(XYZ) = (1, 1, 1) asked: no whole-solid warning
    p = backface(TETRA, '["OYX", "OXZ", "OZY", "XYZ"]', "[0.1, 0.1, 0.1]")
    sol = solve(p, ask=["faces.XYZ.N"])
    assert sol.value("faces.XYZ.N") == (1, 1, 1) and "eye_inside" not in codes(sol)


def test_the_eye_as_view_misconception_takes_v_as_the_eye():
    # V = P = (5, 5, 5) (the eye's coordinates for the view vector): V · N(AED) = 5 + 5 + 5 = 15
    sol = solve(PYRAMID, conventions={"mistake": "eye_as_view"})
    assert sol.value("faces.AED.V") == (5, 5, 5) and sol.value("faces.AED.VdotN") == 15
    assert sol.step("faces.CDE.V").params == {"face": "CDE", "v1": "C"}


def test_the_worked_view_vector_names_the_faces_first_vertex(capsys):
    # the worked face is AED, whose first vertex is A: "V = P − A", (5, 5, 5) − (1, 0, 0) = (4, 5, 5)
    from solver.cli import main
    assert main(["solve", str(ROOT / "problems" / "backface-pyramid-p555.toml"), "--lang", "en"]) == 0
    out = capsys.readouterr().out
    assert "V = P − A\n" in out and "V = (4, 5, 5)" in out and "V = P − E" not in out


def test_a_single_face_has_no_outward_side():
    # outward normals of one triangle: its own centroid is in its plane, N · (A − c) = 0: unknown
    sol = solve(backface("A = [0, 0, 0], B = [1, 0, 0], C = [0, 1, 0]", '["ABC"]', "[0, 0, 5]"),
                conventions={"orientation": "outward"})
    assert sol.value("faces.ABC.N") == (0, 0, 1) and "orientation_unknown" in codes(sol)


def test_a_face_whose_plane_holds_the_reference_point_keeps_its_listed_normal():
    # W = (0, 0, −1) is in no face but moves the centroid of all points (the listed normals' reference)
    # to (⅕, ⅕, 0), on the plane of OYX: N(OYX) = (0, 1, 0) × (1, 0, 0) = (0, 0, −1) is taken as
    # outward. The eye (0.1, 0.1, 0.1) is on the inner side of OYX ((P − O)·(0, 0, −1) = −0.1), of OXZ
    # (N = (0, −1, 0)), OZY (N = (−1, 0, 0)) and XYZ ((P − X)·(1, 1, 1) = −0.7): inside the tetrahedron
    sol = solve(backface(TETRA + ", W = [0, 0, -1]", '["OYX", "OXZ", "OZY", "XYZ"]', "[0.1, 0.1, 0.1]"))
    assert sol.value("faces.OYX.N") == (0, 0, -1) and "eye_inside" in codes(sol)


# --- Lambert -----------------------------------------------------------------------------------

def lambert(given: str):
    return parse_problem(f'id = "l"\ntopic = "lambert"\ntitle = {{ vi = "t", en = "t" }}\n[given]\n{given}\n')


def test_a_zero_normal_is_not_divided_by_zero(capsys):
    # N = (0, 0, 0): |N| = √(0 + 0 + 0) = 0, and n̂ has no direction; the step says so without
    # writing N / |N| = (0, 0, 0) / 0
    p = lambert('normal = [0, 0, 0]\nkd = 1\nlights = [ { intensity = 1, direction = [0, 0, 1] } ]')
    sol = solve(p)
    assert sol.step("n_len").value == 0
    step = sol.step("n")
    assert step.rule == "unit_normal_of_zero" and list(step.inputs) == ["N"] and step.value.code == "zero_normal"


def test_the_final_intensity_says_which_terms_its_formula_lacks():
    # far light: ℓ = (0, 3, 4), |ℓ| = 5, cos θ = (0, 0, 1)·(0, ⅗, ⅘) = ⅘, I = 2 · 0,5 · ⅘ = ⅘, with no
    # ambient term and no 1/d² (a far light)
    far = solve(lambert("normal = [0, 0, 1]\nkd = 0.5\nlights = [ { intensity = 2, direction = [0, 3, 4] } ]"))
    assert far.value("I") == sp.Rational(4, 5) and far.step("I").note == "I_without.no_ambient+no_d2_far"
    # the same light as a point S = (0, 3, 4) seen from P = O: d = 5, I = 1 · 0,5 + 2 · 0,5 · ⅘ / 25
    # = 0,5 + 0,032 = 133/250, every term there; without attenuation 0,5 + 0,8 = 13/10, no 1/d²
    point = lambert("normal = [0, 0, 1]\nat = [0, 0, 0]\nkd = 0.5\nambient = { Ia = 1, ka = 0.5 }\n"
                    "lights = [ { intensity = 2, position = [0, 3, 4] } ]")
    sol = solve(point)
    assert sol.value("I") == sp.Rational(133, 250) and sol.step("I").note is None
    flat = solve(point, conventions={"attenuation": "none"})
    assert flat.value("I") == sp.Rational(13, 10) and flat.step("I").note == "I_without.no_d2_none"


LIGHT = "lights = [ { intensity = 2, direction = [0, 3, 4] } ]"


def test_one_term_asked_alone():
    # diffuse: 2 · 0,5 · ⅘ = ⅘ (cos θ = ⅘ as above); ambient: Ia · ka = 1 · 0,5 = ½
    p = lambert(f"normal = [0, 0, 1]\nkd = 0.5\nambient = {{ Ia = 1, ka = 0.5 }}\n{LIGHT}")
    assert solve(p, ask=["diffuse.1"]).value("diffuse.1") == sp.Rational(4, 5)
    assert solve(p, ask=["ambient"]).value("ambient") == sp.Rational(1, 2)


def test_a_unit_normal_is_not_divided_by_its_length_1():
    # |(0, 0, 1)| = 1: already a unit vector; |(0, 0, 2)| = 2: n̂ = (0, 0, 2)/2 = (0, 0, 1)
    unit = solve(lambert(f"normal = [0, 0, 1]\nkd = 0.5\n{LIGHT}"))
    assert unit.step("n").rule == "unit_normal_already" and unit.value("n") == (0, 0, 1)
    two = solve(lambert(f"normal = [0, 0, 2]\nkd = 0.5\n{LIGHT}"))
    assert two.step("n").rule == "unit_normal" and two.value("n") == (0, 0, 1) and two.step("n_len").value == 2


def test_a_vertex_normal_is_written_with_its_vertex_as_subscript():
    # phong-quad's vertex B: N_B = (3/5, 0, 4/5), |N_B| = √(9/25 + 16/25) = 1: "|N_B| = …", "n̂_B"
    sol = solve(load_problem(ROOT / "problems" / "phong-quad.toml"))
    assert sol.step("vertex.B.n_len").params == {"of": " N_B", "sub": "_B"} and sol.step("vertex.B.n_len").value == 1
    assert sol.step("vertex.B.n").value == (sp.Rational(3, 5), 0, sp.Rational(4, 5))


@pytest.mark.parametrize("lights, where, why", [
    ("[]", "lights", "expected a list of lights"),
    ("5", "lights", "expected a list of lights"),
    ("[5]", "lights[0]", "expected a table { intensity, direction } or { intensity, position }"),
    ("[{ intensity = 1, direction = [0, 0, 1], position = [0, 0, 5] }]", "lights[0].direction",
     "give exactly one of direction (far light) or position (point light)"),
    ("[{ intensity = 1, direction = [0, 0, 1] }, { intensity = 1 }]", "lights[1].direction", "give exactly one of"),
])
def test_a_light_that_is_not_one_is_named_by_its_place(lights, where, why):
    with pytest.raises(ProblemError) as err:
        lambert(f"normal = [0, 0, 1]\nkd = 0.5\nlights = {lights}")
    assert err.value.field == f"given.{where}" and why in str(err.value)


def test_the_unnormalized_normal_misconception_keeps_n_as_given():
    # N = (0, 0, 2) used as n̂: cos θ = (0, 0, 2)·(0, ⅗, ⅘) = 8/5, I = 2 · 0,5 · 8/5 = 8/5 (twice the right ⅘)
    sol = solve(lambert(f"normal = [0, 0, 2]\nkd = 0.5\n{LIGHT}"), conventions={"mistake": "unnormalized_normal"})
    assert sol.value("n") == (0, 0, 2) and sol.value("cos.1") == sp.Rational(8, 5) and sol.value("I") == sp.Rational(8, 5)


# --- answer kinds ------------------------------------------------------------------------------

def _ctx(part="x"):
    import types

    from solver.grading import compare as C
    from solver.grading import kinds as K

    class Floats:
        def _float(self, sol, part, value):
            return float(value)
    return K.Context(None, None, part, types.SimpleNamespace(tolerance=C.Tolerance(), exact_parts=()), Floats())


def test_a_number_part_does_not_read_an_inverse_cosine_in_degrees():
    # acos(0,5) = π/3 = 1,0472 (radians, as a calculator gives it): right for a number part whose
    # value is π/3; for an angle part in degrees the same text is 60°
    from solver.grading import answers as A
    from solver.grading import kinds as K
    assert K.NumberKind().compare(A.number("acos(0,5)"), sp.pi / 3, _ctx())[:2] == (1.0, "correct")
    assert K.AngleKind().compare(A.number("acos(0,5)", angle=True), sp.Integer(60), _ctx())[:2] == (1.0, "correct")
    assert K.NumberKind().compare(A.number("acos(0,5)"), sp.Integer(60), _ctx())[0] == 0.0


def test_the_background_is_nen_in_vietnamese_and_a_surface_keeps_its_name():
    from solver.grading import kinds as K
    label = K.LabelKind()
    assert label.expected("background", "vi", None) == "nền"
    assert label.expected("background", "en", None) == "background"
    assert label.expected("P1", "vi", None) == "P1" and label.expected("P1", "en", None) == "P1"


def test_one_row_of_two_cells_written_on_two_lines_is_that_row():
    # a 1 × 2 buffer (5; 4,5) written one value a line is still its one row
    import types

    from solver.grading import kinds as K
    table, _ = K.TableKind().take("5\n4,5", [[5, 4.5]], types.SimpleNamespace(given={}))
    assert table.rows == (("5", "4,5"),)
    three, _ = K.TableKind().take("5\n4,5\n4", [[5, 4.5, 4]], types.SimpleNamespace(given={}))
    assert three.rows == (("5", "4,5", "4"),)


def test_a_wrong_surface_earns_nothing():
    # zbuffer-two-rectangles: Q is seen at (1, 1), P is behind it there
    from solver.grading import Grader
    z = load_problem(ROOT / "problems" / "zbuffer-two-rectangles.toml")
    right, wrong = (Grader("vi").grade_part(z, "visible.1,1", t) for t in ("Q", "P"))
    assert (right.score, right.verdict) == (1.0, "correct") and (wrong.score, wrong.verdict) == (0.0, "incorrect")


def test_the_same_value_written_twice_is_one_answer():
    # lambert-abc: I = (7 + √2)/4 = 2,10355…; "2,1036; 2,1036" says it twice, "2,1036 hoặc 2,10355" two values
    from solver.grading import Grader
    p = load_problem(ROOT / "problems" / "lambert-abc.toml")
    assert Grader("vi").grade_part(p, "I", "2,1036; 2,1036").verdict == "correct"
    other = Grader("en").grade_part(p, "I", "2,1036 hoặc 2,10355")
    assert other.verdict == "invalid" and "two different answers" in other.feedback


def test_the_zero_normal_of_a_collinear_face_is_right():
    # A, B, C on the x axis: AB × AC = (1, 0, 0) × (2, 0, 0) = (0, 0, 0), no normal; (1; 1; 1) is wrong
    from solver.grading import Grader
    p = backface("A = [0, 0, 0], B = [1, 0, 0], C = [2, 0, 0], E = [0, 1, 0]", '["ABC", "ABE"]')
    zero = Grader("en").grade_part(p, "faces.ABC.N", "(0; 0; 0)")
    assert (zero.score, zero.verdict) == (1.0, "correct") and "cross product is the zero vector" in zero.feedback
    assert Grader("en").grade_part(p, "faces.ABC.N", "(1; 1; 1)").score == 0.0


# --- class statistics --------------------------------------------------------------------------

def test_two_students_have_a_standard_deviation():
    # totals 1 and 3: mean 2, s² = ((1 − 2)² + (3 − 2)²)/(2 − 1) = 2, s = √2 = 1,41421
    from solver.classroom import stats as S
    assert S.sample_variance([1, 3]) == 2.0 and S.sample_sd([1, 3]) == pytest.approx(2 ** 0.5, rel=1e-15)
    assert S.describe([1, 3]).sd == pytest.approx(1.4142135623730951)


def test_statistics_results_cannot_be_changed_after_the_fact():
    # a report holds these: an Undefined is a value (hashable, equal by its reason), a matrix is fixed
    import dataclasses

    from solver.classroom import stats as S
    assert {S.Undefined("one_student"), S.Undefined("one_student")} == {S.Undefined("one_student")}
    m = S.score_matrix([("s1", "q", 1, 2)])
    with pytest.raises(dataclasses.FrozenInstanceError):
        m.students = ("s2",)
    with pytest.raises(dataclasses.FrozenInstanceError):
        S.Undefined("x").reason = "y"
    with pytest.raises(dataclasses.FrozenInstanceError):
        S.item_stats(m, 0).facility = 1.0


def test_a_correlation_is_at_most_1_where_floats_step_past_it():
    # y = ±0,3 · x exactly correlates (r = ±1); in floats Σ dx·dy / √(Σdx² Σdy²) is 1,0000000000000002 here
    from solver.classroom import stats as S
    x = [0, 1.5, 0, 0.75]
    assert S.pearson(x, [v * 0.3 for v in x]) == 1.0
    assert S.pearson(x, [-v * 0.3 for v in x]) == -1.0      # and −1,0000000000000002: at least −1


def test_a_row_of_digits_run_together_and_a_single_column():
    # "1111" for a 1 × 4 frame buffer is four cells; a 4 × 1 column written one a line is four rows
    import types

    from solver.grading import kinds as K
    ns = types.SimpleNamespace(given={})
    assert K.TableKind().take("1111", [[1, 1, 1, 1]], ns)[0].rows == (("1", "1", "1", "1"),)
    assert K.TableKind().take("5\n4\n3\n2", [[5], [4], [3], [2]], ns)[0].rows == (("5",), ("4",), ("3",), ("2",))


def test_a_discrimination_of_exactly_0_2_is_not_flagged():
    # item q scores 2, 0, 1, 0, 0, 1 (of 2), the rest 4, 4, 2, 2, 2, 1: means ⅔ and 5/2,
    # Σ dx·dy = 1, Σ dx² = 10/3, Σ dy² = 15/2, r = 1/√25 = 0,2, not below 0,2; facility ⅔/2 = ⅓ ≥ 0,3
    from solver.classroom import stats as S
    q, rest = [2, 0, 1, 0, 0, 1], [4, 4, 2, 2, 2, 1]
    m = S.score_matrix([(f"s{i}", "q", a, 2) for i, a in enumerate(q)] + [(f"s{i}", "r", b, 4) for i, b in enumerate(rest)])
    st = S.item_stats(m, m.items.index("q"))
    assert st.discrimination == 0.2 and st.facility == pytest.approx(1 / 3) and st.flags() == ()


def test_an_item_of_a_class_with_no_students():
    # the columns fixed by the exam, no student yet: n = 0 and every statistic says why it is missing
    from solver.classroom import stats as S
    st = S.item_stats(S.score_matrix([], items=["q"]), 0)
    assert st.n == 0 and st.max_score == 0.0
    assert all(isinstance(v, S.Undefined) and v.reason == "no_students" for v in (st.mean, st.facility, st.sd, st.discrimination))


# --- comparisons -------------------------------------------------------------------------------

def test_a_right_table_from_its_lowest_row_is_not_called_top_first():
    # rows from y = 0: (P, Q), (Q, Q); the same rows from the top are right too, and said so
    from solver.grading import answers as A
    from solver.grading import compare as C
    same = lambda a, e: a.lower() == e.lower()  # noqa: E731
    assert C.table(A.table("P Q\nQ Q"), [["P", "Q"], ["Q", "Q"]], same) == (1.0, "correct", {})
    assert C.table(A.table("Q Q\nP Q"), [["P", "Q"], ["Q", "Q"]], same) == (1.0, "correct_top_first", {})


def test_an_angle_written_with_pi_is_marked_radians():
    # π/6 for 30°: the angle in radians, not converted: the radians credit 0,75
    from solver.grading import answers as A
    from solver.grading import compare as C
    assert C.angle(A.number("π/6", angle=True), 30.0, C.Tolerance()) == (0.75, "radians_for_degrees", {"degrees": 30.0})
    assert C.marked_radians(A.number("pi/6", angle=True)) and not C.marked_radians(A.number("0,5236", angle=True))


def test_an_order_that_leaves_a_name_out():
    # S1, S3 for S1, S2, S3: right as far as it goes, S2 missing: 0,5 · (3 − 1)/(3 − 1) = 0,5
    from solver.grading import answers as A
    from solver.grading import compare as C
    assert C.order(A.names("S1, S3"), ["S1", "S2", "S3"], None, None, "prefix", 0.5) == (0.5, "order_missing", {"missing": "S2"})


def test_a_row_short_of_a_cell_or_with_one_more():
    # row y = 0 written "P" for (P, Q): 1 wrong cell of 4, 3/4; "P Q Q": the extra cell is wrong, 4/5
    from solver.grading import answers as A
    from solver.grading import compare as C
    same = lambda a, e: a.lower() == e.lower()  # noqa: E731
    short = C.table(A.table("P\nQ Q"), [["P", "Q"], ["Q", "Q"]], same)
    assert short == (0.75, "table_partial", {"wrong": 1, "total": 4, "x": 1, "y": 0, "expected": "Q"})
    long = C.table(A.table("P Q Q\nQ Q"), [["P", "Q"], ["Q", "Q"]], same)
    assert long[:2] == (0.8, "table_partial") and (long[2]["x"], long[2]["wrong"], long[2]["total"]) == (2, 1, 5)


# --- working (the reader's view) ---------------------------------------------------------------

def test_the_working_view_reads_a_chain_by_default_and_keeps_separators():
    import dataclasses

    from solver.grading import working as W
    # "N = (1; 1; 1)": the vector with its brackets by default (a value part); as a names part the brackets go
    assert W.read("N = (1; 1; 1)") == W.Working("(1; 1; 1)", 4)
    assert W.read("N = (1; 1; 1)", chain=False) == W.Working("1; 1; 1", 5)
    # "x = 1, 2": the separators belong to the answer (a list), not two candidates of which 2 is the last
    assert W.read("x = 1, 2").answer == "1, 2" and W.read("2,1; 2,10").answer == "2,1; 2,10"
    with pytest.raises(dataclasses.FrozenInstanceError):
        W.read("2,1").answer = "3"


def test_orders_acceptable_reversed_and_right_up_to_a_first_mistake():
    from solver.grading import answers as A
    from solver.grading import compare as C
    order = ["S1", "S2", "S3"]
    # another order the rule accepts (here: S3 last): right
    assert C.order(A.names("S2, S1, S3"), order, lambda g: g[2] == "S3", None) == (1.0, "order_acceptable", {})
    # sorted the wrong way round: 0, said so
    assert C.order(A.names("S3, S2, S1"), order, None, None, "prefix") == (0.0, "order_reversed", {"expected": "S1, S2, S3"})
    # by key, right up to its first mistake at place 2: (2 − 1)/3
    assert C.order(A.names("S1, S3, S2"), order, None, None, "prefix") == (1 / 3, "order_partial", {"pos": 2, "expected": "S2"})


def test_an_angle_as_a_multiple_of_pi():
    # 0,1667π for 30°: the coefficient 0,1667 is 1/6 = 30°/180° to 4 figures: right in radians, credit 0,75
    from solver.grading import answers as A
    from solver.grading import compare as C
    assert C.angle(A.number("0,1667π", angle=True), 30.0, C.Tolerance()) == (0.75, "radians_for_degrees", {"degrees": 30.0})


def test_a_verdict_nested_past_any_answer_points_at_its_start():
    from solver.errors import AnswerParseError
    from solver.grading import kinds as K
    with pytest.raises(AnswerParseError) as err:
        K.StatusKind().parse("(" * 300 + "x" + ")" * 300, None, None)
    assert err.value.offset == 0 and err.value.reason == "not a verdict: expected visible, hidden, edge-on or degenerate"


def test_normals_the_same_a_multiple_and_a_table_of_no_rows():
    from solver.grading import answers as A
    from solver.grading import compare as C
    tol = C.Tolerance()
    # N = (1, 1, 1): (1; 1; 1) is it (k = 1), (2; 2; 2) a positive multiple (k = 2); N = (0, 0, 2): (0; 0; 4), k = 2
    assert C.vector(A.vector("(1; 1; 1)", 3), (1.0, 1.0, 1.0), tol, True) == (1.0, "correct", {})
    assert C.vector(A.vector("(2; 2; 2)", 3), (1.0, 1.0, 1.0), tol, True) == (1.0, "correct_multiple", {})
    assert C.vector(A.vector("(0; 0; 4)", 3), (0.0, 0.0, 2.0), tol, True) == (1.0, "correct_multiple", {})
    # within 10⁻³ of |a| = 4: (0,003; 0; 4) is still 2 × (0, 0, 2)
    assert C.vector(A.vector("(0,003; 0; 4)", 3), (0.0, 0.0, 2.0), tol, True) == (1.0, "correct_multiple", {})
    # the longest common subsequence of S1, S3, S2 and S1, S2, S3 is S1, S2 (or S1, S3): 2; of an order and itself, 3
    assert C._lcs(["S1", "S3", "S2"], ["S1", "S2", "S3"]) == 2 and C._lcs(["S1", "S2", "S3"], ["S1", "S2", "S3"]) == 3
    same = lambda a, e: a == e  # noqa: E731
    assert C.table(A.table("1"), [], same) == (0.0, "table_shape", {"rows": 0, "cols": 0})
    assert C.table(A.table("1\n2"), [["1", "2"]], same) == (0.0, "table_shape", {"rows": 1, "cols": 2})


# --- answer kinds through the grader (issue 19: the lines no grading test reached) --------------

TWO_PLANES = load_problem(ROOT / "problems" / "zbuffer-two-planes-pixel.toml")
ZERO_VECTOR = load_problem(ROOT / "problems" / "vectors-zero-vector.toml")


def grade(problem, part, text, lang="en"):
    from solver.grading import Grader
    return Grader(lang).grade_part(problem, part, text)


@pytest.mark.parametrize("text", ["2x + y + 3z − 12 = 0", "4x + 2y + 6z = 24", "2x + y + 3z − 12",
                                  "A = 2, B = 1, C = 3, D = −12", "(2; 1; 3; −12)"])
def test_the_plane_of_p1_in_each_of_its_written_forms(text):
    # P1: A = 2, B = 1, C = 3, D = −12: 2x + y + 3z − 12 = 0; 4x + 2y + 6z = 24 is it times 2
    # (4, 2, 6, −24); the left side alone means "= 0"; the coefficients by name or as a tuple
    got = grade(TWO_PLANES, "plane.P1", text)
    assert (got.score, got.verdict) == (1.0, "correct")


def test_a_plane_through_the_origin_is_not_p1():
    # 2x + y + 3z = 0 is (2, 1, 3, 0): no multiple of (2, 1, 3, −12)
    got = grade(TWO_PLANES, "plane.P1", "2x + y + 3z = 0")
    assert (got.score, got.verdict) == (0.0, "incorrect") and "(2, 1, 3, −12)" in got.feedback


def test_a_surface_by_name_and_one_the_problem_lacks():
    # at (1, 1): z(P1) = (12 − 2 − 1)/3 = 3, z(P2) = (4 + 1 − 1)/2 = 2: P2 is nearer (smaller z)
    assert grade(TWO_PLANES, "visible.1,1", "mặt P2", "vi").score == 1.0
    assert grade(TWO_PLANES, "visible.1,1", "P1", "vi").score == 0.0
    none = grade(TWO_PLANES, "visible.1,1", "P3", "vi")
    assert (none.score, none.verdict) == (0.0, "invalid") and "P3" in none.feedback


@pytest.mark.parametrize("lang, word", [("vi", "nền"), ("en", "background")])
def test_the_background_where_a_plane_is_seen_is_wrong(lang, word):
    # both planes cover (1, 1): the background is read as the background, and it is not P2
    got = grade(TWO_PLANES, "visible.1,1", word, lang)
    assert (got.score, got.verdict) == (0.0, "incorrect") and "P2" in got.feedback


@pytest.mark.parametrize("lang, text", [("vi", "véc tơ không"), ("en", "the zero vector"), ("en", "0")])
def test_the_zero_vector_in_words_is_a_cross_product_of_zero(lang, text):
    # a = (0, 0, 0): a × b = (0, 0, 0); in words, or as a lone 0
    got = grade(ZERO_VECTOR, "cross", text, lang)
    assert (got.score, got.verdict) == (1.0, "correct")


def test_the_zero_vector_in_words_is_not_a_plus_b():
    # a + b = (0 + 1, 0 + 2, 0 + 3) = (1, 2, 3), not zero: its first component is wrong
    got = grade(ZERO_VECTOR, "sum", "the zero vector")
    assert (got.score, got.verdict) == (0.0, "incorrect") and "(1, 2, 3)" in got.feedback
    assert grade(ZERO_VECTOR, "sum", "(1; 2; 3)").score == 1.0


def test_the_angle_to_the_zero_vector_is_undefined_not_0():
    # |a| = 0: cos θ = a·b / (|a| |b|) = 0/0 has no value
    assert grade(ZERO_VECTOR, "cos", "undefined").score == 1.0
    zero = grade(ZERO_VECTOR, "cos", "0")
    assert zero.score == 0.0 and "undefined" in zero.feedback


def test_a_normal_from_a_weight_rounded_early_earns_the_early_credit():
    # phong-segment-ratios: N_M = x·N_P + (1 − x)·N_Q with N_P = (0, 0, 1), N_Q = (3/20, 9/20, 4/5),
    # x = 1/3: (1/10, 3/10, 13/15). From x written 0,33: (0,67 · 0,15; 0,67 · 0,45; 0,33 + 0,67 · 0,8)
    # = (0,1005; 0,3015; 0,866): wrong as a value (0,3015 − 0,3 = 0,0015 > 10⁻³ · |N_M|), rounded early
    from solver.grading import Grader
    p = load_problem(ROOT / "problems" / "phong-segment-ratios.toml")
    got = Grader("en").grade(p, {"x": "0,33", "N_M": "(0,1005; 0,3015; 0,866)"})["N_M"]
    assert (got.score, got.verdict) == (0.8, "partial") and "rounded too early" in got.feedback
    assert Grader("en").grade(p, {"x": "0,33", "N_M": "(0,1; 0,3; 0,867)"})["N_M"].score == 1.0


@pytest.mark.parametrize("lang, says", [("en", "last digit is wrong"), ("vi", "chữ số cuối")])
@pytest.mark.parametrize("text", ["0,45", "0,43"])
def test_two_decimals_with_the_last_one_off_is_a_slip(lang, says, text):
    # vectors-slides-operations: cos θ = a·b / (|a| |b|) = 4/(3 · 3) = 4/9 = 0,444…, 0,44 to 2 decimals;
    # 0,45 and 0,43 have the exam's 2 decimals (2 significant figures), the last one off by 1: the slip 0,5
    p = load_problem(ROOT / "problems" / "vectors-slides-operations.toml")
    got = grade(p, "cos", text, lang)
    assert (got.score, got.verdict) == (0.5, "partial") and says in got.feedback
    assert grade(p, "cos", "0,44", lang).score == 1.0 and grade(p, "cos", "0,46", lang).score == 0.0


def test_a_tiny_plane_at_right_angles_to_p1_is_not_p1():
    # (0,0000005; −0,000001; 0; 0) · (2, 1, 3, −12) = 0,000001 − 0,000001 = 0: no multiple of P1,
    # however small each coefficient is next to the absolute floor 10⁻⁶
    got = grade(TWO_PLANES, "plane.P1", "(0,0000005; −0,000001; 0; 0)")
    assert (got.score, got.verdict) == (0.0, "incorrect") and "(2, 1, 3, −12)" in got.feedback


@pytest.mark.parametrize("lang, says", [("en", "two different answers"), ("vi", "hai đáp số khác nhau")])
def test_a_vector_written_twice_is_one_answer_and_two_vectors_are_two(lang, says):
    # lambert-abc: N = AB × AC = (1, 0, −1) × (0, 1, −1) = (0·(−1) − (−1)·1, (−1)·0 − 1·(−1), 1·1 − 0·0) = (1, 1, 1)
    p = load_problem(ROOT / "problems" / "lambert-abc.toml")
    assert grade(p, "N", "(1; 1; 1) hoặc (1; 1; 1)", lang).verdict == "correct"
    assert grade(p, "N", "(1; 1; 1) hoặc (1; 1; 1,0000000001)", lang).verdict == "correct"   # 10⁻¹⁰ apart: one reading
    two = grade(p, "N", "(1; 1; 1) hoặc (1; 1; 1,5)", lang)
    assert (two.score, two.verdict) == (0.0, "invalid") and says in two.feedback


@pytest.mark.parametrize("lang, text", [("vi", "mặt phẳng thứ hai"), ("vi", "mặt thứ 2"), ("en", "the second plane")])
def test_a_surface_by_its_place_in_the_problem(lang, text):
    # the problem lists P1 then P2; P2 is seen at (1, 1) (z = 2 < 3): "the second plane" is P2
    got = grade(TWO_PLANES, "visible.1,1", text, lang)
    assert (got.score, got.verdict) == (1.0, "correct")


def test_the_first_plane_is_p1_and_there_is_no_third():
    assert grade(TWO_PLANES, "visible.1,1", "the first plane").score == 0.0        # P1: z = 3, behind P2
    third = grade(TWO_PLANES, "visible.1,1", "mặt phẳng thứ ba", "vi")            # two planes only
    assert (third.score, third.verdict) == (0.0, "invalid") and "tên một mặt" in third.feedback


SLIDES_SCENE = load_problem(ROOT / "problems" / "depthsort-slides-scene.toml")


@pytest.mark.parametrize("lang, text, says", [("en", "any order", "must list exactly: G, T, S"),
                                              ("vi", "thứ tự nào cũng được", "phải gồm đúng: G, T, S")])
def test_any_order_is_wrong_when_the_background_must_come_first(lang, text, says):
    # keys (average z): G 10, T (5 + 7 + 6)/3 = 6, S (6 + 6 + 4 + 4)/4 = 5; G is behind both, so G
    # is drawn before T and S; T, S can swap (x-extents apart) but not every order is right
    got = grade(SLIDES_SCENE, "draw_order", text, lang)
    assert (got.score, got.verdict) == (0.0, "incorrect") and says in got.feedback
    assert grade(SLIDES_SCENE, "draw_order", "G, S, T", lang).score == 1.0


def test_an_order_of_no_names_or_of_a_name_the_scene_lacks():
    empty = grade(SLIDES_SCENE, "draw_order", "nền", "vi")      # the default background, not in this order
    assert (empty.score, empty.verdict) == (0.0, "invalid") and "thứ tự tên" in empty.feedback
    stranger = grade(SLIDES_SCENE, "draw_order", "G, X, S")
    assert (stranger.score, stranger.verdict) == (0.0, "invalid") and "unknown name in the order 'X'" in stranger.feedback


@pytest.mark.parametrize("lang, text, score", [("vi", "không", 1.0), ("en", "0", 1.0)])
def test_zero_as_a_word_for_a_length_of_0(lang, text, score):
    # |a| = √(0² + 0² + 0²) = 0, |b| = √(1 + 4 + 9) = √14: "không" (zero) is right for |a| only
    assert grade(ZERO_VECTOR, "len_a", text, lang).score == score
    assert grade(ZERO_VECTOR, "len_b", text, lang).score == 0.0


def test_a_plane_vector_written_with_its_z_0():
    # vectors-irrational-2d: a = (1, 0), b = (−√3, 1), a + b = (1 − √3, 1); (1 − √3; 1; 0) is it in space, (…; 2) is not
    p = load_problem(ROOT / "problems" / "vectors-irrational-2d.toml")
    assert grade(p, "sum", "(1 − √3; 1; 0)", "vi").score == 1.0
    off = grade(p, "sum", "(1 − √3; 1; 2)", "vi")
    assert (off.score, off.verdict) == (0.0, "invalid") and "cần 2 thành phần, có 3" in off.feedback


VECTOR_OPS = load_problem(ROOT / "problems" / "vectors-slides-operations.toml")


def test_an_angle_in_whole_degrees_is_one_step_coarse():
    # θ = arccos(4/9) = 63,612…°: 64° is its rounding to 2 significant figures, one short of 3: 0,75
    got = grade(VECTOR_OPS, "angle_deg", "64°")
    assert (got.score, got.verdict) == (0.75, "partial") and "rounded too coarsely" in got.feedback


@pytest.mark.parametrize("lang, says", [("en", "last digit is wrong"), ("vi", "chữ số cuối")])
def test_an_angle_with_three_figures_and_the_last_one_off_is_a_slip(lang, says):
    # θ = 63,612…° is 63,6° to 3 significant figures (1 decimal); 63,5° has them, its last digit one off
    got = grade(VECTOR_OPS, "angle_deg", "63,5°", lang)
    assert (got.score, got.verdict) == (0.5, "partial") and says in got.feedback
    assert grade(VECTOR_OPS, "angle_deg", "63,6°", lang).score == 1.0


def test_a_sorted_list_missing_a_name_and_out_of_order_earns_half_its_common_run():
    # sorted by average z, farthest first: G 10, T 6, S 5 → G, T, S. "S, T" leaves G out and swaps the
    # other two: the longest run in the right order is 1 name of max(3, 2) = 3, half credit: 1/3 · 0,5 = 1/6
    got = grade(SLIDES_SCENE, "sorted", "S, T")
    assert got.score == pytest.approx(1 / 6, abs=1e-6) and "must list exactly: G, T, S" in got.feedback
    assert grade(SLIDES_SCENE, "sorted", "T, S").score == 0.5      # in order, G left out: 0,5 · (3 − 1)/(3 − 1)


def test_the_class_report_reads_a_surface_and_an_order_as_the_grader_does():
    # the report groups a class's answers by value (read_answer): a surface by its name, the
    # background by its word, an order by the scene's names whatever their case
    from solver.classroom.report import read_answer
    from solver.errors import AnswerParseError
    from solver.grading import Grader
    g = Grader("vi")
    assert read_answer(g, TWO_PLANES, "visible.1,1", "mặt P2") == "p2"
    assert read_answer(g, TWO_PLANES, "visible.1,1", "nền") == "background"
    for text in ("P3", "P1, P2"):               # no such plane; two planes for one pixel: from its first character
        with pytest.raises(AnswerParseError, match=rf"unknown surface '{text}' \(at character 1\)"):
            read_answer(g, TWO_PLANES, "visible.1,1", text)
    assert read_answer(g, SLIDES_SCENE, "draw_order", "g, t, s").items == ("G", "T", "S")
    with pytest.raises(AnswerParseError, match="unknown name in the order 'X'"):
        read_answer(g, SLIDES_SCENE, "draw_order", "G, X")
