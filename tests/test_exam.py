"""``cgsolve exam``: the roster read as class files are, a variant per student that does not
depend on the roster's order, the papers' boxes, answers.csv, and the whole cycle: the key's
answers graded by ``cgsolve grade`` are all right, and seeded mistakes are named.

Expected values are worked out here by hand or with plain Python from each variant's own
numbers (|a|² from its a, N·L/|L| from its triangle and light, a face normal taken the wrong
way round), never read from the code under test."""

import csv
import io
import math
import re
import unicodedata
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from solver.classroom import exam as E
from solver.cli import main
from solver.errors import ProblemError, SolverError
from solver.grading import Grader
from solver.grading.batch import ProblemSet
from solver.grading.classfile import student_id
from solver.grading.variants import NoVariants, variant_text
from solver.grading.misconceptions import MISTAKES
from solver.problem import load_problem
from solver.report.document import AnswerBox, Text
from solver.report.render_text import TextRenderer
from solver.solve import solve
from test_hardening_classfile import cp1258_bytes  # Excel's Vietnamese CSV bytes

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = [ROOT / "problems" / f"{n}.toml" for n in ("vectors-slides-operations", "lambert-abc", "backface-pyramid-p555")]
# the parts the grader grades, by hand from DESIGN.md's part lists: vectors 7; Lambert with one far
# light N, n, L, cos θ, the diffuse term, I; the pyramid's five faces N, V, V·N, verdict, then the four sets
PARTS_PER_STUDENT = 7 + 6 + 5 * 4 + 4
SEED = 2026


def _roster(tmp_path, text: str, name="roster.csv", encoding="utf-8") -> Path:
    path = tmp_path / name
    path.write_bytes(cp1258_bytes(text) if encoding == "cp1258" else text.encode(encoding))
    return path


def _exam(tmp_path, roster: Path, out="exam", *extra, problems=PROBLEMS) -> tuple[int, Path]:
    folder = tmp_path / out
    code = main(["exam", *map(str, problems), "--roster", str(roster), "--seed", str(SEED), "-o", str(folder),
                 "--no-pdf", *extra])
    return code, folder


def _rows(path: Path) -> list[dict]:
    return list(csv.DictReader(io.StringIO(path.read_bytes().decode("utf-8-sig"))))


# --- the roster ----------------------------------------------------------------------------

def test_a_roster_is_read_as_spreadsheets_write_it(tmp_path):
    text = "Name;Student;email\r\nNguyễn Văn Đức;SV01;a@x\r\n;;\r\nTrần Thị Bé; SV02 ;b@x\r\n"
    for enc in ("utf-8-sig", "utf-16", "cp1258"):
        students, warnings = E.read_roster(_roster(tmp_path, text, f"r-{enc}.csv", enc))
        assert [(s.id, unicodedata.normalize("NFC", s.name)) for s in students] == \
            [("SV01", "Nguyễn Văn Đức"), ("SV02", "Trần Thị Bé")]
        assert [s.line for s in students] == [2, 4]          # the blank ';;' row is no student
        assert bool(warnings) == (enc == "cp1258")            # a guessed encoding is said
    students, _ = E.read_roster(_roster(tmp_path, "student\nA\nB\n"))
    assert [(s.id, s.name) for s in students] == [("A", ""), ("B", "")]


@pytest.mark.parametrize("text, where, reason", [
    ("student,name\nA,x\n,y\n", "line 3", "empty student id"),
    ("student,name\nA,x\nB,y\nA,z\n", "line 4", "'A' is already on line 2"),
    ("student\nA\n=HYPERLINK(1)\n", "line 3", "starts with '='"),
    ("student\nA\n" + "x" * 121 + "\n", "line 3", "121 characters"),
    ("student,name\nA," + "n" * 201 + "\n", "line 2", "name of 201 characters"),
    ("student\nA\x07b\n", "line 2", "control character"),
    ("name\nA\n", "student", "missing column 'student'"),
    ("student\n", "", "no students"),
])
def test_a_bad_roster_row_is_one_message_naming_its_line(tmp_path, capsys, text, where, reason):
    path = _roster(tmp_path, text)
    with pytest.raises(ProblemError) as err:
        E.read_roster(path)
    assert err.value.field == where and reason in err.value.reason
    code, folder = _exam(tmp_path, path)
    lines = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and reason in lines[0] and str(path) in lines[0]
    assert not folder.exists()                         # refused before any work


def test_a_roster_is_bounded_in_students_and_bytes(tmp_path, monkeypatch):
    many = _roster(tmp_path, "student\n" + "".join(f"S{k}\n" for k in range(1001)))
    with pytest.raises(ProblemError, match="1,001 students"):
        E.read_roster(many)
    monkeypatch.setattr(E, "MAX_ROSTER_BYTES", 100)
    with pytest.raises(ProblemError, match="roster too large"):
        E.read_roster(_roster(tmp_path, "student\n" + "x" * 200 + "\n"))


# --- seeds and variants --------------------------------------------------------------------

def test_a_students_seed_depends_on_the_exam_seed_and_the_id_only():
    seeds = {E.student_seed(SEED, f"SV{k:03d}") for k in range(200)}
    assert all(0 <= s < E.SEED_RANGE for s in seeds) and len(seeds) > 190
    assert E.student_seed(SEED, "SV001") == E.student_seed(SEED, "SV001")
    assert E.student_seed(SEED, "SV001") != E.student_seed(SEED + 1, "SV001")
    assert E.student_seed(SEED, "SV001", 1) != E.student_seed(SEED, "SV001", 0)


def test_a_seed_without_a_usable_variant_gives_way_to_the_next_derived_seed(monkeypatch):
    problem = load_problem(PROBLEMS[1])
    refused = E.student_seed(SEED, "SV01", 0, "lambert-abc")
    real = E.make_variant

    def make(p, seed, *searched):
        if seed == refused:
            raise SolverError(f"{p.id}: no non-degenerate variant found for seed {seed}")
        return real(p, seed)
    monkeypatch.setattr(E, "make_variant", make)
    v = E.variant_for(problem, SEED, "SV01", {})
    assert v.id == f"lambert-abc@{E.student_seed(SEED, 'SV01', 1, 'lambert-abc')}"
    monkeypatch.setattr(E, "make_variant", lambda p, s, *searched: (_ for _ in ()).throw(SolverError("none")))
    with pytest.raises(SolverError, match=f"no usable variant for student 'SV01' in {E.MAX_SEED_TRIES} seeds"):
        E.variant_for(problem, SEED, "SV01", {})


def test_a_topic_without_variants_is_one_message_and_no_files(tmp_path, capsys, monkeypatch):
    def none(p, seed, *searched):
        raise NoVariants(f"{p.id}: variants are not made for topic {p.topic}")
    monkeypatch.setattr(E, "make_variant", none)
    code, folder = _exam(tmp_path, _roster(tmp_path, "student\nA\nB\n"))
    lines = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and lines == [f"error: {p.stem}: variants are not made for topic {p.stem.split('-')[0]}"
                                   for p in PROBLEMS]           # every such problem named, each once
    assert not folder.exists()


def test_the_asked_parts_are_the_graded_ones():
    # by hand: a depth sort's tests, splits and acceptable orders are records (shown, not graded)
    sol = solve(load_problem(ROOT / "problems" / "depthsort-slides-scene.toml"))
    assert E.asked_parts(sol) == ["key.G", "key.T", "key.S", "sorted", "draw_order"]
    sol = solve(load_problem(PROBLEMS[1]))
    assert E.asked_parts(sol) == ["N", "n", "L.1", "cos.1", "diffuse.1", "I"]


def test_bad_problem_files_are_one_line_each(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text('id = "x"\ntopic = "nope"\n')
    twin = tmp_path / "twin.toml"
    twin.write_text(PROBLEMS[1].read_text())
    variant = tmp_path / "variant.toml"
    variant.write_text(PROBLEMS[1].read_text().replace('id = "lambert-abc"', 'id = "lambert-abc@3"'))
    roster = _roster(tmp_path, "student\nA\n")
    code = main(["exam", str(bad), str(PROBLEMS[1]), str(twin), str(variant), "--roster", str(roster), "--seed", "1",
                 "-o", str(tmp_path / "exam"), "--no-pdf"])
    lines = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(lines) == 3
    assert "bad.toml" in lines[0] and "unknown topic" in lines[0]
    assert "twin.toml" in lines[1] and "'lambert-abc'" in lines[1]
    assert "variant.toml" in lines[2] and "is a variant already" in lines[2]
    assert not (tmp_path / "exam").exists()


def test_no_tex_is_said_before_any_work(tmp_path, capsys, monkeypatch):
    import solver.report.render_latex as RL
    monkeypatch.setattr(RL.shutil, "which", lambda name: None)
    folder = tmp_path / "exam"
    code = main(["exam", str(PROBLEMS[0]), "--roster", str(_roster(tmp_path, "student\nA\n")), "--seed", "1",
                 "-o", str(folder)])
    err = capsys.readouterr().err
    assert code == 2 and "apt-get install texlive-luatex" in err and "--no-pdf" in err
    assert not folder.exists()


# --- the exam folder -----------------------------------------------------------------------

def test_answers_csv_is_the_grading_template_in_roster_order(tmp_path):
    code, folder = _exam(tmp_path, _roster(tmp_path, "student,name\nSV02,B\nSV01,A\nSV03,C\n"))
    assert code == 0
    data = (folder / "answers.csv").read_bytes()
    assert data.startswith(b"\xef\xbb\xbfstudent,name,problem,part,answer\r\n") and b"\r\n" in data
    rows = _rows(folder / "answers.csv")
    assert len(rows) == 3 * PARTS_PER_STUDENT and all(r["answer"] == "" for r in rows)
    assert {(r["student"], r["name"]) for r in rows} == {("SV01", "A"), ("SV02", "B"), ("SV03", "C")}
    order = list(dict.fromkeys(r["student"] for r in rows))
    assert order == ["SV02", "SV01", "SV03"]
    sv01 = [r for r in rows if r["student"] == "SV01"]
    problems = list(dict.fromkeys(r["problem"] for r in sv01))
    # SV01 comes first by id, so nothing is taken yet: each problem's first derived seed, its own per problem
    assert problems == [f"{pid}@{E.student_seed(SEED, 'SV01', 0, pid)}"
                        for pid in ("vectors-slides-operations", "lambert-abc", "backface-pyramid-p555")]
    assert [r["part"] for r in sv01[:7]] == ["len_a", "len_b", "sum", "dot", "cross", "cos", "angle_deg"]
    variants = {r["problem"] for r in rows}                       # each student's variant of each problem
    assert len(variants) == 3 * 3
    assert sorted(p.name for p in (folder / "problems").iterdir()) == sorted(
        [f"{p.stem}.toml" for p in PROBLEMS] + [f"{v}.toml" for v in variants])
    for v in variants:                                            # as ``cgsolve variants`` writes them
        name, seed = v.split("@")
        assert (folder / "problems" / f"{v}.toml").read_text(encoding="utf-8") == \
            variant_text(load_problem(ROOT / "problems" / f"{name}.toml"), int(seed))
    assert (folder / "problems" / "lambert-abc.toml").read_bytes() == PROBLEMS[1].read_bytes()
    assert sorted(p.name for p in (folder / "papers").iterdir()) == ["SV01.html", "SV02.html", "SV03.html"]


def _key_answers(key_html: Path) -> dict[str, list[str]]:
    """Each variant's answers as the key states them, box by box (read from key.html)."""
    from lxml import html
    tree = html.fromstring(key_html.read_bytes())
    out = {}
    for entry in tree.find_class("key-entry"):         # one worked solution for the variants it lists
        table = entry.find("article").getnext()
        assert table.tag == "table"
        answers = [tr.findall("td")[2].text_content() for tr in table.find("tbody")]
        out.update((vid, answers) for vid in entry.get("data-variants").split())
    return out


def _fill(rows: list[dict], answer_of) -> str:
    """answers.csv with each row's answer from ``answer_of(row, index of the row in its group)``."""
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(["student", "problem", "part", "answer"])
    k, group = 0, None
    for r in rows:
        k = k + 1 if (r["student"], r["problem"]) == group else 0
        group = (r["student"], r["problem"])
        w.writerow([r["student"], r["problem"], r["part"], answer_of(r, k)])
    return buf.getvalue()


# the seed problems, then problems whose answers are no plain value: an undefined normal (collinear
# face), a zero vector's angle, a face seen edge-on (its verdict), a point outside the polygon, a
# depth and a frame buffer (+∞ and the background in them, depths of pixels outside a surface), a
# painting order
ODD = [ROOT / "problems" / f"{n}.toml" for n in ("lambert-collinear-face", "vectors-zero-vector",
                                               "backface-pyramid-parallel-view", "gouraud-quad-several-points",
                                               "zbuffer-two-rectangles", "depthsort-slides-scene")]


@pytest.mark.parametrize("problems, lang", [(PROBLEMS, "vi"), (ODD, "vi"), (ODD, "en")])
def test_the_keys_answers_are_all_graded_right(tmp_path, problems, lang):
    code, folder = _exam(tmp_path, _roster(tmp_path, "student,name\nSV01,A\nSV02,B\nSV03,C\n"), "exam",
                         "--lang", lang, problems=problems)
    assert code == 0
    key = _key_answers(folder / "key.html")
    rows = _rows(folder / "answers.csv")
    assert {r["problem"] for r in rows} == set(key)               # the key has every variant used
    filled = tmp_path / "filled.csv"
    filled.write_text(_fill(rows, lambda r, k: key[r["problem"]][k]), encoding="utf-8")
    graded = tmp_path / "graded.csv"
    assert main(["grade", str(filled), "--problems", str(folder / "problems"), "-o", str(graded),
                 "--lang", lang]) == 0
    out = _rows(graded)
    assert len(out) == len(rows)
    if problems is ODD:     # the odd answers are asked: "không xác định", the edge-on verdict, buffers
        answers = {r["answer"] for r in out}
        assert {"không xác định", "song song với tia nhìn"} <= answers if lang == "vi" else \
            {"undefined", "edge-on"} <= answers
        frames = [r["answer"] for r in out if r["part"] == "frame"]
        assert len(frames) == 3 and all(("nền" if lang == "vi" else "background") in f for f in frames)
    wrong = [(r["problem"], r["part"], r["answer"], r["feedback"]) for r in out if r["verdict"] != "correct"]
    assert wrong == []


def _cross(u, v):
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def _sub(p, q):
    return tuple(a - b for a, b in zip(p, q))


def _vi(x: float) -> str:
    return f"{x:.6g}".replace(".", ",").replace("-", "−")


def test_seeded_mistakes_are_found_in_each_students_own_variant(tmp_path):
    code, folder = _exam(tmp_path, _roster(tmp_path, "student\nSV01\nSV02\n"))
    assert code == 0
    rows = _rows(folder / "answers.csv")
    problems = ProblemSet(folder / "problems")
    wrong: dict[tuple, str] = {}
    for student in ("SV01", "SV02"):
        mine = {r["problem"].split("@")[0]: problems.get(r["problem"]) for r in rows if r["student"] == student}
        a = [int(c) for c in mine["vectors-slides-operations"].given["a"]]
        squared = sum(c * c for c in a)
        assert squared != math.sqrt(squared)                       # |a|² is a wrong answer for this a
        wrong[(student, mine["vectors-slides-operations"].id, "len_a")] = str(squared)
        lam = mine["lambert-abc"].given
        A, B, C = ([float(c) for c in lam["points"][n]] for n in lam["face"])
        N = _cross(_sub(B, A), _sub(C, A))
        ell = [float(c) for c in lam["lights"][0].direction]
        cos_unnormalized = sum(n * l for n, l in zip(N, ell)) / math.sqrt(sum(l * l for l in ell))
        wrong[(student, mine["lambert-abc"].id, "cos.1")] = _vi(cos_unnormalized)
        bf = mine["backface-pyramid-p555"].given["points"]
        A, E_, D = ([int(c) for c in bf[n]] for n in "AED")
        reversed_n = _cross(_sub(D, A), _sub(E_, A))               # 13 × 12 instead of 12 × 13
        wrong[(student, mine["backface-pyramid-p555"].id, "faces.AED.N")] = "(" + "; ".join(map(str, reversed_n)) + ")"
    filled = tmp_path / "filled.csv"
    # only the mistaken answers: a right answer elsewhere on the paper would contradict the rule
    filled.write_text(_fill(rows, lambda r, k: wrong.get((r["student"], r["problem"], r["part"]), "")), encoding="utf-8")
    graded = tmp_path / "graded.csv"
    assert main(["grade", str(filled), "--problems", str(folder / "problems"), "-o", str(graded)]) == 0
    rules = {"len_a": ("vectors", "length_squared"), "cos.1": ("lambert", "unnormalized_normal"),
             "faces.AED.N": ("backface", "reversed_order")}
    answered = [r for r in _rows(graded) if r["answer"]]
    assert len(answered) == 6
    grader = Grader("vi")
    for r in answered:
        topic, rule = rules[r["part"]]
        mistake = next(m for m in MISTAKES[topic] if m.name == rule)
        assert r["verdict"] == "incorrect" and mistake.vi in r["feedback"], r
        result = grader.grade(problems.get(r["problem"]), {r["part"]: r["answer"]})[r["part"]]
        assert result.rule == rule


def test_same_roster_and_seed_give_the_same_bytes_and_order_does_not_matter(tmp_path):
    roster = _roster(tmp_path, "student,name\nSV01,An\nSV02,Bình\nSV03,Chi\n")
    shuffled = _roster(tmp_path, "student,name\nSV03,Chi\nSV01,An\nSV02,Bình\n", "shuffled.csv")
    _, one = _exam(tmp_path, roster, "one")
    _, two = _exam(tmp_path, roster, "two")
    _, other = _exam(tmp_path, shuffled, "other")
    files = sorted(p.relative_to(one) for p in one.rglob("*") if p.is_file())
    assert files == sorted(p.relative_to(two) for p in two.rglob("*") if p.is_file())
    for rel in files:
        assert (one / rel).read_bytes() == (two / rel).read_bytes(), rel
    for paper in (one / "papers").iterdir():              # each student's paper does not move
        assert paper.read_bytes() == (other / "papers" / paper.name).read_bytes()

    def variants(folder):
        return {(r["student"], r["problem"]) for r in _rows(folder / "answers.csv")}
    assert variants(one) == variants(other)


def test_a_paper_has_the_statement_and_a_box_per_part_but_no_solution(tmp_path):
    code, folder = _exam(tmp_path, _roster(tmp_path, "student,name\nSV01,An\n"))
    assert code == 0
    page = (folder / "papers" / "SV01.html").read_text(encoding="utf-8")
    assert page.count('class="answer-box"') == PARTS_PER_STUDENT
    for words in ("Lời giải", "Đáp số", "Quy ước"):          # the worked solution's sections
        assert f"<h3>{words}" not in page
    seed = E.student_seed(SEED, "SV01", 0, "lambert-abc")
    v = ProblemSet(folder / "problems").get(f"lambert-abc@{seed}")
    kd = f"{float(v.given['kd']):g}".replace(".", ",")      # the variant's own k_d, in the statement
    assert f"<mn>{kd}</mn>" in page
    assert "1.1  |a|" in page and "2.4  cos θ của nguồn sáng 1" in page and "3.1  N của mặt AED" in page
    assert not re.search(r"faces\.AED|cos\.1|len_a", page.split("<main>")[1])   # no part path reaches a reader


def test_a_box_in_text_is_its_label_and_lines_to_write_on():
    text = TextRenderer().render(AnswerBox((Text("1.1  |a|"),), 2))
    assert text.splitlines() == ["  [1.1  |a|]", "     " + "_" * 60, "     " + "_" * 60]


def test_an_english_exam_is_in_english_and_a_vietnamese_one_has_no_english_words(tmp_path):
    roster = _roster(tmp_path, "student,name\nSV01,An\n")
    _, en = _exam(tmp_path, roster, "en", "--lang", "en")
    _, vi = _exam(tmp_path, roster, "vi")
    page_en = (en / "papers" / "SV01.html").read_text(encoding="utf-8")
    assert "Exam paper" in page_en and "Problem 2. Lambert shading" in page_en and "2.4  cos θ of light 1" in page_en
    body_vi = (vi / "papers" / "SV01.html").read_text(encoding="utf-8").split("<main>")[1]
    words = set(re.findall(r"[A-Za-z]{3,}", re.sub(r"<[^>]*>", " ", body_vi)))
    assert not words & {"Problem", "Exam", "Student", "Name", "variant", "the", "face", "light", "Box", "Answer"}
    key_en = (en / "key.html").read_text(encoding="utf-8")
    assert "Answer key" in key_en and "The answer expected in each box of the paper" in key_en


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(rows=st.lists(st.tuples(st.text(max_size=30), st.text(max_size=30)), max_size=8))
def test_any_roster_is_students_or_one_message(tmp_path, rows):
    buf = io.StringIO()
    csv.writer(buf).writerows([("student", "name"), *rows])
    path = _roster(tmp_path, buf.getvalue())
    try:
        students, _ = E.read_roster(path)
    except ProblemError as err:
        assert err.reason and "\n" not in err.reason
        return
    ids = [s.id for s in students]
    assert ids and len(set(ids)) == len(ids)
    assert all(i == i.strip() and not i.startswith(("=", "+", "-", "@", "'")) for i in ids)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.binary(max_size=200))
def test_any_bytes_as_a_roster_are_students_or_one_message(tmp_path, data):
    path = tmp_path / "roster.csv"
    path.write_bytes(b"student,name\n" + data)
    try:
        students, _ = E.read_roster(path)
    except ProblemError:
        return
    ids = [s.id for s in students]
    assert students and len({student_id(i) for i in ids}) == len(ids)         # no two alike
    for s in students:
        assert s.id and s.id == s.id.strip() and len(s.id) <= 120 and not s.id.startswith(("=", "+", "-", "@", "'"))
        assert not any(unicodedata.category(c) in ("Cc", "Cf") for c in s.id), s
        assert s.name == s.name.strip() and len(s.name) <= E.MAX_NAME and s.line >= 2


def test_an_output_that_is_a_file_or_a_linked_papers_folder_is_one_message(tmp_path, capsys):
    roster = _roster(tmp_path, "student\nA\n")
    (tmp_path / "taken").write_text("x")
    code, _ = _exam(tmp_path, roster, "taken")
    lines = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and "taken" in lines[0]
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (tmp_path / "exam").mkdir()
    (tmp_path / "exam" / "papers").symlink_to(elsewhere)
    code, _ = _exam(tmp_path, roster)
    lines = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and "symbolic link" in lines[0]
    assert list(elsewhere.iterdir()) == []


# --- issue 20: a search remembers the tries it judged ---------------------------------------------

@pytest.mark.parametrize("name", ["backface-pyramid-p555", "phong-quad", "zbuffer-two-planes-pixel",
                                  "depthsort-slides-scene"])
def test_a_search_that_remembers_its_tries_writes_the_texts_of_one_that_does_not(name):
    """Seeds of a problem with few variants move its numbers alike; the exam's searches share
    what each try's numbers gave (solved once), and must write, seed for seed, the text a fresh
    search writes: the seed in the id and source, the title kept or generated as the search
    decides."""
    problem = load_problem(Path(__file__).resolve().parents[1] / "problems" / f"{name}.toml")
    original, judged = solve(problem), {}
    fresh = [variant_text(problem, seed, original) for seed in range(40)]
    shared = [variant_text(problem, seed, original, judged) for seed in range(40)]
    again = [variant_text(problem, seed, original, judged) for seed in range(40)]     # every try met before
    assert fresh == shared == again
    assert all(f"@{seed}\"" in text for seed, text in enumerate(fresh))
    tries = len(judged)
    assert set(judged.values()) <= {"no", "kept", "generated"} and tries < 40 * 60
