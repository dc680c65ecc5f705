"""Finding 2: the slides' incremental depth z(x+1, y) = z(x, y) − A/C against the direct formula
z = −(Ax + By + D)/C, along scan lines of 10 to 10⁶ pixels, in float32 and float64.

The plane has integer coefficients, so the exact depth's numerator −(Ax + By + D) is an exact
integer and the reference z = numerator / C is the exact depth correctly rounded to float64
(its own error is at most half an ulp, 1.1e-16 relative: far below what is measured here).
A/C = 1/3·10⁻⁶ is not a binary fraction, so every increment carries a rounding.

Three ways over a raster of LINES scan lines of L pixels:
carried      the slides' increments only: z(x+1) = z − A/C along a line and the next line's
             start z(0, y+1) = z(0, y) − B/C (one anchor for the whole raster)
re-anchored  each line starts from the direct formula, then increments along the line
direct       the direct formula at every pixel
Loops are compiled (numba, as the renderer's), so the time per pixel is the arithmetic's.
"""

from __future__ import annotations

import time

import numpy as np
from numba import njit

PLANE = (1, 2, 3_000_000, -15_000_000)      # A, B, C, D: z = 5 − (x + 2y)/3e6, from 5 down to about 4.67
LINES = 32
LENGTHS = (10, 100, 1_000, 10_000, 100_000, 1_000_000)
VARIANTS = ("carried", "re-anchored", "direct")


@njit(cache=True)
def _errors(k, xs, ys, mode):
    """Max |z − exact| and max |z − exact| / |exact| over a len(ys) × len(xs) raster; k holds A/C,
    B/C, A, B, C, D and xs, ys the pixel coordinates, all in the arithmetic measured (float32 or
    float64, so that numba computes in it); mode 0 carried, 1 re-anchored, 2 direct."""
    a_c, b_c, A, B, C, D = k[0], k[1], k[2], k[3], k[4], k[5]
    Ai, Bi, Ci, Di = int(k[2]), int(k[3]), int(k[4]), int(k[5])
    z_start = -D / C
    worst, worst_rel = 0.0, 0.0
    for y in range(ys.shape[0]):
        if mode == 1:
            z_start = -(B * ys[y] + D) / C
        z = z_start
        for x in range(xs.shape[0]):
            if mode == 2:
                z = -(A * xs[x] + B * ys[y] + D) / C
            exact = -(Ai * x + Bi * y + Di) / Ci           # exact integer numerator, one rounding
            err = abs(np.float64(z) - exact)
            if err > worst:
                worst = err
            if exact != 0 and err / abs(exact) > worst_rel:     # relative error where z ≠ 0
                worst_rel = err / abs(exact)
            z = z - a_c
        z_start = z_start - b_c
    return worst, worst_rel


@njit(cache=True)
def _walk(k, xs, ys, out, mode):
    """The same depths written into a scan-line buffer, without the reference (for timing)."""
    a_c, b_c, A, B, C, D = k[0], k[1], k[2], k[3], k[4], k[5]
    L = out.shape[0]
    z_start = -D / C
    for y in range(ys.shape[0]):
        if mode == 1:
            z_start = -(B * ys[y] + D) / C
        z = z_start
        for x in range(L):
            if mode == 2:
                z = -(A * xs[x] + B * ys[y] + D) / C
            out[x] = z
            z = z - a_c
        z_start = z_start - b_c
    return out[L - 1]


def constants(dtype):
    A, B, C, D = PLANE
    return np.array([dtype(A) / dtype(C), dtype(B) / dtype(C), A, B, C, D], dtype=dtype)


def run(log=print, timing_pixels: int = 16_000_000) -> dict:
    rows = []
    for name, dtype in (("float32", np.float32), ("float64", np.float64)):
        k = constants(dtype)
        for mode, variant in enumerate(VARIANTS):
            for L in LENGTHS:
                worst, worst_rel = _errors(k, np.arange(L, dtype=dtype), np.arange(LINES, dtype=dtype), mode)
                rows.append({"dtype": name, "variant": variant, "length": L, "max_abs": worst, "max_rel": worst_rel})
    timing = []
    L = 1_000_000
    H = max(1, timing_pixels // L)
    for name, dtype in (("float32", np.float32), ("float64", np.float64)):
        k, out = constants(dtype), np.empty(L, dtype=dtype)
        xs, ys = np.arange(L, dtype=dtype), np.arange(H, dtype=dtype)
        for mode, variant in enumerate(VARIANTS):
            _walk(k, xs, ys[:1], out, mode)           # compiled and warm
            best = min(_timed(lambda: _walk(k, xs, ys, out, mode)) for _ in range(3))
            timing.append({"dtype": name, "variant": variant, "ns_per_pixel": best / (L * H) * 1e9})
    log(f"  finding 2: {len(rows)} error runs, {len(timing)} timings")
    return {"errors": rows, "timing": timing, "lines": LINES, "plane": PLANE, "timing_pixels": L * H}


def _timed(fn) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0
