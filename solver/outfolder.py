"""An output folder holds one run of one command, complete: ``exam -o DIR``, ``grade --report
DIR`` and ``book -o DIR`` build their files in a fresh sibling ``DIR.partial-<pid>/`` and put
them into ``DIR`` only at the end.

What is whose. Each command has its own names at the top of its folder (the exam's
``answers.csv``, ``key.*``, ``papers/``, ``problems/`` …) and leaves a record,
``DIR/.cgsolve-<command>``, of every file it wrote. A later run of the same command replaces
those files; everything else in ``DIR`` (a roster, ``graded.csv``, the benchmark's pages beside
the book, another command's output: their names differ) is never touched. A file under one of
the command's names that the record does not list — written by someone else, by an older
cgsolve, or a link — is refused before any work, naming it: nothing a person put there is
deleted silently.

The swap, when the run is done (SIGINT and SIGTERM held meanwhile, so it is not cut halfway):
the command's earlier files move to a sibling ``DIR.old-<pid>/``, the new ones from the
partial folder into ``DIR`` (the record first), and the old folder is removed. Siblings are on
the filesystem of ``DIR`` (renames, never copies; when ``DIR`` is a filesystem of its own, a
mounted stick, they are hidden folders inside it, ``DIR/.cgsolve-partial-<pid>``), ``DIR``
itself is never renamed (a mount point, the current folder, its permissions stay as they are),
and a rename moves a link, never what it points to. Interrupted by SIGINT or SIGTERM, a run removes its partial folder; killed
(SIGKILL, power), it leaves ``DIR.partial-<pid>`` or ``DIR.old-<pid>``, which the next run for
``DIR`` removes once that process is gone, with the TeX folders ``cgsolve-tex-<pid>-*`` that
dead processes left in the temporary folder.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import tempfile
from contextlib import contextmanager
from pathlib import Path

from .errors import SolverError

OURS = ".cgsolve-partial"           # in DIR.partial-<pid> and DIR.old-<pid>: made by this process
MAX_RECORD_BYTES = 64 * 2**20       # 10⁶ rows' sheets are a few 100,000 names
TEX_PREFIX = "cgsolve-tex-"         # TeX's private folders: cgsolve-tex-<pid>-<random>


class OutputRefused(SolverError):
    """An output folder that the command will not write into (one line saying why)."""


# --- what is whose -------------------------------------------------------------------------

def check(target, command: str, names) -> None:
    """Raises OutputRefused when ``target`` is not a folder this run may fill: a link or a
    file, or holding, under one of the command's ``names``, anything its record does not list."""
    target = Path(target)
    if target.is_symlink():
        raise OutputRefused(f"{target}: is a symbolic link; give the folder itself")
    if not target.exists():
        return
    if not target.is_dir():
        raise OutputRefused(f"{target}: not a folder")
    present = [n for n in sorted(names) if os.path.lexists(target / n)]
    if not present:
        return
    listed = _listed(target, command)
    for name in present:
        for path in _walk(target / name):
            rel = path.relative_to(target).as_posix()
            if path.is_symlink():
                raise OutputRefused(f"{path}: is a symbolic link; cgsolve {command} writes only inside {target}: "
                                    "remove the link, or choose another folder")
            if not path.is_dir() and rel not in listed:
                raise OutputRefused(_foreign(path, target, command, listed is _NO_RECORD))


_NO_RECORD: frozenset = frozenset()


def _foreign(path: Path, target: Path, command: str, no_record: bool) -> str:
    why = (f"no record {record_name(command)} of a cgsolve {command} run in {target}" if no_record
           else f"not in the record {record_name(command)} of the last cgsolve {command} run")
    return (f"{path}: not written by cgsolve {command} ({why}); it would be replaced: move it away, "
            f"or choose another folder")


def _listed(target: Path, command: str) -> frozenset:
    """The files the last run of ``command`` wrote into ``target``, by its record."""
    record = target / record_name(command)
    if record.is_symlink() or not record.is_file() or record.stat().st_size > MAX_RECORD_BYTES:
        return _NO_RECORD
    try:
        data = json.loads(record.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, ValueError):
        return _NO_RECORD
    if not isinstance(data, dict) or data.get("command") != command or not isinstance(data.get("files"), list):
        return _NO_RECORD
    return frozenset(f for f in data["files"] if isinstance(f, str)) | {record_name(command)}


def record_name(command: str) -> str:
    """The record of ``command``'s last run in its folder: one per command, so that an exam and
    its report may share a folder (their names differ)."""
    return f".cgsolve-{command}"


def _walk(path: Path):
    """``path`` and, when it is a real folder, everything under it (links are not followed)."""
    yield path
    if path.is_dir() and not path.is_symlink():
        for child in sorted(path.iterdir()):
            yield from _walk(child)


def _record(folder: Path, command: str) -> bytes:
    files = sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*")
                   if p.is_file() and p.name != OURS)
    return (json.dumps({"command": command, "files": files}, ensure_ascii=False, indent=0) + "\n").encode("utf-8")


# --- building and swapping ---------------------------------------------------------------------

@contextmanager
def building(target, command: str, names):
    """Yields a fresh folder beside ``target`` to write the run into; at the end its files
    replace the command's earlier ones in ``target``. On any exception (Ctrl-C and SIGTERM
    included) the fresh folder is removed and ``target`` is as it was."""
    target = Path(os.path.abspath(target))
    check(target, command, names)
    sweep(target)
    partial = _sibling(target, "partial")
    try:
        yield partial
        _write(partial / record_name(command), _record(partial, command))
        with _signals_held():
            check(target, command, names)      # what changed in DIR while the run worked
            _swap(partial, target, names, record_name(command))
    finally:
        with _signals_held():                  # a second Ctrl-C must not leave half of it
            shutil.rmtree(partial, ignore_errors=True)


def final_path(path, partial: Path, target) -> Path:
    """Where a file written into ``partial`` is once the run is swapped into ``target``."""
    return Path(target) / Path(path).relative_to(partial)


def _place(target: Path, kind: str, pid: int) -> Path:
    """Where the ``kind`` ("partial", "old") folder of process ``pid`` goes: beside ``target``,
    on its filesystem; inside it, hidden, when ``target`` is a filesystem of its own (a USB stick
    mounted there: a sibling would be on another one, and the swap's renames would fail)."""
    if _own_filesystem(target):
        return target / f".cgsolve-{kind}-{pid}"
    return target.with_name(f"{target.name}.{kind}-{pid}")


def _own_filesystem(target: Path) -> bool:
    try:
        return target.is_dir() and target.stat().st_dev != target.parent.stat().st_dev
    except OSError:
        return False


def _sibling(target: Path, kind: str) -> Path:
    folder = _place(target, kind, os.getpid())
    if (folder / OURS).is_file() and not folder.is_symlink():
        shutil.rmtree(folder, ignore_errors=True)     # a dead process's leftover, its pid now ours
    try:
        folder.mkdir(parents=True)
        (folder / OURS).write_text(f"{os.getpid()}\n", encoding="utf-8")
    except OSError as err:                        # a read-only parent: said of the folder asked for
        raise OSError(err.errno, f"{err.strerror} (writing beside it, in {target.parent})", str(target)) from err
    return folder


def _swap(partial: Path, target: Path, names, record: str) -> None:
    if not target.exists():
        (partial / OURS).unlink()
        os.rename(partial, target)
        return
    old = _sibling(target, "old")
    try:
        earlier = [n for n in sorted(names) if os.path.lexists(target / n)]
        for name in [*earlier, record] if os.path.lexists(target / record) else earlier:   # the record last
            os.rename(target / name, old / name)
        new = sorted(p.name for p in partial.iterdir() if p.name not in (OURS, record))
        for name in [record, *new]:                                                       # the record first
            os.rename(partial / name, target / name)
    finally:
        shutil.rmtree(old, ignore_errors=True)


@contextmanager
def _signals_held():
    """SIGINT and SIGTERM wait until the swap is done (POSIX; elsewhere the swap is short)."""
    held = {signal.SIGINT, signal.SIGTERM}
    try:
        previous = signal.pthread_sigmask(signal.SIG_BLOCK, held)
    except (AttributeError, ValueError, OSError):
        yield
        return
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


def _write(path: Path, data: bytes) -> None:
    with open(path, "xb") as f:
        f.write(data)


# --- what dead runs left ---------------------------------------------------------------------

def sweep(target) -> None:
    """Removes what killed runs left: ``target.partial-<pid>`` and ``target.old-<pid>`` (or
    ``target/.cgsolve-partial-<pid>`` … on a filesystem of its own) made by cgsolve (they hold
    its mark) of processes that are gone, and their TeX folders."""
    target = Path(target)
    for where, pattern in ((target.parent, re.escape(target.name) + r"\.(?:partial|old)-(\d+)"),
                           (target, r"\.cgsolve-(?:partial|old)-(\d+)")):
        try:
            entries = list(where.iterdir()) if where.is_dir() and not where.is_symlink() else []
        except OSError:
            entries = []
        for path in entries:
            m = re.fullmatch(pattern, path.name)
            if m and not _alive(int(m.group(1))) and not path.is_symlink() and (path / OURS).is_file():
                shutil.rmtree(path, ignore_errors=True)
    sweep_tex_folders()


def sweep_tex_folders() -> None:
    """Removes ``cgsolve-tex-<pid>-*`` of processes that are gone from the temporary folder:
    a TeX run's folder holds names and answers."""
    pattern = re.compile(re.escape(TEX_PREFIX) + r"(\d+)-.+")
    try:
        entries = os.scandir(tempfile.gettempdir())
    except OSError:
        return
    with entries:
        for e in entries:
            m = pattern.fullmatch(e.name)
            if m and e.is_dir(follow_symlinks=False) and not _alive(int(m.group(1))):
                shutil.rmtree(e.path, ignore_errors=True)


def tex_folder_prefix() -> str:
    """The prefix of this process's TeX folders (its pid in it, for :func:`sweep_tex_folders`)."""
    return f"{TEX_PREFIX}{os.getpid()}-"


def _alive(pid: int) -> bool:
    """Whether process ``pid`` exists (when it cannot be told, it does: nothing is removed)."""
    if os.name == "nt":
        return True                  # os.kill would end it: leftovers stay for a person to remove
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError, OSError):
        return True
    return True


# --- bounded by what a user asks -------------------------------------------------------------

def check_free_space(target, needed: int, what: str) -> None:
    """Raises OutputRefused when the filesystem of ``target`` has less than ``needed`` bytes
    free (with a tenth more and 50 MB to spare: the estimate is from a first file)."""
    target = Path(os.path.abspath(target))
    where = next((p for p in (target, *target.parents) if p.exists()), target.anchor)
    free = shutil.disk_usage(where).free
    want = int(needed * 1.1) + 50 * 2**20
    if free < want:
        raise OutputRefused(f"{target}: {what} needs about {_size(want)} and {where} has {_size(free)} free; "
                            "free some space or choose another folder")


def _size(n: int) -> str:
    for unit, scale in (("GB", 10**9), ("MB", 10**6), ("kB", 10**3)):
        if n >= scale:
            return f"{n / scale:.1f} {unit}"
    return f"{n} bytes"
