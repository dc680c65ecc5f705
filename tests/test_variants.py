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
