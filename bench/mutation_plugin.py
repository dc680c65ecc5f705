"""pytest plugin of bench/mutation.py (loaded with ``-p bench.mutation_plugin``), two jobs:

- under coverage (``COVERAGE_PROCESS_START`` set), each test's lines are recorded under its node id:
  the coverage context is switched around every test, and the node id is put in the environment
  so that a command the test runs (``python -m solver …``, measured through coverage's .pth hook
  and the ``sitecustomize`` bench/mutation.py writes) records its lines under the same test;
- with ``CGSOLVE_MUTATION_SELECT`` naming a file of node ids, one a line, only those tests run,
  so a mutant costs the tests that execute its line, not the whole files; the fastest first (their
  times in the coverage run, kept in ``CGSOLVE_MUTATION_TIMES``), so that ``-x`` stops early.
"""

from __future__ import annotations

import os

import pytest

CONTEXT_ENV = "CGSOLVE_MUTATION_CONTEXT"
SELECT_ENV = "CGSOLVE_MUTATION_SELECT"
TIMES_ENV = "CGSOLVE_MUTATION_TIMES"
_times: dict[str, float] = {}


def _coverage():
    if not os.environ.get("COVERAGE_PROCESS_START"):
        return None
    try:
        import coverage
    except ImportError:
        return None
    return coverage.Coverage.current()


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item, nextitem):
    cov = _coverage()
    if cov is None:
        yield
        return
    cov.switch_context(item.nodeid)
    os.environ[CONTEXT_ENV] = item.nodeid
    try:
        yield
    finally:
        os.environ.pop(CONTEXT_ENV, None)
        cov.switch_context("")      # what runs between tests (collection, module imports) is context ""


def pytest_runtest_logreport(report):
    if os.environ.get("COVERAGE_PROCESS_START"):
        _times[report.nodeid] = _times.get(report.nodeid, 0.0) + report.duration


def pytest_sessionfinish(session):
    if os.environ.get("COVERAGE_PROCESS_START") and os.environ.get(TIMES_ENV):
        import json
        with open(os.environ[TIMES_ENV], "w", encoding="utf-8") as f:
            json.dump(_times, f)


def pytest_collection_modifyitems(config, items):
    listed = os.environ.get(SELECT_ENV)
    if not listed:
        return
    with open(listed, encoding="utf-8") as f:
        wanted = set(f.read().splitlines())
    times = {}
    if os.environ.get(TIMES_ENV) and os.path.exists(os.environ[TIMES_ENV]):
        import json
        with open(os.environ[TIMES_ENV], encoding="utf-8") as f:
            times = json.load(f)
    keep = sorted((it for it in items if it.nodeid in wanted), key=lambda it: times.get(it.nodeid, 0.0))
    dropped = [it for it in items if it.nodeid not in wanted]
    if dropped:
        config.hook.pytest_deselected(items=dropped)
    items[:] = keep
