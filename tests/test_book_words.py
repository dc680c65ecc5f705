"""Vietnamese with nothing of the program in it (issue 18): every word of every Vietnamese page of
the bundled problems and of 20 seeded variants of each is a word the lecture uses (the project's
word list, ``solver/report/words/vi_words.txt``), a symbol, or a name the problem gives; no
problem-file key (``vertex_normal = mean``, ``clamp = false``) and no English."""

import pytest

from pages import pages, problem_names, texts, unknown_words, vi_words
from solver.report.blocks import LABELS
from solver.report.build import GROUP_TITLES, TOPIC_TITLES, build
from solver import load_problem, solve


def test_the_word_list_rejects_english_and_program_keys():
    # the checker itself: these leaked into Vietnamese pages before
    for leak in ('dùng orientation = "outward"', "quy ước vertex_normal = mean", "giữ giá trị âm (clamp = false)",
                 "N := N if N · (v₁ − c) > 0, else −N", "Loại bỏ mặt sau (back-face)", "các mặt bottom, slope"):
        assert unknown_words(leak), leak
    # and accepts the lecture's own words, symbols and names
    assert not unknown_words("Véc tơ pháp tuyến N_ABCD của mặt AED, cos θ_A = n̂_A · L; V · N = VₓNₓ + V_yN_y")
    assert not unknown_words("Tô bóng Gouraud: I_Gouraud = x I_P + (1 − x) I_Q", frozenset())


def test_the_words_of_the_book_are_vietnamese():
    chrome = list(LABELS["vi"].values()) + [t["vi"] for t in (*TOPIC_TITLES.values(), *GROUP_TITLES.values())]
    bad = [(text, unknown_words(text)) for text in chrome if unknown_words(text)]
    assert not bad, bad


def test_no_vietnamese_page_has_a_word_outside_the_list():
    bad = {}
    for p, doc in pages("vi"):
        names = problem_names(p)
        for kind, text, where in texts(doc):
            for word in unknown_words(text, names):
                bad.setdefault(word, f"{p.id} {where}: {text[:140]}")
    assert not bad, f"{len(bad)} words: " + "\n".join(f"{w!r} in {ex}" for w, ex in list(bad.items())[:25])


@pytest.mark.parametrize("name", ["backface-pyramid-p555", "gouraud-mesh-mean", "depthsort-piercing", "zbuffer-two-rectangles"])
def test_figure_captions_and_labels_are_vietnamese(name):
    from pathlib import Path
    p = load_problem(Path(__file__).resolve().parent.parent / "problems" / f"{name}.toml")
    doc = build(solve(p), "vi", figures=True)
    names = problem_names(p)
    bad = []
    for f in doc.figures:
        for text in [f.caption, f.alt] + [m.label for m in getattr(f, "marks", ()) if getattr(m, "label", None)]:
            bad += unknown_words(text, names)
    assert not bad, bad


def _doc(name, lang="vi"):
    from pathlib import Path
    return build(solve(load_problem(Path(__file__).resolve().parent.parent / "problems" / f"{name}.toml")), lang)


def test_verbal_results_are_sentences_not_equations():
    lines = [t for _, t, where in texts(_doc("depthsort-cycle")) if where == "line"]
    assert not [t for t in lines if t in ("= không", "= có", "= không cần kiểm tra") or t.startswith("= v₁ = ")]
    assert "Không." in lines and "Có." in lines
    assert "v₁ = (7; 0; 17), v₂ = (9; 0; 17), v₃ = (5; 8; 1)" in lines       # the data of the plane, as data


def test_no_division_by_zero_is_printed_before_undefined():
    # zbuffer-edge-on: W is the plane x − 2 = 0 (C = 0): Δz/Δx = −A/C does not exist; "−1/0" is not written
    lines = [t for _, t, where in texts(_doc("zbuffer-edge-on")) if where == "line"]
    assert not [t for t in lines if t.endswith("/0") or "/0)" in t], lines
    assert any(t.startswith("Δz/Δx không xác định") for t in lines)


def test_formulas_name_the_real_quantities():
    lines = [t for _, t, where in texts(_doc("vectors-slides-operations")) if where == "line"]
    assert "θ = arccos(cos(a, b)) · 180/π" in lines
    for name in ("depthsort-slides-scene", "depthsort-cycle"):
        titles = [t for _, t, where in texts(_doc(name)) if where == "title"]
        assert not [t for t in titles if "(P, Q)" in t or "(P; Q)" in t], titles


def test_no_page_prints_the_problem_files_source_note():
    # the English book printed "Source: course/NOTES.md edge cases: …" (a note of the file's author)
    for lang in ("en", "vi"):
        doc = _doc("backface-pyramid-huge-coordinates", lang)
        assert not doc.source
        assert not [t for _, t, _ in texts(doc) if "NOTES.md" in t]
