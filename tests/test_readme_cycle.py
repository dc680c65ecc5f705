"""The README's class cycle, run as written: its `cgsolve` commands in order (the `lp`,
spreadsheet and browser lines are a person's work: the answers are typed in from the key, one
row with a named wrong rule), then the report's files and links are checked."""

import csv
import io
import shlex
import shutil
from pathlib import Path

from lxml import html

from solver.cli import main
from test_exam import _fill, _key_answers

ROOT = Path(__file__).resolve().parents[1]


def _cycle_commands() -> list[list[str]]:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    block = text.split("The whole cycle, from the exam to the class report, in five commands:", 1)[1]
    block = block.split("```sh", 1)[1].split("```", 1)[0]
    lines = [ln.split("  #", 1)[0].strip() for ln in block.strip().splitlines()]
    assert len(lines) == 5
    return [shlex.split(ln) for ln in lines]


def test_the_readme_cycle_runs_from_exam_to_report(tmp_path, monkeypatch):
    commands = _cycle_commands()
    exam, _, _, grade, _ = commands
    assert exam[0] == grade[0] == "cgsolve" and exam[1] == "exam" and grade[1] == "grade"
    shutil.copytree(ROOT / "problems", tmp_path / "problems")
    (tmp_path / "roster.csv").write_text("student,name\nSV01,Nguyễn Văn An\nSV02,Trần Thị Bình\n", encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    assert main(exam[1:] + ["--no-pdf"]) == 0            # the PDF papers are the TeX tests' concern

    key = _key_answers(Path("exam/key.html"))
    rows = list(csv.DictReader(io.StringIO(Path("exam/answers.csv").read_bytes().decode("utf-8-sig"))))
    assert {r["student"] for r in rows} == {"SV01", "SV02"}
    one_wrong = next(r for r in rows if r["student"] == "SV02" and r["problem"].startswith("lambert-abc@"))

    def answer(r, k):
        return "banana" if r is one_wrong else key[r["problem"]][k]
    Path("exam/answers.csv").write_text(_fill(rows, answer), encoding="utf-8-sig")

    assert main(grade[1:]) == 0
    graded = list(csv.DictReader(io.StringIO(Path("graded.csv").read_bytes().decode("utf-8-sig"))))
    assert [r["verdict"] for r in graded].count("correct") == len(rows) - 1
    page = html.fromstring(Path("report/index.html").read_bytes())
    links = [a.get("href") for a in page.iter("a") if not a.get("href", "#").startswith("#")]
    assert sorted(links) == ["students/SV01.html", "students/SV02.html"]
    assert all(Path("report", href).is_file() for href in links)
    assert "banana" in Path("report/students/SV02.html").read_text(encoding="utf-8")
