"""Worked solutions as text (jinja2 template), in Vietnamese or English."""

from __future__ import annotations

from functools import lru_cache

import jinja2

from ..solve import Solution, used_conventions
from . import format as fmt
from .steps import result, step_view
from .wording import convention_text, warning_text

LABELS = {
    "en": {"problem": "Problem", "source": "Source", "conventions": "Conventions used",
           "solution": "Worked solution", "warnings": "Warnings", "answers": "Answers",
           "substituted": "value given, not computed", "figure": "Figure"},
    "vi": {"problem": "Bài toán", "source": "Nguồn", "conventions": "Quy ước sử dụng",
           "solution": "Lời giải", "warnings": "Cảnh báo", "answers": "Đáp số",
           "substituted": "giá trị cho trước, không tính", "figure": "Hình vẽ"},
}


@lru_cache(maxsize=1)
def _env() -> jinja2.Environment:
    return jinja2.Environment(loader=jinja2.PackageLoader("solver.report", "templates"),
                              keep_trailing_newline=True, autoescape=False)


def context(solution: Solution, lang: str) -> dict:
    """Everything a template needs; shared by text, HTML and LaTeX."""
    p = solution.problem
    answers = [{"part": part, "text": result(solution.step(part), lang), "value": solution.answers[part]}
               for part in solution.parts if part in solution.answers]
    return {
        "t": LABELS[lang], "lang": lang, "id": p.id, "title": p.title[lang], "source": p.source,
        "conventions": [convention_text(k, v, lang) for k, v in used_conventions(p).items()],
        "steps": [step_view(s, lang) for s in solution.steps if not s.internal],
        "warnings": [warning_text(code, lang, params) for code, params in solution.warnings],
        "answers": answers,
    }


def render_text(solution: Solution, lang: str = "en", figure: str | None = None) -> str:
    return _env().get_template("solution.txt.j2").render(**context(solution, lang), figure=figure)


__all__ = ["render_text", "context", "fmt"]
