"""Issue 20: what an exam costs, step by step (wall and CPU time of each), for N students and the
six problems of ``bench/exam_class.py``.

    python bench/exam_cycle.py [--students 200] [--jobs 2] [--no-pdf] [--lang vi]
    python bench/exam_cycle.py --cycle [--students 200] [--jobs 2]

The steps are those ``cgsolve exam`` runs, called one after the other on the same plan:

variants      ``plan_exam``: every student's seeds searched, each variant solved exactly for the key
problems      ``problems/<id>@<seed>.toml``: each chosen variant's text
papers html   every student's paper as a document and as HTML
papers pdf    every paper typeset (``write_paper_pdfs``: PDF_BATCH papers a TeX run, ``--jobs`` runs at once)
key html      the key's nodes rendered (HTML and LaTeX; one worked solution per distinct variant)
key pdf       the key typeset

``--cycle`` times the commands instead: ``cgsolve exam`` with PDFs, then ``cgsolve grade
--report --report-format pdf`` of the answers filled from the key.

CPU is this process's (``time.process_time``) and its children's: lualatex's
(``resource.getrusage(RUSAGE_CHILDREN)``) and the worker processes' (read from /proc: see
:class:`Workers`), measured around each step. The files are written into
a temporary folder, removed at the end. On a loaded machine read the CPU column and the ratios.
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import tempfile
import time
from contextlib import contextmanager
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from exam_class import EXAM  # noqa: E402

from solver.classroom import exam as E, paper  # noqa: E402


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime + _WORKERS.cpu()


class Workers:
    """The CPU time of the worker processes (``--jobs``): they are forked from a fork server,
    not from this process, so RUSAGE_CHILDREN never holds them; /proc is read every 0.5 s for
    the Python processes below this one's children, the last value seen of each kept (a worker's
last half second may be missed), and the watching's own CPU time is taken out of this process's."""

    def __init__(self):
        import threading
        self.seen: dict[int, float] = {}
        self.own = 0.0                  # the CPU time of the watching itself, taken out of this process's
        self._tick = os.sysconf("SC_CLK_TCK")
        threading.Thread(target=self._watch, daemon=True).start()

    def _watch(self):
        while True:
            self._sample()
            self.own = time.thread_time()
            time.sleep(0.5)

    def _sample(self):
        parents = {}
        for entry in os.listdir("/proc"):
            if entry.isdigit():
                try:
                    with open(f"/proc/{entry}/stat") as fh:
                        stat = fh.read()
                except OSError:
                    continue
                name, rest = stat[stat.index("(") + 1:stat.rindex(")")], stat[stat.rindex(")") + 2:].split()
                parents[int(entry)] = (int(rest[1]), name, (int(rest[11]) + int(rest[12])) / self._tick)
        me = os.getpid()
        for pid, (ppid, name, cpu) in parents.items():
            grand = parents.get(ppid)
            if name.startswith("python") and grand is not None and grand[0] == me:
                self.seen[pid] = max(cpu, self.seen.get(pid, 0.0))

    def cpu(self) -> float:
        self._sample()
        return sum(self.seen.values())


_WORKERS = None


def _own_cpu() -> float:
    return time.process_time() - (_WORKERS.own if _WORKERS is not None else 0.0)


@contextmanager
def step(name: str, table: list):
    wall, cpu, kids = time.perf_counter(), _own_cpu(), _children_cpu()
    yield
    table.append((name, time.perf_counter() - wall, _own_cpu() - cpu, _children_cpu() - kids))
    print(f"  {name:12} {table[-1][1]:8.1f} s wall {table[-1][2]:8.1f} s CPU {table[-1][3]:8.1f} s CPU of children",
          file=sys.stderr, flush=True)


def run(students: int, jobs: int, pdf: bool, lang: str = "vi", seed: int = 2026) -> list:
    from solver.grading.variants import file_text
    files = [ROOT / "problems" / f"{p}.toml" for p in EXAM]
    originals = E.load_originals(files)[0]
    by_id = {p.id: p for p, _ in originals}
    roster = [E.Student(f"SV{i:04d}", f"Sinh viên {i}", i + 1) for i in range(1, students + 1)]
    table: list = []
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        with step("variants", table):
            plan = E.plan_exam(originals, roster, seed, lang, jobs=jobs)
        with step("problems", table):
            for vid, v in plan.variants.items():
                (out / f"{vid}.toml").write_text(file_text(v.problem, by_id[v.original]), encoding="utf-8")
        with step("papers html", table):
            docs = [paper.paper_document(plan, s) for s in plan.students]
            for d in docs:
                (out / f"{d.student}.html").write_text(paper.paper_html(d), encoding="utf-8")
        if pdf:
            with step("papers pdf", table):
                failed = paper.write_paper_pdfs([(out / f"{d.student}.pdf", d) for d in docs], jobs=jobs)
                assert not failed, failed
        with step("key html", table):
            page, parts, figures = paper.render_key_parts(plan, latex=pdf, jobs=jobs)
            (out / "key.html").write_text(page, encoding="utf-8")
        if pdf:
            with step("key pdf", table):
                (out / "key.pdf").write_bytes(paper.key_pdf(lang, parts, figures, jobs=jobs))
    return table


def cycle(students: int, jobs: int, lang: str = "vi", seed: int = 2026) -> list:
    """The teacher's cycle as the commands run it: ``cgsolve exam`` (PDFs), then ``cgsolve grade
    --report --report-format pdf`` of the answers filled from the key (a quarter wrong, as
    ``bench/exam_class.py`` fills them; the filling is not timed)."""
    from exam_class import fill, roster

    from solver.cli import main as cli
    files = [str(ROOT / "problems" / f"{p}.toml") for p in EXAM]
    table: list = []
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        roster(out / "roster.csv", students)
        with step("exam", table):
            assert cli(["exam", *files, "--roster", str(out / "roster.csv"), "--seed", str(seed), "-o", str(out / "exam"),
                        "--lang", lang, "--jobs", str(jobs)]) == 0
        plan = E.plan_exam(E.load_originals(files)[0], E.read_roster(out / "roster.csv")[0], seed, lang, jobs=jobs)
        (out / "filled.csv").write_text(fill(plan, 0.25), encoding="utf-8")
        with step("grade+report", table):
            cli(["grade", str(out / "filled.csv"), "--problems", str(out / "exam" / "problems"), "-o",
                 str(out / "graded.csv"), "--report", str(out / "report"), "--report-format", "pdf", "--lang", lang,
                 "--jobs", str(jobs)])
    return table


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--students", type=int, default=200)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--no-pdf", action="store_true")
    ap.add_argument("--lang", default="vi")
    ap.add_argument("--cycle", action="store_true", help="the commands instead: exam with PDFs, then grade --report (PDF)")
    args = ap.parse_args(argv)
    global _WORKERS
    _WORKERS = Workers()
    table = (cycle(args.students, args.jobs, args.lang) if args.cycle else
             run(args.students, args.jobs, not args.no_pdf, args.lang))
    print(f"{args.students} students x {len(EXAM)} problems, --jobs {args.jobs}, {'no PDF' if args.no_pdf else 'PDF'}")
    print(f"{'step':12} {'wall (s)':>9} {'CPU (s)':>9} {'children CPU (s)':>17}")
    for name, wall, cpu, kids in table:
        print(f"{name:12} {wall:9.1f} {cpu:9.1f} {kids:17.1f}")
    print(f"{'total':12} {sum(r[1] for r in table):9.1f} {sum(r[2] for r in table):9.1f} {sum(r[3] for r in table):17.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
