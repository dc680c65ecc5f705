"""A variant exam to grade, built as a teacher builds one: ``exam … --no-pdf`` on a roster, then
``answers.csv`` filled from each student's own key answers, some of them wrong.

    python bench/exam_class.py OUT_DIR [--students 40] [--seed 2026]

writes ``OUT_DIR/exam/`` (the exam folder) and ``OUT_DIR/filled.csv`` (the class file to grade).
The wrong answers are what a student writes: a right number with a digit changed (a slip that
error carried forward follows), a sign lost, an empty box; drawn from a seeded generator, so one
roster and seed give one class file byte for byte.
"""

from __future__ import annotations

import argparse
import csv
import io
import random
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from solver.classroom import exam as E  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
# the six problems of issue 20's 40-student exam (one per topic with variants, the depth buffer's pixel)
EXAM = ("lambert-abc", "backface-pyramid-p555", "gouraud-rectangle", "phong-quad", "vectors-slides-operations",
        "zbuffer-two-planes-pixel")


def roster(path: Path, students: int) -> Path:
    path.write_text("student,name\n" + "".join(f"SV{i:04d},Sinh viên {i}\n" for i in range(1, students + 1)),
                    encoding="utf-8")
    return path


def build(out: Path, students: int = 40, seed: int = 2026, problems=EXAM, lang: str = "vi",
          wrong: float = 0.25, jobs: int | None = 1) -> tuple[Path, Path]:
    """The exam folder and a filled class file for ``students`` students: (exam dir, filled.csv)."""
    from solver.cli import main
    out.mkdir(parents=True, exist_ok=True)
    folder = out / "exam"
    files = [str(ROOT / "problems" / f"{p}.toml") for p in problems]
    argv = ["exam", *files, "--roster", str(roster(out / "roster.csv", students)), "--seed", str(seed),
            "-o", str(folder), "--no-pdf", "--lang", lang]
    if jobs is not None:
        argv += ["--jobs", str(jobs)]
    if main(argv) != 0:
        raise SystemExit("exam failed")
    plan = E.plan_exam(E.load_originals(files)[0], E.read_roster(out / "roster.csv")[0], seed, lang)
    filled = out / "filled.csv"
    filled.write_bytes(fill(plan, wrong).encode("utf-8"))
    return folder, filled


def fill(plan, wrong: float, rng_seed: int = 1) -> str:
    """answers.csv with the key's answer in each box, or (with probability ``wrong``) a wrong one."""
    rng = random.Random(rng_seed)
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(E.ANSWERS_HEADER)
    for s in plan.students:
        for vid in plan.assigned[s.id]:
            for a in plan.variants[vid].asked:
                w.writerow([s.id, s.name, vid, a.part, mistaken(a.expected, rng) if rng.random() < wrong else a.expected])
    return buf.getvalue()


def mistaken(text: str, rng: random.Random) -> str:
    """A wrong answer a student could write in place of ``text``."""
    r = rng.random()
    digits = [m.start() for m in re.finditer(r"[1-9]", text)]
    if r < 0.6 and digits:                     # a slip: one digit changed
        k = rng.choice(digits)
        return text[:k] + str((int(text[k]) + rng.randint(1, 8)) % 10) + text[k + 1:]
    if r < 0.8 and text and text[0] not in "−-(":
        return "−" + text                       # a sign lost
    if r < 0.9:
        return ""                               # left empty
    return "0"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out")
    ap.add_argument("--students", type=int, default=40)
    ap.add_argument("--seed", type=int, default=2026)
    args = ap.parse_args(argv)
    folder, filled = build(Path(args.out), args.students, args.seed, jobs=None)
    print(folder, filled)
    return 0


if __name__ == "__main__":
    sys.exit(main())
