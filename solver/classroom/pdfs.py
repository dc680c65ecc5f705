"""Many short PDFs (a paper or a feedback sheet per student) from few lualatex runs.

A run costs about a second to start (fonts) and little per page, so documents are typeset
PDF_BATCH to a run: each starts with ``\\cgsheet`` (a new page numbered 1), the template
records in the PDF's info entry /CgsolveSheets the page where each starts, and
:func:`split_pages` cuts the PDF back into one file per document (pypdf: a kept library that
copies pages without re-encoding them, so a paper's text is the one-paper run's). A batch TeX
cannot typeset is typeset again in halves, down to the one document that fails, so one bad
document costs only its own PDF.

:class:`Typesetter` runs ``jobs`` batches at once (threads: each waits on its own lualatex
process) while the caller goes on making documents; which documents share a run depends on
their order only, never on ``jobs``, so the files are the same bytes with one job or many.
"""

from __future__ import annotations

import io
import threading
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

PDF_BATCH = 100      # a run: 1.75 s CPU to start, 0.046 s a paper (measured: 100 papers 6.3 s, 25 papers 2.9 s)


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
    run and write one PDF per document; a run that fails is retried in halves, down to the
    document that fails. Returns ``name(document)`` of each document TeX could not typeset."""
    from ..report.publish import write_atomic
    from ..report.render_latex import TexFailed, compile_pdf
    try:
        parts = split_pages(compile_pdf(pages([doc for _, doc in batch]), {}, runs=1), len(batch))
    except (TexFailed, ValueError):
        if len(batch) == 1:
            return [name(batch[0][1])]
        half = (len(batch) + 1) // 2
        return typeset_each(pages, batch[:half], name) + typeset_each(pages, batch[half:], name)
    for (path, _), data in zip(batch, parts):
        write_atomic(path, data)
    return []


def per_thread(renderer):
    """``pages(documents)`` by a renderer of each thread's own (``renderer()`` makes one): a
    renderer keeps state while it renders, and keeps its memo from one batch to the next."""
    local = threading.local()

    def pages(documents) -> str:
        if not hasattr(local, "renderer"):
            local.renderer = renderer()
        return local.renderer.pages(documents)
    return pages


class Typesetter:
    """``add(path, document)`` for each document in order; PDF_BATCH of them go to a TeX run,
    ``jobs`` runs at once. ``pages(documents)`` is their LaTeX, called in the run's thread
    (:func:`per_thread`). ``finish()`` waits for every run and returns
    the names of the documents TeX could not typeset, in order; ``wait_first()`` waits for the
    first batch (whose files tell the size of the rest)."""

    def __init__(self, pages, name, jobs: int = 1, batch: int | None = None):
        self._pages, self._name, self._size = pages, name, batch or PDF_BATCH
        self._pool = ThreadPoolExecutor(max(1, jobs), thread_name_prefix="cgsolve-tex")
        self._batch: list = []
        self._runs: list = []
        self._sizes: list = []

    def add(self, path: Path, document) -> None:
        self._batch.append((path, document))
        if len(self._batch) == self._size:
            self._flush()

    def _flush(self) -> None:
        if self._batch:
            self._runs.append(self._pool.submit(typeset_each, self._pages, self._batch, self._name))
            self._sizes.append(len(self._batch))
            self._batch = []

    def wait_first(self) -> None:
        self._flush()
        if self._runs:
            self._runs[0].result()

    def finish(self, progress=None) -> list[str]:
        """The names of the documents TeX could not typeset, once every run is done;
        ``progress(done)`` is told the documents typeset, run by run in order."""
        self._flush()
        failed, done = [], 0
        try:
            for run, size in zip(self._runs, self._sizes):
                failed += run.result()
                done += size
                if progress is not None:
                    progress(done)
            return failed
        finally:
            self._pool.shutdown()

    def __enter__(self):
        return self

    def __exit__(self, kind, *exc):
        if kind is not None:          # an error or Ctrl-C: queued runs dropped, running ones waited for
            self._pool.shutdown(wait=True, cancel_futures=True)
        return False
