"""Shaders: the swappable part handed to the rasterizer (tinyrenderer's ``IShader``).

A shader has two methods:

* ``vertex(scene, N, keep) -> varyings`` (V × C): per-vertex values the rasterizer carries
  through clipping and interpolates (nothing for flat shading, which works per face);
* ``fragment(polys, pid, face, px, py) -> intensity`` for the visible pixels only.

The light model is the course's, through :mod:`solver.formulas` (``lambert_term``,
``reflect``, ``specular_term``) and :mod:`solver.geometry` (``dot``, ``face_normal``), with the
solver's decisions: a negative cos θ is clamped to 0 (``clamp``), d² only for point lights
(``attenuation``), L toward the light or along the rays (``light_vector``), a specular term
only when the light is in front (cos θ > 0) and R·V > 0. An undefined intensity (a zero
normal, a light at the surface) is NaN here and is reported as an undefined pixel.
"""

from __future__ import annotations

import numpy as np

from .. import formulas, geometry as g
from .pipeline import face_normals, scanline_interpolate
from .scene import RenderError, Scene

SHADINGS = ("flat", "gouraud", "phong")


def _vec(a: np.ndarray) -> tuple:
    return tuple(a[..., c] for c in range(3))


def unit(v: np.ndarray) -> np.ndarray:
    """v / |v| row by row; a zero row has no direction and gives NaN (undefined)."""
    length = np.sqrt(g.dot(_vec(v), _vec(v)))
    with np.errstate(divide="ignore", invalid="ignore"):
        out = v / length[..., None]
    out[length == 0] = np.nan
    return out


def lambert(scene: Scene, n: np.ndarray, at: np.ndarray | None) -> np.ndarray:
    """I = Ia ka + Σ_j I_j k_d cos θ_j (/ d_j²) at unit normals n (… × 3), surface points ``at``."""
    I = np.zeros(n.shape[:-1])
    if scene.ambient is not None:
        Ia, ka = scene.ambient
        I = I + Ia * ka
    for L, d, light in _light_vectors(scene, n.shape, at):
        cos = g.dot(_vec(n), _vec(L))
        if scene.convention("clamp"):
            cos = np.where(cos < 0, 0.0, cos)            # the solver's decision: behind → 0
        I = I + formulas.lambert_term(light.intensity, scene.kd, cos, d)
    return I


def _light_vectors(scene: Scene, shape, at):
    """(L unit toward the light, d for a point light under inverse-square attenuation, light)."""
    along = scene.convention("light_vector") == "along_rays"
    inverse_square = scene.convention("attenuation") != "none"
    for light in scene.lights:
        if light.position is None:
            direction = -np.asarray(light.direction, float) if along else np.asarray(light.direction, float)
            L = np.broadcast_to(unit(direction[None])[0], shape)
            yield L, None, light
        else:
            if at is None:
                raise RenderError("a point light needs surface positions")
            to_light = np.asarray(light.position, float) - at
            d = np.sqrt(g.dot(_vec(to_light), _vec(to_light)))
            with np.errstate(divide="ignore", invalid="ignore"):
                L = to_light / d[..., None]
            L[d == 0] = np.nan                               # a light at the surface: undefined
            yield L, (d if inverse_square else None), light


def specular(scene: Scene, n: np.ndarray, at: np.ndarray | None) -> np.ndarray:
    """Σ_j k_s I_j (R·V)^s (/ d²), R = 2 (n·L) n − L, where cos θ > 0 and R·V > 0."""
    sp = scene.specular
    if sp.viewer is not None:
        V = np.broadcast_to(unit(np.asarray(sp.viewer, float)[None])[0], n.shape)
    else:
        V = unit(np.asarray(sp.viewer_position, float) - at)
    total = np.zeros(n.shape[:-1])
    for L, d, light in _light_vectors(scene, n.shape, at):
        cos = g.dot(_vec(n), _vec(L))
        R = np.stack(formulas.reflect(_vec(n), _vec(L), cos), axis=-1)
        rv = g.dot(_vec(R), _vec(V))
        lit = (cos > 0) & (rv > 0)
        term = formulas.specular_term(sp.ks, light.intensity, np.where(lit, rv, 0.0), int(sp.shininess), d)
        total = total + np.where(lit, term, 0.0)
    return total


def vertex_normals(scene: Scene, N: np.ndarray, keep: np.ndarray) -> np.ndarray:
    """Given vertex normals, or the slides' rule: normalize(Σ unit normals of the faces sharing
    the vertex) (``vertex_normal = "mean"``: Σ/k as it is). Zero sums are undefined (NaN)."""
    mesh = scene.mesh
    if mesh.normals is not None:
        return unit(np.asarray(mesh.normals, float))
    faces, counts = mesh.faces, mesh.counts
    un = unit(N)
    ok = np.isfinite(un).all(axis=1)
    total = np.zeros_like(mesh.points)
    k = np.zeros(len(mesh.points))
    for c in range(faces.shape[1]):
        sel = ok & (counts > c)
        np.add.at(total, faces[sel, c], un[sel])
        np.add.at(k, faces[sel, c], 1)
    if scene.convention("vertex_normal") == "mean":
        with np.errstate(divide="ignore", invalid="ignore"):
            out = total / k[:, None]
        out[~total.any(axis=1)] = np.nan
        return out
    return unit(total)


class FlatShader:
    """One Lambert intensity per face, at its normal (and its centroid, for point lights)."""

    name = "flat"
    per_face = True

    def vertex(self, scene: Scene, N: np.ndarray, keep: np.ndarray) -> np.ndarray:
        mesh = scene.mesh
        self.face_I = np.full(mesh.face_count, np.nan)
        idx = np.nonzero(keep)[0]
        if len(idx):
            at = None                     # the surface point matters for point lights only
            if any(light.position is not None for light in scene.lights):
                at = scene.face_points[idx] if scene.face_points is not None else _centroids(mesh, idx)
            self.face_I[idx] = lambert(scene, unit(N[idx]), at)
        return np.zeros((len(mesh.points), 0))

    def fragment(self, polys, pid, face, px, py) -> np.ndarray:
        return self.face_I[face]


class GouraudShader:
    """Vertex intensities (given, or Lambert at the vertex normals), interpolated by scan line."""

    name = "gouraud"

    def vertex(self, scene: Scene, N: np.ndarray, keep: np.ndarray) -> np.ndarray:
        mesh = scene.mesh
        if mesh.intensities is not None:
            return np.asarray(mesh.intensities, float).reshape(-1, 1)
        return lambert(scene, vertex_normals(scene, N, keep), mesh.points).reshape(-1, 1)

    def fragment(self, polys, pid, face, px, py) -> np.ndarray:
        return scanline_interpolate(polys, pid, px, py)[:, 0]


class PhongShader:
    """Unit vertex normals (and positions) interpolated by scan line, renormalized, then
    Lambert (+ specular) per pixel."""

    name = "phong"

    def vertex(self, scene: Scene, N: np.ndarray, keep: np.ndarray) -> np.ndarray:
        self.scene = scene
        return np.hstack([vertex_normals(scene, N, keep), scene.mesh.points])

    def fragment(self, polys, pid, face, px, py) -> np.ndarray:
        v = scanline_interpolate(polys, pid, px, py)
        n, at = unit(v[:, :3]), v[:, 3:]
        I = lambert(self.scene, n, at)
        if self.scene.specular is not None:
            I = I + specular(self.scene, n, at)
        return I


def _centroids(mesh, idx) -> np.ndarray:
    faces, counts = mesh.faces[idx], mesh.counts[idx]
    valid = np.arange(faces.shape[1])[None, :] < counts[:, None]
    p = mesh.points[np.where(valid, faces, 0)] * valid[:, :, None]
    return p.sum(axis=1) / counts[:, None]


def make_shader(shading, scene: Scene):
    if not isinstance(shading, str):
        return shading
    try:
        return {"flat": FlatShader, "gouraud": GouraudShader, "phong": PhongShader}[shading]()
    except KeyError:
        raise RenderError(f"shading {shading!r}: expected one of {', '.join(SHADINGS)}") from None


__all__ = ["FlatShader", "GouraudShader", "PhongShader", "SHADINGS", "lambert", "make_shader",
           "specular", "unit", "vertex_normals", "face_normals"]
