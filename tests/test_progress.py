"""Issue 20: progress on stderr for the long steps (tqdm), shown only on a terminal and only for
a step that has run 2 s."""

import io

from solver import progress


def test_no_bar_off_a_terminal_or_when_told():
    assert progress.bar(10, "grade", "row", show=False) is None
    with progress.Step(3, "x", "y", show=False) as step:
        step.update(2)                   # a no-op, no error


def test_a_bar_waits_two_seconds_before_it_shows(monkeypatch):
    err = io.StringIO()
    monkeypatch.setattr(progress.sys, "stderr", err)
    b = progress.bar(5, "grade", "row", show=True)
    assert b is not None and b.delay == progress.DELAY == 2.0
    b.update(5)
    b.close()
    assert err.getvalue() == ""         # done within 2 s: nothing was drawn


def test_a_step_past_the_delay_shows_its_count(monkeypatch):
    import time
    err = io.StringIO()
    monkeypatch.setattr(progress.sys, "stderr", err)
    monkeypatch.setattr(progress, "DELAY", 0.05)
    with progress.Step(4, "papers", "paper", show=True) as step:
        time.sleep(0.2)
        step.update(3)
    assert "papers" in err.getvalue() and "3/4" in err.getvalue()
