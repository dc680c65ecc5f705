"""The key's worked solutions in the book's compact form (issue 18): a distinct variant's solution
is its statement and its steps, followed by the answer expected in each box; its answers are not
said twice (the table of boxes is them), and a problem's conventions and figure are printed with
its first variant only (the variants share the conventions; their pictures differ only by numbers
the steps give). The variants follow one another on the page instead of each starting a page."""

import re

import pytest

import class40
from solver.classroom.paper import KeyEntry, KeyHeading, key_nodes
from solver.classroom.paper import ExamLatexRenderer


@pytest.fixture(scope="module")
def exam(tmp_path_factory):
    return class40.make_exam(tmp_path_factory.mktemp("key") / "exam", pdf=False, n=8)


def test_each_variant_is_solved_once_without_its_answers_said_twice(exam):
    nodes = list(key_nodes(exam, figures=True))
    entries_by_problem, current = [], None
    for node in nodes:
        if isinstance(node, KeyHeading):
            current = []
            entries_by_problem.append(current)
        elif isinstance(node, KeyEntry):
            current.append(node)
    assert len(entries_by_problem) == len(class40.PROBLEMS)
    for entries in entries_by_problem:
        first, *later = entries
        assert later, "8 students get more than one distinct variant of each problem"
        assert first.document.conventions and first.document.figures
        for e in entries:
            assert e.document.answers == () and e.document.sections and e.document.statement
            assert e.expected.rows                     # the answer of every box, under the steps
        for e in later:
            assert e.document.conventions == () and e.document.figures == ()


def test_the_variants_follow_one_another_in_the_pdf(exam):
    tex = ExamLatexRenderer()
    nodes = [n for n in key_nodes(exam, figures=False) if isinstance(n, (KeyHeading, KeyEntry))]
    source = "".join(tex.render(n) for n in nodes)
    # a new page per problem (its heading), not per variant: the entries end with a rule
    assert source.count("\\clearpage") == len(class40.PROBLEMS)
    assert len(re.findall(r"\\hrule", source)) == sum(isinstance(n, KeyEntry) for n in nodes)
    assert "\\solsection{Đáp số}" not in source
