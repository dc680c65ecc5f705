"""A Moodle XML question bank of seeded variants, graded by Moodle as this tool grades.

One category per exercise (``$course$/top/<course>/<exercise id>``) holding one question per
variant (``ID@S`` in its name and ``idnumber``), so a quiz can draw a random question from it.
Each answer kind a topic declares maps to the Moodle type that grades it the same way
(:func:`_blanks_for`); what the grader accepts is asked of the grader itself — the exact
value's tolerance, the roundings it marks right or half right, the readings it accepts, the
wrong rules it names — never recomputed here. What Moodle cannot express (error carried
forward, any positive multiple of a normal …) is said in the question's feedback.
"""

from __future__ import annotations

import dataclasses
import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from decimal import ROUND_DOWN, ROUND_HALF_UP, Decimal
from fractions import Fraction
from functools import reduce

import sympy as sp

from ..derivation import Undefined
from ..errors import SolverError
from ..grading.grade import Grader, GradingConfig, part_kind
try:    # the grader's own names and cell comparison (grading/kinds.py after the kinds rework)
    from ..grading.kinds import INF_WORDS, cell_equal, kind_of, labels as answer_names
except ImportError:
    from ..grading.grade import _INF_WORDS as INF_WORDS, _cell_equal as cell_equal, _labels as answer_names
    kind_of = None
from ..grading.misconceptions import mistakes_for
from ..report import format as fmt, layout
from ..report.blocks import BACKGROUND
from ..report.build import build
from ..solve import solve
from ..topics import topic_module
from .moodle_html import blocks_html, latex, no_tex, plain_html, solution_html

# Moodle's grade list (question/format.php): an answer's fraction must be one of these.
GRADE_LIST = (100.0, 90.0, 83.33333, 80.0, 75.0, 70.0, 66.66667, 60.0, 50.0, 40.0, 33.33333, 30.0,
              25.0, 20.0, 16.66667, 14.28571, 12.5, 11.11111, 10.0, 5.0, 0.0)
MAX_ROUNDING_DECIMALS = 12
NUMERIC_KINDS = ("number", "angle")
VECTOR_KINDS = ("vector", "normal", "plane")

WORDS = {
    "en": {
        "notes": "How Moodle grades this question differently from cgsolve",
        "decimal_point": "Type numbers with a decimal point (2.5), not a comma.",
        "decimal_comma": "Type numbers with a decimal comma (2,5), not a point.",
        "degrees": "Give angles in degrees, as a number without the ° sign.",
        "ecf": "Each blank is graded on its own: the credit cgsolve gives an answer that follows "
               "correctly from your own earlier wrong value (error carried forward) is not given here.",
        "digits": "Moodle reads a number's value, not how many digits are written: an answer cgsolve "
                  "gives part of the credit for too few digits ({short} for {exact}) gets the credit of the "
                  "same value written with more digits ({long}).",
        "vector": "A vector's components are graded one by one here; cgsolve marks the whole vector "
                  "wrong when one component is wrong.",
        "normal": "cgsolve accepts any positive multiple of a normal vector; here only the components "
                  "of the normal as computed in the solution are accepted.",
        "plane": "cgsolve accepts any non-zero multiple of a plane (A; B; C; D); here only the plane with "
                 "the coefficient the question gives.",
        "none": "When no face belongs to a set, the answer is the choice “none”.",
        "positions": "An order asked among other parts is graded position by position here; cgsolve "
                     "grades the whole order.",
        "orders": "cgsolve also accepts every other order that paints the same picture (or that ties "
                  "allow); Moodle accepts only the order of the solution.",
        "reading": "cgsolve accepts both readings of a face seen edge-on (visible by the slides' V·N ≥ 0, "
                   "hidden by the strict test V·N > 0); a set of faces here accepts only the slides' reading.",
        "readings": "Where two readings of the lecture are both right, each right choice gets full credit.",
        "undefined": "Parts whose answer is undefined are not asked here (see the worked solution).",
        "exact": "cgsolve asks some parts in exact form (√2/4); Moodle reads decimals only, so a right "
                 "decimal gets full credit here.",
        "credit": "A partial credit that is not on Moodle's grade list is rounded down to it.",
        "marks": "Moodle counts this question's blanks in whole marks: its {points} points are {marks} "
                 "marks here (each blank's share kept).",
        "none_choice": "none", "verdict": "verdict", "with": "with",
    },
    "vi": {
        "notes": "Moodle chấm câu hỏi này khác cgsolve ở những điểm sau",
        "decimal_point": "Nhập số với dấu chấm thập phân (2.5), không dùng dấu phẩy.",
        "decimal_comma": "Nhập số với dấu phẩy thập phân (2,5), không dùng dấu chấm.",
        "degrees": "Ghi góc bằng độ, chỉ ghi số, không kèm dấu °.",
        "ecf": "Mỗi ô được chấm riêng: điểm mà cgsolve cho một đáp số suy ra đúng từ chính giá trị sai "
               "trước đó của bạn (sai số kéo theo) không được tính ở đây.",
        "digits": "Moodle đọc giá trị của số, không xét số chữ số đã viết: đáp số mà cgsolve cho một phần "
                  "số điểm vì quá ít chữ số ({short} thay cho {exact}) được tính như cùng giá trị viết nhiều "
                  "chữ số hơn ({long}).",
        "vector": "Các thành phần của véc tơ được chấm riêng từng thành phần; cgsolve chấm cả véc tơ sai "
                  "khi một thành phần sai.",
        "normal": "cgsolve chấp nhận mọi bội dương của véc tơ pháp tuyến; ở đây chỉ chấp nhận các thành "
                  "phần của pháp tuyến như trong lời giải.",
        "plane": "cgsolve chấp nhận mọi bội khác 0 của mặt phẳng (A; B; C; D); ở đây chỉ chấp nhận mặt phẳng "
                 "có hệ số mà câu hỏi cho.",
        "none": "Khi không có mặt nào thuộc một tập, đáp án là lựa chọn “không có”.",
        "positions": "Một thứ tự hỏi cùng các ý khác được chấm theo từng vị trí; cgsolve chấm cả thứ tự.",
        "orders": "cgsolve còn chấp nhận mọi thứ tự khác cho cùng một hình (hoặc do các khoá bằng nhau); "
                  "Moodle chỉ chấp nhận thứ tự trong lời giải.",
        "reading": "cgsolve chấp nhận cả hai cách hiểu một mặt nhìn theo cạnh (nhìn thấy theo V·N ≥ 0 của "
                   "bài giảng, khuất theo kiểm tra chặt V·N > 0); tập các mặt ở đây chỉ chấp nhận cách hiểu của bài giảng.",
        "readings": "Khi hai cách hiểu bài giảng đều đúng, mỗi lựa chọn đúng đều được trọn điểm.",
        "undefined": "Các ý có đáp số không xác định không được hỏi ở đây (xem lời giải).",
        "exact": "cgsolve yêu cầu một số ý viết ở dạng chính xác (√2/4); Moodle chỉ đọc số thập phân, nên "
                 "một số thập phân đúng được trọn điểm ở đây.",
        "credit": "Điểm từng phần không có trong danh sách điểm của Moodle được làm tròn xuống.",
        "marks": "Moodle tính các ô của câu hỏi này bằng số điểm nguyên: {points} điểm của bài là {marks} "
                 "điểm ở đây (giữ nguyên tỉ lệ giữa các ô).",
        "none_choice": "không có", "verdict": "kết luận", "with": "với",
    },
}
_VERDICT_KEYS = ("visible", "hidden", "edge_on", "degenerate")
STATUS_CHOICES = {"en": ("visible", "hidden", "edge-on", "degenerate"),
                  "vi": ("nhìn thấy", "khuất", "nhìn theo cạnh", "suy biến")}


# --- answers of a blank ------------------------------------------------------------------

@dataclass(frozen=True)
class Alt:
    """One answer Moodle recognises in a blank: its text, tolerance (numeric blanks), credit in
    percent (on the grade list) and the feedback the student then sees."""
    text: str
    fraction: float
    feedback: str = ""
    tolerance: str | None = None


@dataclass
class Blank:
    """One answer field: ``kind`` is NUMERICAL, MULTICHOICE, MULTIRESPONSE or SHORTANSWER."""
    kind: str
    alts: list
    part: str


@dataclass
class Exported:
    """What one problem contributes: its answer fields (by part, in solution order) and the notes
    on what Moodle grades differently."""
    fields: list = field(default_factory=list)     # (part, kind, [Blank]) in solution order
    notes: dict = field(default_factory=dict)      # note key -> the values its sentence quotes

    def note(self, key: str, **values) -> None:
        self.notes.setdefault(key, values)


def on_grade_list(percent: float) -> float:
    """The largest fraction on Moodle's grade list not above ``percent`` (negative: mirrored)."""
    if percent < 0:
        return -on_grade_list(-percent)
    return next(g for g in GRADE_LIST if g <= percent + 1e-4)


def _decimal(value) -> Decimal:
    return Decimal(str(sp.N(value, 30)))


def _plain(d: Decimal) -> str:
    text = format(d, "f")
    return text[1:] if d == 0 and text.startswith("-") else text      # −0.00 is written 0.00


def number_text(x: float) -> str:
    """A float as Moodle reads it: decimal point, exponent allowed (its NUMBER_REGEX)."""
    return "0" if x == 0 else repr(float(x))


def _roundings(exact: Decimal, tol: float) -> list[str]:
    """The value rounded and truncated at 0, 1, 2 … decimals, while a unit of the last place
    is still wider than the tolerance (beyond that every rounding lies inside it)."""
    out = []
    for d in range(MAX_ROUNDING_DECIMALS + 1):
        unit = Decimal(1).scaleb(-d)
        for mode in (ROUND_HALF_UP, ROUND_DOWN):
            text = _plain(exact.quantize(unit, rounding=mode))
            if text not in out:
                out.append(text)
        if float(unit) / 2 <= tol:
            break
    return out


class Answers:
    """The answers a numeric field accepts, asked of the grader: the exact value within this
    tool's tolerance, each rounding it marks right or half right outside that tolerance, the
    values of the wrong rules it names (with their feedback)."""

    def __init__(self, grader: Grader, problem, lang: str):
        self.grader, self.problem, self.lang = grader, problem, lang
        declared = GradingConfig.of(problem)
        self.exact_form = declared.exact_parts
        # Moodle reads decimals only: a part asked in exact form is graded on its decimal value
        self.cfg = dataclasses.replace(declared, exact_parts=frozenset())
        self.exact = grader.solution(problem)

    def tolerance(self, value: float, scale: float | None = None) -> float:
        tol = self.cfg.tolerance
        return max(tol.rtol * (abs(value) if scale is None else scale), tol.atol)

    def grade(self, part: str, text: str):
        r = self.grader.grade_part(self.problem, part, text, cfg=self.cfg)
        return (r.score / r.max_score if r.max_score else 0.0), r.feedback

    def numeric(self, part: str, kind: str, value, index: int | None, out: Exported) -> list[Alt]:
        """Answers of the field for ``part`` (component ``index`` of a vector, else the number)."""
        if part in self.exact_form:
            out.note("exact")
        comps = value if index is not None else (value,)
        floats = [float(c) for c in comps]
        target = floats[index or 0]
        scale = (math.sqrt(sum(f * f for f in floats)) or 1.0) if index is not None else None   # the grader's
        tol = self.tolerance(target, scale)
        accepted = [Alt(number_text(target), 100.0, "", number_text(tol))]
        for text in _roundings(_decimal(comps[index or 0]), tol):
            if abs(float(text) - target) <= tol:
                continue
            score, feedback = self.grade(part, self._typed(comps, index, text, kind))
            if score > 0:
                accepted.append(Alt(text, self.fraction(score, out), feedback, "0"))
        named = self._wrong_rules(part, kind, index, target, tol, floats, out)
        alts, shadowed = first_match_order(accepted, named)
        for short, long in shadowed:
            if short.fraction < long.fraction and short in accepted:   # 5.5 (too few digits) behind 5.50
                exact = _plain(_decimal(comps[index or 0]).quantize(Decimal(1).scaleb(-_places(long.text) - 2)))
                out.note("digits", short=short.text, long=long.text, exact=exact)
        return alts

    def _typed(self, comps, index, text, kind) -> str:
        """What a student would type: the candidate in its place, the exact value elsewhere."""
        if index is None:
            return text
        shown = [text if i == index else _plain(_decimal(c)) for i, c in enumerate(comps)]
        return "(" + "; ".join(shown) + ")"

    def fraction(self, score: float, out: Exported) -> float:
        percent = on_grade_list(score * 100)
        if abs(percent - score * 100) > 1e-4:
            out.note("credit")
        return percent

    def _wrong_rules(self, part, kind, index, target, tol, floats, out) -> list[Alt]:
        """The value each named wrong rule gives this field, with the grader's feedback for it
        (when the grader does not mark it right: a rule may change nothing here)."""
        alts = []
        for mistake in mistakes_for(self.problem):
            try:
                wrong = self.grader.solution(self.problem, mistake=mistake.conventions).answers.get(part)
            except Exception:  # noqa: BLE001 - a wrong rule that cannot run explains no answer
                continue
            try:
                comps = tuple(float(c) for c in wrong) if index is not None else (float(wrong),)
            except (TypeError, ValueError):
                continue
            if len(comps) != len(floats):
                continue
            w = comps[index or 0]
            if not math.isfinite(w) or abs(w - target) <= tol:
                continue
            # the whole wrong value is graded, so that the grader names the rule
            typed = "(" + "; ".join(number_text(c) for c in comps) + ")" if index is not None else number_text(w)
            score, feedback = self.grade(part, typed)
            if score < 1:   # matched as the grader matches a wrong rule's value: within its tolerance
                wrong_scale = (math.sqrt(sum(c * c for c in comps)) or 1.0) if index is not None else None
                alts.append(Alt(number_text(w), self.fraction(score, out), feedback,
                                number_text(self.tolerance(w, wrong_scale))))
        return alts


def _places(text: str) -> int:
    return len(text.partition(".")[2])


def _interval(a: Alt) -> tuple[float, float]:
    v, t = float(a.text), abs(float(a.tolerance or 0))
    return v - t, v + t


def _inside(a: Alt, b: Alt) -> bool:
    """Every response ``a`` matches is matched by ``b`` (Moodle compares values: 5.5 is 5.50)."""
    (lo, hi), (blo, bhi) = _interval(a), _interval(b)
    eps = 1e-12 * max(1.0, abs(lo), abs(hi))
    return blo - eps <= lo and hi <= bhi + eps


def first_match_order(accepted: list[Alt], named: list[Alt]) -> tuple[list[Alt], list[tuple[Alt, Alt]]]:
    """Moodle grades a number by the first answer that matches it. The answers the grader
    accepts (the exact value, its roundings) come first, by credit, then the named wrong rules,
    by credit: a wrong rule is never preferred to an accepted rounding. An answer that lies
    inside an earlier one could never match and is left out; the pairs (left out, the earlier
    answer that takes its responses) are returned too."""
    kept, shadowed = [], []
    for a in sorted(accepted, key=lambda a: -a.fraction) + sorted(named, key=lambda a: -a.fraction):
        earlier = next((b for b in kept if _inside(a, b)), None)
        if earlier is None:
            kept.append(a)
        else:
            shadowed.append((a, earlier))
    return kept, shadowed


# --- fields per answer kind ---------------------------------------------------------------

def _kind(problem, part: str, value) -> str:
    """The answer kind the grader reads this part as (declared by the topic)."""
    if kind_of is not None:
        return kind_of(problem, part)[0].kind.value
    return part_kind(part, value)


def part_name(problem, part: str, kind: str, lang: str) -> str:
    """The part as the question names it: the topic's declared name when it has one (its
    ``ANSWER_PARTS``), else the lecture's symbol, as HTML."""
    from .. import parts as declared_parts
    table = getattr(topic_module(problem.topic), "ANSWER_PARTS", None)
    find = getattr(declared_parts, "find_part", None)
    declared = find(table, part) if table and find else None
    if declared is not None:   # it starts the line: sentence case ("các mặt khuất" → "Các mặt khuất")
        name = declared.name(part, lang)
        return plain_html(name[:1].upper() + name[1:])
    words = layout._word_label(part, lang)
    if words:
        return plain_html(words)
    if kind == "faces" and part in _VERDICT_KEYS:      # a set of faces named by its verdict
        word = STATUS_CHOICES[lang][_VERDICT_KEYS.index(part)]
        return plain_html(f"Các mặt {word}" if lang == "vi" else f"The {word} faces")
    n_lights = len(problem.given.get("lights") or ()) or 1
    symbol = layout.part_label(problem, part, n_lights)
    if symbol == part and part.count(".") >= 2:      # faces.<F>.<what>: what, of the named item
        head, *middle, what = part.split(".")
        what = WORDS[lang]["verdict"] if kind == "status" else what.replace("dot", " · ")
        return f"{latex(what) if kind != 'status' else plain_html(what)} ({plain_html('.'.join(middle))})"
    return latex(symbol)


def _choices_faces(problem) -> list[str]:
    faces = problem.given.get("faces") or {}
    return list(faces)


def _face_blank(part: str, expected: list, problem, lang: str, out: Exported) -> Blank:
    """Moodle's multiple-response scoring, which cgsolve's is: +1/n per right face, −1/m per
    wrong one (m the faces not in the set), never below 0. No face: the choice "none" (with
    every face in the set, "none" is the only wrong choice and takes everything away)."""
    faces = _choices_faces(problem)
    n, m = len(expected), len([f for f in faces if f not in expected])
    if n > 9:
        raise SolverError(f"{problem.id}: {part}: {n} faces in a set, more than Moodle's grade list can weigh")
    right = on_grade_list(100 / n) if n else 0.0
    wrong = -on_grade_list(100 / m) if m else -100.0
    if abs(abs(wrong) - 100 / max(m, 1)) > 1e-4:
        out.note("credit")
    alts = [Alt(name, right if name in expected else wrong) for name in faces]
    if not n:
        out.note("none")
    alts.append(Alt(WORDS[lang]["none_choice"], 100.0 if not n else wrong))
    return Blank("MULTIRESPONSE", alts, part)


def _graded_choices(part: str, words, answers: "Answers", out: Exported) -> list[Alt]:
    """Each choice with the credit and feedback the grader gives it as an answer (a face seen
    edge-on is right as "visible" by the slides and as "hidden" by the strict reading)."""
    alts = []
    for word in words:
        score, feedback = answers.grade(part, word)
        alts.append(Alt(word, answers.fraction(score, out), feedback if score < 1 else ""))
    if sum(a.fraction == 100 for a in alts) > 1:
        out.note("readings")
    return alts


def _status_blank(part: str, lang: str, answers: "Answers", out: Exported) -> Blank:
    """The four verdicts in the lecture's words."""
    return Blank("MULTICHOICE", _graded_choices(part, STATUS_CHOICES[lang], answers, out), part)


def _label_blank(part: str, value: str, problem, answers: "Answers", out: Exported) -> Blank:
    """The surfaces (and the background) an answer may name."""
    return Blank("MULTICHOICE", _graded_choices(part, sorted(answer_names(problem, (value,))), answers, out), part)


def _other_sets(grader: Grader, problem, part: str, value) -> bool:
    """Does an accepted reading of the lecture give this face set another value? (Moodle's
    choice list holds one right set.)"""
    for r in getattr(topic_module(problem.topic), "READINGS", ()):
        if r.concerns(part) and r.applies_to(problem):
            other = grader.solution(problem, mistake=tuple(r.conventions.items())).answers.get(part)
            if other is not None and sorted(other) != sorted(value):
                return True
    return False


def _cell_blank(part: str, cell, answers: Answers, problem) -> Blank:
    """A cell of a depth or frame buffer: a number within the tolerance, or a name with every
    word the grader takes for it ("max", "∞" …)."""
    if isinstance(cell, str):
        # the words the solution prints (+∞, nền) are candidates too: the grader decides
        printed = {"+∞", *BACKGROUND.values()}
        words = [cell] + sorted((INF_WORDS | printed | set(answer_names(problem, ()))) - {cell})
        right = [w for w in words if cell_equal(w, cell, answers.cfg.tolerance)]
        return Blank("SHORTANSWER", [Alt(w, 100.0) for w in right], part)
    tol = answers.tolerance(float(cell))
    return Blank("NUMERICAL", [Alt(number_text(float(cell)), 100.0, "", number_text(tol))], part)


def export_fields(grader: Grader, problem, lang: str) -> Exported:
    """The answer fields of every asked part, in solution order."""
    out = Exported()
    answers = Answers(grader, problem, lang)
    values = answers.exact.answers
    for part in problem.wanted_parts():
        value = values.get(part)
        kind = _kind(problem, part, value)
        if value is None or kind in ("unsupported", "record"):
            continue            # a record (tests, splits): shown in the solution, not graded
        if isinstance(value, Undefined):
            out.note("undefined")
            continue
        out.fields.append((part, kind, _blanks_for(part, kind, value, answers, problem, lang, out)))
    return out


def _blanks_for(part, kind, value, answers: Answers, problem, lang, out: Exported) -> list[Blank]:
    if kind in NUMERIC_KINDS:
        return [Blank("NUMERICAL", answers.numeric(part, kind, value, None, out), part)]
    if kind in VECTOR_KINDS:
        out.note("vector")
        if kind in ("normal", "plane"):
            out.note(kind)
        return [Blank("NUMERICAL", answers.numeric(part, kind, value, i, out), part) for i in range(len(value))]
    if kind == "faces":
        if _other_sets(answers.grader, problem, part, value):
            out.note("reading")
        return [_face_blank(part, list(value), problem, lang, out)]
    if kind == "status":
        return [_status_blank(part, lang, answers, out)]
    if kind == "label":
        return [_label_blank(part, value, problem, answers, out)]
    if kind == "order":
        return [Blank("MULTICHOICE", [Alt(name, 100.0 if name == right else 0.0) for name in value], part)
                for right in value]
    if kind == "table":
        return [_cell_blank(part, cell, answers, problem) for row in value for cell in row]
    raise SolverError(f"{problem.id}: {part}: no Moodle field for an answer of kind {kind}")


def _has_other_orders(grader: Grader, problem, part: str, value) -> bool:
    """Does the grader accept another order than the solution's? (tried over the permutations
    of a short order; a long one is assumed to have some)"""
    from itertools import islice, permutations
    if len(value) > 6:
        return True
    for order in islice(permutations(value), 1, None):
        r = grader.grade_part(problem, part, ", ".join(order))
        if r.score >= r.max_score:
            return True
    return False


# --- Cloze text -----------------------------------------------------------------------------

# Moodle 4.5's Cloze parser (question/type/multianswer/questiontype.php) cuts a blank at "~",
# "#" and "}" not preceded by "\" (or, in an answer, by "&" or "&amp;"), then decodes HTML
# entities, then turns "\}" into "}" and "\#" into "#" — and undoes nothing else ("\/" stays
# "\/"). So every character the cut or the two replacements would read is written as a
# numeric entity, which only the decoding reads; "\" too, lest it hide the blank's own end.
_CLOZE_ENTITY = {"&": "&#38;", "#": "&#35;", "}": "&#125;", "~": "&#126;", "\\": "&#92;",
                 "{": "&#123;", "<": "&lt;", ">": "&gt;", "\n": " ", "\r": " "}


def cloze_escape(stored: str) -> str:
    """The text Moodle's Cloze parser reads back as ``stored`` (an answer, or a feedback's
    HTML). Its last step turns "\\}" into "}" and "\\#" into "#": a backslash before each of
    those two is written first, so that the step gives back exactly ``stored``."""
    protected = stored.replace("}", "\\}").replace("#", "\\#")
    return "".join(_CLOZE_ENTITY.get(c, c) for c in protected)


def cloze_feedback(text: str) -> str:
    """A feedback sentence in a blank: Moodle shows it as HTML."""
    return cloze_escape(no_tex(_esc(text)))


def cloze_answer(text: str, kind: str) -> str:
    """A choice is HTML (shown as text); a short answer is compared with what the student
    types, "*" being its wildcard unless written "\\*"."""
    if kind == "SHORTANSWER":
        return cloze_escape(text.replace("*", "\\*"))
    return cloze_escape(no_tex(_esc(text)))


def _fraction_mark(fraction: float) -> str:
    return "=" if fraction == 100 else f"%{_percent(fraction)}%"


def _percent(fraction: float) -> str:
    return f"{fraction:.5f}".rstrip("0").rstrip(".")


def cloze_blank(b: Blank, weight: int) -> str:
    alts = []
    for a in b.alts:
        if b.kind == "NUMERICAL":       # a number as Moodle's NUMBER_REGEX reads it: nothing to escape
            text = a.text + (f":{a.tolerance}" if a.tolerance is not None else "")
        else:
            text = cloze_answer(a.text, b.kind)
        fb = f"#{cloze_feedback(a.feedback)}" if a.feedback else ""
        alts.append(_fraction_mark(a.fraction) + text + fb)
    return "{" + f"{weight}:{b.kind}:" + "~".join(alts) + "}"


def _lcm(numbers) -> int:
    return reduce(lambda a, b: a * b // math.gcd(a, b), numbers, 1)


def integer_weights(fields, cfg: GradingConfig) -> tuple[dict[int, int], int]:
    """Cloze weights, which Moodle takes as the question's marks (it ignores ``defaultgrade``
    for Cloze) and reads as whole numbers: each part's points shared evenly by its blanks. The
    smallest scale k that makes every share whole is used, so the weights sum to k × the
    points: k = 1 when every part has whole points and no more blanks than points divide.
    Returns the weights (by blank) and k."""
    shares = {}
    for part, _, blanks in fields:
        points = Fraction(str(cfg.max_score(part)))
        for b in blanks:
            shares[id(b)] = points / len(blanks)
    k = _lcm(s.denominator for s in shares.values())
    return {key: int(s * k) for key, s in shares.items()}, k


def _sep(lang: str) -> str:
    return "; " if lang == "vi" else ", "


def plane_scale(value, lang: str) -> str:
    """Which multiple of a plane (A; B; C; D) the blanks take, as the question says it: its D
    (the first non-zero of A, B, C when D = 0). cgsolve accepts any non-zero multiple; told one
    coefficient, a student's plane has one multiple left, the solution's."""
    names = "ABCD"
    k = 3 if value[3] != 0 else next((i for i in range(3) if value[i] != 0), 3)
    return latex(f"{names[k]} = {fmt.exact(value[k], lang)}")


def _field_html(problem, part, kind, blanks, weights, lang, value) -> str:
    name = part_name(problem, part, kind, lang)
    cells = [cloze_blank(b, weights[id(b)]) for b in blanks]
    if kind == "plane":
        body = "(" + _sep(lang).join(cells) + ")" + f", {WORDS[lang]['with']} {plane_scale(value, lang)}"
    elif kind in VECTOR_KINDS:
        body = "(" + _sep(lang).join(cells) + ")"
    elif kind == "order":
        body = " → ".join(cells)
    elif kind == "table":
        body = _table_html(cells, value)
    else:
        body = " ".join(cells)
    return f"<p>{name} = {body}</p>" if kind != "table" else f"<p>{name}:</p>{body}"


def _table_html(cells, value) -> str:
    """A raster table of blanks: rows by y, columns by x, as the solution prints it."""
    x0, y0 = getattr(value, "x0", 0), getattr(value, "y0", 0)
    width = len(value[0]) if value else 0
    head = "<tr><th>y \\ x</th>" + "".join(f"<th>{x0 + i}</th>" for i in range(width)) + "</tr>"
    rows, k = [], 0
    for j, row in enumerate(value):
        rows.append(f"<tr><th>{y0 + j}</th>" + "".join(f"<td>{cells[k + i]}</td>" for i in range(len(row))) + "</tr>")
        k += len(row)
    return f'<table class="generaltable">{head}{"".join(rows)}</table>'


def _esc(text: str) -> str:
    import html
    return html.escape(text)


# --- questions ------------------------------------------------------------------------------

_NOT_XML = re.compile("[^\t\n\r\x20-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]")


def xml_text(text: str) -> str:
    """Text XML 1.0 can hold: a control character from a problem file becomes U+FFFD."""
    return _NOT_XML.sub("\ufffd", text)


def cdata(text: str) -> str:
    """A text field as Moodle writes one: CDATA, "]]>" split over two sections. Moodle's XML
    reader (lib/xmlize.php) drops every piece of character data that is only white space, and
    its parser cuts text at each entity and letter outside ASCII: a space between two escaped
    tags, or before "đ", would be lost; inside CDATA it is kept. A line break (a piece of its
    own) is written as the space it means in HTML."""
    body = re.sub(r"\s*[\r\n]+\s*", " ", xml_text(text)).strip()
    return "<![CDATA[" + body.replace("]]>", "]]]]><![CDATA[>") + "]]>"


def _sub(parent, tag: str, text=None, **attrs):
    el = ET.SubElement(parent, tag, attrs)
    if text is not None:
        el.text = xml_text(str(text))
    return el


def _text(parent, tag: str, html_text: str, fmt: str = "html"):
    el = _sub(parent, tag, format=fmt)
    _sub(el, "text", html_text)
    return el


def _notes_html(notes: dict, lang: str, decimal: str) -> str:
    if not notes:
        return ""
    items = "".join(f"<li>{plain_html(_note(k, values, lang, decimal))}</li>" for k, values in notes.items())
    return f"<h4>{plain_html(WORDS[lang]['notes'])}</h4><ul>{items}</ul>"


def _note(key: str, values: dict, lang: str, decimal: str) -> str:
    """A note's sentence, its numbers written with the separator the site reads."""
    shown = {k: decimal_text(v, decimal) for k, v in values.items()}
    return WORDS[lang][key].format(**shown)


def default_decimal(lang: str) -> str:
    """The separator assumed for a bank in this language (``--decimal`` says another): a comma
    in Vietnamese, a point in English."""
    return "comma" if lang == "vi" else "point"


def decimal_text(number: str, decimal: str) -> str:
    """A number as the student types it on the site (``--decimal``)."""
    text = str(number)
    return text.replace(".", ",") if decimal == "comma" else text


def question(grader: Grader, problem, lang: str, decimal: str | None = None) -> ET.Element:
    """The Moodle question of one problem (or variant); ``decimal`` ("point" or "comma", by
    default the language's) is the separator the question tells students to type: it must be
    the one the Moodle site's language pack reads (an English site reads -0,70 as −70)."""
    decimal = decimal or default_decimal(lang)
    out = export_fields(grader, problem, lang)
    if not out.fields:
        raise SolverError(f"{problem.id}: no part of this problem can be asked in Moodle")
    cfg = GradingConfig.of(problem)
    statement = blocks_html(layout.statement(problem, lang))
    kinds = [k for _, k, _ in out.fields]
    if len(out.fields) == 1 and kinds[0] in NUMERIC_KINDS:
        qtype = "numerical"
    elif len(out.fields) == 1 and kinds[0] == "faces":
        qtype = "multichoice"
    elif len(out.fields) == 1 and kinds[0] == "order":
        qtype = "ordering"
    else:
        qtype = "cloze"
    if qtype == "cloze" and len(out.fields) > 1:
        out.note("ecf")
    if qtype == "cloze" and "order" in kinds:
        out.note("positions")
    for part, kind, _ in out.fields:
        if kind == "order" and _has_other_orders(grader, problem, part, grader.solution(problem).answers[part]):
            out.note("orders")
    if any(k in NUMERIC_KINDS + VECTOR_KINDS or k == "table" for k in kinds):
        # Moodle reads a number with its site's separator (the language pack's decsep): -0,70 is −70 in English
        statement += f"<p><em>{plain_html(WORDS[lang]['decimal_' + decimal])}</em></p>"
    if "angle" in kinds:      # Moodle's number field takes no ° (cgsolve reads "60°" as 60)
        statement += f"<p><em>{plain_html(WORDS[lang]['degrees'])}</em></p>"
    points = sum(Fraction(str(cfg.max_score(p))) for p, _, _ in out.fields)
    body = ""
    if qtype == "cloze":
        weights, k = integer_weights(out.fields, cfg)
        body = _cloze_body(problem, out, weights, lang)
        if k != 1:     # Moodle's marks for a Cloze question are its weights' sum
            out.note("marks", points=_percent(float(points)), marks=_percent(float(points * k)))
    q = ET.Element("question", type=qtype)
    name = _sub(q, "name")
    _sub(name, "text", f"{problem.id} — {problem.title[lang]}")
    _text(q, "questiontext", statement + body)
    feedback = solution_html(build(solve(problem), lang)) + _notes_html(out.notes, lang, decimal)
    _text(q, "generalfeedback", feedback)
    _sub(q, "defaultgrade", _percent(float(points)))
    _sub(q, "penalty", "0")
    _sub(q, "hidden", "0")
    _sub(q, "idnumber", problem.id)
    {"numerical": _numerical, "multichoice": _multichoice, "ordering": _ordering,
     "cloze": lambda q, out, lang: None}[qtype](q, out, lang)
    return q


def _cloze_body(problem, out: Exported, weights, lang) -> str:
    values = solve(problem).answers
    return "".join(_field_html(problem, part, kind, blanks, weights, lang, values[part])
                   for part, kind, blanks in out.fields)


def _answer(q, a: Alt, fmt: str = "moodle_auto_format"):
    el = _sub(q, "answer", fraction=_percent(a.fraction), format=fmt)
    _sub(el, "text", a.text if fmt != "html" else plain_html(a.text))
    _text(el, "feedback", plain_html(a.feedback))
    if a.tolerance is not None:
        _sub(el, "tolerance", a.tolerance)
    return el


def _numerical(q, out: Exported, lang):
    for a in out.fields[0][2][0].alts:
        _answer(q, a)
    _sub(q, "unitgradingtype", "0")
    _sub(q, "unitpenalty", "0")
    _sub(q, "showunits", "3")          # no units
    _sub(q, "unitsleft", "0")


def _multichoice(q, out: Exported, lang):
    _sub(q, "single", "false")
    _sub(q, "shuffleanswers", "true")
    _sub(q, "answernumbering", "none")
    for a in out.fields[0][2][0].alts:
        _answer(q, a, "html")


def _ordering(q, out: Exported, lang):
    """Moodle's ordering question (question/type/ordering, import_from_xml): every item shown
    (its default shows a random subset), ALL_OR_NOTHING as cgsolve grades a painting order (an
    unknown name is read as "relative to the next item"), and ``shownumcorrect`` given: without
    it the importer makes hints with no text format, which PostgreSQL refuses, and the import
    stops there."""
    order = [b.alts[[a.fraction for a in b.alts].index(100.0)].text for b in out.fields[0][2]]
    _sub(q, "layouttype", "VERTICAL")
    _sub(q, "selecttype", "ALL")
    _sub(q, "selectcount", str(len(order)))
    _sub(q, "gradingtype", "ALL_OR_NOTHING")
    _sub(q, "showgrading", "SHOW")
    _sub(q, "numberingstyle", "none")
    _sub(q, "shownumcorrect", "1")
    for position, name in enumerate(order, start=1):
        el = _sub(q, "answer", fraction=str(position), format="html")   # its fraction is the position
        _sub(el, "text", plain_html(name))


def _category(quiz, course: str, problem, lang: str):
    q = _sub(quiz, "question", type="category")
    cat = _sub(q, "category")
    _sub(cat, "text", f"$course$/top/{_path_word(course)}/{_path_word(problem.id)}")
    _text(q, "info", plain_html(problem.title[lang]))
    _sub(q, "idnumber", problem.id)


def _path_word(name: str) -> str:
    """A category name: Moodle splits the path at "/" (a literal one is written "//")."""
    return name.replace("/", "//")


# A bank is one upload and one import: 2000 questions take about 15 minutes to write here and
# an import of that size runs into a site's upload and time limits.
MAX_BANK_QUESTIONS = 2000
# PHP's default upload_max_filesize (a site may set another): a bigger bank is said so.
UPLOAD_LIMIT = 2 * 1024 * 1024


def bank(problems, count: int, seed: int, lang: str = "en", course: str = "cgsolve", warn=print,
         decimal: str | None = None) -> ET.Element:
    """The ``<quiz>`` of ``count`` variants of each problem (seeds ``seed`` … ``seed + count − 1``).
    A problem with no variants (``NoVariants``: none of its numbers can move), or a seed with no
    usable variant, is skipped with one message through ``warn``; the others are exported.
    More than ``MAX_BANK_QUESTIONS`` questions are refused before any is made."""
    from ..grading.variants import NoVariants, make_variant
    if len(problems) * count > MAX_BANK_QUESTIONS:
        raise SolverError(f"{len(problems)} problems × --count {count} = {len(problems) * count} questions: "
                          f"a bank holds at most {MAX_BANK_QUESTIONS} (write several banks)")
    quiz = ET.Element("quiz")
    grader = Grader(lang)
    for problem in problems:
        made = []
        for s in range(seed, seed + count):
            try:
                made.append(question(grader, make_variant(problem, s), lang, decimal))
            except SolverError as err:
                if s == seed and isinstance(err, NoVariants):
                    warn(f"{err}: skipped")
                    break
                warn(f"{err}: {problem.id}@{s} skipped")
        if made:
            _category(quiz, course, problem, lang)
            quiz.extend(made)
    return quiz


def to_xml(quiz: ET.Element) -> bytes:
    """The bank as Moodle XML: every ``<text>`` a CDATA section (:func:`cdata`)."""
    out = ['<?xml version="1.0" encoding="UTF-8"?>\n']
    _write(quiz, 0, out)
    return "".join(out).encode("utf-8")


def _write(el: ET.Element, depth: int, out: list) -> None:
    from xml.sax.saxutils import escape, quoteattr
    pad = "  " * depth
    attrs = "".join(f" {k}={quoteattr(xml_text(str(v)))}" for k, v in el.attrib.items())
    if len(el):
        out.append(f"{pad}<{el.tag}{attrs}>\n")
        for child in el:
            _write(child, depth + 1, out)
        out.append(f"{pad}</{el.tag}>\n")
    elif not el.text:
        out.append(f"{pad}<{el.tag}{attrs}/>\n")
    else:
        body = cdata(el.text) if el.tag == "text" else escape(xml_text(el.text))
        out.append(f"{pad}<{el.tag}{attrs}>{body}</{el.tag}>\n")


def write_bank(paths, count: int, seed: int, output, lang: str = "en", course: str = "cgsolve", warn=print,
               decimal: str | None = None) -> int:
    """``cgsolve moodle``: the bank of the problem files ``paths`` written to ``output``; the
    number of questions written. A file that does not load is reported and skipped; the bank's
    size is said (through ``warn``) before it is written."""
    from pathlib import Path
    from ..errors import user_message
    from ..problem import load_problem
    from ..report.publish import write_atomic
    folder = Path(output).parent
    if not folder.is_dir():     # before any work (the message would name a temporary file)
        raise SolverError(f"{folder}: the folder for {Path(output).name} does not exist")
    problems = []
    for path in paths:
        try:
            problems.append(load_problem(path))
        except SolverError as err:
            warn(user_message(err))
    quiz = bank(problems, count, seed, lang, course, warn, decimal)
    data = to_xml(quiz)
    n = sum(1 for q in quiz if q.get("type") != "category")
    size = f"{len(data) / 1024 / 1024:.1f} MB"
    warn(f"{output}: writing {n} questions, {size}" + (
        " (more than PHP's default upload limit of 2 MB: the site's limit must allow it)"
        if len(data) > UPLOAD_LIMIT else ""))
    write_atomic(Path(output), data)
    return n
