"""The free space an exam and a class report ask for, against what they then write.

    python bench/output_space.py [--students N] [--pdf]

``cgsolve exam`` and ``grade --report`` check the disk once their first 25 papers or sheets
are written (:func:`solver.outfolder.check_free_space`): the rest is estimated from those, the
key from its first student's part. This runs an exam of N students (the README's two problems)
and the report of a class of N students into a temporary folder, records each estimate, and
prints it beside the bytes the folder holds at the end (estimate + what was written when it
was made = the whole, ideally). The check itself adds a tenth and 50 MB to the estimate.
"""

from __future__ import annotations

import argparse
import csv
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from solver import outfolder  # noqa: E402
from solver.cli import main  # noqa: E402

PROBLEMS = ("lambert-abc", "backface-pyramid-p555")


def _size(folder: Path) -> int:
    return sum(p.stat().st_size for p in folder.rglob("*") if p.is_file())


def _run(label: str, folder: Path, argv: list[str]) -> None:
    asked = []
    real = outfolder.check_free_space

    def record(target, needed, what):
        target = Path(target)       # the exam's folder (its partial sibling holds the papers), or students/
        partial = target if target.is_dir() else next(target.parent.glob(f"{target.name}.partial-*"))
        asked.append((needed, _size(partial)))
        real(target, needed, what)
    outfolder.check_free_space = record
    try:
        assert main(argv) == 0
    finally:
        outfolder.check_free_space = real
    (needed, done), total = asked[0], _size(folder)
    print(f"{label}: estimated {needed + done:,} bytes (written {done:,} + the rest {needed:,}), "
          f"wrote {total:,}: {(needed + done) / total:.2f} of it")


def main_(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--students", type=int, default=60)
    ap.add_argument("--pdf", action="store_true", help="papers, key and sheets as PDF too (lualatex)")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        roster = tmp / "roster.csv"
        roster.write_text("student\n" + "".join(f"SV{k:04d}\n" for k in range(args.students)), encoding="utf-8")
        exam = tmp / "exam"
        _run(f"exam of {args.students} students{' (PDF)' if args.pdf else ''}", exam,
             ["exam", *(str(ROOT / "problems" / f"{p}.toml") for p in PROBLEMS), "--roster", str(roster),
              "--seed", "1", "-o", str(exam), *([] if args.pdf else ["--no-pdf"])])
        answers = exam / "answers.csv"
        with answers.open(encoding="utf-8-sig") as fh:       # every box answered "1": wrong, with feedback
            rows = [{**r, "answer": "1"} for r in csv.DictReader(fh)]
        filled = tmp / "filled.csv"
        with filled.open("w", newline="", encoding="utf-8") as fh:
            w = csv.DictWriter(fh, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        report = tmp / "report"
        _run(f"sheets of {args.students} students{' (PDF)' if args.pdf else ''}", report / "students",
             ["grade", str(filled), "--problems", str(exam / "problems"), "-o", str(tmp / "graded.csv"),
              "--report", str(report), *(["--report-format", "pdf"] if args.pdf else [])])


if __name__ == "__main__":
    main_()
