"""Writing solution books to files: HTML, LaTeX (with its figure files) and PDF.

Each file is written whole or not at all (a temporary file beside it, then renamed), and only
where it was asked: figure files go into a folder beside the .tex whose names are made from
problem ids reduced to safe characters.
"""

from __future__ import annotations

import os
import re
import tempfile
import unicodedata
from pathlib import Path

from .build import build_book
from .render_html import render_html
from .render_latex import compile_book, lualatex, render_latex

LANGS = ("vi", "en")


def write_atomic(path: Path, data: bytes) -> None:
    path = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_html(solutions, lang: str, out: Path, figures: bool = True) -> Path:
    write_atomic(Path(out), render_html(build_book(solutions, lang, figures)).encode("utf-8"))
    return Path(out)


def latex_source(solutions, lang: str, figure_dir: str, figures: bool = True) -> tuple[str, dict]:
    return render_latex(build_book(solutions, lang, figures), figure_dir)


def write_latex(solutions, lang: str, out: Path, figures: bool = True) -> Path:
    """``out`` (.tex) and its figures in the folder ``<stem>-figures`` beside it."""
    out = Path(out)
    tex, files = latex_source(solutions, lang, figure_folder(out), figures)
    _write_files(out.parent, files)
    write_atomic(out, tex.encode("utf-8"))
    return out


def figure_folder(out: Path) -> str:
    """``<stem>-figures``, with the stem in the characters a TeX path may hold (the path is
    written into the document unescaped): "my book.tex" → my_book-figures, "Sách giải.tex" →
    Sach_giai-figures."""
    plain = unicodedata.normalize("NFKD", Path(out).stem.replace("đ", "d").replace("Đ", "D"))
    plain = "".join(c for c in plain if not unicodedata.combining(c))
    safe = re.sub(r"[^A-Za-z0-9._-]+", "_", plain).strip("._") or "book"
    return f"{safe}-figures"


def write_pdf(solutions, lang: str, out: Path, figures: bool = True, dropped: list | None = None) -> Path:
    """The PDF book; with a ``dropped`` list, a problem TeX cannot set is left out (its
    error appended there) instead of failing the whole book."""
    out = Path(out)
    lualatex()                     # no TeX: say so before any work
    write_atomic(out, compile_book(build_book(solutions, lang, figures), "figures", dropped))
    return out


BOOK_NAMES = (*(f"book-{lang}.{ext}" for lang in LANGS for ext in ("html", "tex", "pdf")), "figures")


def check_book_folder(folder) -> None:
    """Refuses (OutputRefused) a ``folder`` the book may not fill: before any work."""
    from ..outfolder import check
    check(folder, "book", BOOK_NAMES)


def write_book(solutions, folder: Path, figures: bool = True, pdf: bool = True,
               dropped: list | None = None) -> list[Path]:
    """The book in every language: ``book-<lang>.html``, ``.tex`` (figures in ``figures/``)
    and ``.pdf``, in ``folder``. The files are made beside ``folder`` and replace the book's
    earlier ones at the end (:mod:`solver.outfolder`); other files in ``folder`` stay."""
    from ..outfolder import building, final_path

    if pdf:
        lualatex()
    with building(folder, "book", BOOK_NAMES) as fresh:
        written = _write_book_files(solutions, fresh, figures, pdf, dropped)
    return [final_path(p, fresh, folder) for p in written]


def _write_book_files(solutions, folder: Path, figures: bool, pdf: bool, dropped: list | None) -> list[Path]:
    written, pictures = [], {}          # the languages share the rendered pictures
    for lang in LANGS:
        book = build_book(solutions, lang, figures, pictures)
        html_path = folder / f"book-{lang}.html"
        write_atomic(html_path, render_html(book).encode("utf-8"))
        tex, files = render_latex(book, "figures")
        _write_files(folder, files)
        tex_path = folder / f"book-{lang}.tex"
        write_atomic(tex_path, tex.encode("utf-8"))
        written += [html_path, tex_path]
        if pdf:
            pdf_path = folder / f"book-{lang}.pdf"
            write_atomic(pdf_path, compile_book(book, "figures", dropped))
            written.append(pdf_path)
    return written


def _write_files(base: Path, files: dict[str, bytes]) -> None:
    root = base.resolve()
    for rel, data in files.items():
        target = (base / rel).resolve()
        if root not in target.parents:
            raise ValueError(f"refusing to write outside {base}: {rel}")
        target.parent.mkdir(parents=True, exist_ok=True)
        write_atomic(target, data)
