"""The ``cgsolve`` command (also ``python -m solver``)."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from .errors import SolverError, user_message

EXIT_USAGE = 2
EXIT_INTERRUPTED = 130   # Ctrl-C or SIGTERM, as a shell reports a signal
MAX_VARIANTS = 1000      # variants per run: an exam, not a disk filler


def _problem_files(paths: list[str]) -> list[Path]:
    files: list[Path] = []
    for p in map(Path, paths):
        files.extend(sorted(p.glob("*.toml")) if p.is_dir() else [p])
    return files


def cmd_solve(args) -> int:
    from .problem import load_problem
    from .report.jsonout import to_json, write_json
    from .report.text import on_terminal, render_text
    from .solve import solve

    files = _problem_files(args.paths)
    if not files:
        print("error: no problem files found", file=sys.stderr)
        return EXIT_USAGE
    if args.format in DOCUMENT_FORMATS and not args.output:
        print(f"error: --format {args.format} needs -o FILE", file=sys.stderr)
        return EXIT_USAGE
    status, outputs, solutions = 0, [], []
    for f in files:
        try:
            solution = solve(load_problem(f), exact=not args.float)
            if args.format in DOCUMENT_FORMATS:
                solutions.append(solution)
                continue
            figure = _figure(solution.problem, args.figures) if args.figures else None
            if args.format == "json":
                outputs.append({**to_json(solution, args.lang, for_writing=True), **({"figure": figure} if figure else {})})
            else:
                sys.stdout.write(on_terminal(render_text(solution, args.lang, figure=figure)) + "\n")
        except SolverError as err:
            print(user_message(err), file=sys.stderr)
            status = EXIT_USAGE
        except BrokenPipeError:   # the reader has stopped (| head): no use solving the rest
            raise
        except OSError as err:    # the figures folder: missing, a file, read-only
            print(os_error_message(err), file=sys.stderr)
            status = EXIT_USAGE
        except Exception as err:  # a bug must not stop the other files
            print(f"{f}: {user_message(err)}", file=sys.stderr)
            status = max(status, 1)
    if args.format == "json":
        doc = outputs[0] if len(outputs) == 1 and len(files) == 1 else outputs
        write_json(doc, sys.stdout)
    elif args.format in DOCUMENT_FORMATS:
        status = max(status, _write_document(args.format, solutions, args.lang, args.output))
    return status


DOCUMENT_FORMATS = ("html", "latex", "pdf")


def _write_document(fmt: str, solutions, lang: str, output: str) -> int:
    """The solution book of ``solutions`` as one HTML, LaTeX or PDF file."""
    from .report import publish
    from .report.render_latex import TexFailed, TexMissing

    write = {"html": publish.write_html, "latex": publish.write_latex, "pdf": publish.write_pdf}[fmt]
    dropped: list = []
    try:
        path = write(solutions, lang, Path(output), **({"dropped": dropped} if fmt == "pdf" else {}))
    except TexMissing as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_USAGE
    except TexFailed as err:
        print(f"error: {output}: {err}", file=sys.stderr)
        return 1
    except OSError as err:
        print(f"error: {output}: {err.strerror or err}", file=sys.stderr)
        return EXIT_USAGE
    print(path)
    return _said_dropped(dropped)


def _said_dropped(dropped: list) -> int:
    """Each problem left out of a PDF, with TeX's error; exit status 1 when there is one."""
    for err in dropped:
        print(f"error: {err} (this problem is left out of the PDF; the rest is written)", file=sys.stderr)
    return 1 if dropped else 0


def cmd_book(args) -> int:
    """The solution book of a problem folder in vi and en (HTML, LaTeX and PDF) into a folder."""
    from .problem import load_problem
    from .report import publish
    from .report.render_latex import TexFailed, TexMissing
    from .solve import solve

    files = _problem_files(args.paths)
    if not files:
        print("error: no problem files found", file=sys.stderr)
        return EXIT_USAGE
    publish.check_book_folder(args.output)          # before any work (OutputRefused: one line)
    solutions = [solve(load_problem(f)) for f in files]
    dropped: list = []
    try:
        written = publish.write_book(solutions, Path(args.output), pdf=not args.no_pdf, dropped=dropped)
    except TexMissing as err:
        print(f"error: {err} (or use --no-pdf)", file=sys.stderr)
        return EXIT_USAGE
    except TexFailed as err:
        print(f"error: {err}", file=sys.stderr)
        return 1
    except OSError as err:
        print(f"error: {args.output}: {err.strerror or err}", file=sys.stderr)
        return EXIT_USAGE
    for path in written:
        print(path)
    return _said_dropped(dropped)


def cmd_check(args) -> int:
    from .grading import Grader

    problem = _load_problem_or_variant(args.problem)
    result = Grader(args.lang).grade_part(problem, args.part, args.answer)
    if args.format == "json":
        json.dump(result.__dict__, sys.stdout, ensure_ascii=False, indent=2)
        sys.stdout.write("\n")
    else:
        from .grading.words import verdict_word
        score = f"{result.score:g}/{result.max_score:g}"
        score = score.replace(".", ",") if args.lang == "vi" else score      # a person reads this line
        print(f"{verdict_word(result.verdict, args.lang)}: {score} — {result.feedback}")
        if result.expected:
            print(("đáp số: " if args.lang == "vi" else "expected: ") + result.expected)
    return 0


def _load_problem_or_variant(spec: str):
    """A problem file, or FILE@SEED for one of its seeded variants."""
    from .grading.variants import make_variant, split_variant_id
    from .problem import load_problem

    split = split_variant_id(spec)
    if split and not Path(spec).exists():
        return make_variant(load_problem(split[0]), split[1])
    return load_problem(spec)


def _jobs(text: str) -> int:
    n = int(text)
    if not 1 <= n <= 64:
        raise argparse.ArgumentTypeError(f"must be between 1 and 64, got {n}")
    return n


def _jobs_or_cores(args) -> int:
    from .grading.parallel import default_jobs
    return args.jobs if args.jobs is not None else default_jobs()


def cmd_grade(args) -> int:
    from .grading.batch import grade_file
    from .grading.overrides import read_overrides

    args.jobs = _jobs_or_cores(args)

    if (bad := _report_needs(args)) is not None:
        return bad
    rows = [] if args.report else None          # the graded rows, for the class report
    try:
        decisions = read_overrides(args.overrides, args.encoding) if args.overrides else None
        summary = grade_file(args.answers, args.problems, args.output, args.lang, encoding=args.encoding,
                             bom=not args.no_bom, delimiter=_DELIMITERS.get(args.delimiter),
                             neutralise_formulas=not args.keep_formulas,
                             on_row=rows.append if rows is not None else None, jobs=args.jobs,
                             overrides=decisions, overrides_file=args.overrides or "")
    except OSError as err:
        print(os_error_message(err), file=sys.stderr)
        return EXIT_USAGE
    for w in summary.warnings:
        print(w, file=sys.stderr)
    # the report before the summary: a reader that stops early (| head -1) must not cost it
    if rows is not None and (bad := _write_class_report(args, rows, summary)) is not None:
        return bad
    _print_to_a_reader(summary.text())
    if summary.errors:
        print(f"error: {summary.errors} row(s) could not be graded (verdict error; the feedback says why)",
              file=sys.stderr)
        return 1
    return 0


_DELIMITERS = {"comma": ",", "semicolon": ";", "tab": "\t"}


def _report_needs(args) -> int | None:
    """A --report that cannot be written (not a folder, pdf without TeX): one line, before any grading."""
    if not args.report and args.report_format != "html":
        print("error: --report-format needs --report DIR", file=sys.stderr)
        return EXIT_USAGE
    if args.report and Path(args.report).exists() and not Path(args.report).is_dir():
        print(f"error: {args.report}: not a folder (--report DIR)", file=sys.stderr)
        return EXIT_USAGE
    if args.report and (bad := _report_clash(args)) is not None:
        return bad
    if args.report and args.report_format == "pdf":
        from .report.render_latex import TexMissing, lualatex
        try:
            lualatex()
        except TexMissing as err:
            print(f"error: {err} (or use --report-format html)", file=sys.stderr)
            return EXIT_USAGE
    return None


def _print_to_a_reader(text: str) -> None:
    """``text`` on stdout; a reader that has stopped reading (``| head -1``) is no error: what
    is left unprinted is dropped (the files are written already), and so is the rest."""
    try:
        print(text, flush=True)
    except BrokenPipeError:
        _silence_stdout()


def _silence_stdout() -> None:
    """After a broken pipe: what is left in stdout's buffer goes nowhere, so that Python's
    flush at exit does not fail again ("Exception ignored … BrokenPipeError")."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, AttributeError, ValueError):   # no real stdout (embedded, captured)
        pass


def _report_clash(args) -> int | None:
    """A --report DIR whose files would replace the class file or the graded output, or that
    the report may not fill (a link, a file of someone else's under its names): one line."""
    from .classroom.report import check_folder, overwritten
    from .outfolder import OutputRefused
    clash = overwritten(args.report, (args.answers, args.output))
    if clash is not None:
        print(f"error: {clash}: the class report in {args.report} would write over it (--report DIR: choose another "
              f"folder, or rename the file)", file=sys.stderr)
        return EXIT_USAGE
    try:
        check_folder(args.report)          # checked again at the end, but only after grading
    except OutputRefused as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_USAGE
    return None


def _write_class_report(args, rows, summary) -> int | None:
    """The class report and the students' sheets into --report DIR (its files printed to
    stderr); an exit status on failure."""
    from .classroom.report import write_report
    from .report.render_latex import TexFailed

    from .progress import start
    try:
        with start(_students(rows), f"{args.report}: sheets", "sheet") as progress:
            written = write_report(rows, summary.problems, args.lang, Path(args.report),
                                   pdf=args.report_format == "pdf", grader=summary.grader, names=summary.names,
                                   progress=progress, jobs=args.jobs)
    except TexFailed as err:
        print(f"error: {args.report}: {err}", file=sys.stderr)
        return 1
    except SolverError as err:            # no room on the disk for the sheets, a folder changed meanwhile
        print(f"error: {err}", file=sys.stderr)
        return EXIT_USAGE
    except OSError as err:
        print(os_error_message(err, args.report), file=sys.stderr)
        return EXIT_USAGE
    for path in written:
        print(path, file=sys.stderr)
    return None


def _students(rows) -> int:
    return len({r.student for r in rows})


def _bad_count_or_seed(args) -> int | None:
    """The exit status for a --count or --seed out of range (with its message), else None."""
    if not 1 <= args.count <= MAX_VARIANTS:
        print(f"error: --count must be between 1 and {MAX_VARIANTS}, got {args.count}", file=sys.stderr)
        return EXIT_USAGE
    if args.seed < 0:
        print(f"error: --seed must be 0 or more (variants are named ID@SEED), got {args.seed}", file=sys.stderr)
        return EXIT_USAGE
    from .grading.variants import MAX_SEED
    if args.seed + args.count - 1 > MAX_SEED:     # the grader reads no longer seed back
        print(f"error: --seed plus --count must stay below 10^18 (variants are named ID@SEED), got {args.seed}",
              file=sys.stderr)
        return EXIT_USAGE
    return None


def cmd_variants(args) -> int:
    from .grading.variants import variant_text
    from .problem import child_path, load_problem

    if (bad := _bad_count_or_seed(args)) is not None:
        return bad
    problem = load_problem(args.problem)
    out = Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    for seed in range(args.seed, args.seed + args.count):
        path = child_path(out, f"{problem.id}@{seed}.toml")
        path.write_text(variant_text(problem, seed), encoding="utf-8")
        print(path)
    return 0


def cmd_moodle(args) -> int:
    from .export.moodle import write_bank

    if (bad := _bad_count_or_seed(args)) is not None:
        return bad
    files = _problem_files(args.paths)
    if not files:
        print("error: no problem files found", file=sys.stderr)
        return EXIT_USAGE
    try:
        written = write_bank(files, args.count, args.seed, args.output, args.lang, args.course,
                             warn=lambda msg: print(msg, file=sys.stderr), decimal=args.decimal)
    except SolverError as err:      # too many questions for one bank: refused before any work
        print(f"error: {err}", file=sys.stderr)
        return EXIT_USAGE
    print(f"{args.output}: {written} questions")
    return 0 if written else EXIT_USAGE


_UNITS = {"variants": "student", "papers": "paper", "papers PDF": "paper", "key": "variant"}


def cmd_exam(args) -> int:
    """A paper per student from seeded variants, the answer key and answers.csv, into -o DIR.
    Every check (seed, problem files, roster, TeX, each student's variants) comes before any file."""
    from .classroom import exam
    from .report.render_latex import TexFailed, TexMissing, lualatex

    if args.seed < 0:
        print(f"error: --seed must be 0 or more (variants are named ID@SEED), got {args.seed}", file=sys.stderr)
        return EXIT_USAGE
    files = _problem_files(args.paths)
    if not files:
        print("error: no problem files found", file=sys.stderr)
        return EXIT_USAGE
    originals, errors = exam.load_originals(files)
    for message in errors:
        print(f"error: {message}", file=sys.stderr)
    if errors:
        return EXIT_USAGE
    try:
        students, warnings = exam.read_roster(args.roster, args.encoding)
    except SolverError as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_USAGE
    except OSError as err:
        print(os_error_message(err, args.roster), file=sys.stderr)
        return EXIT_USAGE
    for w in warnings:
        print(w, file=sys.stderr)
    if exam.overwrites(args.output, args.roster, originals):
        print(f"error: {args.roster}: the exam in {args.output} would write over it (--roster: keep the roster "
              f"outside the exam's files, or choose another -o)", file=sys.stderr)
        return EXIT_USAGE
    from .progress import start
    jobs = _jobs_or_cores(args)
    try:
        exam.check_folder(args.output)
        if not args.no_pdf:
            lualatex()
        def stage(what: str, total: int):        # "exam/: papers: 250/1000" on stderr
            return start(total, f"{args.output}: {what}", _UNITS.get(what, ""))
        plan = exam.plan_exam(originals, students, args.seed, args.lang, jobs=jobs, progress=stage)
        counts = exam.write_exam(plan, args.output, pdf=not args.no_pdf, progress=stage, jobs=jobs)
    except TexMissing as err:
        print(f"error: {err} (or use --no-pdf)", file=sys.stderr)
        return EXIT_USAGE
    except TexFailed as err:
        print(f"error: {err}", file=sys.stderr)
        return 1
    except SolverError as err:
        for line in str(err).splitlines():       # several problems without variants: one line each
            print(f"error: {line}", file=sys.stderr)
        return EXIT_USAGE
    print(f"{args.output}: {len(students)} papers ({'HTML and PDF' if not args.no_pdf else 'HTML'}) in papers/, "
          f"key.html{'' if args.no_pdf else ' and key.pdf'}, answers.csv ({counts['rows']} rows), "
          f"{counts['problems']} problem files and {counts['variants']} variants in problems/")
    for pid, n in plan.distinct_variants().items():    # fewer than students: some students share that problem
        print(f"  {pid}: {n} distinct variant{'s' if n != 1 else ''} for {len(students)} students")
    return 0


def cmd_render(args) -> int:
    """Draw a problem's figure or a mesh to PNG (and its depth buffer as a grey PNG)."""
    from .raster import RenderError, render
    from .raster.image import write_depth_png, write_png
    from .raster.meshview import scene_for
    from .raster.scene import check_render_memory

    size = tuple(args.size) if args.size else None
    try:
        if size:
            check_render_memory(size, 0)          # the frame alone, before the mesh is read
        scene = scene_for(args.source, size)
        check_render_memory(size or scene.size, int((scene.mesh.counts - 2).sum()))
        hidden = args.hidden or scene.hidden
        if args.depth_out and hidden != "zbuffer":
            raise RenderError(f"--depth-out needs the depth buffer, not {hidden!r} (use --hidden zbuffer)")
        frame = render(scene, size=size or scene.size, shading=args.shading, hidden=hidden, cull_faces=args.cull)
        write_png(args.output, frame, scene.mesh.colors)
        if args.depth_out:
            write_depth_png(args.depth_out, frame)
    except RenderError as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_USAGE
    st = frame.stats
    print(f"{args.output}: {frame.image.shape[1]} x {frame.image.shape[0]}, {st['faces']} faces "
          f"({st['culled']} culled), {st['visible_pixels']} pixels drawn"
          + (f", {int(frame.undefined.sum())} undefined" if frame.undefined.any() else ""))
    return 0


def _figure(problem, folder: str) -> str | None:
    """Draw the problem's figure into ``folder`` as <id>.png; None for a problem with no picture."""
    from .raster import RenderError, render
    from .raster.image import write_png
    from .raster.problems import scene_from_problem

    try:
        scene = scene_from_problem(problem)
    except RenderError:
        return None
    from .problem import child_path

    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    path = child_path(out, f"{problem.id}.png")
    write_png(path, render(scene), scene.mesh.colors)
    return str(path)


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="cgsolve", description="Exact solver and worked solutions for the "
                                 "hidden-surface and shading exercises of the course.")
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("solve", help="solve problem files and print worked solutions")
    s.add_argument("paths", nargs="+", metavar="FILE_OR_DIR")
    s.add_argument("--lang", choices=("vi", "en"), default="vi")
    s.add_argument("--format", choices=("text", "json") + DOCUMENT_FORMATS, default="text",
                   help="text or json on stdout; html, latex or pdf: one solution book into -o FILE")
    s.add_argument("-o", "--output", metavar="FILE", help="the book's file (html, latex, pdf)")
    s.add_argument("--float", action="store_true", help="float path (fast; same decisions as exact)")
    s.add_argument("--figures", metavar="DIR", help="also draw each problem's figure into DIR/<id>.png")
    s.set_defaults(func=cmd_solve)

    b = sub.add_parser("book", help="write the solution book (vi and en; HTML, LaTeX, PDF) into a folder")
    b.add_argument("paths", nargs="+", metavar="FILE_OR_DIR")
    b.add_argument("-o", "--output", required=True, metavar="DIR")
    b.add_argument("--no-pdf", action="store_true", help="HTML and LaTeX only (no TeX needed)")
    b.set_defaults(func=cmd_book)

    c = sub.add_parser("check", help="grade one answer to one part of a problem")
    c.add_argument("problem", metavar="PROBLEM", help="a problem file (or FILE@SEED for a variant)")
    c.add_argument("part")
    c.add_argument("answer")
    c.add_argument("--lang", choices=("vi", "en"), default="vi")
    c.add_argument("--format", choices=("text", "json"), default="text")
    c.set_defaults(func=cmd_check)

    g = sub.add_parser("grade", help="grade a class CSV (student,problem,part,answer)")
    g.add_argument("answers", metavar="ANSWERS.csv")
    g.add_argument("--problems", required=True, metavar="DIR")
    g.add_argument("-o", "--output", required=True, metavar="GRADED.csv")
    g.add_argument("--lang", choices=("vi", "en"), default="vi")
    g.add_argument("--encoding", metavar="NAME",
                   help="the class file's encoding (default: from its BOM, else UTF-8, else cp1258 with a warning)")
    g.add_argument("--delimiter", choices=tuple(_DELIMITERS),
                   help="the output's separator (default: the input's)")
    g.add_argument("--no-bom", action="store_true", help="write UTF-8 without a BOM (default: with one, for Excel)")
    g.add_argument("--keep-formulas", action="store_true",
                   help="do not neutralise cells starting with = + - @ (default: prefixed with ')")
    g.add_argument("--report", metavar="DIR", help="also write the class report into DIR: index.html, "
                   "stats.csv, gradebook.csv")
    g.add_argument("--report-format", choices=("html", "pdf"), default="html",
                   help="pdf: index.pdf too (needs lualatex); the HTML is always written")
    g.add_argument("--jobs", type=_jobs, default=None, metavar="N",
                   help="grade the students in N processes (default: the cores); the output is the same")
    g.add_argument("--overrides", metavar="FILE", help="a teacher's decisions (student,problem,part,score[,comment]) "
                   "applied on every run; a row naming no graded cell is refused before grading")
    g.set_defaults(func=cmd_grade)

    v = sub.add_parser("variants", help="write N seeded variants of a problem")
    v.add_argument("problem", metavar="PROBLEM")
    v.add_argument("--count", type=int, required=True)
    v.add_argument("--seed", type=int, required=True)
    v.add_argument("-o", "--output", required=True, metavar="DIR")
    v.set_defaults(func=cmd_variants)

    m = sub.add_parser("moodle", help="write a Moodle XML question bank of seeded variants")
    m.add_argument("paths", nargs="+", metavar="PROBLEM")
    m.add_argument("--count", type=int, required=True)
    m.add_argument("--seed", type=int, required=True)
    m.add_argument("-o", "--output", required=True, metavar="FILE")
    m.add_argument("--lang", choices=("vi", "en"), default="vi")
    m.add_argument("--course", default="cgsolve", help="the category under which each exercise gets its own")
    m.add_argument("--decimal", choices=("point", "comma"), default=None,
                   help="the decimal separator the Moodle site reads, said in each question "
                        "(default: comma for --lang vi, point for en); it must match the site's language pack")
    m.set_defaults(func=cmd_moodle)

    e = sub.add_parser("exam", help="a paper per student from seeded variants, the answer key and answers.csv")
    e.add_argument("paths", nargs="+", metavar="PROBLEM")
    e.add_argument("--roster", required=True, metavar="ROSTER.csv", help="columns student and optional name")
    e.add_argument("--seed", type=int, required=True, help="the exam's seed: each student's variant follows from it")
    e.add_argument("-o", "--output", required=True, metavar="DIR")
    e.add_argument("--lang", choices=("vi", "en"), default="vi")
    e.add_argument("--no-pdf", action="store_true", help="HTML papers and key only (no TeX needed)")
    e.add_argument("--jobs", type=_jobs, default=None, metavar="N",
                   help="search the students' variants in N processes (default: the cores); the same files")
    e.add_argument("--encoding", metavar="NAME",
                   help="the roster's encoding (default: from its BOM, else UTF-8, else cp1258 with a warning)")
    e.set_defaults(func=cmd_exam)

    r = sub.add_parser("render", help="draw a problem's figure or a mesh (OBJ, sphere, cube, torus) to PNG")
    r.add_argument("source", metavar="PROBLEM_OR_MESH",
                   help="a problem file, a Wavefront .obj file, or sphere[:SxR], cube, torus[:SxR]")
    r.add_argument("-o", "--output", required=True, metavar="OUT.png")
    r.add_argument("--size", nargs=2, type=int, metavar=("W", "H"))
    r.add_argument("--shading", choices=("flat", "gouraud", "phong"))
    r.add_argument("--hidden", choices=("zbuffer", "painter", "none"))
    r.add_argument("--cull", action=argparse.BooleanOptionalAction, default=None,
                   help="back-face culling by the solver's rule (default: the scene's)")
    r.add_argument("--depth-out", metavar="DEPTH.png", help="also write the depth buffer as a grey image")
    r.set_defaults(func=cmd_render)
    return ap


_CHECK_OPTIONS = {"--lang", "--format"}     # check's options that take a value


def _check_positionals_first(argv: list[str]) -> list[str]:
    """``check FILE PART -0,5``: an answer may start with '-' (-0,5, -sqrt(2)/2); only check's
    own options are options, everything else is a positional (passed after ``--``)."""
    options, positionals, k = [], [], 1
    while k < len(argv):
        a = argv[k]
        if a == "--":
            positionals += argv[k + 1:]
            break
        if a in _CHECK_OPTIONS and k + 1 < len(argv):
            options += argv[k:k + 2]
            k += 2
            continue
        if a in ("-h", "--help") or a.split("=", 1)[0] in _CHECK_OPTIONS and "=" in a:
            options.append(a)
        else:
            positionals.append(a)
        k += 1
    return [argv[0], *options, "--", *positionals]


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] == "check":
        argv = _check_positionals_first(argv)
    args = build_parser().parse_args(argv)
    _text_safe_streams()
    _terminate_as_interrupt()
    try:
        return args.func(args)
    except SolverError as err:
        print(user_message(err), file=sys.stderr)
        return EXIT_USAGE
    except BrokenPipeError:       # the reader stopped (| head -1): what it read is what it wanted
        _silence_stdout()
        return 0
    except OSError as err:        # a missing folder, an output that is a folder, read-only, a name too long
        print(os_error_message(err), file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except (MemoryError, RecursionError) as err:
        print(f"error: input too large to process ({type(err).__name__})", file=sys.stderr)
        return EXIT_USAGE
    except Exception as err:      # noqa: BLE001 - a bug still gets one line, not a traceback
        print(user_message(err), file=sys.stderr)
        return 1


def os_error_message(err: OSError, path=None) -> str:
    """One line naming the path the user gave (never a temporary file)."""
    where = path if path is not None else (err.filename or "")
    return f"error: {where}: {err.strerror or err}" if where else f"error: {err.strerror or err}"


def _interrupt(signum, frame):
    raise KeyboardInterrupt


def _terminate_as_interrupt() -> None:
    """SIGTERM unwinds like Ctrl-C, so a half-written output's temporary file is removed."""
    import signal
    try:
        signal.signal(signal.SIGTERM, _interrupt)
    except ValueError:     # not the main thread (an embedding program): leave its handlers alone
        pass


def _text_safe_streams() -> None:
    """Text to a strict terminal never crashes: an unencodable character becomes an escape."""
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.reconfigure(errors="backslashreplace")
        except (AttributeError, ValueError):
            pass


if __name__ == "__main__":
    sys.exit(main())
