"""What Moodle 4.5's XML importer (question/format/xml/format.php, qformat_xml) and the question
types it hands a question to read, written as checks on one exported ``<question>``.

Taken from the Moodle 4.5.6 source: the fields each ``import_*`` function reads (and what it
does with a missing one), the constants ``qtype_ordering::set_options_for_import`` knows (any
other name silently becomes its default), the grade list ``question/format.php`` holds every
answer fraction of a non-Cloze question to (``match_grade_options``, 'error' mode), and Cloze's
own parser (tests/moodle_cloze.py), which takes the question's mark as the sum of its blanks'
weights and ignores ``defaultgrade``.
"""

from __future__ import annotations

import re

from moodle_cloze import ANSWER_REGEX, NUMBER_REGEX, parse_cloze

# question_bank::fraction_options_full(), in percent
GRADES = (100, 90, 83.33333, 80, 75, 70, 66.66667, 60, 50, 40, 33.33333, 30, 25, 20, 16.66667,
          14.28571, 12.5, 11.11111, 10, 5, 0)
ORDERING = {    # qtype_ordering::set_options_for_import: the names it maps, each option's default
    "layouttype": {"HORIZONTAL", "HORI", "H", "1", "VERTICAL"},
    "selecttype": {"ALL", "EXACT", "CONTIGUOUS", "CONTIG", "RANDOM"},
    "gradingtype": {"ALL_OR_NOTHING", "ABS", "ABSOLUTE", "ABSOLUTE_POSITION", "RELATIVE_NEXT_INCLUDE_LAST",
                    "RELATIVE_ONE_PREVIOUS_AND_NEXT", "RELATIVE_ALL_PREVIOUS_AND_NEXT",
                    "LONGEST_ORDERED_SUBSET", "LONGEST_CONTIGUOUS_SUBSET", "RELATIVE_TO_CORRECT",
                    "RELATIVE_NEXT_EXCLUDE_LAST"},
    "showgrading": {"SHOW", "TRUE", "YES", "1", "HIDE", "FALSE", "NO", "0"},
    "numberingstyle": {"none", "123", "abc", "ABCD", "iii", "IIII"},
}
ANSWER_NUMBERING = {"abc", "ABCD", "123", "iii", "IIII", "none"}     # qtype_multichoice
TRUTH = {"true", "false", "1", "0"}                                    # qformat_xml::trans_single
FORMATS = {"html", "moodle_auto_format", "plain_text", "markdown"}      # qformat_xml::trans_format
QTYPES = {"numerical", "multichoice", "ordering", "cloze"}
# Cloze escapes Moodle does not undo (it undoes only \} and \#): each would be shown as written
NOT_UNDONE = re.compile(r"\\[^}#]")


def on_grade_list(percent: float) -> bool:
    return any(abs(abs(percent) - g) < 1e-5 for g in GRADES)


def _text(q, path: str) -> str:
    el = q.find(path)
    return "" if el is None or el.text is None else el.text


def check_question(q, raw: bytes) -> list[str]:
    """What Moodle's importer would refuse, misread or show wrongly in ``q`` (an lxml element)
    written as the bytes ``raw`` (one question, or a bank holding it): an empty list when it
    reads the question as written."""
    problems = []
    qtype = q.get("type")
    if qtype not in QTYPES:
        return [f"type {qtype!r} is not one this exporter writes"]
    if not _text(q, "name/text").strip():
        problems.append("no name (import_headers: 'xmlimportnoname')")
    for part in ("questiontext", "generalfeedback"):
        el = q.find(part)
        if el is None or el.get("format") not in FORMATS or not _text(q, f"{part}/text").strip():
            problems.append(f"{part}: missing, or its format unknown")
    for number in ("defaultgrade", "penalty"):
        if not re.fullmatch(r"[0-9]+(\.[0-9]+)?", _text(q, number)):
            problems.append(f"{number} is not a number: {_text(q, number)!r}")
    problems += {"numerical": _numerical, "multichoice": _multichoice, "ordering": _ordering,
                 "cloze": _cloze}[qtype](q)
    return problems + _cdata(raw)


def _cdata(raw: bytes) -> list[str]:
    """Every text field a CDATA section: Moodle's xmlize drops the spaces that the XML parser
    hands over as pieces of their own (between two escaped tags, before a letter outside ASCII)."""
    bad = re.findall(rb"<text>(?!<!\[CDATA\[)([^<]+)</text>", raw)
    return [f"text outside CDATA: {b[:60]!r}" for b in bad]


def _answers(q):
    return q.findall("answer")


def _numerical(q) -> list[str]:
    out = []
    answers = _answers(q)
    if not answers:
        out.append("numerical: no answer")
    for a in answers:
        if not re.fullmatch(NUMBER_REGEX, _text(a, "text")):
            out.append(f"numerical: answer {_text(a, 'text')!r} is not a number Moodle reads")
        if not re.fullmatch(r"[0-9.eE+-]+", _text(a, "tolerance") or "0"):
            out.append(f"numerical: tolerance {_text(a, 'tolerance')!r}")
        if not on_grade_list(float(a.get("fraction"))):
            out.append(f"numerical: fraction {a.get('fraction')} not on the grade list")
    if not any(float(a.get("fraction")) == 100 for a in answers):
        out.append("numerical: no answer with full credit")
    if _text(q, "showunits") != "3":
        out.append("numerical: units are shown (showunits is not 3, 'no units')")
    return out


def _multichoice(q) -> list[str]:
    out = []
    if _text(q, "single") not in TRUTH or _text(q, "shuffleanswers") not in TRUTH:
        out.append("multichoice: single or shuffleanswers not a truth value")
    if _text(q, "answernumbering") not in ANSWER_NUMBERING:
        out.append(f"multichoice: answernumbering {_text(q, 'answernumbering')!r}")
    fractions = [float(a.get("fraction")) for a in _answers(q)]
    if len(fractions) < 2:
        out.append("multichoice: fewer than two choices")
    out += [f"multichoice: fraction {f} not on the grade list" for f in fractions if not on_grade_list(f)]
    if _text(q, "single") == "false" and abs(sum(f for f in fractions if f > 0) - 100) > 1e-3:
        out.append("multichoice: the right choices do not add up to 100 %")
    if any(a.get("format") != "html" for a in _answers(q)):
        out.append("multichoice: a choice not written as HTML")
    return out


def _ordering(q) -> list[str]:
    out = [f"ordering: {k} {_text(q, k)!r} is not a name Moodle knows (read as its default)"
           for k, names in ORDERING.items() if _text(q, k) not in names]
    if _text(q, "gradingtype") != "ALL_OR_NOTHING" or _text(q, "selecttype") != "ALL":
        out.append("ordering: not every item shown, all or nothing")
    if q.find("shownumcorrect") is None:
        out.append("ordering: no shownumcorrect (the importer makes hints with no format: the import stops)")
    if len(_answers(q)) < 2:
        out.append("ordering: fewer than two items")
    return out


def _cloze(q) -> list[str]:
    out = []
    text = _text(q, "questiontext/text")
    blanks = parse_cloze(text)
    if not blanks:
        out.append("cloze: no blank")
    if len(re.findall(r"\{[0-9]*:(?:NUMERICAL|MULTICHOICE|MULTIRESPONSE|SHORTANSWER)", text)) != len(blanks):
        out.append("cloze: a blank that Moodle's parser does not read whole")
    for b in blanks:
        if b.qtype == "MULTIRESPONSE":
            if abs(sum(a.fraction for a in b.alts if a.fraction > 0) - 1) > 1e-4:
                out.append("cloze: a set whose right choices do not add up to 100 %")
        elif not any(a.fraction == 1 for a in b.alts):
            out.append(f"cloze: a {b.qtype} blank with no full-credit answer")
    for m in re.finditer(ANSWER_REGEX, text, re.S):
        if NOT_UNDONE.search(m.group(0)):
            out.append(f"cloze: an escape Moodle shows as written: {NOT_UNDONE.search(m.group(0)).group()!r}")
    if "{#" in text:
        out.append("cloze: a '{#' in the text, which Moodle reads as a blank's place")
    return out


def cloze_marks(q) -> int:
    """The question's marks as Moodle counts them: its blanks' weights."""
    return sum(b.weight for b in parse_cloze(_text(q, "questiontext/text")))
