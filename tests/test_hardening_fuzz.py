"""Issue 10 acceptance: random problem files (random TOML values in any field of a bundled
problem of every topic) and random class files (any separator, encoding, BOM and cells).
Every run ends with a result or one clear message, exit status 0, 1 or 2, within a time
bound, and never a traceback or an internal error."""

from __future__ import annotations

import codecs
import contextlib
import io
import time
import tomllib
from pathlib import Path

import tomli_w
from hypothesis import HealthCheck, event, given, settings, strategies as st

from solver.cli import main

ROOT = Path(__file__).resolve().parents[1]
SEEDS = {t: ROOT / "problems" / f for t, f in [
    ("vectors", "vectors-slides-operations.toml"), ("backface", "backface-pyramid-p555.toml"),
    ("zbuffer", "zbuffer-two-rectangles.toml"), ("depthsort", "depthsort-slides-scene.toml"),
    ("lambert", "lambert-point-light-ambient.toml"), ("gouraud", "gouraud-mesh-two-faces.toml"),
    ("phong", "phong-specular.toml")]}
SEED_DATA = {t: tomllib.loads(p.read_text(encoding="utf-8")) for t, p in SEEDS.items()}
TIME_BOUND = 20.0      # seconds per run: generous for a loaded 2-core machine; a bomb takes minutes

HOSTILE_TEXT = ["((1+10^-300)^4)^10000", "1/(sqrt(2)+sqrt(3)-sqrt(5+2*sqrt(6))+10^-300)", "1/(cos(pi/2)*10^20)",
                "1e300", "-1e300", "10^-300", "0", "-1", "sqrt(-1)", "1/0", "tan(pi/2)", "abc", "", "√", "(" * 50,
                "../../x", "=cmd|' /C calc'!A0", "x" * 2000, "2,1036", "(1; 2; 3)", "\x00", "\u202e", "AED",
                "inf", "nan", "9" * 400, "1e-300*1e-300", "sin(10^300)", "asin(2)"]
numbers = st.one_of(st.integers(-10**6, 10**6), st.integers(), st.floats(allow_nan=True, allow_infinity=True),
                    st.sampled_from([0, 1, -1, 2**63, 10**400]))
scalars = st.one_of(numbers, st.booleans(), st.sampled_from(HOSTILE_TEXT), st.text(max_size=30))
values = st.recursive(scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=6), st.dictionaries(st.sampled_from(list("ABCDEPQ") + ["x", "y", "Ia", "ka", "1"]),
                                                 inner, max_size=5)), max_leaves=20)


def paths(data, prefix=()):
    """Every key path of a TOML document (tables and list items)."""
    yield prefix
    items = data.items() if isinstance(data, dict) else enumerate(data) if isinstance(data, list) else ()
    for k, v in items:
        yield from paths(v, prefix + (k,))


def replaced(data, path, value):
    if not path:
        return value
    copy = dict(data) if isinstance(data, dict) else list(data)
    copy[path[0]] = replaced(data[path[0]], path[1:], value)
    return copy


@st.composite
def problem_files(draw):
    topic = draw(st.sampled_from(sorted(SEEDS)))
    data = SEED_DATA[topic]
    for _ in range(draw(st.integers(0, 3))):
        candidates = [p for p in paths(data) if p]
        path = draw(st.sampled_from(candidates))
        data = replaced(data, path, draw(st.one_of(st.integers(-5, 5), values)))   # small ints keep many files valid
    if draw(st.booleans()):
        data = {**data, "grading": draw(st.dictionaries(st.sampled_from(["rtol", "atol", "partial", "ecf_credit",
                                                                          "points", "form"]), values, max_size=3))}
    try:
        return tomli_w.dumps(data)
    except (TypeError, ValueError):       # a value TOML cannot hold (a list of mixed tables): the seed
        return SEEDS[topic].read_text(encoding="utf-8")


def run(args: list[str]) -> tuple[int, str, float]:
    out, err = io.StringIO(), io.StringIO()
    t0 = time.perf_counter()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(args)
    return rc, err.getvalue(), time.perf_counter() - t0


def assert_clean(rc: int, err: str, seconds: float) -> None:
    assert rc in (0, 1, 2), (rc, err)
    assert "Traceback" not in err and "internal error" not in err, err
    assert seconds < TIME_BOUND, seconds


@settings(max_examples=int(__import__("os").environ.get("FUZZ_EXAMPLES", "60")), deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture,
                                                                  HealthCheck.too_slow])
@given(text=problem_files(), part=st.sampled_from(["I", "N", "visible", "sorted", "dot", "z.P.1,1", "cos"]),
       answer=st.sampled_from(HOSTILE_TEXT))
def test_random_problem_files_end_cleanly(tmp_path_factory, text, part, answer):
    folder = tmp_path_factory.mktemp("p")
    f = folder / "p.toml"
    f.write_text(text, encoding="utf-8")
    for args in (["solve", str(f), "--lang", "vi"], ["solve", str(f), "--float", "--format", "json"],
                 ["check", str(f), part, answer, "--lang", "en"],
                 ["variants", str(f), "--count", "1", "--seed", "7", "-o", str(folder / "v")],
                 ["render", str(f), "--size", "24", "24", "-o", str(folder / "f.png")]):
        rc, err, seconds = run(args)
        event(f"{args[0]} exit {rc}")
        assert_clean(rc, err, seconds)
    assert {p.parent for p in folder.rglob("*")} <= {folder, folder / "v"}     # nothing written elsewhere


CELLS = st.one_of(st.sampled_from(HOSTILE_TEXT), st.text(max_size=20),
                  st.sampled_from(["lambert-abc", "backface-pyramid-p555", "lambert-abc@3", "nope", "I", "N",
                                   "visible", "cos.1", 'quo"te', "new\r\nline", ";", "\t", ","]))


@st.composite
def class_files(draw):
    sep = draw(st.sampled_from([",", ";", "\t"]))
    header = draw(st.permutations(["student", "problem", "part", "answer"]))
    header = list(header) + draw(st.lists(st.sampled_from(["note", "lớp", "", "score"]), max_size=2, unique=True))
    if draw(st.integers(0, 9)) == 0:
        header = header[:-1]                                   # sometimes a required column is missing
    rows = draw(st.lists(st.lists(CELLS, min_size=0, max_size=len(header) + 2), max_size=12))

    def cell(c):
        return '"' + c.replace('"', '""') + '"' if any(x in c for x in (sep, '"', "\r", "\n")) else c
    text = "".join(sep.join(cell(c) for c in row) + "\r\n" for row in [header] + rows)
    encoding = draw(st.sampled_from(["utf-8", "utf-8-sig", "utf-16", "cp1258", "latin-1", "bytes"]))
    if encoding == "bytes":
        return text.encode("utf-8", "replace") + draw(st.binary(max_size=20))
    return text.encode(encoding, "replace") if encoding != "utf-8-sig" else codecs.BOM_UTF8 + text.encode()


@settings(max_examples=int(__import__("os").environ.get("FUZZ_EXAMPLES", "60")), deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture,
                                                                  HealthCheck.too_slow])
@given(data=class_files(), options=st.sampled_from([[], ["--no-bom"], ["--delimiter", "tab"], ["--encoding", "cp1258"],
                                                    ["--keep-formulas"]]))
def test_random_class_files_end_cleanly(tmp_path_factory, data, options):
    folder = tmp_path_factory.mktemp("c")
    problems = folder / "problems"
    problems.mkdir()
    for name in ("lambert-abc", "backface-pyramid-p555"):
        (problems / f"{name}.toml").write_bytes((ROOT / "problems" / f"{name}.toml").read_bytes())
    src = folder / "in.csv"
    src.write_bytes(data)
    out = folder / "out.csv"
    rc, err, seconds = run(["grade", str(src), "--problems", str(problems), "-o", str(out), *options])
    assert_clean(rc, err, seconds)
    if rc == 2:
        assert not out.exists()                # refused: nothing written
    else:
        assert out.exists()
    assert not list(folder.glob("*.tmp"))
