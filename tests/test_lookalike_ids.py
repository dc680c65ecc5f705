"""Issue 19, defence in depth: look-alike student ids are one student or refused; each problem
of an exam draws its own seed and two students share a paper only when a problem has fewer
variants than students; ``solve``'s text output escapes terminal control sequences."""

from __future__ import annotations

import unicodedata
from pathlib import Path

import pytest

from solver.classroom import exam as E
from solver.cli import main
from solver.errors import ProblemError
from solver.grading.batch import grade_file
from solver.grading.classfile import student_id

ROOT = Path(__file__).resolve().parents[1]
LAMBERT = ROOT / "problems" / "lambert-abc.toml"
NFC = unicodedata.normalize("NFC", "Nguyễn01")
NFD = unicodedata.normalize("NFD", "Nguyễn01")

# each pair looks the same on a screen and differs as text
LOOK_ALIKES = {
    "nfc-nfd": (NFC, NFD),
    "zero-width-space": ("SV01", "SV\u200b01"),
    "bom-inside": ("SV01", "\ufeffSV01"),
    "fullwidth-digits": ("SV01", "SV\uff10\uff11"),
    "rlo-at-start": ("SV01", "\u202eSV01"),
}


def test_the_pairs_really_differ_as_text():
    assert all(a != b for a, b in LOOK_ALIKES.values())


@pytest.mark.parametrize("pair", LOOK_ALIKES, ids=list(LOOK_ALIKES))
def test_look_alike_ids_in_a_roster_are_refused(tmp_path, pair):
    first, second = LOOK_ALIKES[pair]
    roster = tmp_path / "roster.csv"
    roster.write_text(f"student\n{first}\n{second}\n", encoding="utf-8")
    with pytest.raises(ProblemError, match="line 3") as err:
        E.read_roster(roster)
    assert "already on line 2" in str(err.value) or "invisible character" in str(err.value)


@pytest.mark.parametrize("sid", ["SV\u200b01", "\u202eSV01", "\ufeffSV01", "SV01\u2066"])
def test_an_invisible_character_in_a_roster_id_is_refused_on_its_own(tmp_path, sid):
    roster = tmp_path / "roster.csv"
    roster.write_text(f"student\nSV00\n{sid}\n", encoding="utf-8")
    with pytest.raises(ProblemError, match=r"line 3.*invisible character \(U\+"):
        E.read_roster(roster)


def test_a_decomposed_vietnamese_id_alone_is_kept_as_written(tmp_path):
    roster = tmp_path / "roster.csv"
    roster.write_text(f"student\n{NFD}\n", encoding="utf-8")
    (student,), _ = E.read_roster(roster)
    assert student.id == NFD


def test_student_id_folds_every_look_alike_to_one():
    for a, b in LOOK_ALIKES.values():
        assert student_id(a) == student_id(b)
    assert student_id("SV01") == "SV01" and student_id("sv01") == "sv01"      # case stays: two students


def test_look_alike_ids_in_a_class_file_are_one_student(tmp_path):
    # SV01's rows typed five ways: one student with both answers (I = (7 + √2)/4, N = (1, 1, 1) by
    # the slides' Lambert example), not five students of one row each
    rows = ["student,problem,part,answer",
            "SV01,lambert-abc,I,(7+sqrt(2))/4",
            "SV\u200b01,lambert-abc,N,\"(1; 1; 1)\"",
            "\u202eSV01,lambert-abc,n,\"(1; 1; 1)/sqrt(3)\"",
            "SV\uff10\uff11,lambert-abc,cos.1,(7+sqrt(2))/9",
            f"{NFC},lambert-abc,I,(7+sqrt(2))/4",
            f"{NFD},lambert-abc,N,\"(1; 1; 1)\""]
    answers = tmp_path / "answers.csv"
    answers.write_text("\n".join(rows) + "\n", encoding="utf-8")
    problems = tmp_path / "problems"
    problems.mkdir()
    (problems / "lambert-abc.toml").write_bytes(LAMBERT.read_bytes())
    summary = grade_file(str(answers), str(problems), str(tmp_path / "graded.csv"))
    assert sorted(summary.students) == sorted(["SV01", NFC])
    assert summary.students["SV01"][0] == 4 and summary.students[NFC][0] == 2
    graded = (tmp_path / "graded.csv").read_text(encoding="utf-8-sig")
    assert "SV\u200b01" in graded and NFD in graded          # the output keeps every cell as written


# --- the exam's seeds ----------------------------------------------------------------------------

def test_each_problem_draws_its_own_seed():
    a = [E.student_seed(1, f"S{k}", 0, "lambert-abc") for k in range(50)]
    b = [E.student_seed(1, f"S{k}", 0, "backface-pyramid-p555") for k in range(50)]
    assert all(x != y for x, y in zip(a, b))
    assert max(a + b) >= 10 ** 6          # not taken mod 10⁶: a million seeds met at 1000 students 39 % of the time


def test_two_students_never_share_a_variant_while_the_problem_has_more(tmp_path, monkeypatch, capsys):
    # a problem with 3 variants (by their numbers) and 5 students: 3 distinct, said in the summary;
    # with 8 variants and 5 students every student has their own
    originals, _ = E.load_originals([LAMBERT])
    students = [E.Student(f"SV{k}", "", k + 2) for k in range(5)]
    real = E.make_variant

    def few(kinds):
        def make(problem, seed, *original):
            return real(problem, seed % kinds + 1, *original)   # seeds fold onto `kinds` real variants
        return make
    monkeypatch.setattr(E, "make_variant", few(3))
    plan = E.plan_exam(originals, students, 7, "vi")
    assert plan.distinct_variants() == {"lambert-abc": 3}
    monkeypatch.setattr(E, "make_variant", few(8))
    plan = E.plan_exam(originals, students, 7, "vi")
    numbers = [E.variant_numbers(plan.variants[plan.assigned[s.id][0]].problem) for s in students]
    assert len(set(numbers)) == 5 and plan.distinct_variants() == {"lambert-abc": 5}


def test_the_exam_summary_says_how_many_distinct_variants(tmp_path, capsys):
    roster = tmp_path / "roster.csv"
    roster.write_text("student\nSV01\nSV02\nSV03\n", encoding="utf-8")
    code = main(["exam", str(LAMBERT), "--roster", str(roster), "--seed", "3", "-o", str(tmp_path / "e"), "--no-pdf"])
    out = capsys.readouterr().out
    assert code == 0 and "lambert-abc: 3 distinct variants for 3 students" in out


# --- solve's text output on a terminal -------------------------------------------------------------

def test_solve_text_escapes_terminal_control_sequences(tmp_path, capsys):
    text = LAMBERT.read_text(encoding="utf-8").replace(
        'en = "Lambert shading of triangle ABC"', 'en = "ABC \\u001b]0;pwned\\u0007 \\u001b[2J \\u202e evil"')
    path = tmp_path / "p.toml"
    path.write_text(text, encoding="utf-8")
    assert main(["solve", str(path), "--lang", "en"]) == 0
    out = capsys.readouterr().out
    assert "\x1b" not in out and "\x07" not in out and "\u202e" not in out
    assert "\\x1b]0;pwned\\x07" in out and "\\u202e evil" in out
