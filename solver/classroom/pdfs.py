"""Many short PDFs (a paper or a feedback sheet per student) from few lualatex runs.

A run costs about a second to start (fonts) and little per page, so documents are typeset
PDF_BATCH to a run: each starts with ``\\cgsheet`` (a new page numbered 1), the template
records in the PDF's info entry /CgsolveSheets the page where each starts, and
:func:`split_pages` cuts the PDF back into one file per document. A batch TeX cannot typeset
is typeset document by document, so one bad document costs only its own PDF.
"""

from __future__ import annotations

import io
from pathlib import Path

PDF_BATCH = 25


def split_pages(pdf: bytes, count: int) -> list[bytes]:
    """The PDF of ``count`` documents as ``count`` PDFs, by the start pages TeX recorded in
    its info entry /CgsolveSheets."""
    from pypdf import PdfReader, PdfWriter
    reader = PdfReader(io.BytesIO(pdf))
    starts = [int(n) for n in str((reader.metadata or {}).get("/CgsolveSheets", "")).split()]
    if len(starts) != count or starts != sorted(set(starts)) or (starts and starts[-1] > len(reader.pages)):
        raise ValueError(f"the PDF does not say where its {count} documents start")
    out = []
    for first, end in zip(starts, starts[1:] + [len(reader.pages) + 1]):
        writer = PdfWriter()
        for i in range(first - 1, end - 1):
            writer.add_page(reader.pages[i])
        buffer = io.BytesIO()
        writer.write(buffer)
        out.append(buffer.getvalue())
    return out


def typeset_each(pages, batch: list[tuple[Path, object]], name) -> list[str]:
    """Typeset ``batch`` ((PDF path, document) pairs; ``pages(documents)`` is their LaTeX) in one
    run and write one PDF per document; a run that fails is retried document by document.
    Returns ``name(document)`` of each document TeX could not typeset."""
    from ..report.publish import write_atomic
    from ..report.render_latex import TexFailed, compile_pdf
    try:
        parts = split_pages(compile_pdf(pages([doc for _, doc in batch]), {}, runs=1), len(batch))
    except (TexFailed, ValueError):
        if len(batch) == 1:
            return [name(batch[0][1])]
        return [failed for item in batch for failed in typeset_each(pages, [item], name)]
    for (path, _), data in zip(batch, parts):
        write_atomic(path, data)
    return []
