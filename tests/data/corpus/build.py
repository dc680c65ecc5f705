"""Lay the hand-written corpus out as CSV and split it: ``python tests/data/corpus/build.py``.

The answers, scores and reasons are written by hand in ``source/<topic>.txt``; this script only
numbers them, writes ``dev.csv`` / ``holdout.csv`` and never grades anything. Source format::

    @ problem-id                       # the problem of the lines below (ID or ID@SEED)
    part :: answer :: score :: reason  # score a fraction of the part's credit: 1, 0.75, 2/3 ...

``#`` at the start of a line is a comment; ``\\n`` in an answer is a line break (a table's rows);
an answer that starts with ``{NFD}`` is written decomposed (tone marks as combining characters,
as some keyboards and Excel on macOS store them).
Rows are numbered per topic in the order written, so sources are only ever appended to: a row
keeps its id and its side of the split. The split is stratified by topic and stable: each run of
five consecutive rows of a topic sends one, drawn with a fixed seed, to the holdout.
"""

from __future__ import annotations

import csv
import random
import sys
import unicodedata
from fractions import Fraction
from pathlib import Path

HERE = Path(__file__).resolve().parent
COLUMNS = ("id", "problem", "part", "answer", "teacher_score", "reason")
TOPICS = ("vectors", "backface", "zbuffer", "depthsort", "lambert", "gouraud", "phong")
SEED = 17
BLOCK = 5


def read_source(path: Path) -> list[dict]:
    """The rows of one topic's source file, numbered ``<topic>-0001`` … in order."""
    rows, problem = [], None
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        if line.startswith("@"):
            problem = line[1:].strip()
            continue
        cells = [c.strip() for c in line.split(" :: ")]
        if len(cells) != 4 or problem is None:
            raise SystemExit(f"{path.name}:{n}: expected 'part :: answer :: score :: reason' under '@ problem'")
        part, answer, score, reason = cells
        frac = Fraction(score)
        if not 0 <= frac <= 1:
            raise SystemExit(f"{path.name}:{n}: score {score} is not in [0, 1]")
        rows.append({"id": f"{path.stem}-{len(rows) + 1:04d}", "problem": problem, "part": part,
                     "answer": _layout(answer), "teacher_score": _decimal(frac), "reason": reason})
    return rows


def _layout(answer: str) -> str:
    if answer.startswith("{NFD}"):
        answer = unicodedata.normalize("NFD", answer[5:])
    return answer.replace("\\n", "\n")


def _decimal(frac: Fraction) -> str:
    return f"{float(frac):.4f}".rstrip("0").rstrip(".") if frac.denominator != 1 else str(frac.numerator)


def split(rows: list[dict], topic: str) -> tuple[list[dict], list[dict]]:
    """(dev, holdout): one row of every block of five goes to the holdout (a last, shorter block too
    when the draw falls inside it)."""
    dev, holdout = [], []
    for start in range(0, len(rows), BLOCK):
        block = rows[start:start + BLOCK]
        pick = random.Random(f"{SEED}:{topic}:{start // BLOCK}").randrange(BLOCK)
        for i, row in enumerate(block):
            (holdout if i == pick else dev).append(row)
    return dev, holdout


def build() -> tuple[list[dict], list[dict]]:
    dev, holdout = [], []
    for topic in TOPICS:
        path = HERE / "source" / f"{topic}.txt"
        if path.exists():
            d, h = split(read_source(path), topic)
            dev += d
            holdout += h
    return dev, holdout


def write(path: Path, rows: list[dict]) -> None:
    with open(path, "w", encoding="utf-8", newline="") as fh:
        w = csv.DictWriter(fh, COLUMNS, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


if __name__ == "__main__":
    dev, holdout = build()
    write(HERE / "dev.csv", dev)
    write(HERE / "holdout.csv", holdout)
    print(f"dev {len(dev)} rows, holdout {len(holdout)} rows", file=sys.stderr)
