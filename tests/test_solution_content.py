"""The content of worked solutions (issue 8): exact forms a person can read, each quantity
shown once, the key reasoning of each topic, the lecture's notation and Vietnamese wording.

Every expected value here is worked out by hand from the problem data (comments show how).
"""

import sympy as sp
from hypothesis import given, settings, strategies as st

from solver import expr
from solver.report import format as fmt

r2, r3 = sp.sqrt(2), sp.sqrt(3)


# --- exact forms (solver/report/format.py) ---------------------------------------------

def test_phong_quad_intensity_splits_its_rational_part():
    # I = 1/5 + 304√5866/2933, and √5866/2933 = 2/√5866 since 5866 = 2·2933: 1/5 + 608/√5866
    I = (1520 * sp.sqrt(5866) + 2933) / 14665
    assert fmt.exact(I, "vi") == "0,2 + 608/√5866"
    assert fmt.exact(I, "en") == "0.2 + 608/√5866"


def test_negative_quotient_keeps_the_sum_in_lecture_order():
    assert fmt.exact(-(7 + r2) / 9, "en") == "−(7 + √2)/9"
    assert fmt.exact((7 + r2) / 9, "vi") == "(7 + √2)/9"
    assert fmt.exact(r2 - 7, "en") == "√2 − 7"


def test_minus_sign_is_u2212_in_human_text_and_ascii_in_json():
    assert fmt.exact(sp.Rational(-3, 5), "en") == "−3/5"
    assert fmt.approx(sp.Rational(-3, 5), "vi") == "−0,6"
    assert fmt.exact((1, 0, -1), "vi") == "(1; 0; −1)"
    leaf = fmt.json_leaf(-(7 + r2) / 9)
    assert "−" not in leaf["exact"] and sp.sympify(leaf["exact"]) == -(7 + r2) / 9


def test_vector_common_factor_taken_out():
    # n_M = N_M/|N_M| with N_M = (9, 3, 76)/80: |(9, 3, 76)| = √(81 + 9 + 5776) = √5866
    n_M = tuple(c / sp.sqrt(5866) for c in (9, 3, 76))
    assert fmt.exact(n_M, "vi") == "(9; 3; 76)/√5866"
    assert fmt.exact((r3 / 3, r3 / 3, r3 / 3), "en") == "(1, 1, 1)/√3"
    # ℓ = (√2, 3, 4), |ℓ| = √27 = 3√3
    assert fmt.exact(tuple(c / (3 * r3) for c in (r2, 3, 4)), "en") == "(√2, 3, 4)/(3√3)"
    # nothing to take out: printed as it is
    assert fmt.exact((sp.Rational(1, 2), 0, 0), "vi") == "(1/2; 0; 0)"


def test_angle_in_degrees_by_its_arccos():
    # cos θ = 4/9: θ = arccos(4/9) = 63.6122…°
    theta = 180 * sp.acos(sp.Rational(4, 9)) / sp.pi
    assert fmt.exact(theta, "vi") == "arccos(4/9)"
    assert fmt.approx(theta, "vi") == "63,61°"
    assert fmt.json_leaf(theta)["exact"] == "180*acos(4/9)/pi"


def test_coefficient_of_a_root_without_a_dot():
    assert fmt.exact(3 * r3, "en") == "3√3"
    assert fmt.exact(4 * r3 / 9, "en") == "4√3/9"


_small = st.integers(-12, 12)
_root = st.sampled_from([1, 2, 3, 5, 6, 7, 10, 5866])


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(_small, st.integers(1, 30), _root), min_size=1, max_size=3))
def test_printed_exact_form_reads_back_as_the_same_number(terms):
    """Whatever form the printer picks, the safe parser reads it back to the same value."""
    x = sum((sp.Rational(p, q) * sp.sqrt(k) for p, q, k in terms), sp.Integer(0))
    for lang in ("en",):
        text = fmt.exact(x, lang)
        assert sp.simplify(expr.parse(text) - x) == 0, text


# --- the worked solutions: helpers ---------------------------------------------------

from pathlib import Path  # noqa: E402

from solver import load_problem, solve  # noqa: E402
from solver.report.steps import step_view  # noqa: E402

PROBLEMS = Path(__file__).resolve().parent.parent / "problems"


def _views(name: str, lang: str = "vi") -> list[dict]:
    sol = solve(load_problem(PROBLEMS / name))
    return [step_view(s, lang) | {"rule": s.rule, "step": s.name}
            for s in sol.steps if not s.internal]


def _only(views, **match) -> dict:
    found = [v for v in views if all(v[k] == want for k, want in match.items())]
    assert len(found) == 1, (match, [v["step"] for v in found])
    return found[0]


# --- key reasoning: Lambert ------------------------------------------------------------

def test_lambert_shows_length_of_l_and_n_dot_l_then_one_division():
    views = _views("lambert-abc.toml")
    # ℓ = (√2, 3, 4): |ℓ| = √(2 + 9 + 16) = √27 = 3√3
    length = _only(views, step="l_len.1")
    assert length["substitution"] == "√(2 + 9 + 16)" and length["result"].startswith("3√3 ")
    # N = (1, 1, 1): N·ℓ = √2 + 3 + 4 = 7 + √2
    dot = _only(views, step="Ndotl.1")
    assert dot["substitution"] == "1·√2 + 1·3 + 1·4" and dot["result"].startswith("7 + √2 ")
    # cos θ = (7 + √2)/(√3 · 3√3) = (7 + √2)/9
    cos = _only(views, step="cos.1")
    assert cos["formula"] == "cos θ = N · ℓ / (|N| |ℓ|)"
    assert cos["substitution"] == "(7 + √2) / (√3 · 3√3)" and cos["result"].startswith("(7 + √2)/9 ")
    # no products of unit-vector radicals anywhere
    assert not any("√3/3)·(" in (v["substitution"] or "") for v in views)
    # the answer parts n and L.1 are still there, as unit vectors: (1, 1, 1)/√3 and ℓ/(3√3)
    assert _only(views, step="n")["result"].startswith("(1; 1; 1)/√3")
    assert _only(views, step="L.1")["result"].startswith("(√2; 3; 4)/(3√3)")


def test_last_lambert_step_says_why_no_ambient_and_no_d2():
    last = _views("lambert-abc.toml")[-1]
    assert last["step"] == "I"
    assert "không có số hạng I_a k_a" in last["note"] and "nguồn sáng ở xa" in last["note"]
    en = _views("lambert-abc.toml", "en")[-1]["note"]
    assert "no ambient light" in en and "far away" in en
    # ambient given and a point light attenuated by 1/d²: nothing is missing, no note
    assert _views("lambert-point-light-ambient.toml")[-1]["note"] is None


def test_along_rays_dot_product_is_with_minus_l():
    views = _views("lambert-along-rays-two-lights.toml")
    # ℓ = (0, −3, −4) along the rays: −ℓ = (0, 3, 4), N = (0, 0, 9): N·(−ℓ) = 36, |ℓ| = 5, cos = 36/45 = 4/5
    dot = _only(views, step="Ndotl.1")
    assert dot["formula"].startswith("N · (−ℓ)") and dot["result"] == "36"
    cos = _only(views, step="cos.1")
    assert cos["substitution"] == "36 / (9 · 5)" and cos["result"].startswith("4/5 ")


# --- each quantity once, every repeated block labelled ----------------------------------

def test_phong_quad_computes_ambient_and_l_once_and_skips_unit_normals():
    views = _views("phong-quad.toml")
    assert [v["step"] for v in views].count("ambient") == 1
    assert [v["rule"].split("@")[0] for v in views].count("light_unit_direction") == 1
    # N_A = N_D = (0, 0, 1), N_B = (0,6; 0; 0,8), N_C = (0; 0,6; 0,8): all of length 1, none divided by 1
    for v in "ABCD":
        step = _only(views, step=f"vertex.{v}.n")
        assert step["rule"] == "unit_normal_already" and "không cần chuẩn hoá" in step["title"]
    # every block that is repeated per point names its point: titles are all different
    titles = [v["title"] for v in views]
    assert len(titles) == len(set(titles)), [t for t in titles if titles.count(t) > 1]
    vertex_I = _only(views, step="vertex_I.B")
    assert vertex_I["title"] == "Cường độ sáng tại đỉnh B" and vertex_I["formula"].startswith("I_B = ")


def test_phong_quad_numbers_read_as_by_hand():
    views = _views("phong-quad.toml")
    # N_M = (9/80, 3/80, 19/20): |N_M| = √(81 + 9 + 5776)/80 = √5866/80; n̂_M = (9; 3; 76)/√5866
    assert _only(views, step="n_M_len")["result"].startswith("√5866/80 ")
    assert _only(views, step="n_M")["result"].startswith("(9; 3; 76)/√5866 ")
    # I = 1/5 + 10·(4/5)·76/√5866 = 0,2 + 608/√5866
    assert _only(views, step="I")["result"].startswith("0,2 + 608/√5866 ")


def test_gouraud_mesh_computes_l_once():
    views = _views("gouraud-mesh-two-faces.toml")
    names = [v["step"] for v in views]
    assert names.count("L.1") == 1 and not any(n.startswith("vertex.") and n.endswith(".L.1") for n in names)


def test_mesh_vertex_normal_shows_sum_length_and_that_the_mean_is_not_unit():
    views = _views("gouraud-mesh-two-faces.toml")
    # at B: n̂_ABCD = (0, 0, 1), n̂_BEFC = (−6, 0, 8)/10: S_B = (−3/5, 0, 9/5)
    total = _only(views, step="vertex.B.sum")
    assert total["formula"] == "S_B = n̂_ABCD + n̂_BEFC" and total["result"].startswith("(−3/5; 0; 9/5)")
    # |S_B| = √(9/25 + 81/25) = √90/5 = 3√10/5 = 6/√10
    length = _only(views, step="vertex.B.sum_len")
    assert length["substitution"] == "√(9/25 + 0 + 81/25)" and length["result"].startswith("6/√10 ")
    # n_B = S_B/|S_B| = (−1, 0, 3)/√10; the slides' S_B/2 has length 3/√10 ≈ 0,949, not 1
    normal = _only(views, step="vertex_normal.B")
    assert normal["result"].startswith("(−1; 0; 3)/√10 ")
    assert "3/√10 ≠ 1" in normal["note"] and "không phải véc tơ đơn vị" in normal["note"]
    # a vertex on one face only takes that face's unit normal, nothing to add or divide
    assert _only(views, step="vertex_normal.A")["rule"] == "vertex_normal_single"


def test_gouraud_scan_line_is_written_and_substituted():
    views = _views("gouraud-rectangle.toml")
    span = _only(views, step="span")
    assert span["title"] == "Dòng quét y = 0,5 qua P cắt AD (trái) và BC (phải)"
    # x4 on AD: A(0, 0), D(0, 1): x = 0 + (0 − 0)·(0,5 − 0)/(1 − 0) = 0
    x4 = _only(views, step="left.x")
    assert x4["formula"].startswith("x4 = ") and x4["substitution"] == "0 + (0 − 0)·(0,5 − 0)/(1 − 0)"
    # I4 = 8·(0,5 − 1)/(0 − 1) + 4·(0 − 0,5)/(0 − 1) = 4 + 2 = 6
    I4 = _only(views, step="left.I")
    assert I4["substitution"] == "8 · (0,5 − 1)/(0 − 1) + 4 · (0 − 0,5)/(0 − 1)" and I4["result"] == "6"


# --- notation in Phong ------------------------------------------------------------------

def test_phong_notation_weights_abscissas_and_unit_normals():
    views = _views("phong-quad.toml")
    formulas = " | ".join(v["formula"] for v in views)
    assert " w " not in formulas and "(1 − w)" not in formulas and "I₁" not in formulas and "I₂" not in formulas
    # M(1, 1) on the scan line y = 1: P on AD (A(0,0), D(0,4)): m = PD/AD = (1 − 4)/(0 − 4) = 3/4
    m = _only(views, step="m")
    assert m["formula"].startswith("m = PD/AD = ") and m["substitution"] == "(1 − 4) / (0 − 4)"
    assert _only(views, step="x_P")["formula"].startswith("x_P = ")
    assert _only(views, step="x_Q")["formula"].startswith("x_Q = ")
    assert _only(views, step="N_P")["formula"] == "N_P = m n̂_A + (1 − m) n̂_D"
    assert _only(views, step="x")["formula"].startswith("x = MQ/PQ")


def test_phong_specular_compares_like_with_like_and_shows_the_term():
    views = _views("phong-specular.toml")
    final = _only(views, step="I")
    assert "k_s I_j (R_j · V)ˢ" in final["formula"]    # a superscript, never ^s
    # all normals (0, 0, 1): each vertex gets 4 + 16/5 = 36/5, so Gouraud also gives 36/5
    assert _only(views, step="vertex_I.A")["result"].startswith("36/5 ")
    assert _only(views, step="I_gouraud")["result"].startswith("36/5 ")


# --- Vietnamese wording -----------------------------------------------------------------

def test_backface_decision_is_one_line():
    views = _views("backface-pyramid-p555.toml")
    # N = AE × AD = (1, 1, 1), V = P − A = (4, 5, 5): V·N = 14 > 0
    decision = _only(views, step="faces.AED.status")
    assert decision["substitution"] == "14 > 0 ⇒ mặt AED nhìn thấy"
    # BCE: V·N = −6 (the seed answer)
    assert _only(views, step="faces.BCE.status")["substitution"] == "−6 < 0 ⇒ mặt BCE bị khuất"


def test_edge_on_face_is_parallel_to_the_line_of_sight():
    from solver.report.wording import status_text
    assert status_text("edge_on", "vi") == "song song với tia nhìn (V·N = 0)"


def test_point_light_vector_is_ps():
    views = _views("lambert-point-light-ambient.toml")
    # S = (1, 2, 3), P = (1, 2, 0): PS = S − P = (0, 0, 3)
    step = _only(views, step="toL.1")
    assert step["formula"] == "PS = S − P" and step["result"] == "(0; 0; 3)"


def test_degenerate_span_wording():
    from solver.report.wording import rule_text
    assert rule_text("degenerate_span_x", "vi", {"side": "trái"}) == "Đoạn quét suy biến thành một điểm: hoành độ đầu trái"


def test_depth_sort_records_are_worded_in_vietnamese():
    views = _views("depthsort-cycle.toml")
    tests_line = _only(views, step="tests")["result"]
    splits_line = _only(views, step="splits")["result"]
    for english in ("moved before", "in front of", "split", "disjoint", "plane of"):
        assert english not in tests_line and english not in splits_line
    assert "đưa B lên trước A" in tests_line and "B bị chia cắt theo mặt phẳng của A" in splits_line
    # coordinates inside a record: ";" between components, "−" for negatives, decimal comma
    assert "(7; 0; 17)" in splits_line
    # the JSON keeps the records as they are (a machine reads them)
    sol = solve(load_problem(PROBLEMS / "depthsort-cycle.toml"))
    assert "B,A: A in front of plane of B" in sol.answers["tests"]


def test_draw_step_names_what_was_drawn():
    views = _views("depthsort-slides-scene.toml")
    draw = next(v for v in views if v["rule"] == "ds_draw")
    assert draw["title"].endswith("Các đa giác đã vẽ") and "Đã vẽ" not in draw["title"]


def test_frame_buffer_is_frame_with_the_slides_name_noted():
    from solver.report.wording import CONVENTION, RULES
    texts = [e["vi"] for e in CONVENTION.values()] + [e.get("formula_vi", e["formula"]) for e in RULES.values()]
    texts += [e["vi"] for e in RULES.values()]
    zb = [t for t in texts if "Frame(" in t or "Fresh" in t]
    assert zb and all("Fresh" not in t or "(bài giảng ghi Fresh)" in t for t in zb)


def test_one_spelling_tone_mark_on_the_main_vowel():
    """toạ độ, khoá, chuẩn hoá (not tọa, khóa, hóa) in every Vietnamese text the tool prints."""
    import re
    from solver.report import wording
    old_style = re.compile(r"(?:[òóỏõọ][ae]|(?<![qQ])[ùúủũụ]y)(?![A-Za-zÀ-ỹ])")
    tables = (wording.RULES, wording.NOTES, wording.REASONS, wording.WARNINGS, wording.CONVENTION, wording.STATUS)
    texts = [e.get(k, "") for table in tables for e in table.values() for k in ("vi", "formula_vi")]
    assert texts and not [t for t in texts if old_style.search(t)]


def test_no_english_left_in_vietnamese_solutions():
    """Every bundled solution in vi: none of these English words outside names and symbols."""
    import re
    from solver.report.text import render_text
    english = {"the", "of", "and", "disjoint", "moved", "before", "behind", "front", "split", "plane",
               "undefined", "visible", "hidden", "edge", "left", "right", "vertex", "face", "light", "normal"}
    for path in sorted(PROBLEMS.glob("*.toml")):
        text = render_text(solve(load_problem(path)), "vi")
        body = "\n".join(line for line in text.splitlines() if not line.startswith(("Nguồn:", "Bài toán:")))
        words = set(re.findall(r"(?<![\w_.])[A-Za-z]+(?![\w_])", body))
        assert not (words & english), (path.name, words & english)


def test_numbers_in_titles_and_notes_follow_the_language():
    from solver.report.wording import param_text
    assert param_text(sp.Rational(1, 2), "vi") == "0,5" and param_text(sp.Rational(1, 2), "en") == "0.5"
    assert param_text(sp.Rational(-5, 2), "vi") == "−2,5"
    assert param_text(sp.Rational(1, 3), "vi") == "1/3"          # no terminating decimal: exact
    assert param_text(2.5, "vi") == "2,5" and param_text(3, "vi") == "3"


def test_phong_figure_knows_a_point_outside_from_the_span_step():
    """The span step's value is now the scan line's y; the figure reads "outside" from its rule."""
    from solver import parse_problem
    from solver.raster.problems import phong_points
    p = parse_problem('id = "t"\ntopic = "phong"\ntitle = { vi = "t", en = "t" }\n[given]\n'
                      'polygon = { A = [0, 0], B = [4, 0], C = [4, 4], D = [0, 4] }\n'
                      'normals = { A = [0, 0, 1], B = [0, 0, 1], C = [0, 0, 1], D = [0, 0, 1] }\n'
                      'kd = 0.5\nlights = [ { intensity = 10, direction = [0, 0, 1] } ]\npoint = [9, 9]\n')
    # M(9, 9) lies outside the square [0, 4]²: no P, no Q
    assert phong_points(p, solve(p)) == {"P": None, "Q": None, "M": (9, 9)}


def test_latex_follows_the_text_form():
    # the same readable forms in the JSON's latex field
    assert fmt.latex(-(7 + r2) / 9) == r"-\frac{7 + \sqrt{2}}{9}"
    assert fmt.latex((1520 * sp.sqrt(5866) + 2933) / 14665) == r"0.2 + \frac{608}{\sqrt{5866}}"
    n_M = tuple(c / sp.sqrt(5866) for c in (9, 3, 76))
    assert fmt.latex(n_M) == r"\frac{1}{\sqrt{5866}}\left(9, 3, 76\right)"
    assert fmt.latex((1, 0, -1)) == r"\left(1, 0, -1\right)"
    assert fmt.json_leaf(-(7 + r2) / 9)["latex"] == r"-\frac{7 + \sqrt{2}}{9}"


def test_several_points_each_block_names_its_point():
    """gouraud-quad-several-points shades P, Q, R, S: no two steps have the same title."""
    views = _views("gouraud-quad-several-points.toml")
    titles = [v["title"] for v in views]
    assert len(titles) == len(set(titles)), sorted(t for t in titles if titles.count(t) > 1)
    assert any(t.endswith("— điểm P") for t in titles)


def test_a_step_whose_numbers_end_like_its_result_still_states_it():
    """phong-quad (problems/phong-quad.toml): n̂_A = n̂_D = (0; 0; 1) and m = 3/4, so
    N_P = 3/4·(0; 0; 1) + (1 − 3/4)·(0; 0; 1) = (0; 0; 1): the last term reads like the result,
    but the sum is no result line. A verdict after ⇒ is one ("… ⇒ mặt x=1 bị khuất")."""
    from pathlib import Path
    from solver import load_problem, solve
    from solver.report.text import render_text
    root = Path(__file__).resolve().parents[1]
    text = render_text(solve(load_problem(root / "problems" / "phong-quad.toml")), "vi")
    lines = [ln.strip() for ln in text.splitlines()]
    k = lines.index("= 3/4·(0; 0; 1) + (1 − 3/4)·(0; 0; 1)")
    assert lines[k + 1] == "N_P = (0; 0; 1)"
    cube = render_text(solve(load_problem(root / "problems" / "backface-cube-eye-inside.toml")), "vi")
    assert "= bị khuất" not in cube and "= nhìn thấy" not in cube
