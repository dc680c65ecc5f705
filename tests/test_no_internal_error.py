"""Issue 19, no input ends in "internal error": each case gives a verdict, or one line naming
the field and exit status 2. Expected values are worked by hand in each test's comment."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import sympy as sp

from solver import load_problem, solve
from solver.cli import main
from solver.derivation import Undefined
from solver.errors import ProblemError
from solver.numeric import to_float

ROOT = Path(__file__).resolve().parent.parent


def write(tmp_path: Path, name: str, topic: str, given: str) -> Path:
    path = tmp_path / f"{name}.toml"
    path.write_text(f'id = "{name}"\ntopic = "{topic}"\ntitle = {{ vi = "t", en = "t" }}\n[given]\n{given}\n',
                    encoding="utf-8")
    return path


def cli(capsys, *args) -> tuple[int, str, str]:
    status = main(list(map(str, args)))
    out, err = capsys.readouterr()
    assert "internal error" not in err and "Traceback" not in err, err
    return status, out, err


LAMBERT_ZERO_NORMAL = """normal = [0, 0, 0]
kd = 0.25
lights = [ { intensity = 9, direction = [1, 3, 4] } ]"""


@pytest.mark.parametrize("exact", [True, False])
def test_lambert_zero_normal_is_undefined_not_a_nan_comparison(tmp_path, exact, capsys):
    # N = 0: n̂ has no direction, so cos θ and I are undefined (was TypeError: Invalid NaN comparison)
    path = write(tmp_path, "l-zero", "lambert", LAMBERT_ZERO_NORMAL)
    sol = solve(load_problem(path), exact=exact)
    assert isinstance(sol.value("n"), Undefined) and sol.value("n").code == "zero_normal"
    assert isinstance(sol.value("I"), Undefined)
    status, out, _ = cli(capsys, "solve", path, "--lang", "en", *([] if exact else ["--float"]))
    assert status == 0 and "the normal is the zero vector" in out


HUGE_PYRAMID = """points = { A = ["1e300", 0, 0], B = [0, 0, "-1e300"], C = ["-1e300", 0, 0], D = [0, 0, "1e300"], E = [0, "1e300", 0] }
faces = ["AED", "CDE", "ABE", "BCE", "ADCB"]
eye = [0, "2e300", 0]"""


def test_coordinates_of_1e300_in_floats_are_one_line_naming_the_field(tmp_path, capsys):
    # N of a face is a product of two 1e300 edges: 1e600, beyond floats (was OverflowError)
    path = write(tmp_path, "b-huge", "backface", HUGE_PYRAMID)
    status, _, err = cli(capsys, "solve", path, "--float")
    assert status == 2 and len(err.strip().splitlines()) == 1
    assert "given.eye" in err and "float range" in err     # 2e300: the number farthest from 1
    # exactly it is the pyramid of problems/backface-pyramid-from-eye scaled by 1e300, seen from
    # E + (0, 1e300, 0) straight above the apex: the four side faces are visible, the base ADCB is not
    sol = solve(load_problem(path))
    assert sol.value("visible") == ["AED", "CDE", "ABE", "BCE"] and sol.value("hidden") == ["ADCB"]


def test_vectors_of_1e300_in_floats_name_the_field(tmp_path, capsys):
    path = write(tmp_path, "v-huge", "vectors", 'a = ["1e300", "1e300", 1]\nb = [1, "1e300", 2]')
    status, _, err = cli(capsys, "solve", path, "--float")
    assert status == 2 and "given.a" in err and "without --float" in err


def test_kd_of_10_to_300_in_floats_is_solved(tmp_path):
    # N = (0, 0, 1), ℓ = (1, 3, 4): cos θ = 4/√26; I = 9 · 10^300 · 4/√26 = 36·10^300/√26 ≈ 7.0602e300
    path = write(tmp_path, "l-kd", "lambert",
                 'normal = [0, 0, 1]\nkd = "10^300"\nlights = [ { intensity = 9, direction = [1, 3, 4] } ]')
    assert solve(load_problem(path), exact=False).value("I") == pytest.approx(36e300 / math.sqrt(26), rel=1e-12)


def test_a_point_light_at_1e_150_in_floats_is_solved(tmp_path, capsys):
    # d = 1e-150, cos θ = 1: I = 9 · 0,5 · 1 / d² = 4,5·10^300 (was ZeroDivisionError in the error bound)
    path = write(tmp_path, "l-near", "lambert",
                 'normal = [0, 0, 1]\nkd = 0.5\nat = [0, 0, 0]\nlights = [ { intensity = 9, position = [0, 0, "1e-150"] } ]')
    assert solve(load_problem(path), exact=False).value("I") == pytest.approx(4.5e300, rel=1e-12)
    status, out, _ = cli(capsys, "solve", path, "--float", "--lang", "en")
    assert status == 0 and "I = 4.5·10³⁰⁰" in out


@pytest.mark.parametrize("kd", ["1e400", "1e-400", "1" + "0" * 400])
def test_a_toml_number_beyond_the_limits_is_refused_at_load(tmp_path, kd, capsys):
    # a TOML float (or integer) obeys the limit of a number written as text: no size beyond 10^±305
    path = write(tmp_path, "l-big", "lambert",
                 f'normal = [0, 0, 1]\nkd = {kd}\nlights = [ {{ intensity = 9, direction = [1, 3, 4] }} ]')
    with pytest.raises(ProblemError, match="given.kd"):
        load_problem(path)
    status, _, err = cli(capsys, "solve", path, "--float")
    assert status == 2 and "given.kd" in err


GRAZING = """polygon = { A = [0, 0], B = [4, 0], C = [4, 4], D = [0, 4] }
normals = { A = [0, 0, 1], B = [0, 0, 1], C = [0, 0, 1], D = [0, 0, 1] }
kd = 0.5
lights = [ { intensity = 10, direction = [0, "sind(89.9999999)", "cosd(89.9999999)"] } ]
specular = { ks = 0.5, shininess = 200, viewer = [0, "-sind(89.9999999)", "cosd(89.9999999)"] }
ratios = { m = 0.5, n = 0.5, x = 0.5 }"""


@pytest.mark.parametrize("exact", [True, False])
def test_a_grazing_light_with_a_specular_term_is_evaluated(tmp_path, exact):
    # a = 89.9999999°: |ℓ| = √(sin²a + cos²a) = 1; n̂ = (0, 0, 1), cos θ = cos a = sin(10⁻⁷°);
    # R = 2 cos a · n̂ − L = (0, −sin a, cos a) = V, so R · V = 1 and the specular term is
    # 1/2 · 10 · 1^200 = 5; I = 10 · 1/2 · cos a + 5 = 5 + 5 sin(10⁻⁷°) (exactly: "cannot evaluate … precisely")
    sol = solve(load_problem(write(tmp_path, "p-graze", "phong", GRAZING)), exact=exact)
    want = 5 + 5 * math.sin(math.radians(1e-7))
    value = to_float(sol.value("I")) if exact else sol.value("I")
    assert value == pytest.approx(want, rel=1e-14)
    assert float(sol.value("specular.1")) == pytest.approx(5, rel=1e-14)
    if exact:
        assert sol.value("specular.1") == 5           # 1^200 kept exact: sin² + cos² = 1


def test_a_sum_sympy_cannot_certify_as_a_whole_is_evaluated_term_by_term():
    # sympy's strict evalf gives up on 5·cos(a)/√(cos²a + sin²a) + 5 (the small cosine gets no
    # working precision of its own); each term alone is easy: 5 + 5 sin(10⁻⁷°)
    a = sp.Rational(899999999, 1800000000) * sp.pi
    c, s = sp.cos(a), sp.sin(a)
    x = 5 * c / sp.sqrt(c ** 2 + s ** 2) + 5 * (c ** 2 / (c ** 2 + s ** 2) + s ** 2 / (c ** 2 + s ** 2)) ** 200
    assert to_float(x) == pytest.approx(5 + 5 * math.sin(math.radians(1e-7)), rel=1e-15)


@pytest.mark.parametrize("name", ["my book.tex", "Sách giải.tex"])
def test_latex_to_a_name_with_spaces_or_vietnamese_letters(tmp_path, name, capsys):
    out = tmp_path / name
    status, _, _ = cli(capsys, "solve", ROOT / "problems" / "lambert-abc.toml", "--format", "latex", "-o", out)
    assert status == 0 and out.exists()
    folder = {"my book.tex": "my_book-figures", "Sách giải.tex": "Sach_giai-figures"}[name]
    assert (tmp_path / folder / "lambert-abc-1.png").exists()
    assert f"{{{folder}/lambert-abc-1.png}}" in out.read_text(encoding="utf-8")


TINY_FACE = """points = { A = ["1e-300", 0, 0], B = [0, "1e-300", 0], C = [0, 0, 0] }
faces = ["ABC"]
eye = [0, 0, "1e-300"]"""


def test_floats_take_the_exact_decision_when_a_product_underflows(tmp_path, capsys):
    # AB = (−1e-300, 1e-300, 0), AC = (−1e-300, 0, 0): N = AB × AC = (0, 0, 1e-600);
    # V = P − A = (−1e-300, 0, 1e-300): V · N = 1e-900 > 0, visible (floats: 1e-600 and 1e-900 are 0)
    path = write(tmp_path, "b-tiny", "backface", TINY_FACE)
    for exact in (True, False):
        sol = solve(load_problem(path), exact=exact)
        assert sol.value("faces.ABC.status") == "visible" and sol.value("edge_on") == [], exact
    assert solve(load_problem(path)).value("faces.ABC.VdotN") == sp.Rational(1, 10 ** 900)
    status, out, _ = cli(capsys, "solve", path, "--lang", "en")
    assert status == 0 and "1·10⁻⁹⁰⁰" in out and "≈ 0\n" not in out and "≈ 0 " not in out


# --- TeX: a name it cannot set, its error shown, and only that problem's pages lost -----------

import os  # noqa: E402
import shutil  # noqa: E402

from solver.report import render_latex as RL  # noqa: E402
from solver.report.mathtext import to_latex_inline  # noqa: E402


def test_a_replacement_or_control_character_never_reaches_tex_math_raw():
    # lualatex stops on a raw U+FFFD ("String contains an invalid utf-8 sequence"); a control
    # character is shown as one; in math, as in text, it is written by its code
    for text in ("A\ufffd E = E − A\ufffd", "A\x07 E = E − A\x07"):
        tex = to_latex_inline(text)
        assert "\ufffd" not in tex and "\x07" not in tex and r'\char"FFFD' in tex, tex


def test_tex_error_shows_the_bang_line_and_names_the_problem():
    tex = "\\documentclass{article}\n\\begin{document}\n% cgsolve-problem: first\nok\n% cgsolve-problem: second\n\\foo\n"
    log = ("(./book.aux)\n! Undefined control sequence.\nl.6 \\foo\n          \n"
           "Here is how much of TeX's memory you used:\n")
    err = RL.tex_error(log, tex)
    assert err.problem == "second"
    assert "on problem second" in str(err) and "! Undefined control sequence." in str(err) and "l.6 \\foo" in str(err)
    # an error TeX writes only to the terminal, after a page number: "[1]! Unable to read an entire line"
    err = RL.tex_error("[1{pdftex.map}]! Unable to read an entire line---bufsize=200000.\n", tex)
    assert str(err).splitlines()[1] == "! Unable to read an entire line---bufsize=200000." and err.problem is None


def _need_tex():
    if shutil.which("lualatex") is None or shutil.which("pdftotext") is None:
        if os.environ.get("CI"):
            pytest.fail("CI needs lualatex and pdftotext")
        pytest.skip("lualatex is not installed")


def test_a_problem_tex_cannot_set_costs_only_its_own_pages(tmp_path, monkeypatch, capsys):
    import subprocess
    _need_tex()
    plain = RL.LatexRenderer._render_Document

    def broken(self, d):         # stands for any TeX failure inside one problem's pages
        body = plain(self, d)
        return body.replace("\\subsection{", "\\undefinedcgsolvemacro\\subsection{", 1) if d.id == "lambert-abc" else body
    monkeypatch.setattr(RL.LatexRenderer, "_render_Document", broken)
    out = tmp_path / "book.pdf"
    status, _, err = cli(capsys, "solve", ROOT / "problems" / "lambert-abc.toml",
                         ROOT / "problems" / "backface-pyramid-p555.toml", "--format", "pdf", "-o", out, "--lang", "en")
    assert status == 1 and out.exists()
    assert "on problem lambert-abc" in err and "! Undefined control sequence." in err and "undefinedcgsolvemacro" in err
    text = subprocess.run(["pdftotext", "-enc", "UTF-8", str(out), "-"], capture_output=True, text=True, check=True).stdout
    assert "Faces visible from P(5, 5, 5)" in text and "Lambert shading of triangle ABC" not in text


def test_a_tex_error_with_no_line_costs_only_its_own_problem(tmp_path, monkeypatch, capsys):
    # A PNG cut in half is read at shipout: lualatex stops with "! error: (writepng): reading
    # chunk type failed" and "!  ==> Fatal error occurred", and no "l.N" line to find the problem
    # by: the last problem the log says was started (each ends in \clearpage, so its pages are out
    # before the next starts) is left out, the rest compiled. Here the back-face problem's figures.
    import subprocess
    _need_tex()
    plain = RL.render_latex
    cut = []

    def broken(book, figure_dir="figures"):
        tex, files = plain(book, figure_dir)
        for path in [p for p in files if p.startswith(f"{figure_dir}/backface-pyramid-p555-")]:
            files[path] = files[path][:len(files[path]) // 2]
            cut.append(path)
        return tex, files
    monkeypatch.setattr(RL, "render_latex", broken)
    out = tmp_path / "book.pdf"
    status, _, err = cli(capsys, "solve", ROOT / "problems" / "lambert-abc.toml",
                         ROOT / "problems" / "backface-pyramid-p555.toml", "--format", "pdf", "-o", out, "--lang", "en")
    assert cut, "the back-face problem has a figure to cut"
    assert status == 1 and out.exists(), err
    assert "on problem backface-pyramid-p555" in err and "(writepng): reading chunk type failed" in err, err
    text = subprocess.run(["pdftotext", "-enc", "UTF-8", str(out), "-"], capture_output=True, text=True, check=True).stdout
    assert "Lambert shading of triangle ABC" in text and "Faces visible from P(5, 5, 5)" not in text


def test_a_character_without_a_glyph_costs_only_its_own_problem(tmp_path, capsys):
    # U+E000 (private use) is in no font of the book: the log's "Missing character" lines come
    # after the back-face problem's mark (and in the contents, before any mark): that problem is
    # left out, Lambert's pages are written
    import re
    import subprocess
    _need_tex()
    source = (ROOT / "problems" / "backface-pyramid-p555.toml").read_text(encoding="utf-8")
    bad = tmp_path / "backface-pyramid-p555.toml"
    bad.write_text(re.sub(r"(?m)^title = .*$", lambda m: 'title = { vi = "Mặt \\uE000", en = "Faces \\uE000 seen" }', source),
                   encoding="utf-8")
    out = tmp_path / "book.pdf"
    status, _, err = cli(capsys, "solve", ROOT / "problems" / "lambert-abc.toml", bad, "--format", "pdf", "-o", out,
                         "--lang", "en")
    assert status == 1 and out.exists(), err
    assert "characters without a glyph in the fonts on problem backface-pyramid-p555" in err and "U+E000" in err
    text = subprocess.run(["pdftotext", "-enc", "UTF-8", str(out), "-"], capture_output=True, text=True, check=True).stdout
    assert "Lambert shading of triangle ABC" in text and "Faces" not in text and "seen" not in text


def test_the_log_names_the_problem_an_error_with_no_line_came_from():
    # the k-th mark in the log is the k-th problem of the source; before the first, none
    tex = ("\\begin{document}\n\\typeout{cgsolve-problem-start: 0}\n% cgsolve-problem: first\nok\n"
           "\\typeout{cgsolve-problem-start: 1}\n% cgsolve-problem: second\n\\includegraphics{x.png}\n")
    log = "(./book.aux)\ncgsolve-problem-start: 0\n[1]\ncgsolve-problem-start: 1\n! error:  (file x.png) (readpng): internal error\n!  ==> Fatal error occurred, no output PDF file produced!\n"
    err = RL.tex_error(log, tex)
    assert err.problem == "second" and str(err).splitlines()[1:] == [
        "! error:  (file x.png) (readpng): internal error", "!  ==> Fatal error occurred, no output PDF file produced!"]
    assert RL.tex_error("(./book.aux)\n! error: (file x.png) (readpng): internal error\n", tex).problem is None


def test_names_in_a_pdf_with_a_replacement_and_a_control_character(tmp_path, capsys):
    import subprocess
    _need_tex()
    path = write(tmp_path, "b-names", "backface",
                 'points = { "A\\uFFFD" = [1, 0, 0], "B\\u0007" = [0, 0, -1], C = [-1, 0, 0], D = [0, 0, 1], E = [0, 1, 0] }\n'
                 'faces = [["A\\uFFFD", "E", "D"], ["C", "D", "E"], ["A\\uFFFD", "B\\u0007", "E"]]\neye = [5, 5, 5]')
    out = tmp_path / "names.pdf"
    status, _, err = cli(capsys, "solve", path, "--format", "pdf", "-o", out, "--lang", "en")
    assert status == 0, err
    text = subprocess.run(["pdftotext", "-enc", "UTF-8", str(out), "-"], capture_output=True, text=True, check=True).stdout
    assert "A\ufffd" in text and "Visible faces" in text


def test_names_and_titles_are_bounded_at_load(tmp_path):
    name = "Q" * 65
    path = write(tmp_path, "b-long", "backface",
                 f'points = {{ {name} = [1, 0, 0], B = [0, 0, -1], C = [-1, 0, 0] }}\nfaces = [["{name}", "B", "C"]]\neye = [5, 5, 5]')
    with pytest.raises(ProblemError, match="65 characters: at most 64"):
        load_problem(path)
    ok = write(tmp_path, "b-64", "backface",
               f'points = {{ {name[:64]} = [1, 0, 0], B = [0, 0, -1], C = [-1, 0, 0] }}\nfaces = [["{name[:64]}", "B", "C"]]\neye = [5, 5, 5]')
    assert load_problem(ok).given["points"][name[:64]] == (1, 0, 0)
    long_title = tmp_path / "t.toml"
    long_title.write_text(ok.read_text(encoding="utf-8").replace('vi = "t"', 'vi = "' + "tiêu đề " * 25_000 + '"'),
                          encoding="utf-8")
    with pytest.raises(ProblemError, match="title.vi: 200,000 characters: at most 500"):
        load_problem(long_title)


@pytest.mark.parametrize("exact", [True, False])
def test_one_degenerate_face_is_not_the_eye_inside_the_solid(tmp_path, exact):
    # A, M, C on the x-axis: AMC has no normal, so there is no side of it the eye could be on;
    # and fewer than four planes enclose no solid (a triangle seen from behind is just hidden)
    alone = write(tmp_path, "b-amc", "backface",
                  'points = { A = [1, 0, 0], M = [0, 0, 0], C = [-1, 0, 0] }\nfaces = ["AMC"]\neye = [5, 5, 5]')
    s = solve(load_problem(alone), exact=exact)
    assert s.value("faces.AMC.status") == "degenerate" and "eye_inside" not in [c for c, _ in s.warnings]
    # N = (B − A) × (C − A) = (−1, 1, 0) × (−1, 0, 1) = (1, 1, 1); eye (0, 0, 0): V·N = (−1, 0, 0)·(1, 1, 1) = −1 < 0
    behind = write(tmp_path, "b-one", "backface",
                   'points = { A = [1, 0, 0], B = [0, 1, 0], C = [0, 0, 1] }\nfaces = ["ABC"]\neye = [0, 0, 0]')
    s = solve(load_problem(behind), exact=exact)
    assert s.value("hidden") == ["ABC"] and "eye_inside" not in [c for c, _ in s.warnings]


def test_a_tex_run_past_its_time_is_one_line_not_an_internal_error(tmp_path, monkeypatch, capsys):
    """A lualatex run that outlasts its limit (a loaded machine, a very long document) is a clear
    message and exit 1, as a TeX error is; before, `subprocess.TimeoutExpired` was "internal error"."""
    import shutil
    if not shutil.which("lualatex"):
        pytest.skip("lualatex is not installed")
    from solver.report import render_latex
    monkeypatch.setattr(render_latex, "TEX_TIMEOUT", 0.001)
    problem = Path(__file__).resolve().parents[1] / "problems" / "vectors-slides-operations.toml"
    code = main(["solve", str(problem), "--format", "pdf", "-o", str(tmp_path / "b.pdf")])
    err = capsys.readouterr().err
    assert code == 1 and "did not finish one run in 0.001 s" in err and "internal error" not in err
    assert len(err.strip().splitlines()) == 1 and not (tmp_path / "b.pdf").exists()
