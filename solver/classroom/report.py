"""The class report after grading: ``cgsolve grade … --report DIR``.

Writes into ``DIR`` (created; nothing outside it; each file whole or not at all):

* ``index.html`` (always) and ``index.pdf`` (``pdf=True``): the number of students, mean,
  median and SD of the totals, their histogram, Cronbach's α; per exercise and part (named as
  the lecture names the quantity) facility, SD, discrimination, the count of each verdict,
  credit through error carried forward, the parts flagged for review; per part what went
  wrong (answers matching each named wrong rule, with its sentence, and the five most common
  wrong answers); the students with their totals, each linking to ``students/<name>.html``;
* ``stats.csv``: one row per part (data: decimal point, an undefined value is an empty cell);
* ``gradebook.csv``: one row per student, one column per exercise, then ``total``.

The statistics are :mod:`solver.classroom.stats`'s (its docstring states the decisions:
sample SDs, a missing row scores 0, a duplicated row counts once, the first). Rows that are no
item (an unknown problem or part, a broken problem file, a part that is shown but not graded,
a duplicate) are counted apart with their reason. "Wrong answers" are the answers not fully
right that a student wrote: graded incorrect, partial (error carried forward included) or
invalid (unreadable: a notation many students share shows there), as written, surrounding
spaces removed, cut to 120 characters (so are student ids in the document; the CSVs keep
them whole); an empty answer is *missing*, not a wrong answer.

The report is a :class:`solver.report.document.ClassReport` rendered by the solution book's
HTML and LaTeX renderers: the same escaping of untrusted text (student ids, answers).
"""

from __future__ import annotations

import csv
import io
import math
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable

import numpy as np

from ..grading.batch import VERDICT_COLUMNS, BrokenProblem, review_cell
from ..grading.classfile import neutralise
from ..grading.grade import Grader
from ..grading.kinds import kind_of
from ..grading.misconceptions import MISTAKES
from ..grading.variant_topics import PROBLEM_PART_NAMES
from ..grading.variants import split_variant_id
from ..grading.words import verdict_word
from ..parts import Kind
from ..report.document import Chart, ClassReport, Code, Link, Math, Para, Section, Table, Text, Verbatim
from . import stats
from .files import sheet_name
from .model import GradedRow

TOP_WRONG = 5
MAX_REVIEW_ROWS = 2000  # rows shown for the teacher to look at (graded.csv has them all)
SHOWN_CHARS = 120       # a longer answer or student id is shown cut, with "…" (the CSVs keep ids whole)
WRONG_VERDICTS = ("incorrect", "partial", "invalid")
STATS_COLUMNS = ("problem", "part", "n", "mean", "max_score", "facility", "sd", "discrimination", *VERDICT_COLUMNS)

WORDS = {
    "title": {"en": "Class report", "vi": "Báo cáo kết quả của lớp"},
    "contents": {"en": "Contents", "vi": "Mục lục"},
    "overview": {"en": "Overview", "vi": "Tổng quan"},
    "students_n": {"en": "Students", "vi": "Số sinh viên"},
    "exercise_n": {"en": "Problem {k}", "vi": "Bài {k}"},
    "problem_file": {"en": "Problem file (id)", "vi": "Tệp đề (mã)"},
    "problem_title": {"en": "Title", "vi": "Tên bài"},
    "own_variants": {"en": "the original; each student had a variant with their own numbers",
                     "vi": "đề gốc; mỗi sinh viên làm một biến thể với số liệu riêng"},
    "max_total": {"en": "Highest possible total", "vi": "Tổng điểm tối đa"},
    "mean": {"en": "Mean", "vi": "Trung bình"},
    "median": {"en": "Median", "vi": "Trung vị"},
    "sd": {"en": "Standard deviation", "vi": "Độ lệch chuẩn"},
    "alpha": {"en": "Cronbach's α", "vi": "Hệ số α của Cronbach"},
    "quantity": {"en": "Quantity", "vi": "Đại lượng"},
    "value": {"en": "Value", "vi": "Giá trị"},
    "histogram": {"en": "Total scores: how many students in each interval",
                  "vi": "Tổng điểm: số sinh viên trong mỗi khoảng"},
    "total_score": {"en": "Total score", "vi": "Tổng điểm"},
    "parts": {"en": "Parts", "vi": "Từng câu"},
    "problem": {"en": "Problem", "vi": "Bài"},
    "part": {"en": "Part", "vi": "Câu"},
    "max_score": {"en": "Points", "vi": "Điểm tối đa"},
    "facility": {"en": "Facility", "vi": "Độ dễ"},
    "discrimination": {"en": "Discrimination", "vi": "Độ phân biệt"},
    "stats_note": {"en": "Facility: the mean score as a fraction of the part's points. Discrimination: the "
                         "correlation of the part's score with the rest of the test (total − part). Standard "
                         "deviations divide by n − 1. A student with no answer to a part scores 0 for it.",
                   "vi": "Độ dễ: điểm trung bình chia cho điểm tối đa của câu. Độ phân biệt: hệ số tương quan "
                         "giữa điểm của câu và điểm phần còn lại của bài (tổng − câu). Độ lệch chuẩn chia cho "
                         "n − 1. Sinh viên không trả lời một câu được 0 điểm câu đó."},
    "verdicts": {"en": "Verdicts", "vi": "Kết quả chấm"},
    "ecf_rows": {"en": "Carried forward: answers", "vi": "Tính tiếp: số câu"},
    "ecf_points": {"en": "Carried forward: points", "vi": "Tính tiếp: số điểm"},
    "verdicts_note": {"en": "Carried forward: answers given credit because they follow correctly from the "
                            "student's own earlier wrong value (error carried forward), and the points they "
                            "earned. A student with no row for a part counts as missing.",
                      "vi": "Tính tiếp: các câu trả lời được điểm vì tính đúng từ giá trị sai trước đó của chính "
                            "sinh viên (tính tiếp từ lỗi trước), và số điểm của chúng. Sinh viên không có dòng "
                            "cho một câu được tính là chưa trả lời."},
    "flagged": {"en": "Parts to review", "vi": "Các câu cần xem lại"},
    "none_flagged": {"en": "No part is flagged.", "vi": "Không có câu nào cần xem lại."},
    "flagged_note": {"en": "The parts furthest below a threshold first (facility < 0.3, discrimination < 0.2), "
                           "at most {n}.",
                     "vi": "Các câu xa ngưỡng nhất đứng trước (độ dễ < 0,3, độ phân biệt < 0,2), nhiều nhất {n} câu."},
    "more_flagged": {"en": "{n} more parts are below a threshold, less far: `stats.csv` has the figures of every part.",
                     "vi": "Còn {n} câu khác dưới ngưỡng nhưng gần ngưỡng hơn: số liệu của mọi câu có trong tệp `stats.csv`."},
    "low_facility": {"en": "facility {v} < 0.3: few students got it right; go over this step in class",
                     "vi": "độ dễ {v} < 0,3: ít sinh viên làm đúng; nên giảng lại bước này"},
    "low_discrimination": {"en": "discrimination {v} < 0.2: strong and weak students score alike here; "
                                 "check the question and its key",
                           "vi": "độ phân biệt {v} < 0,2: sinh viên giỏi và yếu làm câu này như nhau; "
                                 "nên kiểm tra lại đề và đáp án"},
    "negative_discrimination": {"en": "discrimination {v} < 0: weaker students did better here than stronger ones; "
                                      "check the key first (a wrong key does this)",
                                "vi": "độ phân biệt {v} < 0: sinh viên yếu làm câu này tốt hơn sinh viên giỏi; "
                                      "nên kiểm tra đáp án trước (đáp án sai thường gây ra điều này)"},
    "wrong": {"en": "What went wrong", "vi": "Các lỗi thường gặp"},
    "nothing_wrong": {"en": "No answer was wrong.", "vi": "Không có câu trả lời sai."},
    "rule": {"en": "Wrong rule the answers match", "vi": "Quy tắc sai mà câu trả lời khớp"},
    "answers": {"en": "Answers", "vi": "Số câu trả lời"},
    "wrong_answer": {"en": "Most common wrong answers", "vi": "Câu trả lời sai gặp nhiều nhất"},
    "also_written": {"en": "also written {0}", "vi": "cũng viết {0}"},
    "count": {"en": "Count", "vi": "Số lần"},
    "mistake": {"en": "Mistake (each student's own variant)", "vi": "Lỗi (trên biến thể của từng sinh viên)"},
    "example": {"en": "For example", "vi": "Ví dụ"},
    "mean_line": {"en": "mean {0}", "vi": "trung bình {0}"},
    "median_line": {"en": "median {0}", "vi": "trung vị {0}"},
    "students": {"en": "Students", "vi": "Sinh viên"},
    "student": {"en": "Student", "vi": "Sinh viên"},
    "name": {"en": "Name", "vi": "Họ và tên"},
    "total": {"en": "Total", "vi": "Tổng"},
    "students_note": {"en": "Each student id links to that student's feedback sheet.",
                      "vi": "Mỗi mã sinh viên dẫn tới phiếu nhận xét của sinh viên đó."},
    "not_counted": {"en": "Rows not counted", "vi": "Các dòng không được tính"},
    "reason": {"en": "Reason", "vi": "Lý do"},
    "rows": {"en": "Rows", "vi": "Số dòng"},
    "undefined": {"en": "undefined: {reason}", "vi": "không xác định: {reason}"},
    "undefined_short": {"en": "undefined", "vi": "không xác định"},
    "nth_pixel": {"en": "pixel no. {k}", "vi": "điểm ảnh thứ {k}"},
    "review": {"en": "Answers for the teacher", "vi": "Các câu trả lời giáo viên cần xem"},
    "review_note": {"en": "First the readings the grader is unsure of (they keep their score; `graded.csv` marks them "
                          "in its `review` column), then the cells a teacher has decided (`cgsolve grade --overrides`).",
                    "vi": "Trước hết là các cách đọc mà máy chấm chưa chắc chắn (vẫn giữ điểm; cột `review` của tệp "
                          "`graded.csv` đánh dấu chúng), sau đó là các ô giáo viên đã chấm lại (lệnh "
                          "`cgsolve grade --overrides`)."},
    "written": {"en": "Answer as written", "vi": "Câu trả lời như đã viết"},
    "read": {"en": "What was read", "vi": "Máy đã đọc"},
    "score": {"en": "Score", "vi": "Điểm"},
    "decided": {"en": "Decided by", "vi": "Người chấm"},
    "by_teacher": {"en": "teacher", "vi": "giáo viên"},
    "by_grader": {"en": "grader (to review)", "vi": "máy chấm (cần xem)"},
    "review_more": {"en": "… and {n} more rows (`graded.csv` lists them all).",
                    "vi": "… và {n} dòng nữa (tệp `graded.csv` có đủ)."},
}

REASONS = {   # why a statistic is undefined (stats.Undefined.reason)
    "no_students": {"en": "no students", "vi": "không có sinh viên"},
    "one_student": {"en": "only one student", "vi": "chỉ có một sinh viên"},
    "constant_item": {"en": "every student has the same score on this part",
                      "vi": "mọi sinh viên có cùng điểm ở câu này"},
    "constant_rest": {"en": "the rest of the test gives every student the same score",
                      "vi": "phần còn lại của bài cho mọi sinh viên cùng số điểm"},
    "one_item": {"en": "fewer than two parts", "vi": "ít hơn hai câu"},
    "constant_total": {"en": "every student has the same total", "vi": "mọi sinh viên có cùng tổng điểm"},
    "no_points": {"en": "the part is worth no points", "vi": "câu này không có điểm"},
}

MISTAKES_SAID = {   # the grader's feedback codes (GradeResult.code) as a mistake, without the variant's numbers
    "wrong_value": {"en": "another value, matching no known mistake", "vi": "giá trị khác, không khớp lỗi nào đã biết"},
    "wrong": {"en": "another value, matching no known mistake", "vi": "giá trị khác, không khớp lỗi nào đã biết"},
    "label_wrong": {"en": "another surface", "vi": "mặt khác"},
    "component_wrong": {"en": "a component of the vector is wrong", "vi": "một thành phần của véc tơ sai"},
    "signs_wrong": {"en": "every component has the wrong sign", "vi": "mọi thành phần đều sai dấu"},
    "length_wrong": {"en": "the right direction, the wrong length", "vi": "đúng hướng nhưng sai độ dài"},
    "opposite_orientation": {"en": "the normal points the other way", "vi": "véc tơ pháp tuyến hướng ngược lại"},
    "too_few_digits": {"en": "the right value, rounded too coarsely", "vi": "giá trị đúng nhưng làm tròn quá thô"},
    "digits_wrong": {"en": "some digits written are wrong", "vi": "một số chữ số đã viết sai"},
    "exact_required": {"en": "a decimal where the exact form is asked", "vi": "số thập phân ở câu yêu cầu dạng chính xác"},
    "undefined_expected": {"en": "a value for a quantity that is undefined",
                           "vi": "một giá trị cho đại lượng không xác định"},
    "undefined_given": {"en": "said undefined, but the quantity exists", "vi": "ghi không xác định nhưng đại lượng xác định"},
    "wrong_dims": {"en": "a vector of another number of components", "vi": "véc tơ có số thành phần khác"},
    "set_partial": {"en": "some faces missing or extra", "vi": "thiếu hoặc thừa một số mặt"},
    "order_partial": {"en": "an order wrong from some position", "vi": "thứ tự sai từ một vị trí"},
    "order_wrong_pair": {"en": "an order that paints a wrong picture", "vi": "thứ tự vẽ ra hình sai"},
    "order_items": {"en": "an order of other polygons", "vi": "thứ tự gồm các đa giác khác"},
    "table_partial": {"en": "some cells of the table wrong", "vi": "một số ô của bảng sai"},
    "table_shape": {"en": "a table of another shape", "vi": "bảng có kích thước khác"},
    "ecf": {"en": "follows from the student's own earlier wrong value", "vi": "tính đúng từ giá trị sai trước đó"},
    "working_slip": {"en": "a slip in the working", "vi": "một bước tính trung gian sai"},
    "last_step_wrong": {"en": "the working is right, its result is not", "vi": "phần tính đúng nhưng kết quả sai"},
    "working_disagrees": {"en": "members of the chain of equalities disagree", "vi": "các vế của chuỗi bằng nhau không khớp"},
    "invalid": {"en": "unreadable", "vi": "không đọc được"},
    "other": {"en": "another mistake", "vi": "lỗi khác"},
}

NOT_COUNTED = {   # why a row is no item
    "unknown_problem": {"en": "the problem is not in the problem folder", "vi": "bài không có trong thư mục bài tập"},
    "unknown_part": {"en": "the problem has no such part", "vi": "bài không có câu này"},
    "broken_problem": {"en": "the problem's file could not be read", "vi": "không đọc được tệp của bài"},
    "not_graded": {"en": "the part is shown, not graded", "vi": "câu chỉ để trình bày, không chấm điểm"},
    "duplicate": {"en": "a second answer of the same student to the same part (the first counts)",
                  "vi": "câu trả lời thứ hai của cùng sinh viên cho cùng câu (tính câu đầu tiên)"},
}


def _w(key: str, lang: str, *args, **params) -> str:
    return WORDS[key][lang].format(*args, **params)


# Collecting the graded rows ------------------------------------------------------------------

@dataclass
class ItemTally:
    """What the rows of one item (exercise, part) say beyond the scores."""
    exercise: str
    part: str
    name: str                   # the part as the lecture names it (the grader's part_name)
    position: int               # the part's place in its problem's solution
    max_score: float = 0.0      # the largest max_score of its rows (the problem's points)
    verdicts: Counter = field(default_factory=Counter)
    ecf_rows: int = 0
    ecf_points: float = 0.0
    rules: Counter = field(default_factory=Counter)     # wrong rule's sentence → answers
    wrong: dict = field(default_factory=dict)           # a wrong answer's value → Counter of its spellings
    mistakes: Counter = field(default_factory=Counter)  # on variants: the mistake's words → answers
    examples: dict = field(default_factory=dict)        # the mistake's words → its first answer as written


class ClassTally:
    """The graded rows of a class reduced to what the report needs, one row at a time (usable
    as ``grade_file``'s ``on_row``): per student and item the first score, per item its counts.
    Memory: the scores, and per item its distinct wrong answers."""

    def __init__(self, problems, lang: str, grader: Grader | None = None):
        self.problems, self.lang = problems, lang
        self.grader = grader if grader is not None else Grader(lang)   # the class's: its part names are cached
        self.students: dict[str, None] = {}
        self.exercises: dict[str, None] = {}
        self.varied: set[str] = set()              # exercises answered on students' own variants
        self.items: dict[tuple, ItemTally] = {}
        self.first: dict[tuple, float] = {}      # (student, item) → the score of its first row
        self.not_counted: Counter = Counter()
        self._known: dict[str, object] = {}
        self.review: list[tuple] = []      # (row, what was read): readings to review, decisions of a teacher
        self.review_more = 0
        self._values: dict[tuple, tuple] = {}     # (problem, part, wrong answer, verdict) → its value

    def __call__(self, row: GradedRow) -> None:
        self.add(row)

    def add(self, row: GradedRow) -> None:
        self.students.setdefault(row.student, None)
        known = self._known.get(row.problem) or self._look_up(row)
        found, exercise, parts, rename = known
        r = row.result
        flag = review_cell(r)
        if flag or getattr(r, "teacher", False):
            if len(self.review) < MAX_REVIEW_ROWS:
                self.review.append((row, flag))
            else:
                self.review_more += 1
        reason = parts if isinstance(parts, str) else self._not_an_item(parts, row.part, r.max_score)
        if reason:
            self.not_counted[reason] += 1
            return
        key = (exercise, rename(row.part) if rename else row.part)
        cell = (row.student, key)
        if cell in self.first:
            self.not_counted["duplicate"] += 1
            return
        self.first[cell] = r.score
        item = self.items.get(key) or self._new_item(key, found, row.part)
        if r.max_score > item.max_score:
            item.max_score = r.max_score
        item.verdicts[r.verdict] += 1
        if r.ecf:
            item.ecf_rows += 1
            item.ecf_points += r.score
        if r.rule:
            item.rules[self._rule_text(found, r.rule, row.part)] += 1
        if r.verdict in WRONG_VERDICTS:
            answer = cut(row.answer.strip())             # cut: a class of huge answers stays small here
            if row.problem != row.exercise:              # a student's own variant: its values are its own
                said = self._mistake(found, r, row.part)
                item.mistakes[said] += 1
                item.examples.setdefault(said, answer)
            else:                                        # one problem for all: equal values are one answer
                seen = (row.problem, row.part, answer, r.verdict)     # a class repeats its wrong answers
                key = self._values.get(seen)
                if key is None:
                    key = self._values[seen] = self._value_key(found, row.part, answer, r.verdict)
                item.wrong.setdefault(key, Counter())[answer] += 1

    def _look_up(self, row: GradedRow) -> tuple:
        """(problem, exercise, its parts or why its rows are no item), once per problem name."""
        found = self.problems.get(row.problem)
        if found is None:
            known = (None, row.exercise, "unknown_problem", None)
        elif isinstance(found, BrokenProblem):
            known = (found, row.exercise, "broken_problem", None)
        else:
            known = (found, row.exercise, frozenset(found.parts()), _variant_part_name(row.problem, found))
            self.exercises.setdefault(row.exercise, None)
            if row.problem != row.exercise:
                self.varied.add(row.exercise)
        self._known[row.problem] = known
        return known

    @staticmethod
    def _not_an_item(parts: frozenset, part: str, max_score: float) -> str:
        if part not in parts:
            return "unknown_part"
        if max_score <= 0:
            return "not_graded"
        return ""

    def _new_item(self, key: tuple, found, part: str) -> ItemTally:
        name = self.grader.part_name(found, part) if key[1] == part else _place_name(found, key[1], part, self.lang)
        item = self.items[key] = ItemTally(key[0], key[1], name, found.parts().index(part))
        return item

    def _mistake(self, found, r, part: str) -> str:
        """The mistake a wrong answer on a variant matches, in words shared by every variant:
        the named wrong rule, else what the grader's feedback says without the variant's numbers."""
        if r.rule:
            return self._rule_text(found, r.rule, part)
        code = "invalid" if r.verdict == "invalid" else r.code
        return MISTAKES_SAID.get(code, MISTAKES_SAID["other"])[self.lang]

    def _value_key(self, found, part: str, answer: str, verdict: str):
        """What makes two wrong answers one: their value as the grader reads it (0 and 0,00, or
        (1; 1; 1) and 1, 1, 1 are one answer), the text when it cannot be read."""
        if verdict != "invalid":
            try:
                return _value_of(read_answer(self.grader, found, part, answer))
            except Exception:  # noqa: BLE001 - an answer the reader refuses is told apart by its text
                pass
        return ("text", answer)

    def _rule_text(self, found, rule: str, part: str) -> str:
        for mistake in MISTAKES.get(found.topic, ()):
            if mistake.name == rule:
                return mistake.text(self.lang, part)
        return rule

    # the statistics --------------------------------------------------------------------------
    def item_order(self) -> list[tuple]:
        """Exercises as the class file first names them, parts in their solution's order."""
        rank = {e: i for i, e in enumerate(self.exercises)}
        return sorted(self.items, key=lambda k: (rank[k[0]], self.items[k].position, k[1]))

    def matrix(self) -> stats.ScoreMatrix:
        """The score matrix (as :func:`stats.score_matrix` makes it: the first row counts, no row
        scores 0), every student of the class included, even one whose rows were all set apart;
        filled with numpy: a 100,000-row class takes a few hundredths of a second."""
        students, items = tuple(self.students), self.item_order()
        row_of = {s: i for i, s in enumerate(students)}
        column_of = {k: j for j, k in enumerate(items)}
        n = len(self.first)
        scores = np.zeros((len(students), len(items)))
        scores[np.fromiter((row_of[s] for s, _ in self.first), np.intp, n),
               np.fromiter((column_of[k] for _, k in self.first), np.intp, n)] = np.fromiter(self.first.values(), float, n)
        return stats.ScoreMatrix(students, tuple(items), scores, tuple(self.items[k].max_score for k in items))


def _variant_part_name(problem_id: str, problem):
    """How an item is named across the variants of one exercise, or None (the part as written):
    a depth buffer's variants probe other pixels, so a pixel is its place in the list (``z.P1.#0``)."""
    make = PROBLEM_PART_NAMES.get(problem.topic)
    return make(problem) if make and split_variant_id(problem_id) else None


def read_answer(grader: Grader, problem, part: str, text: str):
    """The answer as the grader reads it (the final member of a chain of working, parsed by the
    part's kind); raises AnswerParseError when it cannot be read."""
    from ..grading import answers as A, working
    kind = kind_of(problem, part)[0]
    value = grader.solution(problem).answers[part]
    if kind.kind is Kind.TABLE:
        return kind.parse(text, value, problem)
    work = working.read(A.clean(text), chain=kind.chain)
    return kind.parse(work.answer, value, problem)


def _value_of(ans):
    """A hashable value: numbers to 9 significant figures, names as a set when their order does
    not matter (the grader compares sets of faces so), rows of a table as written."""
    def number(x: float) -> float:
        return float(f"{x:.9g}")
    if hasattr(ans, "components"):
        return ("vector", tuple(number(c.value) for c in ans.components))
    if hasattr(ans, "value"):
        return ("number", number(ans.value))
    if hasattr(ans, "items"):
        return ("names", tuple(ans.items))
    if hasattr(ans, "rows"):
        return ("table", tuple(ans.rows))
    return ("text", getattr(ans, "text", repr(ans)))


def _place_name(problem, item_part: str, part: str, lang: str) -> str:
    """The lecture's name of a part whose pixel is a place (``#0``): "z của P1 tại điểm ảnh thứ 1"."""
    declared = kind_of(problem, part)[1]
    fields = declared.match(item_part) if declared else None
    if not fields:
        return item_part
    places = {f: _w("nth_pixel", lang, k=int(f[1:]) + 1) for f in fields if f[:1] == "#" and f[1:].isdigit()}
    name = (declared.vi if lang == "vi" else declared.en).format(*(places.get(f, f) for f in fields))
    for place in places.values():
        name = name.replace(f"({place})", place)     # "tại (1; 3)" but "tại điểm ảnh thứ 1"
    return name


def tally(rows: Iterable[GradedRow], problems, lang: str, grader: Grader | None = None) -> ClassTally:
    t = ClassTally(problems, lang, grader)
    for row in rows:
        t.add(row)
    return t


# Numbers for a reader and for a spreadsheet ---------------------------------------------------

def cut(text: str) -> str:
    """Untrusted text as a table shows it: at most SHOWN_CHARS characters."""
    return text if len(text) <= SHOWN_CHARS else text[:SHOWN_CHARS - 1] + "…"


SCORE_DECIMALS = 2      # a score, its mean and SD: what a teacher writes in a mark book
INDEX_DECIMALS = 3      # facility, discrimination, α: compared with thresholds 0.3 and 0.2


def shown(x, lang: str, decimals: int = INDEX_DECIMALS) -> str:
    """A statistic for a reader: 3 decimals (a score's 2), "−", a decimal comma in Vietnamese."""
    if isinstance(x, stats.Undefined):
        return _w("undefined", lang, reason=REASONS[x.reason][lang])
    text = f"{x:.{decimals}f}".replace("-", "−")
    return text.replace(".", ",") if lang == "vi" else text


def points(x: float, lang: str) -> str:
    """A score as a teacher writes it, to 2 decimals at most: 2, 2,5, 0,67."""
    text = f"{round(x, SCORE_DECIMALS) + 0.0:g}".replace("-", "−")
    return text.replace(".", ",") if lang == "vi" else text


def data(x) -> str:
    """A number for a CSV: decimal point, enough digits; undefined is an empty cell."""
    if isinstance(x, stats.Undefined):
        return ""
    if isinstance(x, int):
        return str(x)
    return format(round(float(x), 12), ".12g")


# The histogram ------------------------------------------------------------------------------------

def bin_width(top: float) -> float:
    """The width of the histogram's bins: 1 point up to 30 points, else the roundest of 1, 2, 2.5, 5
    times a power of ten that makes at most 20 bins (edges 0, 5, 10 … a teacher reads at a glance).

    >>> bin_width(12), bin_width(52), bin_width(100), bin_width(1000)
    (1.0, 5.0, 5.0, 50.0)
    """
    if top <= 30:
        return 1.0
    power = 10.0 ** math.floor(math.log10(top / 20))
    return next(step * power for step in (1, 2, 2.5, 5, 10) if top / (step * power) <= 20)


def histogram(totals, max_total: float, lang: str, pdf: bool = True) -> Chart:
    """The students' totals in bins on round edges (:func:`bin_width`), the mean and the median
    marked, as SVG (and PDF when asked) with no date or random id in them (the same class gives
    the same bytes)."""
    import matplotlib
    from matplotlib.figure import Figure
    from matplotlib.ticker import FuncFormatter, MaxNLocator

    totals = [float(t) for t in totals]
    top = max(float(max_total), max(totals, default=0.0), 1.0)
    width = bin_width(top)
    edges = [k * width for k in range(math.ceil(top / width) + 1)]      # the last edge at or past the top
    comma = FuncFormatter(lambda v, _: points(v, lang))
    with matplotlib.rc_context({"svg.hashsalt": "cgsolve", "svg.fonttype": "path", "pdf.fonttype": 42,
                                "font.family": "DejaVu Sans"}):
        fig = Figure(figsize=(6.4, 3.2))
        ax = fig.add_subplot()
        ax.hist(totals, bins=edges, color="#4a78a8", edgecolor="white")
        if totals:
            d = stats.describe(totals)
            ax.axvline(d.mean, color="#c0392b", linewidth=2, label=_w("mean_line", lang, shown(d.mean, lang, SCORE_DECIMALS)))
            ax.axvline(d.median, color="#222222", linewidth=2, linestyle="--",
                       label=_w("median_line", lang, shown(d.median, lang, SCORE_DECIMALS)))
            ax.legend(loc="upper left", frameon=False)
        ax.set_xlabel(_w("total_score", lang))
        ax.set_ylabel(_w("students_n", lang))
        ax.set_xticks(edges if len(edges) <= 21 else edges[::2])
        ax.xaxis.set_major_formatter(comma)
        ax.yaxis.set_major_locator(MaxNLocator(integer=True))
        ax.yaxis.set_major_formatter(comma)
        ax.set_xlim(0, edges[-1])
        fig.tight_layout()
        svg, pdf_file = io.BytesIO(), io.BytesIO()
        fig.savefig(svg, format="svg", metadata={"Date": None, "Creator": None})
        if pdf:
            fig.savefig(pdf_file, format="pdf", metadata={"CreationDate": None, "ModDate": None, "Creator": None,
                                                          "Producer": None})
    caption = _w("histogram", lang)
    return Chart("histogram", svg.getvalue().decode("utf-8"), pdf_file.getvalue(), caption, caption)


# The document -----------------------------------------------------------------------------------

@dataclass(frozen=True)
class ClassFigures:
    """Every number the report shows, computed once (the document and the CSVs read it)."""
    matrix: stats.ScoreMatrix
    summary: stats.Description
    alpha: object
    items: tuple                # of (ItemTally, stats.ItemStats)
    exercises: tuple            # exercise ids, in order
    exercise_totals: dict       # student → {exercise: points}
    exercise_max: dict          # exercise → points
    labels: dict = None         # exercise → "Bài 1" …: how the document names it (the CSVs keep ids)
    titles: dict = None         # exercise → its problem's title in the class's language


def figures(t: ClassTally) -> ClassFigures:
    m = t.matrix()
    items = tuple((t.items[key], stats.item_stats(m, j)) for j, key in enumerate(m.items))
    exercises = tuple(dict.fromkeys(key[0] for key in m.items))
    per_student = {s: {e: 0.0 for e in exercises} for s in m.students}
    exercise_max = {e: 0.0 for e in exercises}
    for j, (exercise, _) in enumerate(m.items):
        exercise_max[exercise] += m.max_scores[j]
        for i, s in enumerate(m.students):
            per_student[s][exercise] += float(m.scores[i, j])
    # "Bài 1" with a no-break space: a narrow column never breaks it over two lines
    labels = {e: _w("exercise_n", t.lang, k=k + 1).replace(" ", "\u00a0") for k, e in enumerate(exercises)}
    return ClassFigures(m, stats.describe(m.totals()), stats.cronbach_alpha(m), items, exercises,
                        per_student, exercise_max, labels, {e: _exercise_title(t, e) for e in exercises})


def _exercise_title(t: ClassTally, exercise: str) -> str:
    """The title of the problem every student's variant comes from (its own numbers are each
    student's: the sheets and the key quote them)."""
    found = t.problems.get(exercise) if t.problems is not None else None
    title = getattr(found, "title", None)
    title = title.get(t.lang, exercise) if isinstance(title, dict) else exercise
    # the original's title quotes the original's numbers: say that each student had their own
    return f"{title} ({_w('own_variants', t.lang)})" if exercise in t.varied else title


def _t(text: str) -> tuple:
    """Words, with what is between backticks a name the teacher types (`graded.csv`, a column, a
    command) in a code font: a Vietnamese page quotes the program only so."""
    pieces = text.split("`")
    return tuple((Code if k % 2 else Text)(piece) for k, piece in enumerate(pieces) if piece) or (Text(""),)


def build(t: ClassTally, f: ClassFigures, lang: str, pdf: bool = True, sheets: dict | None = None,
          names: dict | None = None) -> ClassReport:
    """The report as a document; ``pdf``: its chart drawn for LaTeX too; ``sheets``: student →
    the sheet's path relative to the report (default ``students/<sheet_name>.html``)."""
    sections = [_overview(f, lang, pdf), _parts(f, lang), _flagged(f, lang), _what_went_wrong(f, lang),
                _students(f, lang, sheets or {}, names or {})]
    if t.review:
        sections.insert(0, _review(t, f, lang))
    if t.not_counted:
        sections.append(_not_counted(t, lang))
    return ClassReport(lang, _w("title", lang), tuple(sections), _w("contents", lang))


def _review(t: ClassTally, f: ClassFigures, lang: str) -> Section:
    """The rows a teacher should see first: readings the grader is unsure of, with the answer as
    written and what was read, then the cells a teacher has decided."""
    ordered = sorted(t.review, key=lambda rf: getattr(rf[0].result, "teacher", False))   # stable: file order kept
    head = tuple(_t(_w(k, lang)) for k in ("student", "problem", "part", "written", "read", "score", "decided"))
    rows = []
    for row, flag in ordered:
        r = row.result
        found = t.problems.get(row.problem) if t.problems is not None else None
        part = t.grader.part_name(found, row.part) if found is not None and not isinstance(found, BrokenProblem) \
            else row.part
        by = "by_teacher" if getattr(r, "teacher", False) else "by_grader"
        rows.append((_t(cut(row.student)), _t(f.labels.get(row.exercise, cut(row.problem))), _t(cut(part)),
                     (Verbatim(cut(row.answer.strip())),), _t(cut(flag or r.feedback)),
                     _t(f"{points(r.score, lang)}/{points(r.max_score, lang)}"), _t(_w(by, lang))))
    blocks = [Para(_t(_w("review_note", lang))), Table(head, tuple(rows))]
    if t.review_more:
        blocks.append(Para(_t(_w("review_more", lang, n=t.review_more))))
    return Section(_w("review", lang), tuple(blocks))


def _overview(f: ClassFigures, lang: str, pdf: bool) -> Section:
    d, max_total = f.summary, sum(f.matrix.max_scores)
    rows = [(_t(_w("students_n", lang)), _t(str(d.n))),
            (_t(_w("max_total", lang)), _t(points(max_total, lang))),
            (_t(_w("mean", lang)), _t(shown(d.mean, lang, SCORE_DECIMALS))),
            (_t(_w("median", lang)), _t(shown(d.median, lang, SCORE_DECIMALS))),
            (_t(_w("sd", lang)), _t(shown(d.sd, lang, SCORE_DECIMALS)))]
    alpha = f.alpha
    alpha_cell = (Math(f"α = {shown(alpha, lang)}"),) if isinstance(alpha, float) else _t(shown(alpha, lang))
    rows.append((_t(_w("alpha", lang)), alpha_cell))
    table = Table((_t(_w("quantity", lang)), _t(_w("value", lang))), tuple(rows))
    legend = Table((_t(_w("problem", lang)), _t(_w("problem_file", lang)), _t(_w("problem_title", lang))),
                   tuple((_t(f.labels[e]), (Code(cut(e)),), _t(f.titles[e])) for e in f.exercises))   # titles whole
    return Section(_w("overview", lang), (table, legend, histogram(f.matrix.totals(), max_total, lang, pdf)))


class _Notes:
    """An undefined value in a table cell: "undefined¹", its reason once under the table (a
    cell stays short enough for a printed table)."""
    MARKS = "¹²³⁴⁵⁶⁷⁸⁹"

    def __init__(self, lang: str):
        self.lang, self.reasons = lang, {}

    def cell(self, x, decimals: int = INDEX_DECIMALS) -> tuple:
        if not isinstance(x, stats.Undefined):
            return _t(shown(x, self.lang, decimals))
        mark = self.reasons.setdefault(x.reason, self.MARKS[len(self.reasons) % len(self.MARKS)])
        return _t(WORDS["undefined_short"][self.lang] + mark)

    def blocks(self) -> tuple:
        return tuple(Para(_t(f"{mark} {_w('undefined', self.lang, reason=REASONS[reason][self.lang])}"))
                     for reason, mark in self.reasons.items())


def _parts(f: ClassFigures, lang: str) -> Section:
    head = tuple(_t(_w(k, lang)) for k in ("problem", "part", "max_score", "mean", "facility", "sd",
                                           "discrimination"))
    notes = _Notes(lang)           # the flags have their own section (a narrower table to print)
    rows = tuple((_t(f.labels[item.exercise]), _t(item.name), _t(points(s.max_score, lang)),
                  notes.cell(s.mean, SCORE_DECIMALS), notes.cell(s.facility), notes.cell(s.sd, SCORE_DECIMALS),
                  notes.cell(s.discrimination))
                 for item, s in f.items)
    verdict_head = (_t(_w("problem", lang)), _t(_w("part", lang)),
                    *(_t(verdict_word(v, lang)) for v in VERDICT_COLUMNS),
                    _t(_w("ecf_rows", lang)), _t(_w("ecf_points", lang)))
    verdict_rows = tuple((_t(f.labels[item.exercise]), _t(item.name), *(_t(str(_count(f, item, v))) for v in VERDICT_COLUMNS),
                          _t(str(item.ecf_rows)), _t(points(item.ecf_points, lang)))
                         for item, _ in f.items)
    return Section(_w("parts", lang), (Table(head, rows), *notes.blocks(), Para(_t(_w("stats_note", lang))),
                                       Table(verdict_head, verdict_rows, _w("verdicts", lang)),
                                       Para(_t(_w("verdicts_note", lang)))))


def _count(f: ClassFigures, item: ItemTally, verdict: str) -> int:
    """Verdict counts over every student: one with no row for the item counts as missing."""
    if verdict != "missing":
        return item.verdicts[verdict]
    return item.verdicts["missing"] + len(f.matrix.students) - sum(item.verdicts.values())


def _flag_text(s: stats.ItemStats, flag: str, lang: str) -> str:
    value = s.facility if flag == "low_facility" else s.discrimination
    if flag == "low_discrimination" and value < 0:     # not "alike": the weaker students did better
        flag = "negative_discrimination"
    return _w(flag, lang, v=shown(value, lang))


MAX_FLAGGED = 10        # the parts a teacher can look at again after one exam


def shortfall(s: stats.ItemStats) -> float:
    """How far below its thresholds a part is, as a fraction of each threshold's range (facility
    0 to 0.3, discrimination −1 to 0.2), the larger of the two: 0 for a part above both.

    >>> shortfall(stats.ItemStats(5, 0.0, 1.0, 0.0, 0.0, 0.5))            # facility 0: as far as can be
    1.0
    >>> round(shortfall(stats.ItemStats(5, 0.5, 1.0, 0.5, 0.1, -0.4)), 9)  # (0.2 + 0.4)/1.2
    0.5
    """
    out = 0.0
    if isinstance(s.facility, float) and s.facility < stats.LOW_FACILITY:
        out = max(out, (stats.LOW_FACILITY - s.facility) / stats.LOW_FACILITY)
    if isinstance(s.discrimination, float) and s.discrimination < stats.LOW_DISCRIMINATION:
        out = max(out, (stats.LOW_DISCRIMINATION - s.discrimination) / (stats.LOW_DISCRIMINATION + 1))
    return out


def _flagged(f: ClassFigures, lang: str) -> Section:
    """The parts to review, worst first (:func:`shortfall`), at most MAX_FLAGGED, each with why
    and what a teacher may do; how many more are flagged, less far below."""
    order = {id(item): k for k, (item, _) in enumerate(f.items)}
    flagged = sorted(((item, s) for item, s in f.items if s.flags()),
                     key=lambda pair: (-shortfall(pair[1]), order[id(pair[0])]))
    if not flagged:
        return Section(_w("flagged", lang), (Para(_t(_w("none_flagged", lang))),))
    rows = tuple((_t(f.labels[item.exercise]), _t(item.name), _t("; ".join(_flag_text(s, x, lang) for x in s.flags())))
                 for item, s in flagged[:MAX_FLAGGED])
    blocks = [Para(_t(_w("flagged_note", lang, n=MAX_FLAGGED))),
              Table((_t(_w("problem", lang)), _t(_w("part", lang)), _t(_w("reason", lang))), rows)]
    if len(flagged) > MAX_FLAGGED:
        blocks.append(Para(_t(_w("more_flagged", lang, n=len(flagged) - MAX_FLAGGED))))
    return Section(_w("flagged", lang), tuple(blocks))


def _what_went_wrong(f: ClassFigures, lang: str) -> Section:
    """Per part: the named wrong rules and the commonest wrong values (one problem for all), or the
    mistakes the answers match (each student's own variant: values differ, mistakes do not)."""
    blocks = []
    for item, _ in f.items:
        if not (item.rules or item.wrong or item.mistakes):
            continue
        blocks.append(Para(_t(f"{f.labels[item.exercise]} — {item.name}")))
        if item.rules and not item.mistakes:
            rows = tuple((_t(text), _t(str(n))) for text, n in _most_common(item.rules))
            blocks.append(Table((_t(_w("rule", lang)), _t(_w("answers", lang))), rows))
        if item.wrong:
            blocks.append(Table((_t(_w("wrong_answer", lang)), _t(_w("count", lang))), _wrong_rows(item, lang)))
        if item.mistakes:
            rows = tuple((_t(text), _t(str(n)), (Verbatim(_short(item.examples[text])),))
                         for text, n in _most_common(item.mistakes)[:TOP_WRONG])
            blocks.append(Table((_t(_w("mistake", lang)), _t(_w("answers", lang)), _t(_w("example", lang))), rows))
    return Section(_w("wrong", lang), tuple(blocks) or (Para(_t(_w("nothing_wrong", lang))),))


def _wrong_rows(item: ItemTally, lang: str) -> tuple:
    """The TOP_WRONG commonest wrong values, each as most often written, with its other spellings."""
    groups = sorted(((sum(c.values()), _most_common(c)) for c in item.wrong.values()),
                    key=lambda g: (-g[0], g[1][0][0]))
    rows = []
    for n, spellings in groups[:TOP_WRONG]:
        cells = [Verbatim(spellings[0][0])]
        if len(spellings) > 1:
            others = ", ".join(_short(text) for text, _ in spellings[1:4]) + (", …" if len(spellings) > 4 else "")
            cells.append(Text(f" ({_w('also_written', lang, others)})"))
        rows.append((tuple(cells), _t(str(n))))
    return tuple(rows)


def _short(text: str, limit: int = 40) -> str:
    return text if len(text) <= limit else text[:limit - 1] + "…"


def _most_common(counter: Counter) -> list:
    """By count, then by text (the same class gives the same order)."""
    return sorted(counter.items(), key=lambda kv: (-kv[1], kv[0]))


def _students(f: ClassFigures, lang: str, sheets: dict, names: dict) -> Section:
    named = any(names.get(s) for s in f.matrix.students)     # a name column only when the class file has names
    head = (_t(_w("student", lang)), *((_t(_w("name", lang)),) if named else ()),
            *(_t(f"{f.labels[e]} ({points(f.exercise_max[e], lang)})") for e in f.exercises),
            _t(f"{_w('total', lang)} ({points(sum(f.exercise_max.values()), lang)})"))
    totals = f.matrix.totals()
    rows = tuple(((Link(cut(s), sheets.get(s) or f"students/{sheet_name(s)}.html"),),
                  *(((Verbatim(cut(names.get(s) or "")),),) if named else ()),
                  *(_t(points(f.exercise_totals[s][e], lang)) for e in f.exercises),
                  _t(points(float(totals[i]), lang)))
                 for i, s in enumerate(f.matrix.students))
    return Section(_w("students", lang), (Para(_t(_w("students_note", lang))), Table(head, rows)))


def _not_counted(t: ClassTally, lang: str) -> Section:
    rows = tuple((_t(NOT_COUNTED[k][lang]), _t(str(n))) for k, n in sorted(t.not_counted.items()))
    return Section(_w("not_counted", lang), (Table((_t(_w("reason", lang)), _t(_w("rows", lang))), rows),))


# The CSV files ------------------------------------------------------------------------------------

def _csv(rows: Iterable[list]) -> bytes:
    """UTF-8 with a BOM and CRLF, as graded.csv (Excel shows Vietnamese right)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\r\n")
    writer.writerows(rows)
    return out.getvalue().encode("utf-8-sig", errors="backslashreplace")   # a lone surrogate: shown, not a crash


def stats_csv(f: ClassFigures) -> bytes:
    """One row per part; the part as the class file names it (for joining with graded.csv)."""
    rows = [list(STATS_COLUMNS)]
    for item, s in f.items:
        rows.append([neutralise(item.exercise), neutralise(item.part), data(s.n), data(s.mean), data(s.max_score),
                     data(s.facility), data(s.sd), data(s.discrimination),
                     *(str(_count(f, item, v)) for v in VERDICT_COLUMNS)])
    return _csv(rows)


def gradebook_csv(f: ClassFigures) -> bytes:
    rows = [["student", *(neutralise(e) for e in f.exercises), "total"]]
    totals = f.matrix.totals()
    for i, s in enumerate(f.matrix.students):
        rows.append([neutralise(s), *(data(f.exercise_totals[s][e]) for e in f.exercises), data(float(totals[i]))])
    return _csv(rows)


# Writing ---------------------------------------------------------------------------------------------

def write_report(rows: Iterable[GradedRow] | ClassTally, problems, lang: str, folder, pdf: bool = False,
                 *, grader=None, names: dict | None = None, progress=None, jobs: int = 1) -> list[Path]:
    """The class report into ``folder`` (see the module docstring), with every student's
    feedback sheet in ``folder/students/`` when given the rows (not only their tally); the
    paths written. ``grader``, the one that graded the class, lends the sheets its solutions;
    ``names``: student → name, shown on the sheets; ``progress(done)`` is told each sheet
    written; ``jobs``: the sheets' TeX runs at once. The files are made beside ``folder`` and replace the report's earlier ones at the
    end (:mod:`solver.outfolder`): an HTML report leaves no PDF of an earlier one."""
    from ..outfolder import building, final_path
    from ..report.render_latex import lualatex

    if pdf:
        lualatex()                       # no TeX: said before any work
    if not isinstance(rows, ClassTally):
        rows = list(rows)                # read twice: the tally, then the sheets
    t = rows if isinstance(rows, ClassTally) else tally(rows, problems, lang, grader)
    f = figures(t)
    with building(folder, "report", REPORT_NAMES) as fresh:
        written, sheet_failure = _write_files(rows, problems, lang, fresh, pdf, t, f, grader, names, progress, jobs)
    written = [final_path(p, fresh, folder) for p in written]
    if sheet_failure is not None:
        raise sheet_failure
    return written


def _write_files(rows, problems, lang: str, folder: Path, pdf: bool, t, f, grader, names, progress, jobs: int = 1):
    """The report's files into the fresh ``folder``: the paths written, and what TeX could not
    typeset (sheets, index.pdf: everything else is written, and that is said after the swap)."""
    from ..report.publish import write_atomic
    from ..report.render_html import HtmlRenderer
    from ..report.render_latex import TexFailed, compile_pdf

    sheets, written, sheet_failure = {}, [], None
    if not isinstance(rows, ClassTally):
        from .sheets import write_sheets
        try:
            paths = write_sheets(rows, problems, lang, folder, pdf, names=names, grader=grader,
                                 points=(f.exercise_totals, f.exercise_max), progress=progress, jobs=jobs)
        except TexFailed as err:         # some PDF sheets: every HTML sheet and the rest are written
            paths, sheet_failure = {}, err
        sheets = {s: p.relative_to(folder).as_posix() for s, p in paths.items()}
        written += [folder / "students"] if paths else []
    doc = build(t, f, lang, pdf, sheets, names)
    for name, content in (("index.html", HtmlRenderer().render(doc).encode("utf-8", errors="backslashreplace")),
                          ("stats.csv", stats_csv(f)), ("gradebook.csv", gradebook_csv(f))):
        write_atomic(folder / name, content)
        written.append(folder / name)
    if pdf:
        from .report_tex import ReportLatex
        renderer = ReportLatex("figures")
        tex = renderer.render(doc)
        try:       # one run: no contents, and the long tables' columns have fixed widths
            write_atomic(folder / "index.pdf", compile_pdf(tex, renderer.files, runs=1))
            written.append(folder / "index.pdf")
        except TexFailed as err:        # said with the sheets' own failure, which it would hide
            sheet_failure = TexFailed(f"{sheet_failure}; index.pdf: {err}" if sheet_failure is not None else str(err))
    return written, sheet_failure


REPORT_FILES = ("index.html", "index.pdf", "stats.csv", "gradebook.csv")
REPORT_NAMES = (*REPORT_FILES, "students")     # the report's own names in its folder (outfolder)


def check_folder(folder) -> None:
    """Refuses (OutputRefused) a ``folder`` the report may not fill: before any grading."""
    from ..outfolder import check
    check(folder, "report", REPORT_NAMES)


def overwritten(folder, keep) -> Path | None:
    """The first path of ``keep`` (the class file, the graded output) that writing the report into
    ``folder`` would replace — one of its own files, or inside ``students/`` — else None. A
    report written beside a class file named ``stats.csv`` would replace the teacher's answers."""
    folder = Path(folder).resolve()
    own = {folder / name for name in REPORT_FILES}
    for path in map(Path, keep):
        target = path.resolve()
        if target in own or target.parent == folder / "students":
            return path
    return None
