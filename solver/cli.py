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
    from .report.jsonout import to_json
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
            if args.format == "json":
                outputs.append(to_json(solution, args.lang))
            else:
                sys.stdout.write(render_text(solution, args.lang) + "\n")
        except SolverError as err:
            print(user_message(err), file=sys.stderr)
            status = EXIT_USAGE
        except Exception as err:  # a bug must not stop the other files
            print(f"{f}: {user_message(err)}", file=sys.stderr)
            status = max(status, 1)
    if args.format == "json":
        doc = outputs[0] if len(outputs) == 1 and len(files) == 1 else outputs
        json.dump(doc, sys.stdout, ensure_ascii=False, indent=2)
        sys.stdout.write("\n")
    return status


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="cgsolve", description="Exact solver and worked solutions for the "
                                 "hidden-surface and shading exercises of the course.")
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("solve", help="solve problem files and print worked solutions")
    s.add_argument("paths", nargs="+", metavar="FILE_OR_DIR")
    s.add_argument("--lang", choices=("vi", "en"), default="vi")
    s.add_argument("--format", choices=("text", "json"), default="text")
    s.add_argument("--float", action="store_true", help="float path (fast; same decisions as exact)")
    s.set_defaults(func=cmd_solve)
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
