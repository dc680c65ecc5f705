"""Issue 20: ``cgsolve exam`` writes each variant it chose as ``problems/ID@SEED.toml`` and
``cgsolve grade`` reads it instead of searching again from the seed; a file that is not what the
seed's generator writes (edited by hand) is refused, and so is one whose original is missing.
Reading the files gives the same bytes of graded.csv as searching again."""

import csv
import io
import shutil
from pathlib import Path

import pytest

from solver.cli import main
from solver.grading import batch
from solver.grading.variants import is_variant_text, variant_text
from solver.problem import load_problem

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = [ROOT / "problems" / f"{n}.toml" for n in ("vectors-slides-operations", "lambert-abc")]


def _rows(path: Path) -> list[dict]:
    return list(csv.DictReader(io.StringIO(path.read_bytes().decode("utf-8-sig"))))


@pytest.fixture(scope="module")
def exam(tmp_path_factory) -> Path:
    tmp = tmp_path_factory.mktemp("exam")
    roster = tmp / "roster.csv"
    roster.write_text("student\nSV01\nSV02\n", encoding="utf-8")
    assert main(["exam", *map(str, PROBLEMS), "--roster", str(roster), "--seed", "7", "-o", str(tmp / "exam"),
                 "--no-pdf", "--lang", "en"]) == 0
    # answers: |a| as 5 for every student (right only where the variant's a has length 5), I as 2
    rows = _rows(tmp / "exam" / "answers.csv")
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(["student", "problem", "part", "answer"])
    for r in rows:
        w.writerow([r["student"], r["problem"], r["part"], {"len_a": "5", "I": "2", "cross": "(1; 2; 3)"}.get(r["part"], "")])
    (tmp / "filled.csv").write_text(buf.getvalue(), encoding="utf-8")
    return tmp


def _grade(folder: Path, problems: Path, out: str) -> tuple[int, bytes]:
    code = main(["grade", str(folder / "filled.csv"), "--problems", str(problems), "-o", str(folder / out),
                 "--lang", "en"])
    return code, (folder / out).read_bytes()


def _variant_files(problems: Path) -> list[Path]:
    return sorted(p for p in problems.glob("*@*.toml"))


def test_the_exam_writes_each_variant_as_the_variants_command_does(exam):
    files = _variant_files(exam / "exam" / "problems")
    used = {r["problem"] for r in _rows(exam / "exam" / "answers.csv")}
    assert {f.stem for f in files} == used and len(used) == 4      # 2 students × 2 problems
    for f in files:
        name, seed = f.stem.split("@")
        assert f.read_text(encoding="utf-8") == variant_text(load_problem(ROOT / "problems" / f"{name}.toml"), int(seed))


def test_grade_reads_the_files_and_gives_the_bytes_a_search_gives(exam, monkeypatch, tmp_path):
    searched = tmp_path / "originals"          # the same folder without the variant files: every variant searched
    searched.mkdir()
    for p in PROBLEMS:
        shutil.copy(exam / "exam" / "problems" / p.name, searched / p.name)
    code_search, by_search = _grade(exam, searched, "searched.csv")
    monkeypatch.setattr(batch, "make_variant", lambda *a: pytest.fail("a variant with a file was searched for"))
    code_files, by_files = _grade(exam, exam / "exam" / "problems", "read.csv")
    assert code_search == code_files == 0
    assert by_files == by_search
    verdicts = {r["verdict"] for r in _rows(exam / "read.csv")}
    assert verdicts <= {"correct", "incorrect", "missing", "partial"} and "missing" in verdicts


def _copy_exam_problems(exam: Path, to: Path) -> Path:
    shutil.copytree(exam / "exam" / "problems", to)
    return to


@pytest.mark.allow_error          # a refused variant file's rows are graded `error`, saying why
@pytest.mark.parametrize("edit", [
    lambda t: t.replace("\na = [", "\na = [1", 1),                                   # a number changed
    lambda t: t + "\n# checked by hand\n",                                            # even a comment
    lambda t: t.replace('en = "', 'en = "Exam: ', 1),                                 # the title
])
def test_a_hand_edited_variant_file_is_refused_on_its_rows_only(exam, tmp_path, edit):
    problems = _copy_exam_problems(exam, tmp_path / "problems")
    target = next(f for f in _variant_files(problems) if f.stem.startswith("vectors"))
    text = target.read_text(encoding="utf-8")
    assert edit(text) != text
    target.write_text(edit(text), encoding="utf-8")
    code, _ = _grade(exam, problems, "edited.csv")
    rows = _rows(exam / "edited.csv")
    mine = [r for r in rows if r["problem"] == target.stem]
    others = [r for r in rows if r["problem"] != target.stem]
    assert code == 1 and mine and all(r["verdict"] == "error" for r in mine)
    assert f"the variant file {target} is not variant {target.stem.split('@')[1]} of vectors-slides-operations" \
        in mine[0]["feedback"]
    assert all(r["verdict"] != "error" for r in others)


@pytest.mark.allow_error          # a refused variant file's rows are graded `error`, saying why
def test_a_variant_file_is_checked_whatever_its_file_name(exam, tmp_path):
    """A variant's id in a file named otherwise is still a variant: checked, not taken as it is."""
    problems = _copy_exam_problems(exam, tmp_path / "problems")
    target = next(f for f in _variant_files(problems) if f.stem.startswith("lambert"))
    text = target.read_text(encoding="utf-8")
    target.unlink()
    (problems / "mine.toml").write_text(text + "# edited\n", encoding="utf-8")
    code, _ = _grade(exam, problems, "renamed.csv")
    mine = [r for r in _rows(exam / "renamed.csv") if r["problem"] == target.stem]
    assert code == 1 and all(r["verdict"] == "error" for r in mine)


@pytest.mark.allow_error          # a refused variant file's rows are graded `error`, saying why
def test_a_variant_file_without_its_original_is_refused(exam, tmp_path):
    problems = _copy_exam_problems(exam, tmp_path / "problems")
    (problems / "lambert-abc.toml").unlink()
    code, _ = _grade(exam, problems, "orphan.csv")
    rows = _rows(exam / "orphan.csv")
    lambert = [r for r in rows if r["problem"].startswith("lambert-abc@")]
    assert code == 1 and lambert and all(r["verdict"] == "error" for r in lambert)
    assert "which is not in the problems folder" in lambert[0]["feedback"]
    assert all(r["verdict"] != "error" for r in rows if r["problem"].startswith("vectors"))


@pytest.mark.allow_error          # a refused variant file's rows are graded `error`, saying why
def test_the_refusal_in_vietnamese_has_no_english(exam, tmp_path):
    problems = _copy_exam_problems(exam, tmp_path / "problems")
    target = next(f for f in _variant_files(problems) if f.stem.startswith("vectors"))
    target.write_text(target.read_text(encoding="utf-8") + "#\n", encoding="utf-8")
    main(["grade", str(exam / "filled.csv"), "--problems", str(problems), "-o", str(tmp_path / "vi.csv")])
    feedback = next(r["feedback"] for r in _rows(tmp_path / "vi.csv") if r["problem"] == target.stem)
    words = feedback.replace(str(target), "").replace("vectors-slides-operations", "")
    assert "không chấm được" in words and "đề số" in words
    assert not {"the", "variant", "file", "edited", "seed", "exam"} & set(words.replace(":", " ").split())


def test_a_try_of_the_generator_is_told_from_any_other_text():
    problem = load_problem(PROBLEMS[1])
    text = variant_text(problem, 11)
    assert is_variant_text(problem, 11, text)
    assert not is_variant_text(problem, 12, text)                   # another seed's generator
    assert not is_variant_text(problem, 11, text.replace("kd = ", "kd = 1", 1) if "kd = " in text else text + " ")
    assert not is_variant_text(problem, 11, text.replace("\n", "\r\n"))


def test_a_file_the_exam_wrote_is_known_by_its_digest_without_replaying_its_seed(exam, monkeypatch):
    """The digest line an exam writes lets grade skip the replay of the seed's tries (about 2 ms a
    file); the hand edits above change the text under it, so they are replayed and refused."""
    from solver.grading import variants
    code_before, before = _grade(exam, exam / "exam" / "problems", "read-first.csv")
    monkeypatch.setattr(variants, "_tries", lambda *a: pytest.fail("a file with its digest was replayed"))
    code, by_digest = _grade(exam, exam / "exam" / "problems", "by-digest.csv")
    assert code == code_before == 0 and by_digest == before


def test_a_variant_file_without_its_digest_line_is_replayed_and_read(exam, tmp_path):
    """A file written before the digest line (or with that line cut off) is checked as before."""
    problems = _copy_exam_problems(exam, tmp_path / "problems")
    for f in _variant_files(problems):
        text = f.read_text(encoding="utf-8")
        cut = text[:text.rindex("# sha256: ")]
        assert cut != text and "sha256" not in cut
        f.write_text(cut, encoding="utf-8")
    code, by_replay = _grade(exam, problems, "no-digest.csv")
    _, by_digest = _grade(exam, exam / "exam" / "problems", "with-digest.csv")
    assert code == 0 and by_replay == by_digest


def test_a_digest_is_of_the_text_its_seed_and_its_original():
    problem = load_problem(PROBLEMS[1])
    text = variant_text(problem, 11)
    body, line = text[:text.rindex("# sha256: ")], text[text.rindex("# sha256: "):]
    assert is_variant_text(problem, 11, text) and is_variant_text(problem, 11, body)
    other = load_problem(PROBLEMS[0])
    from solver.grading.variants import _unsigned
    assert _unsigned(problem, 11, text) == (body, True)
    assert _unsigned(problem, 12, text)[1] is False                 # another seed
    assert _unsigned(other, 11, text)[1] is False                   # another original
    edited = body.replace("kd = ", "kd = 1", 1) if "kd = " in body else body + "#\n"
    assert _unsigned(problem, 11, edited + line) == (edited, False)
    assert not is_variant_text(problem, 11, edited + line)          # replayed: not a try's text
