"""The document as LaTeX for lualatex, and the PDF compiled from it.

Why lualatex (fontspec + unicode-math) and not pdflatex with T5: the words and formulas are
Unicode (Vietnamese letters with stacked accents, √ · ≈ ⇒ ₁ …), which lualatex typesets as
written, and its PDF carries a Unicode text layer, so a reader can search and copy "Đáp số".

Every text from a problem file is escaped (:func:`mathtext.escape_tex`); TeX always runs
with ``-no-shell-escape`` and with file access restricted to its working folder. The second
wall, for Lua code that escaping would have let through: ``--nosocket`` and
``templates/tex_wall.lua`` (run before the format: no file written, removed or renamed outside
the run's folder, no program, no C library; LuaTeX's ``--safer`` does the same, but
luaotfload refuses to run under it).
"""

from __future__ import annotations

import dataclasses
import hashlib
import os
import re
import shutil
import subprocess
import tempfile
from functools import lru_cache
from pathlib import Path

import jinja2

from .build import outline
from .document import Book, Document, ExactForm, Math, Para, Renderer, Section, StepBlock, Table, Text
from .mathtext import clean, escape_literal_tex, escape_tex, split_symbols, to_latex_inline

TEX_PACKAGES = ("texlive-luatex", "texlive-latex-recommended", "texlive-fonts-recommended",
                "texlive-lang-other", "texlive-pictures", "fonts-lmodern")


class TexMissing(RuntimeError):
    """No lualatex on this machine."""


TEX_TIMEOUT = 1800     # seconds of one lualatex run: the whole book takes about 1 min on a free core


class TexFailed(RuntimeError):
    """lualatex ran and failed; the message holds TeX's error (its ``!`` line and the input
    line it stopped at), and ``problem`` the id of the problem whose pages hold that line."""

    def __init__(self, message: str, problem: str | None = None):
        super().__init__(message)
        self.problem = problem


PROBLEM_MARK = "% cgsolve-problem: "    # starts each problem's pages in the source: an error's line names it
# ... and written to the log as the k-th problem starts, for an error with no line (an image TeX
# cannot read, a fault at shipout): the last one before the "!" names it, since every problem
# ends in \clearpage (its pages are shipped before the next one's mark)
LOG_MARK = "cgsolve-problem-start: "


def prose(text: str) -> str:
    """Words with the lecture's indexed symbols (N_A, the unit normal n̂_M) as math."""
    return "".join(escape_tex(p[1]) if p[0] == "text" else f"${_tex_base(p[1])}_{{{escape_tex(p[2])}}}$"
                   for p in split_symbols(text))


def _tex_base(base: str) -> str:
    """n̂ (a combining circumflex) as \\hat{n}: the math font has no precomposed glyph for it."""
    return f"\\hat{{{escape_tex(base[0])}}}" if base.endswith("\u0302") else escape_tex(base)


class LatexRenderer(Renderer):
    def __init__(self, figure_dir: str = "figures"):
        self.figure_dir = figure_dir      # PNG layers are referred to as figure_dir/<name>.png
        self.files: dict[str, bytes] = {}  # what must be written beside the .tex

    def _render_Text(self, t: Text) -> str:
        return prose(t.text)

    def _render_Code(self, c) -> str:
        return f"\\texttt{{{escape_literal_tex(c.text)}}}"

    def _render_Verbatim(self, v) -> str:
        """Untrusted text as written (an answer, an id): escaped, without TeX's ligatures."""
        return escape_literal_tex(v.text)

    def _render_Math(self, m: Math) -> str:
        return to_latex_inline(m.text)

    def _render_Para(self, p: Para) -> str:
        return self.inline(p.parts) + "\n\n"

    def _render_StepBlock(self, s: StepBlock) -> str:
        given = f" ({escape_tex(self.labels['substituted'])})" if s.given else ""
        lines = "".join(f"\\solline{{{self.render(x)}}}\n" for x in s.lines)     # a formula, or a sentence
        note = f"\\solnote{{{prose(s.note)}}}\n" if s.note else ""
        exact = self.render(ExactForm(s.exact, self.labels.get("exact", ""))) if s.exact else ""
        return f"\\item \\soltitle{{{prose(s.title)}{given}}}\n{lines}{exact}{note}"

    def _render_ExactForm(self, e: ExactForm) -> str:
        """A note in small type under the decimal: the exact form, broken where it must."""
        lines = "\\\\ ".join(to_latex_inline(x.text) for x in e.parts)
        return f"\\solexact{{{escape_tex(e.label)}}}{{{lines}}}\n"

    def _render_Table(self, t: Table) -> str:
        cols = "|" + "c|" * len(t.header)
        head = " & ".join(self.inline(c) for c in t.header) + r" \\ \hline"
        body = "\n".join(" & ".join(self.inline(c) for c in r) + r" \\ \hline" for r in t.rows)
        caption = f"\\textbf{{{escape_tex(t.caption)}}}\\\\[2pt]\n" if t.caption else ""
        # a minipage: the caption never stays at the foot of a page without its table
        return (f"\\begin{{center}}\\begin{{minipage}}{{\\linewidth}}\\centering\\small {caption}"
                f"\\soltable{{\\begin{{tabular}}{{{cols}}}\\hline\n{head}\n{body}\n"
                f"\\end{{tabular}}}}\\end{{minipage}}\\end{{center}}\n")

    def _render_Section(self, s: Section) -> str:
        out, items = [f"\\solsection{{{escape_tex(s.title)}}}\n"], []

        def flush():
            if items:
                out.append(f"\\begin{{enumerate}}\\setcounter{{enumi}}{{{self._n - len(items)}}}\n"
                           + "".join(items) + "\\end{enumerate}\n")
                items.clear()
        for b in s.blocks:
            if isinstance(b, StepBlock):
                self._n += 1
                items.append(self.render(b))
            else:
                flush()
                out.append(self.render(b))
        flush()
        return "".join(out)

    def _render_Figure(self, f) -> str:
        from .figures import print_width_cm, to_tikz
        name = f"{self._doc_id}-{self._fig_index}.png"
        self._fig_index += 1
        path = f"{self.figure_dir}/{name}"
        if f.png is not None:
            self.files[path] = f.png
        return ("\\begin{center}\n" + to_tikz(f, path, print_width_cm(f))
                + f"\n\n{{\\small {escape_tex(f.caption)}}}\n\\end{{center}}\n")

    def _render_Document(self, d: Document) -> str:
        self.labels, self._n, self._doc_id, self._fig_index = d.labels, 0, _safe(d.id), 1
        t = d.labels
        out = [f"{PROBLEM_MARK}{clean(d.id)}\n\\subsection{{{escape_tex(d.title)}}}\n"]
        if d.source:
            out.append(f"{{\\small\\itshape {escape_tex(t['source'])}: {escape_tex(d.source)}}}\n\n")
        if d.statement:
            out.append(f"\\solsection{{{escape_tex(t['statement'])}}}\n" + "".join(self.render(b) for b in d.statement))
        out += [self.render(f) for f in d.figures]
        if d.conventions:          # (a key's later variants say them once, with the first)
            out.append(f"\\solsection{{{escape_tex(t['conventions'])}}}\n\\begin{{itemize}}\n"
                       + "".join(f"\\item {prose(c)}\n" for c in d.conventions) + "\\end{itemize}\n")
        out += [self.render(s) for s in d.sections]
        if d.warnings:
            out.append(f"\\solsection{{{escape_tex(t['warnings'])}}}\n\\begin{{itemize}}\n"
                       + "".join(f"\\item {prose(x)}\n" for x in d.warnings) + "\\end{itemize}\n")
        if d.answers:              # (a key's answers are its table of boxes)
            out.append(f"\\solsection{{{escape_tex(t['answers'])}}}\n" + "".join(self.render(b) for b in d.answers))
        return "".join(out) + "\\clearpage\n"

    def _render_Book(self, b: Book) -> str:
        parts, k = [], 0         # k: the problem's place in the source (its PROBLEM_MARK line's)
        for part, topics in outline(b):
            if part is not None:       # the lecture's examples, exercises, edge cases: Phần I, II, III
                parts.append(f"\\part{{{escape_tex(part)}}}\n")
            for topic, docs in topics:
                parts.append(f"\\section{{{escape_tex(topic)}}}\n")
                for d in docs:          # the log names each problem as it begins (a TeX error's owner)
                    parts += [f"\\typeout{{{LOG_MARK}{k}}}\n", self.render(d)]
                    k += 1
        return _env().get_template("book.tex.j2").render(   # one problem: no page for a one-line contents
            babel="vietnamese" if b.lang == "vi" else "english", title=escape_tex(b.title),
            body="".join(parts), contents=len(b.documents) > 1)

    # the class report -------------------------------------------------------------------
    LONG_TABLE_ROWS = 35     # a tabular does not break across pages: longer tables are cut, header repeated

    def _render_Link(self, link) -> str:
        return escape_tex(link.text)     # a PDF is read on its own: the sheet's name, no link

    def _render_Chart(self, c) -> str:
        path = f"{self.figure_dir}/{c.name}.pdf"
        self.files[path] = c.pdf
        return (f"\\begin{{center}}\n\\includegraphics[width=12cm]{{{path}}}\n\n"
                f"{{\\small {escape_tex(c.caption)}}}\n\\end{{center}}\n")

    def _render_ClassReport(self, r) -> str:
        self.labels = {}
        parts = []
        for s in r.sections:
            parts.append(f"\\section{{{escape_tex(s.title)}}}\n")
            for b in s.blocks:
                if isinstance(b, Table) and len(b.rows) > self.LONG_TABLE_ROWS:
                    n = self.LONG_TABLE_ROWS
                    parts += [self.render(Table(b.header, b.rows[k:k + n], b.caption if k == 0 else None))
                              for k in range(0, len(b.rows), n)]
                else:
                    parts.append(self.render(b))
        return _env().get_template("book.tex.j2").render(
            babel="vietnamese" if r.lang == "vi" else "english", title=escape_tex(r.title), body="".join(parts),
            contents=True)

    def _render_AnswerBox(self, b) -> str:
        """A framed box the width of the text, the label at its top, room for ``b.lines`` lines
        (plain LaTeX: any preamble renders it)."""
        return ("\\par\\smallskip\\noindent\\fbox{\\parbox[t][" + f"{1 + 1.4 * b.lines:.1f}"
                + "\\baselineskip][t]{\\dimexpr\\linewidth-2\\fboxsep-2\\fboxrule\\relax}{\\textbf{"
                + self.inline(b.parts) + "}}}\\par\n")


def _safe(name: str) -> str:
    return "".join(c if c.isascii() and (c.isalnum() or c in "-_") else "_" for c in name) or "figure"


@lru_cache(maxsize=1)
def _env() -> jinja2.Environment:
    return jinja2.Environment(loader=jinja2.PackageLoader("solver.report", "templates"),
                              autoescape=False, keep_trailing_newline=True,
                              block_start_string="<%", block_end_string="%>",
                              variable_start_string="<<", variable_end_string=">>",
                              comment_start_string="<#", comment_end_string="#>")


def render_latex(book: Book, figure_dir: str = "figures") -> tuple[str, dict[str, bytes]]:
    """The book as LaTeX source, and the figure files it includes (path → bytes)."""
    r = LatexRenderer(figure_dir)
    return r.render(book), r.files


def lualatex() -> str:
    exe = shutil.which("lualatex")
    if exe is None:
        raise TexMissing("lualatex is not installed; on Debian: apt-get install " + " ".join(TEX_PACKAGES))
    return exe


TEX_WALL = Path(__file__).with_name("templates") / "tex_wall.lua"


@lru_cache(maxsize=4)
def _font_caches(exe: str) -> tuple[str, Path | None]:
    """Where luaotfload keeps its caches (TEXMFCACHE), and its font names index there.

    The wall lets luaotfload write only in the run's folder, so that folder comes first in
    TEXMFCACHE and the usual places after it, where it still reads the fonts' caches; the
    names index it reads only from where it writes, so a copy of it (some 50 kB) goes into the
    run's folder (without one, luaotfload would index every font again in each run)."""
    caches = os.environ.get("TEXMFCACHE", "")
    if not caches:
        kpsewhich = shutil.which("kpsewhich", path=str(Path(exe).parent)) or shutil.which("kpsewhich")
        try:
            caches = subprocess.run([kpsewhich, "-var-value", "TEXMFCACHE"], capture_output=True, text=True,
                                    timeout=30, stdin=subprocess.DEVNULL).stdout.strip() if kpsewhich else ""
        except (OSError, subprocess.SubprocessError):
            caches = ""
    caches = caches or os.path.expanduser("~/.texlive/texmf-var")
    names = (Path(c, *LUAOTFLOAD_NAMES) for c in caches.split(os.pathsep) if c)
    return caches, next((n for n in names if n.is_dir() and any(n.glob("luaotfload-names.*"))), None)


LUAOTFLOAD_NAMES = ("luatex-cache", "generic", "names")


_MISSING = re.compile(r"^Missing character: .*$", re.M)
_OVERFULL = re.compile(r"^Overfull \\[hv]box \((\d+(?:\.\d+)?)pt too (?:wide|high)\)(.*)$", re.M)


_SCALED = re.compile(r"^cgsolve-table-scaled: (\d+(?:\.\d+)?)pt into (\d+(?:\.\d+)?)pt at (\d+(?:\.\d+)?) ?pt", re.M)
MIN_TABLE_PT = 8.0


def log_problems(log: str, overfull_pt: float = 1.0) -> list[str]:
    """What a reader would see wrong on the page, from a lualatex log: every character the font
    has no glyph for (printed as nothing: z for z̄), every box wider than the text by more than
    ``overfull_pt`` points (runs off the paper), and every table scaled to fit below 8 pt."""
    out = [m.group(0) for m in _MISSING.finditer(log)]
    out += [m.group(0) for m in _OVERFULL.finditer(log) if float(m.group(1)) > overfull_pt]
    for m in _SCALED.finditer(log):
        size = float(m.group(3)) * float(m.group(2)) / float(m.group(1))
        if size < MIN_TABLE_PT:
            out.append(f"table set at {size:.1f} pt: {m.group(0)}")
    return out


def compile_pdf(tex: str, files: dict[str, bytes], runs: int = 3) -> bytes:
    """The PDF of ``tex``; a missing character (a glyph the fonts lack) fails the build, naming
    the problem the first one is in."""
    pdf, log = compile_pdf_and_log(tex, files, runs)
    missing = [line for line in log_problems(log, overfull_pt=float("inf"))]
    if missing:
        lines = log.splitlines()       # the first problem with one (the contents repeat its title: none there)
        problem = next((p for i, x in enumerate(lines) if _MISSING.match(x)
                        and (p := problem_in_log(lines[:i], tex)) is not None), None)
        raise TexFailed(f"characters without a glyph in the fonts{f' on problem {problem}' if problem else ''}:\n"
                        + "\n".join(sorted(set(missing))[:20]), problem)
    return pdf


def compile_pdf_and_log(tex: str, files: dict[str, bytes], runs: int = 3) -> tuple[bytes, str]:
    """Compile ``tex`` (with its figure files) in a private folder; return the PDF's bytes and
    the last run's log.

    Shell escape is off and TeX may read and write only inside that folder (openin_any and
    openout_any "p"aranoid). Dates are fixed so that the same source gives the same PDF.
    Three runs: the contents are written by the first, printed by the second (which moves
    every page by the contents' own length) and right from the third."""
    from ..outfolder import sweep_tex_folders, tex_folder_prefix
    exe = lualatex()
    digest = hashlib.sha256(tex.encode()).hexdigest()
    sweep_tex_folders()                       # those of killed runs hold names and answers
    with tempfile.TemporaryDirectory(prefix=tex_folder_prefix()) as tmp:
        work = Path(tmp)
        (work / "book.tex").write_text(tex.replace("@@SOURCE-SHA256@@", digest), encoding="utf-8")
        for rel, data in files.items():
            target = work / rel
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(data)
        caches, names = _font_caches(exe)
        if names is not None:
            shutil.copytree(names, work.joinpath(*LUAOTFLOAD_NAMES))
        env = {**os.environ, "openin_any": "p", "openout_any": "p", "shell_escape": "f",
               "SOURCE_DATE_EPOCH": "0", "FORCE_SOURCE_DATE": "1", "TEXMFOUTPUT": str(work),
               "TEXMFCACHE": os.pathsep.join((str(work), caches))}
        for _ in range(runs):
            try:
                proc = subprocess.run([exe, f"--lua={TEX_WALL}", "--nosocket", "-no-shell-escape",
                                       "-interaction=nonstopmode", "-halt-on-error",
                                       "book.tex"], cwd=work, env=env, stdin=subprocess.DEVNULL,
                                      capture_output=True, timeout=TEX_TIMEOUT)
            except subprocess.TimeoutExpired:
                raise TexFailed(f"lualatex did not finish one run in {TEX_TIMEOUT} s (a loaded machine, or a "
                                f"document too long for one PDF: --no-pdf, or fewer problems)") from None
            if proc.returncode != 0:
                log = (work / "book.log").read_text(errors="replace") if (work / "book.log").exists() else ""
                raise tex_error(log + "\n" + proc.stdout.decode("utf-8", "replace"), tex)
        if os.environ.get("CGSOLVE_TEX_LOGS"):     # a folder the tests read the logs from (overfull boxes)
            shutil.copyfile(work / "book.log", Path(os.environ["CGSOLVE_TEX_LOGS"]) / f"{digest[:20]}.log")
        return (work / "book.pdf").read_bytes(), (work / "book.log").read_text(errors="replace")


def tex_error(log: str, tex: str) -> TexFailed:
    """TeX's own words from its log (and its terminal output, where some errors are only
    written): the ``!`` line, the ``l.N`` line after it, and the problem whose pages hold line N
    (with no ``l.N`` line, the last problem started in the log before the ``!``; the end of the
    log when there is no ``!`` line)."""
    lines = log.splitlines()
    bang = next((i for i, x in enumerate(lines) if re.match(r"(.*\])?! ", x)), None)   # "[1]! Unable to read …" too
    if bang is None:
        return TexFailed("lualatex failed:\n" + "\n".join(lines[-25:]))
    lines[bang] = lines[bang][lines[bang].index("! "):]
    at = next((i for i in range(bang + 1, min(bang + 30, len(lines))) if re.match(r"l\.\d+", lines[i])), None)
    shown = [lines[bang][:200]]
    if at is not None:                 # TeX's "l.72 <the line up to the error>" and the rest of it below
        shown += [x[:200] for x in lines[at:at + 2]]
        number = int(re.match(r"l\.(\d+)", lines[at]).group(1))
        source = tex.splitlines()[:number]
        problem = next((x[len(PROBLEM_MARK):] for x in reversed(source) if x.startswith(PROBLEM_MARK)), None)
    else:
        shown += [x[:200] for x in lines[bang + 1:bang + 2] if x.startswith("! ")]   # "!  ==> Fatal error …"
        problem = problem_in_log(lines[:bang], tex)
    where = f" on problem {problem}" if problem else ""
    return TexFailed(f"lualatex failed{where}:\n" + "\n".join(shown), problem)


def problem_in_log(lines: list[str], tex: str) -> str | None:
    """The id of the last problem the log ``lines`` say was started (None: before the first)."""
    k = next((int(m.group(1)) for x in reversed(lines) if (m := re.search(re.escape(LOG_MARK) + r"(\d+)", x))), None)
    ids = [x[len(PROBLEM_MARK):] for x in tex.splitlines() if x.startswith(PROBLEM_MARK)]
    return ids[k] if k is not None and k < len(ids) else None


MAX_DROPPED = 3      # problems left out of one PDF before the whole book is refused


def compile_book(book: Book, figure_dir: str = "figures", dropped: list | None = None) -> bytes:
    """The book's PDF; a problem TeX cannot set costs only its own pages: it is left out, the
    rest compiled again (at most MAX_DROPPED times), and its error appended to ``dropped``."""
    while True:
        tex, files = render_latex(book, figure_dir)
        try:
            return compile_pdf(tex, files)
        except TexFailed as err:
            rest = tuple(d for d in book.documents if d.id != err.problem)
            if err.problem is None or not rest or len(rest) == len(book.documents) or (
                    dropped is not None and len(dropped) >= MAX_DROPPED) or dropped is None:
                raise
            dropped.append(err)
            book = dataclasses.replace(book, documents=rest)


def source_digest(tex: str) -> str:
    """The digest a compiled PDF records of its source (so a stale PDF can be told)."""
    return hashlib.sha256(tex.encode()).hexdigest()
