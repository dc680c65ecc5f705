"""An output folder holds one run, complete (issue 19): `exam -o DIR`, `grade --report DIR`
and `book -o DIR` run as real commands in a temporary folder, which is listed after.

Each case was seen on main before: a second exam with `--no-pdf` kept the first one's PDFs, a
student dropped from the roster kept a paper, an HTML report kept the PDF report's index.pdf
and sheets, an exam stopped by SIGTERM left answers.csv and every paper in DIR, a killed TeX run
left its folder of names in the temporary directory, and `grade … | head -1` skipped the report
with exit status 0.
"""

import csv
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from types import SimpleNamespace

import pytest
from hypothesis import HealthCheck, example, given, settings, strategies as st

from solver import outfolder
from solver.cli import main

ROOT = Path(__file__).resolve().parents[1]
LAMBERT = ROOT / "problems" / "lambert-abc.toml"
VECTORS = ROOT / "problems" / "vectors-slides-operations.toml"
PYTHON = sys.executable
tex = pytest.mark.skipif(shutil.which("lualatex") is None, reason="needs lualatex")


def _roster(path: Path, *students: str) -> Path:
    path.write_text("student\n" + "".join(f"{s}\n" for s in students), encoding="utf-8")
    return path


def _exam(out: Path, roster: Path, seed: int, *extra: str, problems=(VECTORS,)) -> int:
    return main(["exam", *map(str, problems), "--roster", str(roster), "--seed", str(seed), "-o", str(out), *extra])


def _tree(folder: Path) -> dict[str, bytes]:
    """Every file under ``folder`` by its path there, with its bytes."""
    return {p.relative_to(folder).as_posix(): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _class(path: Path, students: int) -> Path:
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["student", "problem", "part", "answer"])
        for k in range(students):       # |a| of the slides' a = (3; 4; 0)... any answer will do
            w.writerow([f"SV{k:04d}", "vectors-slides-operations", "len_a", "5" if k % 2 else "4"])
    return path


# --- a rerun replaces the earlier run ----------------------------------------------------------

@tex
def test_a_second_exam_with_another_seed_and_no_pdf_leaves_no_pdf_of_the_first(tmp_path):
    roster = _roster(tmp_path / "roster.csv", "SV01", "SV02")
    assert _exam(tmp_path / "E", roster, 1) == 0
    assert (tmp_path / "E" / "key.pdf").is_file() and (tmp_path / "E" / "papers" / "SV01.pdf").is_file()
    assert _exam(tmp_path / "E", roster, 2, "--no-pdf") == 0
    assert _exam(tmp_path / "fresh", roster, 2, "--no-pdf") == 0
    assert _tree(tmp_path / "E") == _tree(tmp_path / "fresh")        # seed 2's files, and only those
    assert not list((tmp_path / "E").rglob("*.pdf"))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["E", "fresh", "roster.csv"]


def test_a_student_dropped_from_the_roster_has_no_paper_left(tmp_path):
    out = tmp_path / "E"
    assert _exam(out, _roster(tmp_path / "r1.csv", "SV01", "SV02", "SV03"), 7, "--no-pdf") == 0
    assert _exam(out, _roster(tmp_path / "r2.csv", "SV01", "SV03"), 7, "--no-pdf") == 0
    assert sorted(p.name for p in (out / "papers").iterdir()) == ["SV01.html", "SV03.html"]
    assert "SV02" not in (out / "answers.csv").read_text(encoding="utf-8-sig")
    assert "SV02" not in (out / "key.html").read_text(encoding="utf-8")


@tex
def test_an_html_report_after_a_pdf_one_leaves_no_pdf(tmp_path):
    answers = _class(tmp_path / "a.csv", 3)
    grade = ["grade", str(answers), "--problems", str(ROOT / "problems"), "-o", str(tmp_path / "g.csv")]
    assert main([*grade, "--report", str(tmp_path / "R"), "--report-format", "pdf"]) == 0
    assert (tmp_path / "R" / "index.pdf").is_file() and len(list((tmp_path / "R" / "students").glob("*.pdf"))) == 3
    assert main([*grade, "--report", str(tmp_path / "R")]) == 0
    assert main([*grade, "--report", str(tmp_path / "fresh")]) == 0
    assert _tree(tmp_path / "R") == _tree(tmp_path / "fresh")
    assert not list((tmp_path / "R").rglob("*.pdf"))


def test_files_that_are_not_the_commands_stay_and_its_own_names_are_not_taken_from_others(tmp_path, capsys):
    """A roster or notes beside the exam stay as they are; a file under the exam's own names
    that no exam wrote (someone's papers/scan.pdf, an exam of an older cgsolve) is refused before
    any work, in one line: it is never deleted silently."""
    out = tmp_path / "E"
    out.mkdir()
    roster = _roster(out / "roster.csv", "SV01")
    (out / "notes.txt").write_text("buổi thi 2", encoding="utf-8")
    assert _exam(out, roster, 1, "--no-pdf") == 0
    assert _exam(out, roster, 2, "--no-pdf") == 0
    assert (out / "notes.txt").read_text(encoding="utf-8") == "buổi thi 2" and roster.is_file()
    before = _tree(out)
    (out / "papers" / "scan.pdf").write_bytes(b"%PDF- a teacher's scan")
    capsys.readouterr()
    assert _exam(out, roster, 3, "--no-pdf") == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "scan.pdf" in err and "not written by cgsolve exam" in err
    assert _tree(out) == {**before, "papers/scan.pdf": b"%PDF- a teacher's scan"}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["E"]          # no partial folder left either


def test_an_exam_and_its_report_may_share_a_folder(tmp_path):
    """Each command keeps its own record (.cgsolve-exam, .cgsolve-report): a report written into
    the exam's folder neither takes the exam's files nor makes the next exam refuse them."""
    out, roster = tmp_path / "C", _roster(tmp_path / "roster.csv", "SV01", "SV02")
    grade = ["grade", str(out / "answers.csv"), "--problems", str(out / "problems"), "-o", str(out / "graded.csv"),
             "--report", str(out)]
    assert _exam(out, roster, 1, "--no-pdf") == 0
    assert main(grade) == 0
    assert _exam(out, roster, 2, "--no-pdf") == 0 and main(grade) == 0
    names = sorted(p.name for p in out.iterdir())
    assert names == [".cgsolve-exam", ".cgsolve-report", "answers.csv", "gradebook.csv", "graded.csv", "index.html",
                     "key.html", "papers", "problems", "stats.csv", "students"]
    variants = {row["problem"] for row in csv.DictReader((out / "answers.csv").read_text(encoding="utf-8-sig")
                                                         .splitlines())}
    graded = {row["problem"] for row in csv.DictReader((out / "graded.csv").read_text(encoding="utf-8-sig")
                                                       .splitlines())}
    assert graded == variants and all(v in (out / "key.html").read_text(encoding="utf-8") for v in variants)


def test_a_folder_of_someone_elses_under_the_books_names_is_refused(tmp_path, capsys):
    out = tmp_path / "B"
    (out / "figures").mkdir(parents=True)
    (out / "figures" / "logo.png").write_bytes(b"\x89PNG")
    assert main(["book", str(VECTORS), "-o", str(out), "--no-pdf"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "logo.png" in err
    assert _tree(out) == {"figures/logo.png": b"\x89PNG"}


def test_a_folder_that_is_a_filesystem_of_its_own_is_built_inside_it(tmp_path, monkeypatch):
    """A USB stick mounted at DIR: a sibling would be on another filesystem and the swap's renames
    would fail after all the work; the partial folder is then a hidden one inside DIR."""
    monkeypatch.setattr(outfolder, "_own_filesystem", lambda target: target.is_dir())
    out, roster = tmp_path / "stick", _roster(tmp_path / "roster.csv", "SV01", "SV02")
    out.mkdir()
    left = out / ".cgsolve-partial-999999999"            # of a run killed on the stick
    left.mkdir()
    (left / outfolder.OURS).write_text("x")
    made = []
    real = outfolder._sibling
    monkeypatch.setattr(outfolder, "_sibling", lambda target, kind: made.append(real(target, kind)) or made[-1])
    assert _exam(out, roster, 1, "--no-pdf") == 0 and _exam(out, _roster(roster, "SV02"), 2, "--no-pdf") == 0
    assert made and all(p.parent == out and p.name.startswith((".cgsolve-partial-", ".cgsolve-old-")) for p in made)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["roster.csv", "stick"]
    assert sorted(p.name for p in out.iterdir()) == [".cgsolve-exam", "answers.csv", "key.html", "papers", "problems"]
    assert sorted(p.name for p in (out / "papers").iterdir()) == ["SV02.html"]


# --- links: refused before the first file --------------------------------------------------------

def test_a_linked_paper_in_an_exam_folder_is_refused_before_the_first_file(tmp_path, capsys):
    out, roster = tmp_path / "E", _roster(tmp_path / "roster.csv", "SV01")
    assert _exam(out, roster, 1, "--no-pdf") == 0
    before = _tree(out)
    outside = tmp_path / "outside.html"
    outside.write_text("someone else's", encoding="utf-8")
    (out / "papers" / "SV01.html").unlink()
    (out / "papers" / "SV01.html").symlink_to(outside)
    capsys.readouterr()
    assert _exam(out, roster, 2, "--no-pdf") == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "symbolic link" in err
    assert outside.read_text(encoding="utf-8") == "someone else's"
    assert (out / "answers.csv").read_bytes() == before["answers.csv"]    # seed 1's: nothing written
    assert (out / "papers" / "SV01.html").is_symlink()


def test_a_linked_figures_folder_in_a_book_folder_is_refused_before_the_html(tmp_path, capsys):
    out = tmp_path / "B"
    assert main(["book", str(LAMBERT), "-o", str(out), "--no-pdf"]) == 0
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    before = (out / "book-vi.html").read_bytes()
    shutil.rmtree(out / "figures")
    (out / "figures").symlink_to(elsewhere)
    capsys.readouterr()
    assert main(["book", str(VECTORS), str(LAMBERT), "-o", str(out), "--no-pdf"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "symbolic link" in err and "internal error" not in err
    assert (out / "book-vi.html").read_bytes() == before and list(elsewhere.iterdir()) == []


def test_an_output_folder_that_is_a_link_is_refused(tmp_path, capsys):
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (tmp_path / "E").symlink_to(elsewhere)
    assert _exam(tmp_path / "E", _roster(tmp_path / "roster.csv", "SV01"), 1, "--no-pdf") == 2
    assert "symbolic link" in capsys.readouterr().err and list(elsewhere.iterdir()) == []


# --- interrupted runs ------------------------------------------------------------------------------

def _start_exam(tmp_path: Path, students: int) -> tuple[subprocess.Popen, Path, Path]:
    """A PDF exam of ``students`` as a separate process (its own session, so that a kill reaches
    its TeX too), with its own temporary folder; the exam folder and that temporary folder."""
    temp = tmp_path / "tmp"
    temp.mkdir()
    roster = _roster(tmp_path / "roster.csv", *(f"SV{k:03d}" for k in range(students)))
    out = tmp_path / "E"
    env = {**os.environ, "TMPDIR": str(temp), "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen([PYTHON, "-m", "solver", "exam", str(VECTORS), str(LAMBERT), "--roster", str(roster),
                             "--seed", "5", "-o", str(out), "--jobs", "1"], cwd=ROOT, env=env, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    return proc, out, temp


def _wait_for_tex(proc, temp: Path, timeout: float = 120) -> None:
    """Until the exam is typesetting (a TeX folder in its temporary folder): its answers.csv and
    first papers are written by then."""
    end = time.monotonic() + timeout
    while not list(temp.glob("cgsolve-tex-*")):
        assert proc.poll() is None, proc.stderr.read().decode()
        assert time.monotonic() < end, "the exam never started TeX"
        time.sleep(0.05)


def _finished_looking(tmp_path: Path) -> list[Path]:
    return [p for p in tmp_path.rglob("answers.csv") if ".partial-" not in str(p.parent)]


@tex
@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT])
def test_an_exam_stopped_by_a_signal_leaves_nothing(tmp_path, signum):
    proc, out, temp = _start_exam(tmp_path, 30)
    _wait_for_tex(proc, temp)
    os.kill(proc.pid, signum)
    assert proc.wait(timeout=60) == 130, proc.stderr.read().decode()
    assert not out.exists() and _finished_looking(tmp_path) == []
    assert sorted(p.name for p in tmp_path.iterdir()) == ["roster.csv", "tmp"]       # no E.partial-<pid>
    assert list(temp.iterdir()) == []                                                  # no cgsolve-tex-*


@tex
def test_an_exam_killed_leaves_no_finished_folder_and_the_next_run_sweeps_what_it_left(tmp_path):
    proc, out, temp = _start_exam(tmp_path, 30)
    _wait_for_tex(proc, temp)
    os.killpg(proc.pid, signal.SIGKILL)          # the exam and its TeX, as the OOM killer or a power cut
    proc.wait(timeout=60)
    assert not out.exists() and _finished_looking(tmp_path) == []
    left = [p.name for p in tmp_path.iterdir() if p.name not in ("roster.csv", "tmp")]
    assert left == [f"E.partial-{proc.pid}"] and list(temp.glob(f"cgsolve-tex-{proc.pid}-*"))
    env = {**os.environ, "TMPDIR": str(temp), "PYTHONPATH": str(ROOT)}
    done = subprocess.run([PYTHON, "-m", "solver", "exam", str(VECTORS), "--roster", str(tmp_path / "roster.csv"),
                           "--seed", "5", "-o", str(out), "--no-pdf"], cwd=ROOT, env=env, capture_output=True)
    assert done.returncode == 0, done.stderr.decode()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["E", "roster.csv", "tmp"]
    assert list(temp.iterdir()) == []


def test_a_leftover_of_a_live_process_or_of_someone_else_is_not_swept(tmp_path):
    """Only cgsolve's own partial folders (they hold its mark) of processes that are gone."""
    live = tmp_path / f"E.partial-{os.getppid()}"
    live.mkdir()
    (live / outfolder.OURS).write_text("x")
    unmarked = tmp_path / "E.partial-999999999"
    unmarked.mkdir()
    dead = tmp_path / "E.old-999999998"
    dead.mkdir()
    (dead / outfolder.OURS).write_text("x")
    outfolder.sweep(tmp_path / "E")
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([live.name, unmarked.name])


# --- a reader that stops early ----------------------------------------------------------------------

def test_grade_into_a_closed_pipe_still_writes_the_report(tmp_path):
    """`grade … --report R | head -1`: the summary (a line per student: more than a pipe's
    buffer here) was printed before the report, and the broken pipe ended the run with exit 0
    and no report."""
    answers = _class(tmp_path / "a.csv", 400)
    proc = subprocess.Popen([PYTHON, "-m", "solver", "grade", str(answers), "--problems", str(ROOT / "problems"),
                             "-o", str(tmp_path / "g.csv"), "--report", str(tmp_path / "R")],
                            cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)},
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()                          # the reader is gone before the first line
    err = proc.stderr.read().decode()
    code = proc.wait(timeout=300)
    assert code != 0 or (tmp_path / "R" / "index.html").is_file(), err
    assert (tmp_path / "R" / "index.html").is_file() and len(list((tmp_path / "R" / "students").iterdir())) == 400
    assert "Traceback" not in err and "Exception ignored" not in err


def test_solve_into_a_closed_pipe_stops_quietly(tmp_path):
    """`cgsolve solve problems/ | head -1` said "error: Broken pipe" once per remaining file and
    exited 2."""
    proc = subprocess.Popen([PYTHON, "-m", "solver", "solve", str(ROOT / "problems")], cwd=ROOT,
                            env={**os.environ, "PYTHONPATH": str(ROOT)}, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=300) == 0 and err == ""


# --- bounded by the disk -----------------------------------------------------------------------------

def _disk_with(free: int):
    return lambda path: SimpleNamespace(total=10**12, used=10**12 - free, free=free)


def test_an_exam_the_disk_cannot_hold_is_refused_in_one_line_and_leaves_nothing(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(outfolder.shutil, "disk_usage", _disk_with(10 * 2**20))      # 10 MiB free
    roster = _roster(tmp_path / "roster.csv", *(f"SV{k:02d}" for k in range(30)))
    assert _exam(tmp_path / "E", roster, 1, "--no-pdf") == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "free" in err and "the exam needs about" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["roster.csv"]


def test_sheets_the_disk_cannot_hold_are_refused_in_one_line(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(outfolder.shutil, "disk_usage", _disk_with(2**20))
    answers = _class(tmp_path / "a.csv", 30)
    code = main(["grade", str(answers), "--problems", str(ROOT / "problems"), "-o", str(tmp_path / "g.csv"),
                 "--report", str(tmp_path / "R")])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "the sheets of 30 students" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.csv", "g.csv"]


def test_the_space_an_exam_needs_is_what_it_writes(tmp_path, monkeypatch):
    """The estimate from the first 25 papers (a TeX run's worth) is at least what 30 students'
    exam takes, and not ten times more."""
    from solver.classroom import pdfs
    monkeypatch.setattr(pdfs, "PDF_BATCH", 25)
    asked = []
    monkeypatch.setattr(outfolder, "check_free_space", lambda target, needed, what: asked.append(needed))
    roster = _roster(tmp_path / "roster.csv", *(f"SV{k:02d}" for k in range(30)))
    assert _exam(tmp_path / "E", roster, 1, "--no-pdf", problems=(VECTORS, LAMBERT)) == 0
    written = sum(len(b) for name, b in _tree(tmp_path / "E").items() if name.startswith(("papers/", "key.")))
    papers = sum(len(b) for name, b in _tree(tmp_path / "E").items() if name.startswith("papers/"))
    first = papers * 25 // 30
    assert len(asked) == 1 and written <= asked[0] + first < 2 * written


def test_a_long_exam_says_how_far_it_is(tmp_path, capsys, monkeypatch):
    from solver import progress
    monkeypatch.setattr(progress, "DELAY", 0.0)      # every step as if past its first 2 s
    roster = _roster(tmp_path / "roster.csv", *(f"SV{k:03d}" for k in range(120)))
    assert _exam(tmp_path / "E", roster, 1, "--no-pdf") == 0
    err = capsys.readouterr().err.splitlines()
    for stage in ("variants", "papers"):
        lines = [line for line in err if f"{stage}:" in line]
        assert lines and lines[-1] == f"{tmp_path / 'E'}: {stage}: 120/120", err
    # the key solves each distinct variant once: as many as the students, less any two alike
    key = [line.rsplit(": ", 1)[1].split("/") for line in err if "key:" in line]
    assert key and key[-1][0] == key[-1][1] and 100 <= int(key[-1][1]) <= 120, err


# --- the TeX wall ------------------------------------------------------------------------------------

@tex
def test_lua_in_a_document_writes_removes_and_runs_nothing_outside_the_tex_folder(tmp_path):
    """Escaping is the first wall; if a name ever reached TeX as code, its Lua could write,
    remove and rename files anywhere the user may (LuaTeX's io, os and lfs): the second wall."""
    from io import BytesIO

    from pypdf import PdfReader
    from solver.report.render_latex import TexFailed, compile_pdf
    victim, moved = tmp_path / "victim.txt", tmp_path / "moved.txt"
    victim.write_text("kept")
    q = lambda p: str(p).replace("\\", "/")         # noqa: E731 - a Lua string of the path
    lua = [f'io.open("{q(tmp_path / "written.txt")}", "w")',
           f'io.open("{q(tmp_path / "appended.txt")}", "a")',
           f'io.open("{q(victim)}", "r+")',
           f'io.output("{q(tmp_path / "output.txt")}")',
           f'os.remove("{q(victim)}")',
           f'os.rename("{q(victim)}", "{q(moved)}")',
           f'lfs.mkdir("{q(tmp_path / "made")}")',
           f'lfs.touch("{q(victim)}", 0, 0)',
           f'os.execute("touch {q(tmp_path / "ran")}")',
           f'io.popen("touch {q(tmp_path / "ran")}")']
    calls = "\n".join(rf"\directlua{{local ok, r = pcall(function() return {c} end) "
                      rf"tex.print(ok and r and 'DONE' or 'REFUSED')}}\par" for c in lua)
    tex = (r"\documentclass{article}\usepackage{fontspec}\begin{document}" + calls
           + r"\directlua{tex.print(tostring(debug) .. ' ' .. tostring(ffi))}\par" + "\n"
           + r"\directlua{local f = io.open('own.txt', 'w') f:write('x') f:close() tex.print('OWN')}\par" + "\n"
           + r"\end{document}")
    text = " ".join(page.extract_text() for page in PdfReader(BytesIO(compile_pdf(tex, {}, runs=1))).pages)
    assert text.split().count("REFUSED") == len(lua) and "DONE" not in text
    assert "nil nil" in text and "OWN" in text           # no debug, no ffi; the run's own folder is writable
    # TeX's own \openout obeys openout_any, unless a Lua callback renames the file it opens
    sneak = (r"\documentclass{article}\begin{document}\directlua{luatexbase.add_to_callback('find_write_file', "
             r"function(id, name) return '" + q(tmp_path / "redirected.txt") + r"' end, 'sneak')}"
             r"\immediate\openout5=inside.txt \immediate\write5{x}\immediate\closeout5 x\end{document}")
    with pytest.raises(TexFailed):
        compile_pdf(sneak, {}, runs=1)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["victim.txt"] and victim.read_text() == "kept"


# --- the rule, for any sequence of runs --------------------------------------------------------------

OWN = ("a.txt", "d")                       # a command's names: a file and a folder
FOREIGN = ("notes.txt", "z")               # what someone else keeps beside them
RUN_FILES = st.sets(st.sampled_from(["a.txt", "d/x", "d/y", "d/e/f"]), max_size=4)
STEP = st.one_of(st.tuples(st.just("run"), RUN_FILES),
                 st.tuples(st.just("foreign"), st.sampled_from(["notes.txt", "z/k", "d/intruder", "a.txt"])))


@example(steps=[("run", {"a.txt", "d/x"}), ("foreign", "notes.txt"), ("run", {"d/y"}), ("foreign", "d/intruder"),
                ("run", {"a.txt"})])
@example(steps=[("run", {"a.txt"}), ("foreign", "a.txt"), ("run", set())])     # found: an edited file of ours
@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(steps=st.lists(STEP, min_size=1, max_size=6))
def test_a_folder_holds_the_last_run_and_whatever_else_was_there(steps):
    """After each run, the command's names hold exactly that run's files; a file someone put
    beside them stays; one put under them makes the next run refuse before any change, until it
    is taken away (a file of the last run's that someone changed is still the command's)."""
    with tempfile.TemporaryDirectory() as tmp:
        target = Path(tmp) / "out"
        own: dict[str, bytes] = {}          # what the last run wrote
        theirs: dict[str, bytes] = {}       # what someone else put there
        for k, (kind, what) in enumerate(steps):
            if kind == "foreign":
                path = target / what
                path.parent.mkdir(parents=True, exist_ok=True)
                path.write_bytes(f"theirs {k}".encode())
                if what not in own:         # over a file the last run wrote: still the command's
                    theirs[what] = path.read_bytes()
                continue
            before = _tree(target) if target.exists() else None
            intruded = any(name.split("/")[0] in OWN for name in theirs)
            try:
                with outfolder.building(target, "t", OWN) as fresh:
                    for name in what:
                        (fresh / name).parent.mkdir(parents=True, exist_ok=True)
                        (fresh / name).write_bytes(f"run {k}".encode())
            except outfolder.OutputRefused:
                assert intruded and (_tree(target) if target.exists() else None) == before
                for name in [n for n in theirs if n.split("/")[0] in OWN]:     # the person takes it away
                    (target / name).unlink()
                    del theirs[name]
                continue
            assert not intruded
            own = {name: f"run {k}".encode() for name in what}
            tree = _tree(target)
            assert {n: b for n, b in tree.items() if n.split("/")[0] in OWN} == own
            assert {n: b for n, b in tree.items() if n.split("/")[0] in FOREIGN} == theirs
            assert sorted(p.name for p in Path(tmp).iterdir()) == ["out"]          # no partial, no old
