"""Class files as spreadsheets write them: the encoding, the separator and the header,
found before any grading, and the rows streamed.

Encodings: a BOM decides (UTF-8, UTF-16 LE/BE: Excel's "Unicode Text"); UTF-16 without
a BOM is recognised by its zero bytes; otherwise the file must be UTF-8 throughout, or it is
read as cp1258 (Windows Vietnamese, what Excel writes in a Vietnamese locale) with a
warning; ``encoding=`` forces one. A file that does not decode is refused with the line,
never read with replaced characters: input cells reach the output exactly.

Separators: ``,`` ``;`` (Excel where the decimal mark is a comma) or tab, chosen as the one
that makes the header hold the required columns; Excel's ``sep=;`` first line is obeyed.
Fields may be of any size (a long answer is graded *invalid*, not a crash).

>>> neutralise("=HYPERLINK(\\"http://x\\")"), neutralise("2,1036"), recover(neutralise("'=1"))
('\\'=HYPERLINK("http://x")', '2,1036', "'=1")
"""

from __future__ import annotations

import codecs
import csv
import itertools
import sys
import unicodedata
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import ProblemError

SEPARATORS = (",", ";", "\t")
# OWASP CSV injection: a cell starting with one of these is a formula (or DDE) to a
# spreadsheet. A leading apostrophe makes it text; cells that already start with one get
# another, so the original is always the cell minus one leading apostrophe.
_FORMULA_START = ("=", "+", "-", "@", "\t", "\r", "'")


def neutralise(cell: str) -> str:
    """The cell as text a spreadsheet will not run as a formula."""
    return "'" + cell if cell.startswith(_FORMULA_START) else cell


def student_id(cell: str) -> str:
    """The student a cell names, whatever look-alike form it was typed or exported in: NFC and
    NFD of one name, fullwidth digits (ＳＶ０１), and invisible characters — a zero-width space,
    a BOM inside the file, a direction override (U+202E) — are one student (NFKC, format
    characters removed). The output keeps the cell as written; summaries, the report and the
    sheets group by this.

    >>> student_id("\u202eSV\u200b01") == student_id("ＳＶ０１") == "SV01"
    True
    """
    if cell.isascii():
        return cell
    visible = "".join(c for c in cell if unicodedata.category(c) != "Cf")
    return unicodedata.normalize("NFKC", visible).strip()


def recover(cell: str) -> str:
    """The original text of a neutralised output cell."""
    return cell[1:] if cell.startswith("'") else cell


@dataclass(frozen=True)
class OutputDialect:
    delimiter: str = ","
    encoding: str = "utf-8-sig"      # with a BOM, so Excel shows Vietnamese correctly
    neutralise: bool = True


class _Undecodable(Exception):
    def __init__(self, line: int):
        self.line = line


@dataclass
class ClassFile:
    """A checked class file: how to read it, its header, and where each group ends."""

    path: Path
    encoding: str
    delimiter: str
    skip_sep_line: bool
    header: list[str]
    index: dict[str, int]                      # required column -> position
    width: int = 0                             # the widest row, in cells
    count: int = 0                             # data rows
    # (student, problem) -> its last row number, only for groups whose rows are not
    # contiguous (a sorted export has none: a group ends where the next one starts)
    scattered: dict = field(default_factory=dict)
    warnings: list = field(default_factory=list)

    def rows(self):
        """Each data row's cells, in file order (blank lines skipped)."""
        with open(self.path, encoding=self.encoding, newline="") as fh:
            reader = csv.reader(_lines(fh, self.skip_sep_line), delimiter=self.delimiter)
            next(reader, None)
            for cells in reader:
                if cells:
                    yield cells

    def cell(self, cells: list[str], name: str) -> str:
        k = self.index[name]
        return cells[k] if k < len(cells) else ""

    def column(self, name: str) -> int | None:
        """The position of an optional column (``name``), matched as required ones are."""
        return next((k for k, h in enumerate(self.header) if _norm(h) == name), None)

    def group_key(self, cells: list[str]) -> tuple[str, str]:
        # a roster (``cgsolve exam``) has no problem column: its groups are its students
        problem = self.cell(cells, "problem") if "problem" in self.index else ""
        return student_id(self.cell(cells, "student")), problem

    def _kept(self, added) -> list[int]:
        return [k for k, name in enumerate(self.header) if name not in added]

    def out_header(self, added) -> list[str]:
        """Input columns (the grader's own replaced), unnamed extra cells as extra1 …, then ``added``."""
        taken = set(self.header)
        extras = []
        n = 1
        while len(extras) < self.width - len(self.header):
            if f"extra{n}" not in taken:
                extras.append(f"extra{n}")
            n += 1
        return [self.header[k] for k in self._kept(added)] + extras + list(added)

    def kept_cells(self, cells: list[str], added) -> list[str]:
        kept = [cells[k] if k < len(cells) else "" for k in self._kept(added)]
        extra = cells[len(self.header):]
        return kept + extra + [""] * (self.width - len(self.header) - len(extra))


def _lines(fh, skip_first: bool):
    lines = iter(fh)
    if skip_first:
        next(lines, None)
    return lines


def open_class_file(path: str | Path, required: tuple[str, ...], encoding: str | None = None) -> ClassFile:
    """Check a class file (one streamed pass) or raise ProblemError naming file, line and reason.

    Raises OSError when the file cannot be read at all.
    """
    path = Path(path)
    with open(path, "rb") as fh:
        head = fh.read(4096)
    csv.field_size_limit(sys.maxsize)       # any cell size: a long answer is invalid, not a crash
    if encoding:
        codec = _codec(path, encoding)
        try:
            return _scan(path, codec, required)
        except _Undecodable as err:
            raise ProblemError(str(path), f"line {err.line}", f"not valid {encoding} text") from None
    codec = _sniff(head)
    try:
        return _scan(path, codec, required)
    except _Undecodable as err:
        if codec != "utf-8":
            raise ProblemError(str(path), f"line {err.line}", f"not valid {codec} text: give --encoding") from None
        first_bad = err.line
    try:
        cf = _scan(path, "cp1258", required)
    except _Undecodable as err:
        raise ProblemError(str(path), f"line {err.line}",
                           "neither UTF-8 nor cp1258 (Windows Vietnamese) text: give --encoding") from None
    cf.warnings.append(f"warning: {path}: not UTF-8 (line {first_bad}); read as cp1258 (Windows Vietnamese). "
                       "Check the names in the output, or give --encoding")
    return cf


def _codec(path: Path, name: str) -> str:
    try:
        return codecs.lookup(name).name
    except LookupError:
        raise ProblemError(str(path), "", f"unknown encoding {name!r}") from None


def _sniff(head: bytes) -> str:
    if head.startswith(codecs.BOM_UTF8):
        return "utf-8-sig"
    if head.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
        return "utf-16"
    sample = head[:len(head) // 2 * 2]
    if sample and sample.count(0) * 3 >= len(sample):      # ASCII text in UTF-16: every other byte 0
        odd_zeros = sample[1::2].count(0)
        return "utf-16-le" if odd_zeros >= sample[0::2].count(0) else "utf-16-be"
    return "utf-8"


def _scan(path: Path, codec: str, required: tuple[str, ...]) -> ClassFile:
    line = 1
    try:
        with open(path, encoding=codec, newline="") as fh:
            first = fh.readline()
            sep = _sep_line(first)
            header_line = fh.readline() if sep else first
            delimiter = sep or _separator(header_line, required)
            reader = csv.reader(itertools.chain([header_line], fh), delimiter=delimiter)
            header = [h.lstrip("\ufeff") if k == 0 else h for k, h in enumerate(next(reader, []))]
            cf = ClassFile(path, codec, delimiter, bool(sep), header, _index(path, header, required, delimiter))
            line = reader.line_num
            seen: set[int] = set()      # hashes of finished groups: small, and only for this pass
            previous = None
            for cells in reader:
                line = reader.line_num
                if not cells:
                    continue
                key = cf.group_key(cells)
                if key != previous:
                    if hash(key) in seen:   # met before (or a hash twin): note where it really ends
                        cf.scattered[key] = cf.count
                    if previous is not None:
                        seen.add(hash(previous))
                    previous = key
                elif key in cf.scattered:
                    cf.scattered[key] = cf.count
                cf.count += 1
                cf.width = max(cf.width, len(cells))
            cf.width = max(cf.width, len(header))
            return cf
    except UnicodeError:
        raise _Undecodable(line + 1) from None
    except csv.Error as err:
        raise ProblemError(str(path), f"line {line + 1}", f"not a CSV file: {err}") from None


def _sep_line(first: str) -> str | None:
    """Excel's ``sep=;`` line: the separator it names."""
    text = first.lstrip("\ufeff").rstrip("\r\n")
    if text.lower().startswith("sep=") and len(text) == 5:
        return text[4]
    return None


def _norm(name: str) -> str:
    return name.strip().lower()


def _separator(header_line: str, required: tuple[str, ...]) -> str:
    """The separator under which the header names the most required columns (then the most cells)."""
    def score(d):
        cells = next(csv.reader([header_line.lstrip("\ufeff")], delimiter=d), [])
        return sum(r in {_norm(c) for c in cells} for r in required), len(cells)
    return max(SEPARATORS, key=score)


def _index(path: Path, header: list[str], required: tuple[str, ...], delimiter: str) -> dict[str, int]:
    seen: dict[str, int] = {}
    for k, name in enumerate(header):
        if name and name in seen:
            raise ProblemError(str(path), "header", f"column {name!r} appears twice: rename one")
        seen.setdefault(name, k)
    index: dict[str, int] = {}
    for k, name in enumerate(header):
        key = _norm(name)
        if key in required:
            if key in index:
                raise ProblemError(str(path), "header", f"two columns are named {key!r}: rename one")
            index[key] = k
    missing = [c for c in required if c not in index]
    if missing:
        shown = {",": "','", ";": "';'", "\t": "tab"}[delimiter]
        raise ProblemError(str(path), missing[0], f"missing column {missing[0]!r} (the CSV needs "
                           f"{', '.join(required)}; read as {shown}-separated, header: {header[:8]})")
    return index
