"""Pieces shared by several topics: a face's normal from its vertex order, reading a face."""

from __future__ import annotations

from .. import geometry as g
from ..derivation import Noted
from ..errors import DegenerateGeometry
from ..problem import split_names


def face_normal(d, prefix: str, name: str, face: str, names: list[str], verts: list[tuple],
                reverse: bool = False):
    """N = (v_j − v_1) × (v_k − v_1) for the first non-collinear triple (the slides' 12 × 13).

    Records the two edge vectors as ``{prefix}e1``, ``{prefix}e2`` and N as ``name``.
    ``reverse`` computes 13 × 12 instead: the "reversed vertex order" misconception.
    """
    if d.has(name):
        return d.value(name)
    if name in d.substitute:   # a given N needs no edge vectors
        return d.step(name, "face_normal", lambda: None, params={"face": face})
    tri = d.decide(f"{prefix}triple", lambda: g.first_noncollinear(verts))
    if tri is None:
        return d.step(name, "face_normal", lambda: _raise("collinear_face", face),
                      inputs={"v1": verts[0], "v2": verts[1], "v3": verts[2]}, params={"face": face})
    i, j, k = tri
    e1 = d.step(f"{prefix}e1", "edge_vector", lambda: g.sub(verts[j], verts[i]),
                inputs={names[j]: verts[j], names[i]: verts[i]}, params={"from": names[i], "to": names[j]})
    e2 = d.step(f"{prefix}e2", "edge_vector", lambda: g.sub(verts[k], verts[i]),
                inputs={names[k]: verts[k], names[i]: verts[i]}, params={"from": names[i], "to": names[k]})
    skipped = (j, k) != (1, 2)
    a, b = (e2, e1) if reverse else (e1, e2)
    la, lb = f"{names[i]}{names[j]}", f"{names[i]}{names[k]}"
    if reverse:
        la, lb = lb, la
    return d.step(name, "face_normal_cross",
                  lambda: Noted(g.cross(a, b), "skipped_collinear") if skipped else g.cross(a, b),
                  inputs={"a": a, "b": b}, params={"face": face, "a": la, "b": lb})


def name_path(part: str, lead: int, tail: int = 0) -> tuple[str, ...]:
    """A part's levels: ``lead`` words, one name of the problem kept whole (it may hold
    dots: a face "x=1.5", a pixel "0.25,3"), then ``tail`` words.

    >>> name_path("faces.x=1.5.N", 1, 1)
    ('faces', 'x=1.5', 'N')
    >>> name_path("left.x.P.1", 2)
    ('left', 'x', 'P.1')
    """
    words = part.split(".")
    if len(words) <= lead + tail:
        return tuple(words)
    middle = words[lead:len(words) - tail]
    return (*words[:lead], ".".join(middle), *words[len(words) - tail:])


def _raise(code, *params):
    raise DegenerateGeometry(code, *params)


def read_face(f) -> dict:
    """Either ``points`` + ``face`` (normal from the vertex order) or a given ``normal``."""
    if f.has("face") == f.has("normal"):
        f.fail("face", "give exactly one of face (with points) or normal")
    if f.has("normal"):
        return {"points": None, "face": None, "normal": f.vector("normal")}
    points = f.points("points")
    names = split_names(f.raw("face"), points, f.file, f.where("face"))
    if len(names) < 3:
        f.fail("face", f"a face needs at least 3 points, got {len(names)}")
    return {"points": points, "face": names, "normal": None}


def read_faces(f, points) -> dict[str, list[str]]:
    """``faces``: a list ("AED" or ["A", "E", "D"]) or a table name → point names."""
    spec = f.raw("faces")
    where = f.where("faces")
    if isinstance(spec, dict):
        items = [(str(k), v, f"{where}.{k}") for k, v in spec.items()]
    elif isinstance(spec, list):
        items = [(_face_name(v), v, f"{where}[{i}]") for i, v in enumerate(spec)]
    else:
        f.fail("faces", "expected a list of faces (\"AED\" or [\"A\", \"E\", \"D\"]) or a table name → points")
    faces: dict[str, list[str]] = {}
    for name, v, at in items:
        names = split_names(v, points, f.file, at)
        if len(names) < 3:
            f.fail(at.removeprefix(f.prefix + "."), f"a face needs at least 3 points, got {len(names)}")
        if name in faces:
            f.fail(at.removeprefix(f.prefix + "."), f"face {name!r} is listed twice")
        faces[name] = names
    if not faces:
        f.fail("faces", "no faces")
    return faces


def _face_name(v) -> str:
    if isinstance(v, str):
        return "".join(c for c in v if c not in " ,-")
    if isinstance(v, list):
        names = [str(n) for n in v]
        return "".join(names) if all(len(n) == 1 for n in names) else "-".join(names)
    return str(v)
