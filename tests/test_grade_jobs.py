"""Issue 20: ``cgsolve grade --jobs N`` grades students in N processes with the bytes of one:
graded.csv and every file of the class report (index, stats, gradebook, each student's sheet)."""

import csv
import io
import random
from pathlib import Path

import pytest

from solver.cli import main
from solver.grading import parallel

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = [ROOT / "problems" / f"{n}.toml" for n in ("vectors-slides-operations", "lambert-abc",
                                                       "backface-pyramid-p555")]


def _rows(path: Path) -> list[dict]:
    return list(csv.DictReader(io.StringIO(path.read_bytes().decode("utf-8-sig"))))


@pytest.fixture(scope="module")
def exam(tmp_path_factory) -> Path:
    """Six students' variants; answers drawn from a few texts per part (some right by chance, most
    wrong, some empty, some unreadable), so grading runs every path: ECF, named mistakes, invalid."""
    tmp = tmp_path_factory.mktemp("jobs")
    (tmp / "roster.csv").write_text("student,name\n" + "".join(f"SV{i},Tên {i}\n" for i in range(6)), encoding="utf-8")
    assert main(["exam", *map(str, PROBLEMS), "--roster", str(tmp / "roster.csv"), "--seed", "3", "-o",
                 str(tmp / "exam"), "--no-pdf"]) == 0
    rng = random.Random(5)
    texts = ["5", "(1; 2; 3)", "", "0,5", "hiện", "ABC, BCE", "abc(", "2,1", "−1"]
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(["student", "problem", "part", "answer"])
    for r in _rows(tmp / "exam" / "answers.csv"):
        w.writerow([r["student"], r["problem"], r["part"], rng.choice(texts)])
    (tmp / "filled.csv").write_text(buf.getvalue(), encoding="utf-8")
    return tmp


def _files(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def test_two_processes_write_the_bytes_of_one(exam, monkeypatch):
    pools = []
    real = parallel._pool
    monkeypatch.setattr(parallel, "_pool", lambda *a: pools.append(a) or real(*a))
    out = {}
    for jobs in (1, 2):
        code = main(["grade", str(exam / "filled.csv"), "--problems", str(exam / "exam" / "problems"),
                     "-o", str(exam / f"graded{jobs}.csv"), "--report", str(exam / f"report{jobs}"), "--jobs", str(jobs)])
        assert code == 0
        out[jobs] = ((exam / f"graded{jobs}.csv").read_bytes(), _files(exam / f"report{jobs}"))
    assert len(pools) == 1 and pools[0][0] == 2            # --jobs 2 did use two processes
    assert out[1][0] == out[2][0]
    assert out[1][1].keys() == out[2][1].keys() and len(out[1][1]) == 3 + 6 + 1    # index, stats, gradebook, 6 sheets, the record
    assert out[1][1] == out[2][1]
    verdicts = {r["verdict"] for r in _rows(exam / "graded2.csv")}
    assert {"correct", "incorrect", "missing", "invalid"} <= verdicts


def test_chunks_are_whole_students_in_order():
    keys = [("a", "p"), ("a", "q"), ("b", "p"), ("b", "q"), ("c", "p"), ("d", "p"), ("d", "q"), ("e", "p")]
    chunks = parallel._chunks(keys, 1)
    assert [k for c in chunks for k in c] == keys
    assert all(c[-1][0] != n[0][0] for c, n in zip(chunks, chunks[1:]))     # no student cut in two


def test_too_few_groups_are_graded_in_this_process(tmp_path, monkeypatch):
    monkeypatch.setattr(parallel, "_pool", lambda *a: pytest.fail("a pool for two groups"))
    src = tmp_path / "a.csv"
    src.write_text("student,problem,part,answer\nS1,lambert-abc,I,1\nS2,lambert-abc,I,2\n", encoding="utf-8")
    assert main(["grade", str(src), "--problems", str(ROOT / "problems"), "-o", str(tmp_path / "g.csv"),
                 "--jobs", "2"]) == 0
    assert [r["verdict"] for r in _rows(tmp_path / "g.csv")] == ["incorrect", "incorrect"]


def test_jobs_out_of_range_is_a_usage_error(tmp_path, capsys):
    with pytest.raises(SystemExit) as err:
        main(["grade", "a.csv", "--problems", str(ROOT / "problems"), "-o", str(tmp_path / "g.csv"), "--jobs", "0"])
    assert err.value.code == 2 and "--jobs" in capsys.readouterr().err


def test_an_exam_searched_in_two_processes_is_the_exam_of_one(exam, tmp_path, monkeypatch):
    pools = []
    real = parallel.pool
    monkeypatch.setattr(parallel, "pool", lambda jobs, *a: pools.append(jobs) or real(jobs, *a))
    out = {}
    for jobs in (1, 2):
        assert main(["exam", *map(str, PROBLEMS), "--roster", str(exam / "roster.csv"), "--seed", "3", "-o",
                     str(tmp_path / f"exam{jobs}"), "--no-pdf", "--jobs", str(jobs)]) == 0
        out[jobs] = _files(tmp_path / f"exam{jobs}")
    assert pools == [2, 2]                      # 15 searches after the first student, then 18 worked solutions of the key: two processes each for --jobs 2
    assert out[1] == out[2] and len(out[1]) == 6 + 1 + 1 + 3 + 18 + 1   # papers, key, answers, problems, variants, the record
