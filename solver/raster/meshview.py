"""Scenes for the command line: a problem file's figure, or a mesh framed by a default camera.

A mesh (OBJ file or built-in) is seen from above and in front, at a distance that fits its
bounding sphere, lit by a far light over the viewer's shoulder, with Phong-friendly vertex
normals (given, or the slides' normalized sum).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .scene import Camera, Light, Mesh, RenderError, Scene, builtin_mesh, load_obj


def mesh_scene(mesh: Mesh, size: tuple | None = None) -> Scene:
    W, H = size or (256, 256)
    if mesh.face_count and len(mesh.points):
        used = mesh.points[np.unique(mesh.faces[mesh.faces >= 0])]
        lo, hi = used.min(axis=0), used.max(axis=0)
    else:
        lo = hi = np.zeros(3)
    centre = (lo + hi) / 2
    radius = float(np.linalg.norm(hi - lo)) / 2 or 1.0
    direction = np.array([0.45, 0.55, 1.0])
    direction /= np.linalg.norm(direction)
    eye = centre + direction * radius * 3.2
    camera = Camera(tuple(eye), tuple(centre), (0.0, 1.0, 0.0), fov=40.0, near=radius * 0.5, far=radius * 8)
    light = Light(1.0, direction=tuple(direction + np.array([0.4, 0.5, 0.0])))
    return Scene(mesh, camera, size=(W, H), lights=(light,), kd=0.85, ambient=(1.0, 0.12), cull=True,
                 shading="gouraud")


def scene_for(source: str, size: tuple | None = None) -> Scene:
    """A problem file (.toml), an OBJ file, or a built-in mesh name."""
    path = Path(source)
    if path.suffix.lower() == ".toml":
        from ..problem import load_problem
        from .problems import scene_from_problem
        return scene_from_problem(load_problem(path), size)
    if path.suffix.lower() == ".obj":
        return mesh_scene(load_obj(path), size)
    if path.exists():
        raise RenderError(f"{source}: expected a .toml problem or an .obj mesh")
    return mesh_scene(builtin_mesh(source), size)
