"""Issue 10, the command line and output paths: nothing is written outside the folder asked
for, bounded counts, answers that start with '-', one line (never a traceback) for any
OSError, and render's memory limit checked before any work."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from solver import parse_problem
from solver.cli import main
from solver.errors import ProblemError
from solver.problem import child_path, is_safe_id

ROOT = Path(__file__).resolve().parent.parent
LAMBERT = ROOT / "problems" / "lambert-abc.toml"


def problem_text(pid: str) -> str:
    return LAMBERT.read_text(encoding="utf-8").replace('id = "lambert-abc"', f'id = "{pid}"')


@pytest.mark.parametrize("pid", ["../../x", "/etc/passwd", "a/b", "..", ".", ".hidden", "a\\b", "x\x00y",
                                 "a b", "C:x", "", "x" * 121, "lambert@-5", "lambert@1@2"])
def test_an_id_that_is_not_a_plain_name_is_refused_at_load(pid):
    text = problem_text(pid.replace("\\", "\\\\").replace("\x00", "\\u0000"))
    with pytest.raises(ProblemError) as err:
        parse_problem(text, "p.toml")
    assert err.value.field == "id" and "letters, digits" in err.value.reason


@pytest.mark.parametrize("pid", ["lambert-abc", "Lambert_ABC.v2", "p1", "lambert-abc@17"])
def test_plain_ids_and_variant_ids_load(pid):
    assert parse_problem(problem_text(pid)).id == pid
    assert is_safe_id(pid)


def test_output_paths_cannot_leave_the_folder_even_so(tmp_path):
    assert child_path(tmp_path, "a@1.toml") == tmp_path / "a@1.toml"
    for name in ("../x.toml", "/tmp/x.toml", "..", "a/../../x"):
        with pytest.raises(ProblemError):
            child_path(tmp_path, name)


def run(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "solver", *map(str, args)], capture_output=True, text=True,
                          cwd=cwd or ROOT, timeout=120)


def test_variants_of_a_traversing_id_write_nothing_outside(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(problem_text("../../escaped"), encoding="utf-8")
    out = tmp_path / "a" / "b" / "out"
    r = run("variants", bad, "--count", 1, "--seed", 1, "-o", out)
    assert r.returncode == 2 and "id" in r.stderr and "Traceback" not in r.stderr
    assert not list(tmp_path.rglob("escaped*"))


@pytest.mark.parametrize("count", [0, -1, 1001, 1_000_000_000])
def test_variants_count_is_bounded_and_positive(tmp_path, count, capsys):
    assert main(["variants", str(LAMBERT), "--count", str(count), "--seed", "1", "-o", str(tmp_path / "o")]) == 2
    assert "--count must be between 1 and 1000" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()          # refused before anything is written


def test_negative_seeds_are_refused_and_written_seeds_are_accepted_back(tmp_path, capsys):
    assert main(["variants", str(LAMBERT), "--count", "1", "--seed", "-5", "-o", str(tmp_path)]) == 2
    assert "--seed must be 0 or more" in capsys.readouterr().err
    assert main(["variants", str(LAMBERT), "--count", "1", "--seed", "0", "-o", str(tmp_path)]) == 0
    written = tmp_path / "lambert-abc@0.toml"
    assert written.exists() and parse_problem(written.read_text(encoding="utf-8")).id == "lambert-abc@0"


@pytest.mark.parametrize("answer, verdict", [("-0,5", "incorrect"), ("-sqrt(2)/2", "incorrect"),
                                             ("-(-(7+sqrt(2))/4)", "correct")])
def test_check_takes_an_answer_starting_with_minus_as_an_answer(answer, verdict, capsys):
    # I = (7 + √2)/4 (slides' Lambert example): -0,5 and -√2/2 are wrong answers, not options
    assert main(["check", str(LAMBERT), "I", answer, "--lang", "en"]) == 0
    assert capsys.readouterr().out.startswith(verdict + ":")


def test_check_options_still_work_around_a_minus_answer(capsys):
    assert main(["check", "--format", "json", str(LAMBERT), "I", "-1"]) == 0
    assert '"verdict": "incorrect"' in capsys.readouterr().out


@pytest.mark.parametrize("output, reason", [
    ("{tmp}/missing/dir/x.png", "No such file or directory"),
    ("{tmp}", "Is a directory"),
    ("{tmp}/" + "n" * 300 + ".png", "File name too long"),
])
def test_render_os_errors_are_one_line_naming_the_path(tmp_path, output, reason):
    path = output.format(tmp=tmp_path)
    r = run("render", "cube", "--size", 16, 16, "-o", path)
    assert r.returncode == 2
    assert r.stderr.strip().count("\n") == 0 and "Traceback" not in r.stderr
    assert path in r.stderr and reason in r.stderr


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes anywhere")
def test_variants_into_a_read_only_folder_is_one_line(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        r = run("variants", LAMBERT, "--count", 1, "--seed", 1, "-o", ro)
    finally:
        ro.chmod(0o700)
    assert r.returncode == 2 and "Permission denied" in r.stderr and str(ro) in r.stderr
    assert "Traceback" not in r.stderr


def test_variants_output_that_is_a_file_is_one_line(tmp_path):
    f = tmp_path / "file"
    f.write_text("x")
    r = run("variants", LAMBERT, "--count", 1, "--seed", 1, "-o", f)
    assert r.returncode == 2 and str(f) in r.stderr and "Traceback" not in r.stderr


@pytest.mark.parametrize("args", [("torus:4096x4096",), ("cube", "--size", 16384, 16384), ("cube", "--size", 8192, 8192)])
def test_render_refuses_a_frame_beyond_its_memory_limit_before_any_work(tmp_path, args):
    import time
    t0 = time.perf_counter()
    r = run("render", *args, "-o", tmp_path / "x.png")
    assert time.perf_counter() - t0 < 30            # interpreter start-up only: was 46 s and 7.4 GB, or a MemoryError
    assert r.returncode == 2 and "GiB of memory (limit 3 GiB)" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "x.png").exists()


def test_render_of_a_problem_with_overflowing_coordinates_names_the_field(tmp_path):
    text = (ROOT / "problems" / "backface-pyramid-p555.toml").read_text(encoding="utf-8")
    bad = tmp_path / "big.toml"
    bad.write_text(text.replace("eye = [5, 5, 5]", "eye = [1e200, 1e200, 1e200]"), encoding="utf-8")
    r = run("render", bad, "-o", tmp_path / "x.png")
    assert r.returncode == 2 and "given.eye[0]: too large to draw" in r.stderr
    assert "near/far" not in r.stderr and "Traceback" not in r.stderr


def test_solve_figures_into_a_file_is_one_line_naming_it(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    assert main(["solve", str(ROOT / "problems" / "backface-pyramid-p555.toml"), "--figures", str(blocker)]) == 2
    err = capsys.readouterr().err
    assert str(blocker) in err and "internal error" not in err and err.count("\n") == 1
