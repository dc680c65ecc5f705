"""Lay the hand-written sources of the second corpus out as dev.csv and holdout.csv (issue 17).

    python tests/data/corpus2/build.py

Each ``source/<topic>.txt`` line is ``problem | part | answer | teacher_score | reason`` (lines
starting with ``#`` are the hand values the rows were scored against; an answer may itself hold
" | ", so the first two fields are cut from the left and the last two from the right; ``\\n`` in
an answer is a line break, as a table's rows are written). Rows are numbered per topic in the
order written, ``c2-<topic>-NNNN``. The split is stratified by topic and stable: in each topic,
every run of four consecutive rows sends one row, drawn with
``random.Random("corpus2:<topic>:<run>")``, to the holdout (a last, shorter run only when the
draw falls inside it), so appending rows never moves a row from one side to the other. Nothing
here grades anything.
"""

from __future__ import annotations

import csv
import random
from pathlib import Path

HERE = Path(__file__).resolve().parent
COLUMNS = ["id", "problem", "part", "answer", "teacher_score", "reason"]
RUN = 4


def read_source(path: Path) -> list[dict]:
    rows = []
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        problem, part, rest = line.split(" | ", 2)
        answer, score, reason = rest.rsplit(" | ", 2)
        float(score)                        # a malformed line fails the build here, with its number
        rows.append({"problem": problem.strip(), "part": part.strip(),
                     "answer": answer.replace("\\n", "\n"), "teacher_score": score.strip(),
                     "reason": reason.strip()})
    return rows


def split(topic: str, rows: list[dict]) -> tuple[list[dict], list[dict]]:
    dev, holdout = [], []
    for number, row in enumerate(rows, 1):
        row["id"] = f"c2-{topic}-{number:04d}"
    for start in range(0, len(rows), RUN):
        run = rows[start:start + RUN]
        pick = random.Random(f"corpus2:{topic}:{start // RUN}").randrange(RUN)
        for i, row in enumerate(run):
            (holdout if i == pick else dev).append({c: row[c] for c in COLUMNS})
    return dev, holdout


def build() -> tuple[list[dict], list[dict]]:
    dev, holdout = [], []
    for path in sorted((HERE / "source").glob("*.txt")):
        d, h = split(path.stem, read_source(path))
        dev += d
        holdout += h
    return dev, holdout


def write(name: str, rows: list[dict]) -> None:
    with open(HERE / f"{name}.csv", "w", encoding="utf-8", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=COLUMNS, lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)


if __name__ == "__main__":
    dev, holdout = build()
    write("dev", dev)
    write("holdout", holdout)
    print(f"dev {len(dev)} rows, holdout {len(holdout)} rows")
