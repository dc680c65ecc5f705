"""A port of Moodle's own Cloze parser (question/type/multianswer/questiontype.php) and of its
numerical grading, to read back what the exporter wrote as Moodle would.

The regular expressions are Moodle's, written for Python's ``re``: PHP's ``(?<!\\\\|&|&amp;)``
(alternatives of different widths) becomes three look-behinds, which mean the same.
"""

from __future__ import annotations

import html
import re
from dataclasses import dataclass

NUMBER_REGEX = r"-?(([0-9]+[.,]?[0-9]*|[.,][0-9]+)([eE][-+]?[0-9]+)?)"
NUMERICAL_ALTERNATIVE_REGEX = "^(" + NUMBER_REGEX + ")(:" + NUMBER_REGEX + ")?$"
NUMERICAL_CORRECT_ANSWER, NUMERICAL_ABS_ERROR_MARGIN = 1, 6

ANSWER_ALTERNATIVE_FRACTION_REGEX = r"=|%(-?[0-9]+(?:[.,][0-9]*)?)%"
ANSWER_ALTERNATIVE_ANSWER_REGEX = r".+?(?<!\\)(?<!&)(?<!&amp;)(?=[~#}]|$)"
ANSWER_ALTERNATIVE_FEEDBACK_REGEX = r".*?(?<!\\)(?=[~}]|$)"
ANSWER_ALTERNATIVE_REGEX = ("(" + ANSWER_ALTERNATIVE_FRACTION_REGEX + ")?"
                            "(" + ANSWER_ALTERNATIVE_ANSWER_REGEX + ")"
                            "(#(" + ANSWER_ALTERNATIVE_FEEDBACK_REGEX + "))?")
ANSWER_ALTERNATIVE_REGEX_PERCENTILE_FRACTION = 2
ANSWER_ALTERNATIVE_REGEX_FRACTION = 1
ANSWER_ALTERNATIVE_REGEX_ANSWER = 3
ANSWER_ALTERNATIVE_REGEX_FEEDBACK = 5

ANSWER_TYPE_DEF_REGEX = ("(NUMERICAL|NM)|(MULTICHOICE|MC)|(MULTICHOICE_V|MCV)|(MULTICHOICE_H|MCH)|"
                         "(SHORTANSWER|SA|MW)|(SHORTANSWER_C|SAC|MWC)|"
                         "(MULTICHOICE_S|MCS)|(MULTICHOICE_VS|MCVS)|(MULTICHOICE_HS|MCHS)|"
                         "(MULTIRESPONSE|MR)|(MULTIRESPONSE_H|MRH)|(MULTIRESPONSE_S|MRS)|(MULTIRESPONSE_HS|MRHS)")
ANSWER_START_REGEX = r"\{([0-9]*):(" + ANSWER_TYPE_DEF_REGEX + "):"
ANSWER_REGEX = (ANSWER_START_REGEX + "(" + ANSWER_ALTERNATIVE_REGEX + "(~" + ANSWER_ALTERNATIVE_REGEX + ")*)\\}")



@dataclass
class ClozeAlt:
    fraction: float          # 0 … 1 as Moodle stores it
    answer: str              # unescaped, entities decoded
    feedback: str
    tolerance: float | None = None


@dataclass
class ClozeBlank:
    weight: int
    qtype: str
    alts: list


def unescape(text: str) -> str:
    """What Moodle 4.5 makes of an answer or feedback it has cut out of a blank: HTML entities
    decoded (html_entity_decode), then "\\}" read as "}" and "\\#" as "#" — nothing else."""
    return html.unescape(text).replace("\\}", "}").replace("\\#", "#")


def parse_cloze(questiontext: str) -> list[ClozeBlank]:
    """The blanks of a Cloze question text, as Moodle's ``qtype_multianswer_extract_question``."""
    blanks = []
    for m in re.finditer(ANSWER_REGEX, questiontext, re.S):
        qtype = m.group(2)
        if qtype in ("NM",):
            qtype = "NUMERICAL"
        remaining = _alternatives_of(m)
        alts = []
        while remaining:
            a = re.match("^" + ANSWER_ALTERNATIVE_REGEX, remaining, re.S)
            assert a is not None, remaining[:80]
            frac_mark = a.group(ANSWER_ALTERNATIVE_REGEX_FRACTION)
            pct = a.group(ANSWER_ALTERNATIVE_REGEX_PERCENTILE_FRACTION)
            fraction = 1.0 if frac_mark == "=" else (float(pct.replace(",", ".")) / 100 if pct else 0.0)
            answer = a.group(ANSWER_ALTERNATIVE_REGEX_ANSWER)
            feedback = unescape(a.group(ANSWER_ALTERNATIVE_REGEX_FEEDBACK) or "")
            tol = None
            if qtype == "NUMERICAL":
                n = re.match(NUMERICAL_ALTERNATIVE_REGEX, answer)
                assert n is not None, f"not a Moodle number: {answer!r}"
                answer = n.group(NUMERICAL_CORRECT_ANSWER)
                tol = float(n.group(NUMERICAL_ABS_ERROR_MARGIN)) if n.group(NUMERICAL_ABS_ERROR_MARGIN) else 0.0
            else:
                answer = unescape(answer)
            alts.append(ClozeAlt(fraction, answer, feedback, tol))
            remaining = remaining[a.end():]
            remaining = remaining[1:] if remaining.startswith("~") else remaining
        blanks.append(ClozeBlank(int(m.group(1) or 1), qtype, alts))
    return blanks


def _alternatives_of(m: re.Match) -> str:
    """The text between ``{w:TYPE:`` and the closing ``}``."""
    start = re.match(ANSWER_START_REGEX, m.group(0)).end()
    return m.group(0)[start:-1]


def numerical_grade(alts, response: float) -> tuple[float, str]:
    """Moodle's numerical grading: the first answer whose interval holds the response
    (answer ± tolerance, widened by PHP's float precision as Moodle does)."""
    for a in alts:
        tol = abs(a.tolerance or 0.0) + 1e-14
        if float(a.answer) - tol <= response <= float(a.answer) + tol:
            return a.fraction, a.feedback
    return 0.0, ""
