"""The course's formulas, each written once, for exact numbers, floats and numpy arrays.

Every function uses only + - * / (and ``geometry``), so the solver's steps call it with
sympy numbers or bounded floats, and the renderer calls it with numpy arrays of pixels:
nobody keeps a second copy of a course formula. Decisions (clamping, visibility, which
edges a scan line crosses) stay with the callers, who must make them exactly.

>>> plane_depth((0, 0, 4, -20), 1, 1)
5.0
>>> lerp(0.25, 8, 4)
5.0
"""

from __future__ import annotations


def plane_depth(plane, x, y):
    """Depth buffer: z = −(A x + B y + D) / C on the plane Ax + By + Cz + D = 0 (C ≠ 0)."""
    a, b, c, d = plane
    return -(a * x + b * y + d) / c


def depth_steps(plane):
    """The slides' increments: z(x + 1, y) − z(x, y) = −A/C and z(x, y + 1) − z(x, y) = −B/C."""
    a, b, c, _ = plane
    return -a / c, -b / c


def lerp(w, a, b):
    """w·a + (1 − w)·b: interpolation with the weight w of a (numbers, arrays or vectors)."""
    if isinstance(a, tuple):
        return tuple(lerp_number(w, x, y) for x, y in zip(a, b))
    return lerp_number(w, a, b)


def lerp_number(w, a, b):
    """w·a + (1 − w)·b for numbers or arrays (the renderer's compiled loops call this one)."""
    return w * a + (1 - w) * b


def edge_weight(t, t_u, t_w):
    """Weight of endpoint U at t on edge U–W: the slides' (y4 − y2)/(y1 − y2) for I4."""
    return (t - t_w) / (t_u - t_w)


def span_weight(x, x_left, x_right):
    """Weight of the span's left end at x: the slides' (x5 − x6)/(x5 − x4) for I6."""
    return (x_right - x) / (x_right - x_left)


def edge_x(a, b, y):
    """x where edge a–b (not horizontal) meets the scan line y."""
    return a[0] + (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1])


def lambert_term(intensity, kd, cos, d=None):
    """I_j k_d cos θ (/ d² for a point light under inverse-square attenuation)."""
    value = intensity * kd * cos
    return value if d is None else value / (d * d)


def reflect(n, L, cos):
    """R = 2 (n · L) n − L for a unit normal n, with cos = n · L given."""
    if isinstance(n, tuple):
        return tuple(2 * cos * x - y for x, y in zip(n, L))
    return 2 * cos * n - L


def specular_term(ks, intensity, r_dot_v, shininess: int, d=None):
    """k_s I_j (R · V)^s (/ d²), for R · V > 0 and a light in front of the surface."""
    value = ks * intensity * r_dot_v ** shininess
    return value if d is None else value / (d * d)
