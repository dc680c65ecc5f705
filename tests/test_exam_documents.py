"""The exam's papers and key in the real tools: Debian's Chromium through Playwright (offline:
no console error, no request, every <math> rendered) and lualatex read back with pdftotext.
Student ids and names from a hostile roster land inside exam/papers/ and print literally."""

import csv
import io
import os
import shutil
import subprocess
import unicodedata
from pathlib import Path

import pytest

from solver.classroom.files import sheet_name
from solver.cli import main
from test_report_html import MATH_BOXES, _open, browser  # noqa: F401 - the shared offline browser

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = [ROOT / "problems" / f"{n}.toml" for n in ("vectors-slides-operations", "lambert-abc")]
HOSTILE = [("../../x", "Nguyễn Thị Ánh Tuyết"), ("CON", "Trần Đức Bảo & 100% {x} $y #1 _z"),
           ("<script>alert(1)</script>", "<img src=x onerror=alert(2)>"), (r"\input{/etc/passwd}", r"\write18{touch x}"),
           ("N_A", "x_1 y_B")]        # no symbol reading: N_A is no N with index A


def _roster(tmp_path, students) -> Path:
    import csv
    path = tmp_path / "roster.csv"
    with open(path, "w", encoding="utf-8", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["student", "name"])
        w.writerows(students)
    return path


def _exam(tmp_path, students, pdf: bool) -> Path:
    out = tmp_path / "exam"
    code = main(["exam", *map(str, PROBLEMS), "--roster", str(_roster(tmp_path, students)), "--seed", "11",
                 "-o", str(out), *([] if pdf else ["--no-pdf"])])
    assert code == 0
    return out


def _files(tmp_path) -> set[str]:
    return {str(p.relative_to(tmp_path)) for p in tmp_path.rglob("*") if p.is_file()}


def _variant_files(out: Path) -> set[str]:
    """Each variant answers.csv names, as the exam writes it: problems/ID@SEED.toml."""
    import csv
    with (out / "answers.csv").open(encoding="utf-8-sig", newline="") as fh:
        return {f"exam/problems/{row['problem']}.toml" for row in csv.DictReader(fh)}


def test_hostile_ids_write_inside_the_papers_folder(tmp_path):
    out = _exam(tmp_path, HOSTILE, pdf=False)
    names = {f"exam/papers/{sheet_name(sid)}.html" for sid, _ in HOSTILE}
    assert len(names) == len(HOSTILE)
    assert _files(tmp_path) == {"roster.csv", "exam/.cgsolve-exam", "exam/answers.csv", "exam/key.html",
                                "exam/problems/vectors-slides-operations.toml", "exam/problems/lambert-abc.toml"} | names \
        | _variant_files(out)
    for p in (out / "papers").iterdir():
        assert p.resolve().parent == (out / "papers").resolve()


def test_papers_and_key_render_offline_and_print_names_literally(browser, tmp_path):
    out = _exam(tmp_path, HOSTILE, pdf=False)
    for sid, name in HOSTILE:
        page, seen = _open(browser, out / "papers" / f"{sheet_name(sid)}.html")
        assert seen == {"requests": [], "errors": [], "dialogs": []}
        assert page.evaluate("document.querySelectorAll('script, img').length") == 0
        assert page.evaluate("document.querySelector('td.student').textContent") == sid
        assert page.evaluate("document.querySelector('td.name').textContent") == name
        assert page.evaluate("document.querySelectorAll('.answer-box').length") == 7 + 6
        assert page.evaluate("document.querySelectorAll('math').length") >= 2      # a, b; k_d
        assert page.evaluate(MATH_BOXES) == 0, "a <math> element has no rendered box"
        page.close()
    page, seen = _open(browser, out / "key.html")
    assert seen == {"requests": [], "errors": [], "dialogs": []}
    cells = page.evaluate("Array.from(document.querySelector('table.boxes').tBodies[0].rows).map(r => r.cells[0].textContent + '|' + r.cells[1].textContent)")
    assert cells == [f"{sid}|{name}" for sid, name in HOSTILE]
    # one worked solution per distinct variant: each variant of answers.csv is in exactly one
    solved = page.evaluate("Array.from(document.querySelectorAll('.key-entry')).map(e => e.dataset.variants)")
    used = {r["problem"] for r in csv.DictReader(io.StringIO((out / "answers.csv").read_text(encoding="utf-8-sig")))}
    assert sorted(v for ids in solved for v in ids.split()) == sorted(used)
    assert page.evaluate("document.querySelectorAll('article').length") == len(solved)
    assert page.evaluate(MATH_BOXES) == 0
    page.close()


def _need(tool):
    if shutil.which(tool) is None:
        if os.environ.get("CI"):
            pytest.fail(f"CI needs {tool} for the PDF test")
        pytest.skip(f"{tool} is not installed")


def _pdf_text(path: Path) -> str:
    text = subprocess.run(["pdftotext", str(path), "-"], capture_output=True, text=True, check=True).stdout
    return " ".join(unicodedata.normalize("NFC", text).split())


def test_pdf_papers_and_key_print_the_roster_literally_and_tex_writes_nothing(tmp_path, monkeypatch):
    for tool in ("lualatex", "pdftotext"):
        _need(tool)
    monkeypatch.chdir(tmp_path)
    students = [HOSTILE[3], HOSTILE[1]]               # \input{/etc/passwd}; TeX's specials in a Vietnamese name
    out = _exam(tmp_path, students, pdf=True)
    stems = [sheet_name(sid) for sid, _ in students]
    assert _files(tmp_path) == {"roster.csv", "exam/.cgsolve-exam", "exam/answers.csv", "exam/key.html", "exam/key.pdf",
                                "exam/problems/vectors-slides-operations.toml", "exam/problems/lambert-abc.toml",
                                *(f"exam/papers/{s}.{ext}" for s in stems for ext in ("html", "pdf"))} | _variant_files(out)
    for (sid, name), stem in zip(students, stems):
        text = _pdf_text(out / "papers" / f"{stem}.pdf")
        assert f"Mã số: {sid}" in text and f"Họ và tên: {name}" in text
        assert "Bài 1." in text and "1.1 |a|" in text and "Lời giải" not in text
        assert "root:" not in text                      # /etc/passwd was printed as a name, not read
        others = [o for o, _ in students if o != sid]
        assert all(f"Mã số: {o}" not in text for o in others)     # one TeX run for all, cut per student
    key = _pdf_text(out / "key.pdf")
    assert "Đáp án" in key and "Lời giải" in key and students[0][0] in key and "root:" not in key


def _text(path: Path) -> bytes:
    return subprocess.run(["pdftotext", str(path), "-"], capture_output=True, check=True).stdout


def test_pdfs_typeset_many_a_run_read_as_one_a_run_and_the_same_bytes_with_two_jobs(tmp_path, monkeypatch):
    """Issue 20: papers typeset PDF_BATCH a TeX run (here 2) and cut per student, the key's worked
    solutions KEY_CHUNK a run (here 2) and joined, two runs at once: each paper's text is what a
    run of that paper alone prints, the key's what one run of the whole key prints, and --jobs 2
    writes the bytes of --jobs 1."""
    for tool in ("lualatex", "pdftotext"):
        _need(tool)
    from solver.classroom import exam as E, paper, pdfs
    from solver.report.render_latex import compile_pdf
    monkeypatch.setattr(pdfs, "PDF_BATCH", 2)
    monkeypatch.setattr(paper, "KEY_CHUNK", 2)
    roster = _roster(tmp_path, [("SV01", "An"), ("SV02", "Nguyễn Thị Ánh Tuyết"), ("SV03", "Chi")])
    out = {}
    for jobs in (1, 2):
        assert main(["exam", str(PROBLEMS[0]), "--roster", str(roster), "--seed", "11", "-o",
                     str(tmp_path / f"exam{jobs}"), "--jobs", str(jobs)]) == 0
        out[jobs] = {p.relative_to(tmp_path / f"exam{jobs}").as_posix(): p.read_bytes()
                     for p in sorted((tmp_path / f"exam{jobs}").rglob("*.pdf"))}
    assert list(out[1]) == ["key.pdf", "papers/SV01.pdf", "papers/SV02.pdf", "papers/SV03.pdf"] and out[1] == out[2]
    plan = E.plan_exam(E.load_originals(PROBLEMS[:1])[0], E.read_roster(roster)[0], 11, "vi")
    for student in plan.students:
        alone = tmp_path / f"alone-{student.id}.pdf"
        alone.write_bytes(paper.paper_pdf(paper.paper_document(plan, student)))
        assert _text(tmp_path / "exam1" / "papers" / f"{student.id}.pdf") == _text(alone)
    _, tex, files = paper.render_key(plan)                  # the whole key, one TeX run
    (tmp_path / "key-one-run.pdf").write_bytes(compile_pdf(tex, files, runs=1))
    whole, parts = _text(tmp_path / "key-one-run.pdf"), _text(tmp_path / "exam1" / "key.pdf")
    assert whole == parts and "Bài 1 · đề số" in parts.decode()


def test_a_paper_tex_cannot_typeset_costs_only_its_own_pdf(tmp_path, monkeypatch, capsys):
    """Papers are typeset many to a TeX run; a run that fails is retried paper by paper, so the
    other students' papers and the key are still written, and the one that failed is named."""
    for tool in ("lualatex", "pdftotext"):
        _need(tool)
    from solver.classroom import paper
    body = paper.ExamLatexRenderer._paper_body

    def broken_for_sv02(self, p):
        return body(self, p) + ("\\undefinedcommandforthetest\n" if p.student == "SV02" else "")
    monkeypatch.setattr(paper.ExamLatexRenderer, "_paper_body", broken_for_sv02)
    monkeypatch.chdir(tmp_path)
    roster = tmp_path / "roster.csv"
    roster.write_text("student,name\nSV01,An\nSV02,Bình\nSV03,Chi\n", encoding="utf-8")
    code = main(["exam", str(PROBLEMS[0]), "--roster", str(roster), "--seed", "5", "-o", "exam"])
    assert code == 1 and "SV02" in capsys.readouterr().err
    papers = tmp_path / "exam" / "papers"
    assert sorted(p.name for p in papers.glob("*.pdf")) == ["SV01.pdf", "SV03.pdf"]
    assert "Mã số: SV03" in _pdf_text(papers / "SV03.pdf") and (tmp_path / "exam" / "key.pdf").exists()
