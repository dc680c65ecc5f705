"""Problem files: one test per malformed-file error, exact number reading, and the CLI.

Each error must name the file and the field (err.file, err.field) and say why.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp

from solver import ProblemError, load_problem, parse_problem, solve

ROOT = Path(__file__).resolve().parents[1]
R = sp.Rational
FILE = "bad.toml"

HEAD = 'id = "t"\ntopic = "{topic}"\ntitle = {{ vi = "v", en = "v" }}\n'
VECTORS = HEAD.format(topic="vectors") + "[given]\na = [1, 2, 3]\nb = [4, 5, 6]\n"
PYRAMID_GIVEN = ('points = { A = [1, 0, 0], B = [0, 0, -1], C = [-1, 0, 0], D = [0, 0, 1], E = [0, 1, 0] }\n'
                 'faces = ["AED", "CDE", "ABE", "BCE", "ADCB"]\n'
                 'eye = [5, 5, 5]\n')
BACKFACE = HEAD.format(topic="backface") + "[given]\n" + PYRAMID_GIVEN


def backface(given: str = PYRAMID_GIVEN, extra: str = "") -> str:
    return extra + HEAD.format(topic="backface") + "[given]\n" + given


def vectors(given: str = "a = [1, 2, 3]\nb = [4, 5, 6]\n", top: str = "", tail: str = "") -> str:
    return top + HEAD.format(topic="vectors") + "[given]\n" + given + tail


def test_good_files_load():
    assert parse_problem(VECTORS, FILE).topic == "vectors"
    assert parse_problem(BACKFACE, FILE).topic == "backface"


# (case id, file text, expected field, words the reason must contain)
BAD = [
    # --- bad TOML
    ("bad-toml", 'id = "t"\ntopic = \n', "", "toml"),
    ("bad-toml-duplicate-key", 'id = "u"\n' + VECTORS, "", "toml"),
    ("bad-toml-unclosed-string", 'id = "t\n', "", "toml"),
    # --- unknown topic
    ("unknown-topic", VECTORS.replace('"vectors"', '"raytracing"'), "topic", "raytracing"),
    # --- missing fields
    ("missing-id", VECTORS.replace('id = "t"\n', ""), "id", "missing"),
    ("missing-topic", VECTORS.replace('topic = "vectors"\n', ""), "topic", "missing"),
    ("missing-title", VECTORS.replace('title = { vi = "v", en = "v" }\n', ""), "title", "missing"),
    ("missing-title-en", VECTORS.replace('en = "v"', 'fr = "v"'), "title.en", "missing"),
    ("missing-given", HEAD.format(topic="vectors"), "given", "missing"),
    ("missing-given-b", vectors("a = [1, 2, 3]\n"), "given.b", "missing"),
    ("missing-given-a", vectors("b = [1, 2, 3]\n"), "given.a", "missing"),
    ("missing-given-points", backface('faces = ["AED"]\neye = [5, 5, 5]\n'), "given.points", "missing"),
    ("missing-given-faces", backface(PYRAMID_GIVEN.replace('faces = ["AED", "CDE", "ABE", "BCE", "ADCB"]\n', "")),
     "given.faces", "missing"),
    ("missing-eye-and-direction", backface(PYRAMID_GIVEN.replace("eye = [5, 5, 5]\n", "")), "given.eye", "eye"),
    # --- mistyped fields
    ("id-is-number", VECTORS.replace('id = "t"', "id = 5"), "id", "text"),
    ("topic-is-list", VECTORS.replace('topic = "vectors"', 'topic = ["vectors"]'), "topic", "text"),
    ("title-is-string", VECTORS.replace('title = { vi = "v", en = "v" }', 'title = "v"'), "title", "table"),
    ("title-vi-is-number", VECTORS.replace('vi = "v"', "vi = 3"), "title.vi", "text"),
    ("given-is-number", HEAD.format(topic="vectors") + "given = 3\n", "given", "table"),
    ("vector-is-string", vectors('a = "1, 2, 3"\nb = [4, 5, 6]\n'), "given.a", "list"),
    ("number-is-boolean", vectors("a = [true, 0, 0]\nb = [4, 5, 6]\n"), "given.a[0]", "boolean"),
    ("number-is-table", vectors("a = [{ x = 1 }, 0, 0]\nb = [4, 5, 6]\n"), "given.a[0]", "number"),
    ("number-is-list", vectors("a = [[1], 0, 0]\nb = [4, 5, 6]\n"), "given.a[0]", "number"),
    ("vector-too-long", vectors("a = [1, 2, 3, 4]\nb = [4, 5, 6]\n"), "given.a", "4"),
    ("vector-too-short", vectors("a = [1]\nb = [4, 5, 6]\n"), "given.a", "1"),
    ("vector-dims-mismatch", vectors("a = [1, 2]\nb = [4, 5, 6]\n"), "given.b", "match"),
    ("eye-two-numbers", backface(PYRAMID_GIVEN.replace("eye = [5, 5, 5]", "eye = [5, 5]")), "given.eye", "3"),
    ("eye-is-boolean", backface(PYRAMID_GIVEN.replace("eye = [5, 5, 5]", "eye = [5, false, 5]")),
     "given.eye[1]", "boolean"),
    ("point-is-string", backface(PYRAMID_GIVEN.replace("A = [1, 0, 0]", 'A = "1, 0, 0"')), "given.points.A", "list"),
    ("point-coordinate-boolean", backface(PYRAMID_GIVEN.replace("A = [1, 0, 0]", "A = [1, true, 0]")),
     "given.points.A[1]", "boolean"),
    ("points-is-list", backface('points = [[1, 0, 0]]\nfaces = ["AED"]\neye = [5, 5, 5]\n'), "given.points", "table"),
    ("points-empty", backface('points = {}\nfaces = ["AED"]\neye = [5, 5, 5]\n'), "given.points", "table"),
    ("faces-is-number", backface(PYRAMID_GIVEN.replace('faces = ["AED", "CDE", "ABE", "BCE", "ADCB"]', "faces = 5")),
     "given.faces", "list"),
    ("face-is-number", backface(PYRAMID_GIVEN.replace('"CDE"', "7")), "given.faces[1]", "names"),
    ("ask-is-string", vectors(top='ask = "len_a"\n'), "ask", "list"),
    ("ask-has-number", vectors(top="ask = [1]\n"), "ask", "list"),
    ("conventions-is-number", backface(extra="conventions = 3\n"), "conventions", "table"),
    # --- faces
    ("unknown-point-in-face", backface(PYRAMID_GIVEN.replace('"AED"', '"AEX"')), "given.faces[0]", "X"),
    ("unknown-point-in-list-face", backface(PYRAMID_GIVEN.replace('"AED"', '["A", "E", "Q"]')), "given.faces[0]", "Q"),
    ("unknown-point-in-table-face",
     backface(PYRAMID_GIVEN.replace('faces = ["AED", "CDE", "ABE", "BCE", "ADCB"]',
                                    'faces = { top = ["A", "E", "Q"] }')), "given.faces.top", "Q"),
    ("face-two-points", backface(PYRAMID_GIVEN.replace('"AED"', '"AE"')), "given.faces[0]", "3"),
    ("face-one-point-list", backface(PYRAMID_GIVEN.replace('"CDE"', '["C"]')), "given.faces[1]", "3"),
    ("face-listed-twice", backface(PYRAMID_GIVEN.replace('"CDE"', '"AED"')), "given.faces[1]", "twice"),
    ("faces-empty", backface(PYRAMID_GIVEN.replace('["AED", "CDE", "ABE", "BCE", "ADCB"]', "[]")),
     "given.faces", "face"),
    ("eye-and-direction", backface(PYRAMID_GIVEN + "view_direction = [0, 0, -1]\n"), "given.eye", "exactly one"),
    ("zero-view-direction", backface(PYRAMID_GIVEN.replace("eye = [5, 5, 5]", "view_direction = [0, 0, 0]")),
     "given.view_direction", "zero"),
    # --- unparseable number strings
    ("number-string-trailing-op", vectors('a = ["1+", 0, 0]\nb = [4, 5, 6]\n'), "given.a[0]", "1+"),
    ("number-string-name", vectors('a = [1, "abc", 0]\nb = [4, 5, 6]\n'), "given.a[1]", "abc"),
    ("number-string-div-zero", vectors('a = [1, 2, 3]\nb = [4, 5, "1/0"]\n'), "given.b[2]", "zero"),
    ("number-string-injection", vectors('a = ["__import__(\'os\')", 0, 0]\nb = [4, 5, 6]\n'), "given.a[0]", "read"),
    ("number-string-empty", vectors('a = ["", 0, 0]\nb = [4, 5, 6]\n'), "given.a[0]", "empty"),
    ("point-string-bad", backface(PYRAMID_GIVEN.replace("E = [0, 1, 0]", 'E = [0, "1..", 0]')),
     "given.points.E[1]", "read"),
    ("toml-inf", vectors("a = [inf, 0, 0]\nb = [4, 5, 6]\n"), "", "finite"),
    ("toml-nan", vectors("a = [nan, 0, 0]\nb = [4, 5, 6]\n"), "", "finite"),
    # --- conventions
    ("unknown-convention", backface(PYRAMID_GIVEN + "[conventions]\nfoo = 1\n"), "conventions.foo", "unknown"),
    ("convention-of-other-topic", backface(PYRAMID_GIVEN + "[conventions]\nclamp = true\n"),
     "conventions.clamp", "unknown"),
    ("convention-for-vectors", vectors(tail="[conventions]\norientation = \"outward\"\n"),
     "conventions.orientation", "unknown"),
    ("bad-convention-value", backface(PYRAMID_GIVEN + '[conventions]\nedge_on = "maybe"\n'),
     "conventions.edge_on", "hidden"),
    ("bad-convention-type", backface(PYRAMID_GIVEN + "[conventions]\norientation = true\n"),
     "conventions.orientation", "outward"),
    ("bad-view-vector", backface(PYRAMID_GIVEN + '[conventions]\nview_vector = "sideways"\n'),
     "conventions.view_vector", "from_eye"),
    # --- ask
    ("unknown-ask-part", vectors(top='ask = ["nope"]\n'), "ask", "nope"),
    ("ask-cross-in-2d", vectors("a = [1, 2]\nb = [3, 4]\n", top='ask = ["cross"]\n'), "ask", "cross"),
    ("ask-unknown-face", backface(extra='ask = ["faces.XYZ.N"]\n'), "ask", "XYZ"),
    ("ask-flipped-without-outward", backface(extra='ask = ["flipped"]\n'), "ask", "flipped"),
]


@pytest.mark.parametrize("text, field, words", [c[1:] for c in BAD], ids=[c[0] for c in BAD])
def test_malformed_file(text, field, words):
    with pytest.raises(ProblemError) as info:
        parse_problem(text, FILE)
    err = info.value
    assert err.file == FILE
    assert err.field == field, f"field {err.field!r}, reason {err.reason!r}"
    assert len(err.reason) >= 5
    assert words.lower() in err.reason.lower(), err.reason
    assert FILE in str(err) and (field in str(err))


def test_error_from_disk_names_the_path(tmp_path):
    f = tmp_path / "broken.toml"
    f.write_text(VECTORS.replace('"vectors"', '"raytracing"'), encoding="utf-8")
    with pytest.raises(ProblemError) as info:
        load_problem(f)
    assert info.value.file == str(f) and info.value.field == "topic"


def test_missing_file(tmp_path):
    with pytest.raises(ProblemError) as info:
        load_problem(tmp_path / "nope.toml")
    assert info.value.file == str(tmp_path / "nope.toml")
    assert "read" in info.value.reason


def test_not_utf8(tmp_path):
    f = tmp_path / "latin1.toml"
    f.write_bytes(VECTORS.replace('"v"', '"\xe9"').encode("latin-1"))
    with pytest.raises(ProblemError) as info:
        load_problem(f)
    assert info.value.file == str(f) and "UTF-8" in info.value.reason


def test_utf8_bom_is_accepted(tmp_path):
    f = tmp_path / "bom.toml"
    f.write_bytes(b"\xef\xbb\xbf" + VECTORS.encode("utf-8"))
    assert load_problem(f).id == "t"


# --------------------------------------------------------------------------- exact numbers
def test_toml_floats_are_exact():
    p = parse_problem(vectors("a = [0.25, 1e-10, \"1e-10\"]\nb = [0.1, -2.5e3, 1_000.5]\n"), FILE)
    # 0.25 = 1/4; 1e-10 (TOML float) and "1e-10" (string) are both 10^-10 exactly
    assert p.given["a"] == (R(1, 4), R(1, 10**10), R(1, 10**10))
    assert all(isinstance(c, sp.Rational) for c in p.given["a"])
    # 0.1 = 1/10 (not the binary float 3602879701896397/2^55); -2.5e3 = -2500; 1_000.5 = 2001/2
    assert p.given["b"] == (R(1, 10), sp.Integer(-2500), R(2001, 2))


def test_string_numbers_are_exact():
    p = parse_problem(vectors('a = ["sqrt(2)", "7/3", "2,5"]\nb = ["1e-20", "2^-1", "sind(30)"]\n'), FILE)
    assert p.given["a"] == (sp.sqrt(2), R(7, 3), R(5, 2))            # 2,5 is 5/2 (decimal comma)
    assert p.given["b"] == (R(1, 10**20), R(1, 2), R(1, 2))


def test_big_integers_are_exact():
    p = parse_problem(vectors("a = [1152921504606846977, 0, 0]\nb = [1, 2, 3]\n"), FILE)
    assert p.given["a"][0] == sp.Integer(2**60 + 1)                   # not rounded to 2^60


def test_problem_is_frozen():
    p = parse_problem(VECTORS, FILE)
    with pytest.raises(Exception):
        p.id = "other"


def test_ask_selects_parts():
    p = parse_problem(backface(extra='ask = ["faces.AED", "visible"]\n'), FILE)
    assert p.wanted_parts() == ["faces.AED.N", "faces.AED.V", "faces.AED.VdotN", "faces.AED.status", "visible"]
    p = parse_problem(backface(extra='ask = ["faces.*.status"]\n'), FILE)
    assert p.wanted_parts() == [f"faces.{F}.status" for F in ("AED", "CDE", "ABE", "BCE", "ADCB")]


# --------------------------------------------------------------------------- CLI
def run_cli(*args, cwd=ROOT):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, "-m", "solver", *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=300)


def test_cli_bad_file_exits_2_without_traceback(tmp_path):
    bad = tmp_path / "badfile.toml"
    bad.write_text(backface(PYRAMID_GIVEN.replace('"AED"', '"AEX"')), encoding="utf-8")
    r = run_cli("solve", str(bad))
    assert r.returncode == 2
    assert "Traceback" not in r.stderr + r.stdout
    assert "badfile.toml" in r.stderr and "given.faces[0]" in r.stderr and "'X'" in r.stderr


def test_cli_bad_toml_exits_2(tmp_path):
    bad = tmp_path / "badfile.toml"
    bad.write_text("id = \n", encoding="utf-8")
    for fmt in ("text", "json"):
        r = run_cli("solve", str(bad), "--format", fmt)
        assert r.returncode == 2 and "Traceback" not in r.stderr and "badfile.toml" in r.stderr


def test_cli_bad_expression_shows_pointer(tmp_path):
    bad = tmp_path / "badexpr.toml"
    bad.write_text(vectors('a = ["2+*3", 0, 0]\nb = [1, 2, 3]\n'), encoding="utf-8")
    r = run_cli("solve", str(bad))
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert "given.a[0]" in r.stderr


def test_cli_missing_file_exits_2(tmp_path):
    r = run_cli("solve", str(tmp_path / "nothing.toml"))
    assert r.returncode == 2 and "Traceback" not in r.stderr


def test_cli_good_and_bad_in_one_directory(tmp_path):
    (tmp_path / "a-good.toml").write_text(VECTORS.replace('"t"', '"good-one"'), encoding="utf-8")
    (tmp_path / "b-bad.toml").write_text(VECTORS.replace('"vectors"', '"raytracing"'), encoding="utf-8")
    r = run_cli("solve", str(tmp_path), "--lang", "en")
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert "b-bad.toml" in r.stderr and "good-one" in r.stdout


def _no_nan(name):
    raise AssertionError(f"non-JSON constant {name} in the output")


def _check_leaf(leaf, where):
    assert isinstance(leaf, dict) and "value" in leaf, where
    if leaf["value"] is None:
        assert leaf.get("status") == "undefined", where
        assert isinstance(leaf.get("reason"), str) and leaf["reason"], where
    else:
        assert isinstance(leaf.get("exact"), str) and isinstance(leaf.get("latex"), str), where
        _check_value(leaf["value"], where)


def _check_value(v, where):
    """A number, a string, or a (nested) list of them; null only inside tables (e.g. an empty pixel)."""
    if isinstance(v, list):
        for x in v:
            if x is not None:
                _check_value(x, where)
    else:
        assert isinstance(v, (int, float, str)) and not isinstance(v, bool), (where, v)


def _leaves(node, path=()):
    if isinstance(node, dict) and "value" in node:
        yield path, node
        return
    assert isinstance(node, dict) and node, path
    for k, v in node.items():
        yield from _leaves(v, path + (k,))


def _part_path(part: str) -> tuple:
    if part.startswith("faces."):
        F, what = part[len("faces."):].rsplit(".", 1)
        return ("faces", F, what)
    return tuple(part.split("."))


def test_cli_json_output_contract():
    r = run_cli("solve", "problems/", "--format", "json")
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr
    docs = json.loads(r.stdout, parse_constant=_no_nan)
    assert isinstance(docs, list) and len(docs) == len(list((ROOT / "problems").glob("*.toml")))
    ids = set()
    for doc in docs:
        for key in ("id", "topic", "conventions", "answers", "steps", "warnings"):
            assert key in doc, (doc.get("id"), key)
        assert doc["id"] not in ids
        ids.add(doc["id"])
        assert isinstance(doc["conventions"], dict)
        assert isinstance(doc["steps"], list) and all("name" in s and "rule" in s for s in doc["steps"])
        assert all(isinstance(w, dict) and "code" in w and "message" in w for w in doc["warnings"])
        leaves = list(_leaves(doc["answers"]))
        assert leaves, doc["id"]
        for path, leaf in leaves:
            _check_leaf(leaf, (doc["id"], path))
        if doc["topic"] in ("vectors", "backface"):
            # the nesting follows the part paths of the solution
            files = [f for f in (ROOT / "problems").glob("*.toml") if load_problem(f).id == doc["id"]]
            solution = solve(load_problem(files[0]))
            assert {p for p, _ in leaves} == {_part_path(p) for p in solution.answers}
    seed = next(d for d in docs if d["id"] == "backface-pyramid-p555")
    # by hand (course/NOTES.md): V.N = 14, 4, 4, -6, -10
    assert [seed["answers"]["faces"][F]["VdotN"]["value"] for F in ("AED", "CDE", "ABE", "BCE", "ADCB")] == \
        [14, 4, 4, -6, -10]
    assert seed["answers"]["visible"]["value"] == ["AED", "CDE", "ABE"]
    zero = next(d for d in docs if d["id"] == "vectors-zero-vector")
    assert zero["answers"]["cos"]["value"] is None and "zero vector" in zero["answers"]["cos"]["reason"]
    assert zero["answers"]["angle_deg"]["value"] is None


def test_cli_json_single_file_is_an_object():
    r = run_cli("solve", "problems/backface-pyramid-p555.toml", "--format", "json")
    assert r.returncode == 0
    doc = json.loads(r.stdout, parse_constant=_no_nan)
    assert isinstance(doc, dict) and doc["id"] == "backface-pyramid-p555"
    assert doc["answers"]["faces"]["ADCB"]["N"]["value"] == [0, -2, 0]     # AD × AC by hand


def test_cli_json_degenerate_leaf():
    r = run_cli("solve", str(ROOT / "problems/backface-degenerate-face.toml"), "--format", "json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout, parse_constant=_no_nan)
    leaf = doc["answers"]["faces"]["AMC"]["N"]
    assert leaf["value"] is None and leaf["status"] == "undefined" and "collinear" in leaf["reason"]
    assert doc["answers"]["faces"]["AMC"]["status"]["value"] == "degenerate"
    assert doc["answers"]["degenerate"]["value"] == ["AMC"]


@pytest.mark.parametrize("lang", ["vi", "en"])
def test_cli_text_over_problems(lang):
    r = run_cli("solve", "problems/", "--lang", lang)
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr and "nan" not in r.stdout.lower().split()


@pytest.mark.parametrize("lang", ["vi", "en"])
def test_cli_text_degenerate_face(lang):
    r = run_cli("solve", str(ROOT / "problems/backface-degenerate-face.toml"), "--lang", lang)
    assert r.returncode == 0 and "internal error" not in r.stderr, r.stderr


def test_cli_float_over_problems():
    r = run_cli("solve", "problems/", "--float", "--format", "json")
    assert r.returncode == 0 and "internal error" not in r.stderr, r.stderr
