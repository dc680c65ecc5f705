"""Issue 20: one progress mechanism for exam, grade and the report (solver/progress.py): a tqdm
bar on a terminal, plain lines ``label: done/total`` elsewhere (a log), nothing for a step done
within 2 s."""

import io

import pytest

from solver import progress


class Clock:
    """time.monotonic as the test sets it."""

    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


@pytest.fixture
def clock(monkeypatch):
    c = Clock()
    monkeypatch.setattr(progress.time, "monotonic", c)
    return c


class Terminal(io.StringIO):
    def isatty(self):
        return True


def test_off_a_terminal_a_step_past_two_seconds_prints_plain_lines_every_two_seconds(clock):
    log = io.StringIO()                       # a log file: not a terminal
    with progress.start(10, "exam/: papers", "paper", stream=log) as p:
        clock.now += 1.0
        p(1)                                  # 1 s in: nothing yet
        clock.now += 1.5
        p(3)                                  # 2.5 s in: the first line
        clock.now += 0.5
        p(4)                                  # 0.5 s after it: too soon
        clock.now += 2.0
        p(6)                                  # 2 s after it: the next
        clock.now += 0.1
        p(10)                                 # done: said at once
    assert log.getvalue() == "exam/: papers: 3/10\nexam/: papers: 6/10\nexam/: papers: 10/10\n"


def test_off_a_terminal_a_quick_step_prints_nothing(clock):
    log = io.StringIO()
    with progress.start(1000, "grade", "row", stream=log) as p:
        for k in range(1, 1001):
            clock.now += 0.001                 # the whole step 1 s
            p(k)
    assert log.getvalue() == ""


def test_the_last_count_is_said_when_a_step_ends_short_of_its_total(clock):
    log = io.StringIO()
    with progress.start(5, "key", stream=log) as p:
        clock.now += 3
        p.update(2)
        clock.now += 0.5
        p.update(1)                           # too soon for a line; the end says it
    assert log.getvalue() == "key: 2/5\nkey: 3/5\n"


def test_on_a_terminal_a_tqdm_bar_after_two_seconds():
    from tqdm import tqdm
    term = Terminal()
    p = progress.start(5, "grade", "row", stream=term)
    assert isinstance(p._bar, tqdm) and p._bar.delay == progress.DELAY == 2.0
    p.update(5)
    p.close()
    assert term.getvalue() == ""             # done within 2 s: nothing was drawn


def test_on_a_terminal_a_step_past_the_delay_draws_its_count(monkeypatch):
    import time
    term = Terminal()
    monkeypatch.setattr(progress, "DELAY", 0.05)
    with progress.start(4, "papers", "paper", stream=term) as p:
        time.sleep(0.2)
        p.update(3)
    assert "papers" in term.getvalue() and "3/4" in term.getvalue() and "\r" in term.getvalue()


def test_grade_shows_nothing_when_told_and_a_bar_when_forced(monkeypatch):
    assert progress.bar(10, "grade", "row", show=False) is None
    err = Terminal()
    monkeypatch.setattr(progress.sys, "stderr", err)
    b = progress.bar(5, "grade", "row", show=True)
    assert b._bar is not None
    b.close()
    with progress.Step(3, "x", "y", show=False) as step:
        step.update(2)                        # a no-op, no error


def test_a_closed_stream_costs_the_progress_not_the_run(clock):
    log = io.StringIO()
    p = progress.start(3, "papers", stream=log)
    log.close()
    clock.now += 5
    p(1)                                       # ValueError on a closed file: swallowed
    p(3)
    p.close()


def test_exam_prints_its_steps_in_a_log(tmp_path, monkeypatch, capsys):
    """`cgsolve exam … 2> log`: the steps' plain lines, once a step is past 2 s (here: at once)."""
    from pathlib import Path

    from solver.cli import main
    monkeypatch.setattr(progress, "DELAY", 0.0)
    monkeypatch.setattr(progress, "EVERY", 0.0)
    roster = tmp_path / "roster.csv"
    roster.write_text("student,name\nSV01,An\nSV02,Bình\n", encoding="utf-8")
    problem = Path(__file__).resolve().parents[1] / "problems" / "vectors-slides-operations.toml"
    assert main(["exam", str(problem), "--roster", str(roster), "--seed", "5", "-o", str(tmp_path / "E"),
                 "--no-pdf", "--jobs", "1"]) == 0
    lines = capsys.readouterr().err.splitlines()
    out = str(tmp_path / "E")
    for line in (f"{out}: variants: 2/2", f"{out}: papers: 2/2", f"{out}: key: 2/2"):
        assert line in lines
    assert not any("\r" in x or "\x1b" in x for x in lines)
