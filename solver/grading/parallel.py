"""Grading a class in several processes (``cgsolve grade --jobs N``), with the bytes of one.

A student's rows of one problem are one group (error carried forward works inside it, and
nothing crosses groups: the grader's caches only save work), so groups can be graded anywhere.
The rows are read into memory, their groups sent to N worker processes in chunks of whole
students (a student's problems share nothing either, but a chunk keeps a worker's caches warm
on the problems it has), and the results put back in file order. Each worker reads the problems
folder itself, as the parent does, so a variant is checked or searched where it is graded, and
sends it back with the results (the class report reads it in the parent).
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import threading
from concurrent.futures import ProcessPoolExecutor

MIN_GROUPS_PER_JOB = 4      # fewer: a process costs more to start than it saves


def default_jobs() -> int:
    """The cores this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def graded_in_order(cf, problems, grader, bar, problems_dir: str, lang: str, jobs: int):
    """(cells, result) for every row of ``cf`` in file order, its groups graded in ``jobs``
    processes (in this one when there are too few groups to share)."""
    from .batch import _graded_in_order

    rows = list(cf.rows())
    groups: dict[tuple, list[int]] = {}
    for i, cells in enumerate(rows):
        groups.setdefault(cf.group_key(cells), []).append(i)
    jobs = min(jobs, len(groups) // MIN_GROUPS_PER_JOB)
    if jobs <= 1 or _over_variant_limit(groups):
        yield from _graded_in_order(cf, problems, grader, bar)
        return
    keys = list(groups)
    # the first student's groups are graded here first: what every worker would do once (compile the
    # reader's patterns, fill sympy's and the grader's caches for each exercise) is done once, and
    # workers forked from this process start with it
    first = [key for key in keys if key[0] == keys[0][0]]
    chunks = [first] + _chunks([key for key in keys if key[0] != keys[0][0]], jobs)
    tasks = [[(key[1], [{"part": cf.cell(rows[i], "part"), "answer": cf.cell(rows[i], "answer")} for i in groups[key]])
              for key in chunk] for chunk in chunks]
    results: list = [None] * len(rows)
    done = 0

    def place(chunk, graded):
        for key, group_results in zip(chunk, graded):
            for i, r in zip(groups[key], group_results):
                results[i] = r
            if bar is not None:
                bar.update(len(groups[key]))

    place(first, _graded_chunk(problems, grader, tasks[0]))
    _inherited[:] = [problems, grader]
    try:
        with running(_pool(jobs, problems_dir, lang)) as pool:
            for chunk, (graded, built) in zip(chunks[1:], pool.map(_grade_chunk, tasks[1:])):
                problems.adopt(built)             # the report reads them here: not searched or checked again
                place(chunk, graded)
                while done < len(rows) and results[done] is not None:     # rows out as soon as they are in order
                    yield rows[done], results[done]
                    done += 1
    finally:
        _inherited.clear()
    for i in range(done, len(rows)):
        yield rows[i], results[i]


def _over_variant_limit(groups) -> bool:
    """Whether a problem has more variants named than the grader builds (batch's limit): which
    rows are refused depends on the order variants are first met, which one process keeps."""
    from .batch import MAX_VARIANTS_PER_PROBLEM
    from .variants import split_variant_id
    named: dict[str, set] = {}
    for _, pname in groups:
        split = split_variant_id(pname)
        if split:
            named.setdefault(split[0], set()).add(pname)
    return any(len(v) > MAX_VARIANTS_PER_PROBLEM for v in named.values())


def _chunks(keys: list, jobs: int) -> list[list]:
    """Consecutive groups, cut only between students, about four chunks a job (a slow chunk
    at the end waits for less)."""
    target = max(1, len(keys) // (jobs * 4))
    chunks, current = [], []
    for k, key in enumerate(keys):
        current.append(key)
        if len(current) >= target and (k + 1 == len(keys) or keys[k + 1][0] != key[0]):
            chunks.append(current)
            current = []
    if current:
        chunks.append(current)
    return chunks


# --- the workers ---------------------------------------------------------------------------

_state: dict = {}       # a worker's problems and grader (one per process)
_inherited: list = []   # the parent's problems and grader while its pool runs: a forked worker grades with them


def _pool(jobs: int, problems_dir: str, lang: str) -> ProcessPoolExecutor:
    return pool(jobs, _start, (str(problems_dir), lang))


def pool(jobs: int, initializer=None, initargs=()) -> ProcessPoolExecutor:
    """``jobs`` worker processes, forked from this one when it runs no other thread (they start
    in milliseconds with everything it has imported and loaded); otherwise (a progress bar's
    thread: a fork would copy its locks held) a fork server starts them from a clean process
    with the grader imported already, which costs a second start of Python and sympy (about
    0.7 s, as much as a 40-student exam's grading on one core)."""
    methods = multiprocessing.get_all_start_methods()
    if "fork" in methods and threading.active_count() == 1:
        context = multiprocessing.get_context("fork")
    else:
        context = multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")
        if "forkserver" in methods:
            context.set_forkserver_preload(["solver.grading.batch"])
    return ProcessPoolExecutor(jobs, mp_context=context, initializer=_worker_start, initargs=(initializer, initargs))


@contextlib.contextmanager
def running(pool: ProcessPoolExecutor):
    """``with running(pool(...)) as p:`` the pool, shut down at the end; on an interrupt or an
    error its queued work is dropped and its processes stopped at once (a plain ``with`` waits
    for every queued chunk, and hangs when Ctrl-C has killed a worker starting up)."""
    try:
        yield pool
    except BaseException:
        pool.shutdown(wait=False, cancel_futures=True)
        for process in list((getattr(pool, "_processes", None) or {}).values()):
            process.terminate()
        raise
    pool.shutdown()


def _worker_start(initializer, initargs) -> None:
    """Ctrl-C reaches the whole process group: the parent stops the work and cleans up (its
    output's temporary file); a worker prints no traceback of its own."""
    import signal
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)    # a forked worker has the parent's handler: stop, clean nothing
    if initializer is not None:
        initializer(*initargs)


def _start(problems_dir: str, lang: str) -> None:
    """A worker's problems and grader: the parent's, warm, when it was forked from it (its
    caches only save work: the results are the same), else read afresh."""
    if _inherited:
        _state["problems"], _state["grader"] = _inherited
        return
    from .batch import ProblemSet
    from .grade import Grader
    _state["problems"], _state["grader"] = ProblemSet(problems_dir), Grader(lang)


def _grade_chunk(groups: list) -> tuple[list, dict]:
    """Each group's results: (problem name, [{part, answer}]) → [GradeResult]; and the variants
    this chunk named, as the worker's problems have them (for the parent's)."""
    problems = _state["problems"]
    return _graded_chunk(problems, _state["grader"], groups), problems.variants_of({name for name, _ in groups})


def _graded_chunk(problems, grader, groups: list) -> list:
    from .batch import grade_group
    return [grade_group(problems.get(name), dicts, grader, name) for name, dicts in groups]
