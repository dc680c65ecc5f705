"""The class report of an exam of variants: every student's own variant of one exercise counts
as one problem, part by part — also for a depth buffer, whose variants probe other pixels (the
part ``z.P1.3,1`` of one student is the part ``z.P1.0,0`` of another: the first probed pixel)."""

import csv
from pathlib import Path

from lxml import html as lxml_html

from solver.cli import main

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = str(ROOT / "problems")

# zbuffer-two-planes-pixel@1: P1: x + y + 3z − 13 = 0, P2: −x + y + 4z − 5 = 0, pixels (3, 1), (6, 2)
#   z.P1 = (13 − x − y)/3: (3, 1) → 3, (6, 2) → 5/3;  z.P2 = (5 + x − y)/4: (3, 1) → 7/4, (6, 2) → 9/4
#   seen: (3, 1) P2 (7/4 < 3), (6, 2) P1 (5/3 < 9/4)
# zbuffer-two-planes-pixel@2: P1: 2x + y + 4z − 12 = 0, P2: −x + y + 3z − 4 = 0, pixels (0, 0), (3, 1)
#   z.P1 = (12 − 2x − y)/4: (0, 0) → 3, (3, 1) → 5/4;  z.P2 = (4 + x − y)/3: (0, 0) → 4/3, (3, 1) → 2
#   seen: (0, 0) P2, (3, 1) P1
# S2 writes z.P1 at its first pixel as 2 (wrong): that place has facility 1/2, every other 1.
V1, V2 = "zbuffer-two-planes-pixel@1", "zbuffer-two-planes-pixel@2"
CLASS = [
    ("S1", V1, "z.P1.3,1", "3"), ("S1", V1, "z.P2.3,1", "7/4"), ("S1", V1, "visible.3,1", "P2"),
    ("S1", V1, "z.P1.6,2", "5/3"), ("S1", V1, "z.P2.6,2", "9/4"), ("S1", V1, "visible.6,2", "P1"),
    ("S2", V2, "z.P1.0,0", "2"), ("S2", V2, "z.P2.0,0", "4/3"), ("S2", V2, "visible.0,0", "P2"),
    ("S2", V2, "z.P1.3,1", "5/4"), ("S2", V2, "z.P2.3,1", "2"), ("S2", V2, "visible.3,1", "P1"),
]


def _graded(tmp_path, lang):
    tmp_path.mkdir(exist_ok=True)
    answers = tmp_path / "answers.csv"
    with answers.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["student", "problem", "part", "answer"])
        w.writerows(CLASS)
    report = tmp_path / "report"
    main(["grade", str(answers), "--problems", PROBLEMS, "-o", str(tmp_path / "graded.csv"),
          "--lang", lang, "--report", str(report)])
    return report


def _rows(path: Path) -> list[dict]:
    with path.open(encoding="utf-8-sig", newline="") as fh:
        return list(csv.DictReader(fh))


def test_depth_buffer_variants_are_one_item_per_probed_pixel(tmp_path):
    report = _graded(tmp_path, "en")
    stats = {r["part"]: r for r in _rows(report / "stats.csv")}
    assert sorted(stats) == sorted(f"{q}.#{k}" for k in (0, 1) for q in ("z.P1", "z.P2", "visible"))
    assert all(r["problem"] == "zbuffer-two-planes-pixel" and r["n"] == "2" and r["missing"] == "0"
               for r in stats.values())
    assert stats["z.P1.#0"]["facility"] == "0.5" and stats["z.P1.#0"]["incorrect"] == "1"
    assert all(stats[p]["facility"] == "1" for p in stats if p != "z.P1.#0")
    book = {r["student"]: r for r in _rows(report / "gradebook.csv")}
    assert (book["S1"]["total"], book["S2"]["total"]) == ("6", "5")


def test_a_probed_pixel_is_named_by_its_place_in_each_language(tmp_path):
    for lang, first, second in (("en", "z of P1 at pixel no. 1", "the surface seen at pixel no. 2"),
                                ("vi", "z của P1 tại điểm ảnh thứ 1", "mặt nhìn thấy tại điểm ảnh thứ 2")):
        report = _graded(tmp_path / lang, lang)
        text = lxml_html.parse(str(report / "index.html")).getroot().text_content()
        assert first in text and second in text
        assert ".#0" not in text and ".#1" not in text        # the place is a word, not a path
