"""Seeded exam variants (tracker issue 4): ``cgsolve variants PROBLEM --count N --seed S -o DIR``.

N files, the same bytes for the same seed (also across processes with different hash
seeds), each a valid problem that solves with no undefined answer; and a grading CSV that
names ``ID@S`` as its problem is graded against that regenerated variant.
"""

from __future__ import annotations

import csv
import io
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from solver import Undefined, load_problem, parse_problem, solve
from solver.grading import Grader
from solver.grading import batch
from solver.grading.variants import make_variant, split_variant_id, variant_text

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = ["lambert-abc", "backface-pyramid-p555", "gouraud-rectangle", "phong-quad",
            "vectors-slides-operations"]


def run_cli(*args, env=None):
    e = dict(os.environ)
    e["PYTHONPATH"] = str(ROOT) + os.pathsep + e.get("PYTHONPATH", "")
    e.update(env or {})
    return subprocess.run([sys.executable, "-m", "solver", *args], cwd=ROOT, env=e,
                          capture_output=True, text=True, timeout=300)


def files_of(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def no_undefined(sol) -> None:
    for part, value in sol.answers.items():
        assert not isinstance(value, Undefined), (sol.problem.id, part, value)
        assert value not in ("degenerate", "edge_on"), (sol.problem.id, part, value)


def as_float(value) -> float:
    return float(value)


@pytest.fixture(scope="module")
def lambert_variants(tmp_path_factory):
    """The CLI run twice for lambert-abc, seeds 17..20, under two different hash seeds."""
    a, b = tmp_path_factory.mktemp("va"), tmp_path_factory.mktemp("vb")
    for folder, hashseed in ((a, "1"), (b, "12345")):
        r = run_cli("variants", "problems/lambert-abc.toml", "--count", "4", "--seed", "17", "-o", str(folder),
                    env={"PYTHONHASHSEED": hashseed})
        assert r.returncode == 0, r.stderr
    return a, b


def test_cli_writes_count_files(lambert_variants):
    a, _ = lambert_variants
    assert sorted(files_of(a)) == [f"lambert-abc@{s}.toml" for s in (17, 18, 19, 20)]


def test_cli_is_deterministic_for_a_seed(lambert_variants):
    a, b = lambert_variants
    assert files_of(a) == files_of(b)


def test_cli_variants_load_and_solve(lambert_variants):
    a, _ = lambert_variants
    original = solve(load_problem(ROOT / "problems" / "lambert-abc.toml"))
    values = set()
    for seed in (17, 18, 19, 20):
        p = load_problem(a / f"lambert-abc@{seed}.toml")
        assert p.id == f"lambert-abc@{seed}" and p.topic == "lambert"
        sol = solve(p)
        no_undefined(sol)
        assert sol.parts == original.parts
        assert math.isfinite(as_float(sol.value("I")))
        values.add(float(sol.value("I")))
    # they are variants: the numbers changed
    assert len(values) > 1 or values != {float(original.value("I"))}


def test_cli_matches_the_library(lambert_variants):
    a, _ = lambert_variants
    p = load_problem(ROOT / "problems" / "lambert-abc.toml")
    for seed in (17, 18):
        assert (a / f"lambert-abc@{seed}.toml").read_text(encoding="utf-8") == variant_text(p, seed)


def test_different_seeds_differ():
    p = load_problem(ROOT / "problems" / "lambert-abc.toml")
    texts = {variant_text(p, s) for s in range(1, 6)}
    assert len(texts) == 5


@pytest.mark.parametrize("name", PROBLEMS)
def test_variants_of_every_topic_solve_without_undefined(name):
    p = load_problem(ROOT / "problems" / f"{name}.toml")
    for seed in (1, 3):
        text = variant_text(p, seed)
        v = parse_problem(text, f"{name}@{seed}")
        assert v.id == f"{name}@{seed}" and v.topic == p.topic
        sol = solve(v)
        no_undefined(sol)
        assert sol.parts == solve(p).parts
        # the float path gives the same parts and never NaN
        flo = solve(v, exact=False)
        assert set(flo.answers) == set(sol.answers)
        for part, value in flo.answers.items():
            for x in (value if isinstance(value, tuple) else (value,)):
                if isinstance(x, float):
                    assert math.isfinite(x), (name, seed, part)


def test_backface_variant_keeps_its_faces():
    p = load_problem(ROOT / "problems" / "backface-pyramid-p555.toml")
    v = make_variant(p, 17)
    sol = solve(v)
    assert sorted(sol.value("visible") + sol.value("hidden")) == sorted(["AED", "CDE", "ABE", "BCE", "ADCB"])
    assert sol.value("edge_on") == []


def test_variant_ids():
    assert split_variant_id("lambert-abc@17") == ("lambert-abc", 17)
    assert split_variant_id("lambert-abc") is None
    assert split_variant_id("a@b@3") == ("a@b", 3)


# --- grading against a variant ---------------------------------------------------------------

def _decimal(x: float) -> str:
    return f"{x:.10f}"


def test_csv_names_a_variant(tmp_path, lambert_variants):
    a, _ = lambert_variants
    problems = tmp_path / "problems"
    problems.mkdir()
    shutil.copy(ROOT / "problems" / "lambert-abc.toml", problems)
    variant = load_problem(a / "lambert-abc@17.toml")                      # the file the CLI wrote
    want = solve(variant)
    I17 = float(want.value("I"))
    I = (7 + math.sqrt(2)) / 4                                             # the original's answer
    assert abs(I17 - I) > 1e-3, "seed 17 must change I for this test to mean something"
    src = tmp_path / "in.csv"
    buf = io.StringIO()
    csv.writer(buf).writerows([
        ["student", "problem", "part", "answer"],
        ["A", "lambert-abc@17", "I", _decimal(I17)],
        ["B", "lambert-abc@17", "I", "(7+sqrt(2))/4"],
        ["C", "lambert-abc", "I", "(7+sqrt(2))/4"],
        ["D", "lambert-abc@17", "N", "(%s; %s; %s)" % tuple(_decimal(float(c)) for c in want.value("N"))],
        ["E", "lambert-abc@x", "I", "1"],
        ["F", "nope@3", "I", "1"],
    ])
    src.write_text(buf.getvalue(), encoding="utf-8")
    out = tmp_path / "out.csv"
    batch.grade_file(str(src), str(problems), str(out), lang="en", show_progress=False)
    rows = list(csv.DictReader(io.StringIO(out.read_text(encoding="utf-8"))))
    assert [r["verdict"] for r in rows] == ["correct", "incorrect", "correct", "correct", "invalid", "invalid"]
    # the expected column is the regenerated variant's answer, as the grader prints it
    assert rows[0]["expected"] == Grader("en").grade_part(variant, "I", "0").expected
    assert rows[0]["expected"] != rows[2]["expected"]


def test_cli_check_on_a_variant(lambert_variants):
    a, _ = lambert_variants
    I17 = float(solve(load_problem(a / "lambert-abc@17.toml")).value("I"))
    r = run_cli("check", "problems/lambert-abc.toml@17", "I", _decimal(I17), "--lang", "en")
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("correct")
    r = run_cli("check", "problems/lambert-abc.toml@17", "I", "(7+sqrt(2))/4", "--lang", "en")
    assert r.stdout.startswith("incorrect")


def test_cli_variants_bad_problem_is_a_clear_error(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('id = "x"\ntopic = "nope"\n', encoding="utf-8")
    r = run_cli("variants", str(bad), "--count", "2", "--seed", "1", "-o", str(tmp_path / "out"))
    assert r.returncode == 2
    assert "Traceback" not in r.stderr


# --- depth buffer and depth sort (issue 11) --------------------------------------------------
# Values below are worked out in the test from the variant's own numbers (read back from its
# TOML text with exact fractions), never taken from the solver.

import re  # noqa: E402
import tomllib  # noqa: E402
from fractions import Fraction  # noqa: E402

from hypothesis import given, settings, strategies as st  # noqa: E402

from solver.errors import SolverError  # noqa: E402
from solver.grading import variant_toml  # noqa: E402

ZBUFFER = sorted(p.stem for p in (ROOT / "problems").glob("zbuffer-*.toml"))
DEPTHSORT = sorted(p.stem for p in (ROOT / "problems").glob("depthsort-*.toml"))
BACKFACE = sorted(p.stem for p in (ROOT / "problems").glob("backface-*.toml"))
ALL = sorted(p.stem for p in (ROOT / "problems").glob("*.toml"))
SEEDS = range(10)


def _load(name):
    return load_problem(ROOT / "problems" / f"{name}.toml")


def _exact(text: str) -> dict:
    return tomllib.loads(text, parse_float=Fraction)


def _variants(name, seeds=SEEDS):
    """seed → (variant problem, its given data read exactly) for the seeds that have a variant."""
    p, out = _load(name), {}
    for s in seeds:
        try:
            text = variant_text(p, s)
        except SolverError as err:
            assert name in str(err) and "variant" in str(err)          # one clear message
            continue
        out[s] = (parse_problem(text, f"{name}@{s}"), _exact(text)["given"])
    return out


def _plane_z(A, B, C, D, x, y):
    return -(Fraction(A) * x + Fraction(B) * y + Fraction(D)) / Fraction(C)


def test_zbuffer_two_planes_by_hand():
    """z = −(Ax + By + D)/C at each probed pixel, the nearer (smaller z) plane seen, from the
    variant's own coefficients; the increments −A/C and −B/C."""
    for seed, (v, given) in _variants("zbuffer-two-planes-pixel", range(5)).items():
        sol = solve(v)
        planes, pixels = given["planes"], given["pixels"]
        assert [list(p) for p in pixels] != [[1, 1], [4, 2]] or planes != _exact(
            (ROOT / "problems/zbuffer-two-planes-pixel.toml").read_text("utf-8"))["given"]["planes"]
        for x, y in pixels:
            key = f"{x},{y}"
            zs = {S: _plane_z(P["A"], P["B"], P["C"], P["D"], x, y) for S, P in planes.items()}
            for S, z in zs.items():
                assert Fraction(str(sol.value(f"z.{S}.{key}"))) == z, (seed, S, key)
            nearest = min(zs.values())
            assert list(zs.values()).count(nearest) == 1             # no tie: the original has none
            assert sol.value(f"visible.{key}") == min(zs, key=zs.get)
        for S, P in planes.items():
            assert Fraction(str(sol.value(f"dzdx.{S}"))) == -Fraction(P["A"]) / P["C"]
            assert Fraction(str(sol.value(f"dzdy.{S}"))) == -Fraction(P["B"]) / P["C"]
        # the original asks about two pixels that show different planes: so does the variant
        assert len({sol.value(f"visible.{x},{y}") for x, y in pixels}) == 2


def _cross(u, v):
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def test_zbuffer_two_rectangles_by_hand():
    """Square P (axis-aligned, one depth) and the tilted Q: Q's plane through its first three
    vertices by the cross product, coverage of the axis-aligned squares read off their corners."""
    for seed, (v, given) in _variants("zbuffer-two-rectangles", range(4)).items():
        sol = solve(v)
        pts = given["points"]
        P = [pts[n] for n in "ABCD"]
        Q = given["surfaces"]["Q"]
        assert len({p[2] for p in P}) == 1, "P moved as a whole: still one depth"
        zP = P[0][2]
        a, b, c = Q[0], Q[1], Q[2]
        N = _cross([b[i] - a[i] for i in range(3)], [c[i] - a[i] for i in range(3)])
        D = -sum(N[i] * a[i] for i in range(3))
        assert sum(N[i] * Q[3][i] for i in range(3)) + D == 0, "Q stays planar"

        def inside(square, x, y):
            xs, ys = [p[0] for p in square], [p[1] for p in square]
            return min(xs) <= x <= max(xs) and min(ys) <= y <= max(ys)
        for x, y in given["pixels"]:
            key = f"{x},{y}"
            seen = {}
            if inside(P, x, y):
                assert Fraction(str(sol.value(f"z.P.{key}"))) == zP
                seen["P"] = Fraction(zP)
            else:
                assert isinstance(sol.value(f"z.P.{key}"), Undefined)
            if inside(Q, x, y):
                zQ = _plane_z(N[0], N[1], N[2], D, x, y)
                assert Fraction(str(sol.value(f"z.Q.{key}"))) == zQ
                seen["Q"] = zQ
            else:
                assert isinstance(sol.value(f"z.Q.{key}"), Undefined)
            want = min(seen, key=lambda S: (seen[S], S != "P")) if seen else "background"
            assert sol.value(f"visible.{key}") == want, (seed, key)


def _avg_z(poly):
    return sum(Fraction(v[2]) for v in poly) / len(poly)


def test_depthsort_slides_scene_by_hand():
    """Keys are the average z of each polygon's own vertices; far to near is decreasing key; T and
    S keep disjoint x-extents (x never moves), so the one recorded test is the x-extent test."""
    for seed, (v, given) in _variants("depthsort-slides-scene", range(5)).items():
        sol = solve(v)
        polys = given["polygons"]
        keys = {S: _avg_z(poly) for S, poly in polys.items()}
        for S, k in keys.items():
            assert Fraction(str(sol.value(f"key.{S}"))) == k
        by_key = sorted(polys, key=lambda S: -keys[S])            # stable: equal keys keep the list order
        assert sol.value("sorted") == by_key
        T, S = polys["T"], polys["S"]
        assert max(p[0] for p in T) < min(p[0] for p in S)
        assert sol.value("tests") == ["T,S: x-extents disjoint"]
        assert sol.value("draw_order") == by_key


def _plane_side(poly, point):
    """s(v) = A x + B y + C z + D for the plane of poly, signs chosen so that C ≥ 0 (s > 0: behind)."""
    a, b, c = poly[0], poly[1], poly[2]
    N = _cross([b[i] - a[i] for i in range(3)], [c[i] - a[i] for i in range(3)])
    if N[2] < 0:
        N = tuple(-n for n in N)
    D = -sum(N[i] * a[i] for i in range(3))
    return sum(N[i] * point[i] for i in range(3)) + D


def test_depthsort_plane_test_by_hand():
    """The pair is settled by test 4 as in the original: the depth extents overlap, and every
    vertex of Q is in front of (or on) P's plane, from the variant's own vertices."""
    for seed, (v, given) in _variants("depthsort-newell-plane-test", range(5)).items():
        sol = solve(v)
        P, Q = given["polygons"]["P"], given["polygons"]["Q"]
        zP, zQ = [p[2] for p in P], [q[2] for q in Q]
        assert min(zP) < max(zQ) and min(zQ) < max(zP), "depth extents still overlap"
        assert not (max(p[2] for p in P) <= min(zQ))
        assert all(_plane_side(P, q) <= 0 for q in Q)
        assert any(_plane_side(Q, p) > 0 for p in P) and any(_plane_side(Q, p) < 0 for p in P), \
            "P straddles Q's plane: test 3 cannot settle the pair"
        assert sol.value("tests") == ["P,Q: Q in front of plane of P"]
        assert sol.value("draw_order") == ["P", "Q"]


def _coverage(sol):
    gv = sol.problem.given
    return [sum(1 for S in gv["surfaces"]
                if not (isinstance(sol.value(f"z.{S}.{key}"), Undefined)
                        and sol.value(f"z.{S}.{key}").code == "zb.outside_surface")) for key in gv["pixels"]]


def _edge_on(sol):
    return {S for S in sol.problem.given["surfaces"]
            if not isinstance(sol.value(f"plane.{S}"), Undefined) and sol.value(f"plane.{S}")[2] == 0}


@pytest.mark.parametrize("name", ZBUFFER)
def test_zbuffer_variants_keep_the_exercise(name):
    original = solve(_load(name))
    ogiven = _exact((ROOT / "problems" / f"{name}.toml").read_text("utf-8"))["given"]
    made = _variants(name)
    assert len(made) == len(SEEDS), f"{name}: variants for seeds {sorted(made)} only"
    codes = {c for c, _ in original.warnings}
    for seed, (v, given) in made.items():
        sol = solve(v)
        assert given != ogiven
        assert _coverage(sol) == _coverage(original), (name, seed)
        assert _edge_on(sol) == _edge_on(original)                         # C = 0 only where it was
        assert {c for c, _ in sol.warnings} == codes                       # a tie only if the original has one
        undefined = [p for p, x in sol.answers.items() if isinstance(x, Undefined)]
        assert len(undefined) == sum(isinstance(x, Undefined) for x in original.answers.values())
        _pixels_stay(ogiven, given)
        _polygons_stay_planar(ogiven, given)


def _pixels_stay(ogiven, given):
    old, new = ogiven.get("pixels", []), given.get("pixels", [])
    assert len(new) == len(old) and len({tuple(p) for p in new}) == len(new)
    r = ogiven.get("raster")
    for (x0, y0), (x1, y1) in zip(old, new):
        if r and r["x"][0] <= x0 <= r["x"][1] and r["y"][0] <= y0 <= r["y"][1]:
            assert r["x"][0] <= x1 <= r["x"][1] and r["y"][0] <= y1 <= r["y"][1]
        assert (x1 - x0, y1 - y0) == (new[0][0] - old[0][0], new[0][1] - old[0][1])   # one shift


def _polygons_stay_planar(ogiven, given):
    """x and y never move; a polygon of 4+ vertices moves by one depth offset."""
    def vertices(g, S):
        spec = g["surfaces"][S]
        return spec if isinstance(spec, list) else [g["points"][n] for n in spec]
    for S in ogiven.get("surfaces", {}):
        old, new = vertices(ogiven, S), vertices(given, S)
        assert [v[:2] for v in old] == [v[:2] for v in new]
        if len(old) >= 4:
            assert len({b[2] - a[2] for a, b in zip(old, new)}) == 1, S


@pytest.mark.parametrize("name", DEPTHSORT)
def test_depthsort_variants_keep_newells_decisions(name):
    original = solve(_load(name))
    ogiven = _exact((ROOT / "problems" / f"{name}.toml").read_text("utf-8"))["given"]
    made = _variants(name)
    assert len(made) == len(SEEDS), f"{name}: variants for seeds {sorted(made)} only"
    for seed, (v, given) in made.items():
        sol = solve(v)
        assert given != ogiven
        assert sol.value("tests") == original.value("tests"), (name, seed)
        assert len(sol.value("splits")) == len(original.value("splits"))
        assert len(sol.value("draw_order")) == len(original.value("draw_order"))
        assert {c for c, _ in sol.warnings} == {c for c, _ in original.warnings}
        for S, poly in ogiven["polygons"].items():            # each polygon moved as a whole along z
            new = given["polygons"][S]
            assert [p[:2] for p in new] == [p[:2] for p in poly]
            assert len({b[2] - a[2] for a, b in zip(poly, new)}) == 1


@pytest.mark.parametrize("name", BACKFACE)
def test_backface_variants_keep_the_number_of_visible_faces(name):
    original = solve(_load(name))
    for seed, (v, _) in _variants(name, range(5)).items():
        sol = solve(v)
        assert len(sol.value("visible")) == len(original.value("visible")), (name, seed)
        assert len(sol.value("edge_on")) == len(original.value("edge_on"))


def test_problems_whose_numbers_cannot_move_say_so():
    for name in ("vectors-irrational-2d", "backface-pyramid-tiny-coordinates"):
        with pytest.raises(SolverError, match="no number of it can move"):
            variant_text(_load(name), 1)


@pytest.mark.parametrize("name", ["zbuffer-two-planes-pixel", "depthsort-cycle"])
def test_depth_variants_are_deterministic_across_processes(name, tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    for folder, hashseed in ((a, "1"), (b, "4242")):
        r = run_cli("variants", f"problems/{name}.toml", "--count", "5", "--seed", "17", "-o", str(folder),
                    env={"PYTHONHASHSEED": hashseed})
        assert r.returncode == 0, r.stderr
    assert sorted(files_of(a)) == [f"{name}@{s}.toml" for s in range(17, 22)]
    assert files_of(a) == files_of(b)
    assert (a / f"{name}@17.toml").read_text("utf-8") == variant_text(_load(name), 17)


# --- titles quote the variant's own numbers ---------------------------------------------------

_TITLE_NUMBER = {"en": re.compile(r"\d+(?:\.\d+)?"), "vi": re.compile(r"\d+(?:,\d+)?")}


def _title_numbers(title: str, lang: str) -> list[Fraction]:
    """Every number written in a title, except digits ending a name (T1, v1)."""
    out = []
    for m in _TITLE_NUMBER[lang].finditer(title):
        if m.start() and title[m.start() - 1].isalpha():
            continue
        out.append(Fraction(m[0].replace(",", ".")))
    return out


def _given_numbers(data) -> set:
    if isinstance(data, dict):
        return set().union(*(_given_numbers(v) for v in data.values())) if data else set()
    if isinstance(data, list):
        return set().union(*(_given_numbers(v) for v in data)) if data else set()
    if isinstance(data, (int, Fraction)) and not isinstance(data, bool):
        return {abs(Fraction(data))}
    return set()


@pytest.mark.parametrize("name", ALL)
def test_variant_titles_quote_only_the_variants_numbers(name):
    p = _load(name)
    for seed in (1, 2, 3):
        try:
            text = variant_text(p, seed)
        except SolverError:
            continue
        data = _exact(text)
        numbers = _given_numbers(data["given"])
        for lang in ("vi", "en"):
            title = data["title"][lang]
            assert title, (name, lang)
            for x in _title_numbers(title, lang):
                assert x in numbers, (name, seed, lang, title, x)
            if any(x not in numbers for x in _title_numbers(p.title[lang], lang)):
                assert title != p.title[lang]
        if "vi" in data["title"]:
            assert not re.search(r"\d\.\d", data["title"]["vi"]), "decimal comma in Vietnamese"


def test_the_issues_two_titles():
    v = _exact(variant_text(_load("backface-pyramid-p555"), 3))
    x, y, z = v["given"]["eye"]
    assert (x, y, z) != (5, 5, 5)
    assert v["title"] == {"en": f"Faces visible from P({x}, {y}, {z})", "vi": f"Các mặt nhìn thấy từ P({x}; {y}; {z})"}
    v = _exact(variant_text(_load("gouraud-rectangle"), 3))
    px, py = v["given"]["point"]
    assert (px, py) != (Fraction(1, 2), Fraction(1, 2))
    en = f"P({float(px):g}, {float(py):g})"
    vi = en.replace(".", ",").replace(", ", "; ")
    assert v["title"]["en"] == f"Gouraud shading of rectangle ABCD at {en}"
    assert v["title"]["vi"] == f"Tô bóng Gouraud cho hình chữ nhật ABCD tại {vi}"


# --- compact TOML -----------------------------------------------------------------------------

@pytest.mark.parametrize("name", ALL)
def test_bundled_problems_round_trip_through_the_compact_writer(name):
    data = tomllib.loads((ROOT / "problems" / f"{name}.toml").read_text("utf-8"))
    assert tomllib.loads(variant_toml.dumps(data)) == data


@pytest.mark.parametrize("name", ALL)
def test_variant_files_are_compact(name):
    p = _load(name)
    try:
        text = variant_text(p, 2)
    except SolverError:
        return
    data = tomllib.loads(text)
    body = text[:text.rindex("# sha256: ")]                     # the digest line ends the file (grade's check)
    assert re.fullmatch(r"# sha256: [0-9a-f]{64}\n", text[len(body):])
    assert variant_toml.dumps(data) == body                     # what was read is what is written
    lines = text.splitlines()
    assert not any(re.fullmatch(r"\s*[-+]?[\d.e]+,?\s*|\s*\[?\s*|\s*\]\s*,?", line) for line in lines if line), text
    assert [line for line in lines if line.startswith("[")] == \
        [f"[{k}]" for k, v in data.items() if isinstance(v, dict) and k != "title"]
    assert lines[:2] == [f'id = "{name}@2"', f'topic = "{p.topic}"']


_SCALARS = st.one_of(st.integers(-2 ** 63, 2 ** 63 - 1), st.booleans(), st.text(),
                     st.floats(allow_nan=False), st.sampled_from(['"""', "\\", 'a"b', "x\ny", "\t'", "\x7f"]))
_VALUES = st.recursive(_SCALARS, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                                          st.dictionaries(st.text(), inner, max_size=4)),
                       max_leaves=20)


@settings(max_examples=200, deadline=None)
@given(st.dictionaries(st.text(), st.one_of(_VALUES, st.dictionaries(st.text(), _VALUES, max_size=5)), max_size=6))
def test_hostile_strings_survive_the_round_trip(data):
    assert tomllib.loads(variant_toml.dumps(data)) == data


# --- hostile and random input ------------------------------------------------------------------

def _scene(n: int) -> str:
    """n squares at their own depths, overlapping in places (an untrusted, large depth sort)."""
    import random
    rng = random.Random(2)
    polys = []
    for i in range(n):
        x, y, z = rng.randint(0, 30), rng.randint(0, 30), rng.randint(5, 95)
        polys.append(f"P{i} = [[{x}, {y}, {z}], [{x + 6}, {y}, {z}], [{x + 6}, {y + 6}, {z}], [{x}, {y + 6}, {z}]]")
    return ('id = "scene"\ntopic = "depthsort"\ntitle = { vi = "x", en = "x" }\n[given]\npolygons = { '
            + ", ".join(polys) + " }\n")


def test_a_large_depth_sort_gets_its_answer_in_bounded_time():
    import time
    from sympy.core.cache import clear_cache
    p = parse_problem(_scene(32), "scene")
    best = math.inf
    for _ in range(3):
        clear_cache()
        t = time.process_time()
        try:
            variant_text(p, 1)
        except SolverError as err:
            assert "scene" in str(err)
        best = min(best, time.process_time() - t)
        if best < 20:
            break
    assert best < 20, best


_COEF = st.integers(-6, 6)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(_COEF, _COEF, _COEF, _COEF), min_size=1, max_size=3),
       st.lists(st.tuples(st.integers(0, 5), st.integers(0, 5)), min_size=1, max_size=3, unique=True),
       st.integers(0, 10 ** 6))
def test_random_plane_problems_get_a_variant_or_a_clear_refusal(planes, pixels, seed):
    body = ", ".join(f"S{i} = {{ A = {a}, B = {b}, C = {c}, D = {d} }}" for i, (a, b, c, d) in enumerate(planes))
    text = (f'id = "rnd"\ntopic = "zbuffer"\ntitle = {{ vi = "x", en = "x" }}\n[given]\nplanes = {{ {body} }}\n'
            f"pixels = {[list(p) for p in pixels]}\nraster = {{ x = [0, 5], y = [0, 5] }}\n")
    try:
        p = parse_problem(text, "rnd")
    except SolverError:
        return                                               # A = B = C = 0: not a problem at all
    try:
        out = variant_text(p, seed)
    except SolverError as err:
        assert "rnd" in str(err)
        return
    v = parse_problem(out, f"rnd@{seed}")
    new = _exact(out)["given"]
    for (a, b, c, d), S in zip(planes, new["planes"]):
        P = new["planes"][S]
        for old, key in ((a, "A"), (b, "B"), (c, "C"), (d, "D")):
            assert (old > 0) == (P[key] > 0) and (old == 0) == (P[key] == 0)   # sign kept, zero kept
    assert _coverage(solve(v)) == _coverage(solve(p))
    assert {c for c, _ in solve(v).warnings} == {c for c, _ in solve(p).warnings}


def test_points_shared_by_a_square_and_a_triangle_move_with_the_square():
    """A, B belong to the square P and to the triangle T: they move with P's one offset (P stays
    planar), and E, a vertex of T alone, moves freely."""
    text = ('id = "shared"\ntopic = "zbuffer"\ntitle = { vi = "x", en = "x" }\n[given]\n'
            'points = { A = [0, 0, 5], B = [4, 0, 5], C = [4, 4, 5], D = [0, 4, 5], E = [2, 2, 1] }\n'
            'surfaces = { P = ["A", "B", "C", "D"], T = "ABE" }\npixels = [[1, 1], [3, 3]]\n'
            'raster = { x = [0, 4], y = [0, 4] }\n')
    p = parse_problem(text, "shared")
    moved_e = set()
    for seed in range(8):
        pts = _exact(variant_text(p, seed))["given"]["points"]
        assert len({pts[n][2] for n in "ABCD"}) == 1, (seed, pts)
        assert all(pts[n][:2] == v for n, v in zip("ABCDE", ([0, 0], [4, 0], [4, 4], [0, 4], [2, 2])))
        moved_e.add(pts["E"][2] - pts["A"][2])
    assert len(moved_e) > 1, "E moves on its own"


def test_unit_normals_stay_unit_in_a_variant():
    """phong-quad gives unit normals with rational components, (0; 0; 1) and (0,6; 0; 0,8) =
    (3/5; 0; 4/5), so that every step stays short: its variants keep them (moved, (0,4; 0; 0,8) had
    length √0,8 and n̂_M became a radical no student could write), and still move other numbers.
    A normal that is not a unit vector (phong-segment-ratios' (3; 0; 4)) moves as before."""
    quad = load_problem(ROOT / "problems" / "phong-quad.toml")
    for seed in range(5):
        v = make_variant(quad, seed)
        for n in v.raw["given"]["normals"].values():
            assert sum(float(c) ** 2 for c in n) == pytest.approx(1.0, abs=1e-12)
        assert v.raw["given"] != quad.raw["given"]
    ratios = load_problem(ROOT / "problems" / "phong-segment-ratios.toml")
    moved = {str(make_variant(ratios, seed).raw["given"]["normals"]["B"]) for seed in range(5)}
    assert len(moved) > 1
