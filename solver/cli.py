"""The ``cgsolve`` command (also ``python -m solver``)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .errors import SolverError, user_message

EXIT_USAGE = 2


def _problem_files(paths: list[str]) -> list[Path]:
    files: list[Path] = []
    for p in map(Path, paths):
        files.extend(sorted(p.glob("*.toml")) if p.is_dir() else [p])
    return files


def cmd_solve(args) -> int:
    from .problem import load_problem
    from .report.jsonout import to_json, write_json
    from .report.text import render_text
    from .solve import solve

    files = _problem_files(args.paths)
    if not files:
        print("error: no problem files found", file=sys.stderr)
        return EXIT_USAGE
    status, outputs = 0, []
    for f in files:
        try:
            solution = solve(load_problem(f), exact=not args.float)
            figure = _figure(solution.problem, args.figures) if args.figures else None
            if args.format == "json":
                outputs.append({**to_json(solution, args.lang, for_writing=True), **({"figure": figure} if figure else {})})
            else:
                sys.stdout.write(render_text(solution, args.lang, figure=figure) + "\n")
        except SolverError as err:
            print(user_message(err), file=sys.stderr)
            status = EXIT_USAGE
        except Exception as err:  # a bug must not stop the other files
            print(f"{f}: {user_message(err)}", file=sys.stderr)
            status = max(status, 1)
    if args.format == "json":
        doc = outputs[0] if len(outputs) == 1 and len(files) == 1 else outputs
        write_json(doc, sys.stdout)
    return status


def cmd_check(args) -> int:
    from .grading import Grader

    problem = _load_problem_or_variant(args.problem)
    result = Grader(args.lang).grade_part(problem, args.part, args.answer)
    if args.format == "json":
        json.dump(result.__dict__, sys.stdout, ensure_ascii=False, indent=2)
        sys.stdout.write("\n")
    else:
        print(f"{result.verdict}: {result.score:g}/{result.max_score:g} — {result.feedback}")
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


def cmd_grade(args) -> int:
    from .grading.batch import grade_file

    try:
        summary = grade_file(args.answers, args.problems, args.output, args.lang)
    except OSError as err:
        print(f"error: {err.filename or ''}: {err.strerror or err}", file=sys.stderr)
        return EXIT_USAGE
    print(summary.text())
    return 0


def cmd_variants(args) -> int:
    from .grading.variants import variant_text
    from .problem import load_problem

    problem = load_problem(args.problem)
    out = Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    for seed in range(args.seed, args.seed + args.count):
        path = out / f"{problem.id}@{seed}.toml"
        path.write_text(variant_text(problem, seed), encoding="utf-8")
        print(path)
    return 0


def cmd_render(args) -> int:
    """Draw a problem's figure or a mesh to PNG (and its depth buffer as a grey PNG)."""
    from .raster import RenderError, render
    from .raster.image import write_depth_png, write_png
    from .raster.meshview import scene_for

    size = tuple(args.size) if args.size else None
    try:
        scene = scene_for(args.source, size)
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
    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"{problem.id}.png"
    write_png(path, render(scene), scene.mesh.colors)
    return str(path)


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="cgsolve", description="Exact solver and worked solutions for the "
                                 "hidden-surface and shading exercises of the course.")
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("solve", help="solve problem files and print worked solutions")
    s.add_argument("paths", nargs="+", metavar="FILE_OR_DIR")
    s.add_argument("--lang", choices=("vi", "en"), default="vi")
    s.add_argument("--format", choices=("text", "json"), default="text")
    s.add_argument("--float", action="store_true", help="float path (fast; same decisions as exact)")
    s.add_argument("--figures", metavar="DIR", help="also draw each problem's figure into DIR/<id>.png")
    s.set_defaults(func=cmd_solve)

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
    g.set_defaults(func=cmd_grade)

    v = sub.add_parser("variants", help="write N seeded variants of a problem")
    v.add_argument("problem", metavar="PROBLEM")
    v.add_argument("--count", type=int, required=True)
    v.add_argument("--seed", type=int, required=True)
    v.add_argument("-o", "--output", required=True, metavar="DIR")
    v.set_defaults(func=cmd_variants)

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


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except SolverError as err:
        print(user_message(err), file=sys.stderr)
        return EXIT_USAGE
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
