"""A 40-student exam of variants, answered from its key with some answers wrong, shared by the
tests of the class's pages (test_class_pages*.py) and by ``python tests/class40.py DIR`` (which
writes the exam, the answers and the report there, for measuring and looking at them).

The exam: lambert-abc, backface-pyramid-p555, zbuffer-two-rectangles and depthsort-slides-scene,
each student with their own variant (seed 2026). The answers are the key's, except (student k,
counted from 0):

* k % 4 == 1: every number of the first problem's boxes is 0, written ``0`` or ``0,00`` by turns
  (one wrong value in two spellings: the report groups them);
* k % 4 == 2: every vector of a box ``(a; b; c)`` with each sign turned;
* k % 5 == 3: the second problem left blank.
"""

from __future__ import annotations

import csv
import io
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from solver.classroom import exam as E  # noqa: E402
from solver.parts import Kind  # noqa: E402

PROBLEMS = [ROOT / "problems" / f"{n}.toml" for n in
            ("lambert-abc", "backface-pyramid-p555", "zbuffer-two-rectangles", "depthsort-slides-scene")]
SEED = 2026
STUDENTS = 40
_FAMILY = ["Nguyễn", "Trần", "Lê", "Phạm", "Hoàng", "Huỳnh", "Phan", "Vũ", "Võ", "Đặng"]
_MIDDLE = ["Văn", "Thị", "Thu", "Minh", "Quốc", "Ngọc", "Đức", "Hải"]
_GIVEN = ["An", "Bình", "Chi", "Dung", "Đức", "Giang", "Hà", "Khoa", "Lan", "Minh", "Nam", "Phúc",
          "Quân", "Sơn", "Tâm", "Uyên", "Vy", "Yến"]
_VECTOR = re.compile(r"^\(([^()]*)\)$")


def roster(path: Path, n: int = STUDENTS) -> Path:
    rows = ["student,name"] + [f"SV{k + 1:02d},{_FAMILY[k % 10]} {_MIDDLE[k % 8]} {_GIVEN[(7 * k) % 18]}"
                               for k in range(n)]
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    return path


def make_exam(folder: Path, pdf: bool, lang: str = "vi", n: int = STUDENTS):
    """The exam planned and written into ``folder`` (as ``cgsolve exam`` does); the Exam."""
    folder.mkdir(parents=True, exist_ok=True)
    students, _ = E.read_roster(roster(folder.parent / f"{folder.name}-roster.csv", n))
    originals, errors = E.load_originals(PROBLEMS)
    assert not errors
    exam = E.plan_exam(originals, students, SEED, lang)
    E.write_exam(exam, folder, pdf=pdf)
    return exam


def _turned(text: str) -> str | None:
    """``(1; −2; 3)`` as ``(−1; 2; −3)``; None for any other form."""
    m = _VECTOR.match(text)
    if not m:
        return None
    comps = [c.strip() for c in m.group(1).split(";")]
    return "(" + "; ".join(c[1:] if c.startswith("−") else ("0" if c == "0" else f"−{c}") for c in comps) + ")"


def answer(k: int, problem_index: int, asked) -> str:
    """Student k's answer to one box (see the module docstring)."""
    if k % 5 == 3 and problem_index == 1:
        return ""
    if k % 4 == 1 and problem_index == 0 and asked.kind in (Kind.NUMBER, Kind.ANGLE):
        return "0" if k % 8 == 1 else "0,00"
    if k % 4 == 2 and asked.kind in (Kind.VECTOR, Kind.NORMAL):
        return _turned(asked.expected) or asked.expected
    return asked.expected


def answers_text(exam) -> str:
    """The filled class file: answers.csv's columns and rows, each answer per :func:`answer`."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["student", "name", "problem", "part", "answer"])
    for k, s in enumerate(exam.students):
        for i, vid in enumerate(exam.assigned[s.id]):
            for a in exam.variants[vid].asked:
                w.writerow([s.id, s.name, vid, a.part, answer(k, i, a)])
    return buf.getvalue()


if __name__ == "__main__":          # python tests/class40.py DIR [--pdf]
    import time
    from solver.cli import main
    out, pdf = Path(sys.argv[1]), "--pdf" in sys.argv
    t0 = time.perf_counter()
    exam = make_exam(out / "exam", pdf)
    t1 = time.perf_counter()
    (out / "filled.csv").write_text(answers_text(exam), encoding="utf-8")
    args = ["grade", str(out / "filled.csv"), "--problems", str(out / "exam" / "problems"),
            "-o", str(out / "graded.csv"), "--report", str(out / "report")]
    code = main(args + (["--report-format", "pdf"] if pdf else []))
    print(f"exam {t1 - t0:.1f} s, grade {time.perf_counter() - t1:.1f} s, exit {code}", file=sys.stderr)
