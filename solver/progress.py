"""Progress on stderr for the long steps of ``exam``, ``grade`` and the class report: one
mechanism for all of them.

A step says how many units it has (``start(total, label, unit)``) and how far it is
(``update(n)`` adds n, ``p(done)`` sets the count). Nothing is shown for a step done within
2 s (a small class sees nothing). After that, on a terminal, a tqdm bar with its count and
rate; anywhere else (a log, a pipe, a CI job), a plain line ``label: done/total`` at most
every 2 s and one at the end, so that a log shows the run moving without a bar's control
characters.

    with start(1000, "exam/: papers", "paper") as p:
        for k, ... in enumerate(..., 1):
            ...
            p(k)
"""

from __future__ import annotations

import sys
import time

DELAY = 2.0          # seconds a step runs before anything of it is shown
EVERY = 2.0          # seconds between two plain lines of one step


class Progress:
    """One step's progress; a no-op when told not to show."""

    def __init__(self, total: int, label: str, unit: str, stream=None, show: bool = True, tty: bool | None = None):
        self.total, self.label, self.done = total, label, 0
        self.stream = stream if stream is not None else sys.stderr
        self._show = show
        self._bar = None
        self._start = time.monotonic()
        self._last = None              # when the last plain line was printed (None: not yet)
        self._said = 0                 # the count it said
        if show and (tty if tty is not None else _is_terminal(self.stream)):
            from tqdm import tqdm
            self._bar = tqdm(total=total, desc=label, unit=unit, file=self.stream, delay=DELAY, leave=False)

    def __call__(self, done: int) -> None:
        """The step has done ``done`` units (of ``total``)."""
        self.update(done - self.done)

    def update(self, n: int = 1) -> None:
        if not self._show:
            return
        self.done += n
        if self._bar is not None:
            self._bar.update(n)
            return
        now = time.monotonic()
        if now - self._start < DELAY:
            return
        if self._last is None or now - self._last >= EVERY or self.done >= self.total:
            self._line(now)

    def close(self) -> None:
        """The step is over: the bar removed, or (plain lines) the last count said if any was."""
        if self._bar is not None:
            self._bar.close()
            self._bar = None
        elif self._show and self._last is not None and self._said != self.done:
            self._line(time.monotonic())

    def _line(self, now: float) -> None:
        self._last, self._said = now, self.done
        try:
            print(f"{self.label}: {self.done}/{self.total}", file=self.stream, flush=True)
        except (OSError, ValueError):        # stderr closed: the run goes on without its progress
            self._show = False

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


def _is_terminal(stream) -> bool:
    try:
        return stream.isatty()
    except (AttributeError, ValueError):
        return False


def start(total: int, label: str, unit: str = "", stream=None, show: bool = True) -> Progress:
    """The progress of a step of ``total`` units, shown on ``stream`` (stderr) as the module says."""
    return Progress(total, label, unit, stream, show)


def bar(total: int, desc: str, unit: str, show: bool | None = None) -> Progress | None:
    """``grade``'s progress: None when told not to show (``show=False``); ``show=True`` forces a
    bar as on a terminal; ``None``, the default: as :func:`start` shows it."""
    if show is False:
        return None
    return Progress(total, desc, unit, tty=True if show else None)


class Step(Progress):
    """``with Step(total, desc, unit) as p:`` … ``p.update(n)``: closed at the end, even on an
    error; ``show=False`` shows nothing."""

    def __init__(self, total: int, desc: str, unit: str, show: bool | None = None):
        super().__init__(total, desc, unit, show=show is not False, tty=True if show else None)


def silent(total: int = 0, label: str = "", unit: str = "") -> Progress:
    """A step that shows nothing (a library call without a progress)."""
    return Progress(total, label, unit, show=False)
