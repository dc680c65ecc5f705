"""Progress bars on stderr for the long steps of ``exam`` and ``grade`` (tqdm).

A bar appears only when stderr is a terminal and only once its step has run for 2 s: a small
class or a pipe sees nothing; a 1000-student exam sees each step's count and rate."""

from __future__ import annotations

import sys

DELAY = 2.0          # seconds a step runs before its bar appears


def bar(total: int, desc: str, unit: str, show: bool | None = None):
    """A bar for ``total`` units of one step, or None when nothing is to be shown."""
    if show is None:
        show = sys.stderr.isatty()
    if not show:
        return None
    from tqdm import tqdm
    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, delay=DELAY, leave=False)


class Step:
    """``with Step(total, desc, unit) as b:`` … ``b.update(n)``: a bar closed at the end, even on
    an error; ``update`` is a no-op when no bar is shown."""

    def __init__(self, total: int, desc: str, unit: str, show: bool | None = None):
        self._bar = bar(total, desc, unit, show)

    def __enter__(self):
        return self

    def update(self, n: int = 1) -> None:
        if self._bar is not None:
            self._bar.update(n)

    def __exit__(self, *exc):
        if self._bar is not None:
            self._bar.close()
        return False
