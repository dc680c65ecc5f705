"""The rasterizer's hot loops, compiled with numba: cover (edge setup and the exact row spans)
and the hidden-surface resolve (depth test or painter's order), fused for the renderer
(:func:`cover_resolve`) and one stage at a time (:func:`cover_spans`, :func:`expand_spans`,
:func:`fragment_depths`, :func:`depth_resolve`), all from the same inlined pieces: the setup
(:func:`_setup`), the span of a row (:func:`_span`), the depth plane (:func:`_plane_at`) and the
depth test (:func:`_wins`). Then the visible pixels for the shader (:func:`visible`) and the
frame's buffers (:func:`write_per_polygon`, :func:`write_values`); before covering, the
per-face and per-vertex stages: normals and the back-face test (:func:`normals_cull`), the
projection (:func:`affine`), clip's outcodes and divide (:func:`clip_classify`) and the
clipping itself (:func:`clip_polygons`), with the arithmetic of :mod:`solver.geometry` and of
the numpy stages they replaced, in the same order (bit-identical results).

Why numba and not numpy (measured, bench/render_speed.py, against Mesa's llvmpipe in the same
run): the numpy version walked the rows of all triangles as arrays, built a dozen temporaries
per step, materialized every fragment and resolved depth with ``np.minimum.at``: 3.4–6.8x
llvmpipe's frame time. These loops visit each triangle's rows and each fragment once, with no
list of fragments at all: about 1.5–2.5x. Clipping was a Python loop per crossing polygon
(0.13 ms each: 4.7x llvmpipe with 5 % of the triangles crossing a side); it is a kernel too.
One thread: bands of rows across two threads measured no faster here, and cost seconds more
to compile. There is one code path: the stages in :mod:`solver.raster.pipeline` call these
kernels, and nothing else covers a pixel.

Compiled lazily and only when the work pays for it (:class:`Kernel`): a small call runs the
same function interpreted, so a figure of a few faces never waits for the compiler (a cold
compile of the kernels a frame needs takes about 2 s); the machine code is cached on disk
(``__pycache__`` next to this file, else the user's cache directory, see :func:`_njit`).

Every kernel does exactly the arithmetic the stage's documentation states, in the same order and
in the same precision (float64 for the edge quotients, as the numpy version did: the coverage is
bit-identical, tests/test_raster_llvmpipe.py checks it pixel for pixel against llvmpipe).
"""

from __future__ import annotations

import contextlib
import contextvars
import functools
from types import FunctionType

import numpy as np

from .. import formulas, geometry as g

# The solver's own vector formulas: one source for the slides' cross product and the dot
# product, in the solver's steps and in these kernels alike (compiled with them).
_cross = g.cross
_dot = g.products_sum         # g.dot is this, plus an exact rewrite numba cannot compile

# … and the slides' scan-line formulas (Gouraud's I4, I5, I6; Phong's N_P, N_Q, N_M)
_edge_weight = formulas.edge_weight
_edge_x = formulas.edge_x
_span_weight = formulas.span_weight
_lerp = formulas.lerp_number

SUB = 256             # subpixel steps per pixel (pipeline.SUB)
_FREE = 1e18          # a bound that bounds nothing

# --- one source, run compiled or interpreted ----------------------------------------------------
#
# Why two ways to run the same source: compiling these kernels takes seconds (about 2 s of JIT
# on a cold cache), while a figure of five faces at 256 x 256 pixels is about a hundred
# thousand loop steps, which the interpreter runs in about a tenth of a second. So a kernel
# runs tiered, as a JIT does: interpreted (numba is not even imported) while its calls are
# small and few, compiled once one call is large or the interpreted ones add up (a long run:
# many figures, a benchmark); once compiled in this process it is always used. The source,
# the arithmetic and the results are the same either way (tests/test_raster.py renders scenes
# both ways and compares every buffer bit for bit). Costs are in loop steps of about 1 µs
# interpreted (each kernel's ``cost`` is scaled to that, measured on this machine).

INTERPRET_BUDGET = 150_000    # steps one interpreted call may take (about 0.1 s)
HOT = 300_000                 # interpreted steps of one kernel after which it is compiled
_MODE = contextvars.ContextVar("solver_raster_kernel_mode", default="auto")
_NJIT = dict(nogil=True, error_model="numpy")
_HELPERS: dict = {}           # name → (numba options, whether its globals are this module's)
_KERNELS: dict = {}
_NAMESPACE: dict | None = None


@contextlib.contextmanager
def mode(how: str):
    """Run the kernels ``"compiled"``, ``"interpreted"`` or ``"auto"`` (by size) in this block."""
    if how not in ("auto", "compiled", "interpreted"):
        raise ValueError(f"kernel mode {how!r}: expected auto, compiled or interpreted")
    token = _MODE.set(how)
    try:
        yield
    finally:
        _MODE.reset(token)


def _helper(inline: bool = True, own_globals: bool = True, name: str | None = None):
    """Mark a function the kernels call (by the global ``name``): compiled with them, inlined
    when ``inline``; ``own_globals``: defined in this module (else compiled as it is)."""
    def mark(fn):
        _HELPERS[name or fn.__name__] = (dict(inline="always") if inline else {}, own_globals)
        return fn
    return mark


_helper(inline=False, own_globals=False, name="_cross")(_cross)
_helper(inline=False, own_globals=False, name="_dot")(_dot)
for _name in ("_edge_weight", "_edge_x", "_span_weight", "_lerp"):
    _helper(inline=False, own_globals=False, name=_name)(globals()[_name])


class Kernel:
    """A loop written once in (numba's subset of) Python: called interpreted when ``cost`` of
    the arguments (loop steps) is within :data:`INTERPRET_BUDGET` and the kernel's interpreted
    steps stay within :data:`HOT`, else compiled (numba, machine code cached on disk)."""

    def __init__(self, fn, cost):
        self.py_func = fn
        self._cost = cost
        self._compiled = None
        self._spent = 0               # interpreted steps so far
        functools.update_wrapper(self, fn)

    def __call__(self, *args):
        how = _MODE.get()
        if how == "auto":
            how = "compiled"
            if self._compiled is None:
                cost = self._cost(*args)
                if cost <= INTERPRET_BUDGET and self._spent + cost <= HOT:
                    how = "interpreted"
                    self._spent += cost
        if how == "interpreted":
            with np.errstate(all="ignore"):   # as compiled (error_model="numpy"): inf or NaN, silently
                return self.py_func(*args)
        return self.compiled(*args)

    @property
    def compiled(self):
        if self._compiled is None:
            ns = _numba_namespace()
            self._compiled = _njit(_rebind(self.py_func, ns), {})
            ns[self.py_func.__name__] = self._compiled
        return self._compiled


def _kernel(cost):
    def make(fn):
        k = Kernel(fn, cost)
        _KERNELS[fn.__name__] = k
        return k
    return make


def _rebind(fn, ns):
    """The same code with ``ns`` as its globals (where the helpers are compiled functions)."""
    out = FunctionType(fn.__code__, ns, fn.__name__, fn.__defaults__, fn.__closure__)
    out.__qualname__, out.__doc__ = fn.__qualname__, fn.__doc__
    return out


def _njit(fn, options):
    """numba.njit with the machine code cached on disk: next to this file when its
    ``__pycache__`` is writable, else in the user's cache directory (numba's own fallback;
    NUMBA_CACHE_DIR overrides both); compiled for this process only when neither is writable."""
    from numba import njit
    try:
        return njit(cache=True, **_NJIT, **options)(fn)
    except RuntimeError:             # "cannot cache function …: no locator available"
        return njit(cache=False, **_NJIT, **options)(fn)


def _numba_namespace() -> dict:
    """This module's globals with every helper replaced by its compiled version (made once)."""
    global _NAMESPACE
    if _NAMESPACE is None:
        from numba.extending import overload
        overload(_like, inline="always")(_like_impl)
        ns = dict(globals())
        for name, (options, own_globals) in _HELPERS.items():
            fn = globals()[name]
            ns[name] = _njit(_rebind(fn, ns) if own_globals else fn, options)
        _NAMESPACE = ns
    return _NAMESPACE


def _cover_cost(X, Y, W, H, *rest):
    """Steps of covering triangles X, Y: per triangle, per row of its box in the viewport
    (three edges) and per pixel of the box (an upper bound of the pixels covered)."""
    T = len(X)
    if T > INTERPRET_BUDGET:
        return T
    x_lo = np.clip(np.ceil(X.min(axis=1) / SUB), 0, W)
    x_hi = np.clip(np.floor(X.max(axis=1) / SUB), -1, W - 1)
    y_lo = np.clip(np.ceil(Y.min(axis=1) / SUB), 0, H)
    y_hi = np.clip(np.floor(Y.max(axis=1) / SUB), -1, H - 1)
    rows = np.maximum(y_hi - y_lo + 1, 0)
    cols = np.maximum(x_hi - x_lo + 1, 0)
    return T + int((rows * (cols + 3)).sum())


def _like(x, arr):
    """x cast to the dtype of ``arr`` (in compiled code: float32 arithmetic for float32 buffers)."""
    return arr.dtype.type(x)


def _like_impl(x, arr):
    """numba's version of :func:`_like` (registered when the kernels are first compiled)."""
    ty = arr.dtype
    return lambda x, arr: ty(x)


@_helper()
def _setup(X, Y, t, W, H, E):
    """Setup of snapped triangle t: orient it so its signed area is positive (interior to the
    right of each edge, y down), give each edge its constants A, B, C as float64 in E (3 × 3,
    the fill rule's bias in C) and return the pixel bounds (x_lo, x_hi, y_lo, y_hi); an empty
    range (y_hi < y_lo) when the snapped area is zero or no sample can be inside."""
    x0, x1, x2 = X[t, 0], X[t, 1], X[t, 2]
    y0, y1, y2 = Y[t, 0], Y[t, 1], Y[t, 2]
    area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
    if area == 0:                            # zero area after snapping draws nothing
        return 0.0, -1.0, 0.0, -1.0
    if area < 0:
        x1, x2 = x2, x1
        y1, y2 = y2, y1
    x_lo = max(np.ceil(min(x0, x1, x2) / SUB), 0.0)
    x_hi = min(np.floor(max(x0, x1, x2) / SUB), W - 1.0)
    y_lo = max(np.ceil(min(y0, y1, y2) / SUB), 0.0)
    y_hi = min(np.floor(max(y0, y1, y2) / SUB), H - 1.0)
    for e in range(3):
        if e == 0:
            xa, ya, xb, yb = x0, y0, x1, y1
        elif e == 1:
            xa, ya, xb, yb = x1, y1, x2, y2
        else:
            xa, ya, xb, yb = x2, y2, x0, y0
        idx = xb - xa
        idy = yb - ya
        # the fill rule: bias 0 on a top edge (dy = 0, dx > 0) or a left edge (dy < 0)
        bias = 0.0 if (idy < 0 or (idy == 0 and idx > 0)) else 1.0
        dx = float(idx)
        dy = float(idy)
        A = -SUB * dy
        B = SUB * dx
        C = dy * float(xa) - dx * float(ya) - bias
        E[e, 0] = A
        E[e, 1] = B
        E[e, 2] = C
        if A == 0:                           # a horizontal edge only limits the rows
            qj = -C / B
            if B > 0:
                y_lo = max(y_lo, np.ceil(qj))
            elif B < 0:
                y_hi = min(y_hi, np.floor(qj))
    if x_lo > x_hi:
        return x_lo, x_hi, 0.0, -1.0
    return x_lo, x_hi, y_lo, y_hi


@_helper()
def _span(E, j, x_lo, x_hi):
    """The covered columns [lo, hi] of row j (float64; empty when hi < lo): edge e keeps
    i ≥ q (A > 0) or i ≤ q (A < 0), q = (−B·j − C)/A."""
    qlo = -_FREE
    qhi = _FREE
    for e in range(3):
        A = E[e, 0]
        if A > 0:
            q = (-E[e, 1] * j + -E[e, 2]) / A
            if q > qlo:
                qlo = q
        elif A < 0:
            q = (-E[e, 1] * j + -E[e, 2]) / A
            if q < qhi:
                qhi = q
    return max(np.ceil(qlo), x_lo), min(np.floor(qhi), x_hi)


@_helper()
def _wins(z, d, t, o, later_wins):
    """Whether fragment (depth z, triangle t) takes a pixel holding depth d, owner o: the nearest
    depth wins; at equal depth the first drawn triangle (test z < Depth) or the last drawn
    (z ≤ Depth); owners start at −1 (no owner yet). The outcome does not depend on the order
    the fragments come in, so it is the sequential loop of the slides in drawing order.
    A fragment whose depth is NaN never passes. No branches: a span's loop vectorizes."""
    return (z < d) | ((z == d) & ((t > o) if later_wins else ((t < o) | (o < 0))))


@_helper()
def _plane_at(px0, py0, pz0, gx, gy, t, lo, j):
    """Triangle t's window depth at the sample (lo, j), in float64."""
    return pz0[t] + gx[t] * (lo - px0[t]) + gy[t] * (j - py0[t])


@_kernel(cost=_cover_cost)
def cover_spans(X, Y, W, H, with_depth, px0, py0, pz0, gx, gy):
    """Exact spans of snapped triangles (X, Y: T × 3 int64, 1/256-pixel units from the
    pixel-centre lattice). Returns (tri, j, lo, count, z_lo, z_dx), non-empty spans only,
    triangle by triangle and row by row. See :func:`solver.raster.pipeline.cover`."""
    T = X.shape[0]
    E = np.empty((3, 3))
    total = 0
    for t in range(T):
        x_lo, x_hi, y_lo, y_hi = _setup(X, Y, t, W, H, E)
        if y_hi >= y_lo:
            total += int(y_hi - y_lo + 1)
    tri = np.empty(total, dtype=np.int64)
    jj = np.empty(total, dtype=np.int64)
    lo_out = np.empty(total, dtype=np.int64)
    cnt = np.empty(total, dtype=np.int64)
    z_lo = np.empty(total if with_depth else 0)
    z_dx = np.empty(total if with_depth else 0)
    m = 0
    for t in range(T):
        x_lo, x_hi, y_lo, y_hi = _setup(X, Y, t, W, H, E)
        for r in range(int(y_hi - y_lo + 1) if y_hi >= y_lo else 0):
            j = y_lo + r
            lo, hi = _span(E, j, x_lo, x_hi)
            if hi >= lo:
                tri[m] = t
                jj[m] = int(j)
                lo_out[m] = int(lo)
                cnt[m] = int(hi - lo + 1)
                if with_depth:
                    z_lo[m] = _plane_at(px0, py0, pz0, gx, gy, t, lo, j)
                    z_dx[m] = gx[t]
                m += 1
    if with_depth:
        return tri[:m], jj[:m], lo_out[:m], cnt[:m], z_lo[:m], z_dx[:m]
    return tri[:m], jj[:m], lo_out[:m], cnt[:m], z_lo, z_dx


@_kernel(cost=_cover_cost)
def cover_resolve(X, Y, W, H, zbuffer, later_wins, px0, py0, pz0, gx, gy, depth, owner):
    """Cover and resolve at once: each span of :func:`cover_spans` goes straight into the
    buffers (no list of spans or fragments is ever made). ``zbuffer``: the depth test of
    :func:`_wins` with the depth of :func:`fragment_depths` (the span's first pixel
    in float64, then z_lo + z_dx·k in the buffer's dtype); otherwise the painter's order (the
    last drawn triangle, the highest index, wins). Returns the number of fragments."""
    T = X.shape[0]
    E = np.empty((3, 3))
    n_frag = 0
    for t in range(T):
        x_lo, x_hi, y_lo, y_hi = _setup(X, Y, t, W, H, E)
        for r in range(int(y_hi - y_lo + 1) if y_hi >= y_lo else 0):
            j = y_lo + r
            lo, hi = _span(E, j, x_lo, x_hi)
            if hi < lo:
                continue
            n = int(hi - lo + 1)
            p0 = int(j) * W + int(lo)
            n_frag += n
            ds = depth[p0:p0 + n]               # the span's pixels: contiguous, the loop vectorizes
            os = owner[p0:p0 + n]
            t32 = np.int32(t)
            if zbuffer:
                zl = _like(_plane_at(px0, py0, pz0, gx, gy, t, lo, j), depth)
                zd = _like(gx[t], depth)
                for k in range(n):
                    z = zl + zd * _like(k, depth)
                    d = ds[k]
                    o = os[k]
                    win = _wins(z, d, t32, o, later_wins)
                    ds[k] = z if win else d
                    os[k] = t32 if win else o
            else:
                for k in range(n):
                    o = os[k]
                    os[k] = t32 if t32 > o else o
    return n_frag


@_kernel(cost=lambda tri, j, lo, count, W: len(count) + int(count.sum()))
def expand_spans(tri, j, lo, count, W):
    """Per fragment (int32): pixel index (row·W + column), triangle, column offset in its span,
    and the span it belongs to."""
    n = 0
    for s in range(len(count)):
        n += count[s]
    pix = np.empty(n, dtype=np.int32)
    ftri = np.empty(n, dtype=np.int32)
    k = np.empty(n, dtype=np.int32)
    span = np.empty(n, dtype=np.int32)
    f = 0
    for s in range(len(count)):
        p0 = j[s] * W + lo[s]
        t = tri[s]
        for i in range(count[s]):
            pix[f] = p0 + i
            ftri[f] = t
            k[f] = i
            span[f] = s
            f += 1
    return pix, ftri, k, span


@_kernel(cost=lambda z_lo, z_dx, k, span, out: len(k))
def fragment_depths(z_lo, z_dx, k, span, out):
    """out[f] = z_lo[span] + z_dx[span]·k in the buffers' precision (z_lo, z_dx and ``out`` of
    one dtype: float32 arithmetic for float32 buffers, as the numpy version)."""
    for f in range(len(k)):
        s = span[f]
        out[f] = z_lo[s] + z_dx[s] * _like(k[f], out)
    return out


@_kernel(cost=lambda pix, tri, z, depth, owner, later_wins: len(pix))
def depth_resolve(pix, tri, z, depth, owner, later_wins):
    """The depth test of :func:`_wins` over a list of fragments, in any order."""
    for f in range(len(pix)):
        p = pix[f]
        if _wins(z[f], depth[p], tri[f], owner[p], later_wins):
            depth[p] = z[f]
            owner[p] = tri[f]
    return owner, depth


@_kernel(cost=lambda owner_tri, tri_pid, poly_face: 2 * len(owner_tri))
def visible(owner_tri, tri_pid, poly_face):
    """The pixels a triangle owns (owner ≥ 0), the polygon and the mesh face each shows."""
    n = 0
    for p in range(len(owner_tri)):
        n += owner_tri[p] >= 0
    vis = np.empty(n, dtype=np.int32)          # int32: half the memory to fault in and write
    pid = np.empty(n, dtype=np.int32)
    face = np.empty(n, dtype=np.int32)
    m = 0
    for p in range(len(owner_tri)):
        o = owner_tri[p]
        if o >= 0:
            vis[m] = p
            q = tri_pid[o]
            pid[m] = q
            face[m] = poly_face[q]
            m += 1
    return vis, pid, face


# --- the per-face and per-vertex stages: cull, project, clip's outcodes ------------------------

@_helper()
def _normal(points, a, b, c):
    """N = (v_b − v_a) × (v_c − v_a), as :func:`solver.geometry.face_normal` computes it."""
    ax = points[b, 0] - points[a, 0]
    ay = points[b, 1] - points[a, 1]
    az = points[b, 2] - points[a, 2]
    bx = points[c, 0] - points[a, 0]
    by = points[c, 1] - points[a, 1]
    bz = points[c, 2] - points[a, 2]
    return _cross((ax, ay, az), (bx, by, bz))


@_kernel(cost=lambda points, faces, *rest: 6 * len(faces) + 2 * faces.size)
def normals_cull(points, faces, counts, N, with_normals, mode, vec, to_eye, keep_edge_on, keep):
    """Face normals and the back-face decision in one pass over the faces.

    ``with_normals``: compute N (the first non-collinear triple (1, j, k), j < k in order, as
    :func:`solver.raster.pipeline.face_normals`) into ``N``, else read it. ``mode`` 0: keep the
    faces with N ≠ 0; 1: a perspective view from the eye ``vec`` (V = P − v1, or v1 − P when not
    ``to_eye``); 2: a parallel view with the constant V = ``vec``. Visible iff σ·V·N > 0 (σ = −1
    when not ``to_eye``), or = 0 with ``keep_edge_on``; a face with N = 0 is never kept."""
    F = faces.shape[0]
    K = faces.shape[1]
    for f in range(F):
        a = faces[f, 0]
        if with_normals:
            nx, ny, nz = _normal(points, a, faces[f, 1], faces[f, 2])
            if K > 3 and nx == 0 and ny == 0 and nz == 0:
                cnt = counts[f]
                done = False
                for j in range(1, K):
                    for k in range(j + 1, K):
                        if j == 1 and k == 2:
                            continue
                        if cnt <= k:
                            break
                        nx, ny, nz = _normal(points, a, faces[f, j], faces[f, k])
                        if nx != 0 or ny != 0 or nz != 0:
                            done = True
                            break
                    if done:
                        break
            N[f, 0] = nx
            N[f, 1] = ny
            N[f, 2] = nz
        else:
            nx, ny, nz = N[f, 0], N[f, 1], N[f, 2]
        nonzero = nx != 0 or ny != 0 or nz != 0
        if mode == 0:
            keep[f] = nonzero
            continue
        if mode == 1:
            if to_eye:
                vx = vec[0] - points[a, 0]
                vy = vec[1] - points[a, 1]
                vz = vec[2] - points[a, 2]
            else:
                vx = points[a, 0] - vec[0]
                vy = points[a, 1] - vec[1]
                vz = points[a, 2] - vec[2]
        else:
            vx, vy, vz = vec[0], vec[1], vec[2]
        vn = _dot((vx, vy, vz), (nx, ny, nz))
        if not to_eye:
            vn = -vn
        keep[f] = ((vn > 0) or (vn == 0 and keep_edge_on)) and nonzero
    return N, keep


@_kernel(cost=lambda points, matrix, out: 6 * len(points))
def affine(points, matrix, out):
    """out = [points, 1] @ matrix.T, each entry as ((x·a + y·b) + z·c) + d."""
    R = matrix.shape[0]
    for v in range(points.shape[0]):
        x = points[v, 0]
        y = points[v, 1]
        z = points[v, 2]
        for r in range(R):
            out[v, r] = x * matrix[r, 0] + y * matrix[r, 1] + z * matrix[r, 2] + matrix[r, 3]
    return out


@_kernel(cost=lambda hom, faces, planes, xyz: 2 * (hom.shape[0] * planes.shape[0] + faces.size))
def clip_classify(hom, faces, planes, xyz):
    """Outcodes (a bit per plane: a·x + b·y + c·z + d·w < 0) of every vertex, then per face
    0: all its vertices inside, 1: crossing a plane, 2: all beyond one plane (padding −1
    repeats vertex 0); and the perspective divide xyz = (x, y, z) / w of every vertex."""
    V = hom.shape[0]
    P = planes.shape[0]
    code = np.empty(V, dtype=np.uint8)
    for v in range(V):
        x = hom[v, 0]
        y = hom[v, 1]
        z = hom[v, 2]
        w = hom[v, 3]
        c = np.uint8(0)
        for b in range(P):
            if x * planes[b, 0] + y * planes[b, 1] + z * planes[b, 2] + w * planes[b, 3] < 0:
                c |= np.uint8(1 << b)
        code[v] = c
        xyz[v, 0] = x / w
        xyz[v, 1] = y / w
        xyz[v, 2] = z / w
    F = faces.shape[0]
    K = faces.shape[1]
    status = np.empty(F, dtype=np.uint8)
    for f in range(F):
        c0 = code[faces[f, 0]]
        c_or = c0
        c_and = c0
        for k in range(1, K):
            v = faces[f, k]
            c = code[v] if v >= 0 else c0
            c_or |= c
            c_and &= c
        status[f] = 0 if c_or == 0 else (2 if c_and != 0 else 1)
    return status


def _clip_cost(hom, var, faces, counts, status, planes, *rest):
    """Steps of clipping: per face, and per crossing face its vertices against each plane."""
    crossing = int(np.count_nonzero(status == 1))
    return len(faces) + crossing * (faces.shape[1] + planes.shape[0]) * planes.shape[0] * (4 + var.shape[1])


@_kernel(cost=_clip_cost)
def clip_polygons(hom, var, faces, counts, status, planes, xyz0, face_ids):
    """Sutherland–Hodgman against each plane in turn, for the faces that cross one
    (``status`` 1 from :func:`clip_classify`; 0: inside, kept as they are; 2: dropped), and
    the clipped polygons in the order the faces came (why: at an exact depth tie the earlier
    face wins under the test z < Depth, and without a depth test the later one paints over).

    Each plane keeps the vertices a with d(a) = a·plane ≥ 0 and adds, on an edge a → b that
    crosses it, a + t (b − a) with t = d(a) / (d(a) − d(b)), in homogeneous coordinates and
    for the varyings alike; a polygon left with fewer than three vertices is gone. New
    vertices come after the given ones, divided by w. Returns (xyz, var, faces padded with
    −1, counts, face ids) of the polygons kept."""
    F = faces.shape[0]
    K = faces.shape[1]
    V = hom.shape[0]
    C = var.shape[1]
    NP = planes.shape[0]
    M = K + NP                          # each plane adds at most one vertex
    n_cross = 0
    for f in range(F):
        if status[f] == 1:
            n_cross += 1
    new_h = np.empty((n_cross * M, 4))
    new_v = np.empty((n_cross * M, C))
    kept = np.zeros(F, dtype=np.int64)  # vertices of each face's polygon after clipping (0: gone)
    first = np.zeros(F, dtype=np.int64)
    ah = np.empty((M, 4))
    av = np.empty((M, C))
    bh = np.empty((M, 4))
    bv = np.empty((M, C))
    n_new = 0
    K_out = K
    for f in range(F):
        if status[f] == 0:
            kept[f] = counts[f]
            continue
        if status[f] != 1:
            continue
        n = counts[f]
        for i in range(n):
            ah[i, :] = hom[faces[f, i], :]
            av[i, :] = var[faces[f, i], :]
        for p in range(NP):
            m = 0
            for i in range(n):
                j = i + 1 if i + 1 < n else 0
                da = ah[i, 0] * planes[p, 0] + ah[i, 1] * planes[p, 1] + ah[i, 2] * planes[p, 2] + ah[i, 3] * planes[p, 3]
                db = ah[j, 0] * planes[p, 0] + ah[j, 1] * planes[p, 1] + ah[j, 2] * planes[p, 2] + ah[j, 3] * planes[p, 3]
                if da >= 0:
                    bh[m, :] = ah[i, :]
                    bv[m, :] = av[i, :]
                    m += 1
                if (da >= 0) != (db >= 0):
                    t = da / (da - db)
                    for c in range(4):
                        bh[m, c] = ah[i, c] + t * (ah[j, c] - ah[i, c])
                    for c in range(C):
                        bv[m, c] = av[i, c] + t * (av[j, c] - av[i, c])
                    m += 1
            ah, bh = bh, ah
            av, bv = bv, av
            n = m
            if n < 3:
                break
        if n < 3:
            continue
        kept[f] = n
        first[f] = V + n_new
        new_h[n_new:n_new + n, :] = ah[:n, :]
        new_v[n_new:n_new + n, :] = av[:n, :]
        n_new += n
        K_out = max(K_out, n)
    P = 0
    for f in range(F):
        if kept[f] > 0:
            P += 1
    xyz = np.empty((V + n_new, 3))
    xyz[:V, :] = xyz0
    for v in range(n_new):
        w = new_h[v, 3]
        xyz[V + v, 0] = new_h[v, 0] / w
        xyz[V + v, 1] = new_h[v, 1] / w
        xyz[V + v, 2] = new_h[v, 2] / w
    var_out = np.empty((V + n_new, C))
    var_out[:V, :] = var
    var_out[V:, :] = new_v[:n_new, :]
    faces_out = np.full((P, K_out), -1, dtype=np.int64)
    counts_out = np.empty(P, dtype=np.int64)
    ids_out = np.empty(P, dtype=np.int64)
    r = 0
    for f in range(F):
        n = kept[f]
        if n == 0:
            continue
        if status[f] == 0:
            faces_out[r, :K] = faces[f, :]
        else:
            for i in range(n):
                faces_out[r, i] = first[f] + i
        counts_out[r] = n
        ids_out[r] = face_ids[f]
        r += 1
    return xyz, var_out, faces_out, counts_out, ids_out


@_kernel(cost=lambda xyz, faces, counts: 4 * faces.size)
def fans(xyz, faces, counts):
    """Fans from the first vertex of the polygons that turn one way only in window space
    (x, y of ``xyz``; a triangle always does): the triangles (T × 3 vertex indices) polygon by
    polygon in the order given, the polygon of each, and whether each polygon is convex (a
    non-convex one gets no triangles here). The turn at vertex b between a and c is
    (b − a) × (c − a), z component."""
    P = faces.shape[0]
    convex = np.ones(P, dtype=np.bool_)
    T = 0
    for p in range(P):
        n = counts[p]
        if n > 3:
            pos = False
            neg = False
            for i in range(n):
                a = faces[p, i - 1 if i > 0 else n - 1]
                b = faces[p, i]
                c = faces[p, i + 1 if i + 1 < n else 0]
                turn = ((xyz[b, 0] - xyz[a, 0]) * (xyz[c, 1] - xyz[a, 1])
                        - (xyz[b, 1] - xyz[a, 1]) * (xyz[c, 0] - xyz[a, 0]))
                pos = pos or turn > 0
                neg = neg or turn < 0
            convex[p] = not (pos and neg)
        if convex[p] and n >= 3:
            T += n - 2
    tri = np.empty((T, 3), dtype=np.int64)
    owner = np.empty(T, dtype=np.int64)
    t = 0
    for p in range(P):
        if not convex[p]:
            continue
        for k in range(1, counts[p] - 1):
            tri[t, 0] = faces[p, 0]
            tri[t, 1] = faces[p, k]
            tri[t, 2] = faces[p, k + 1]
            owner[t] = p
            t += 1
    return tri, owner, convex


# --- write ---------------------------------------------------------------------------------------

@_kernel(cost=lambda owner_tri, *rest: 2 * len(owner_tri))
def write_per_polygon(owner_tri, tri_pid, poly_face, poly_value, image, owner, undefined):
    """The frame from one value per polygon (a flat shader): every pixel a triangle owns gets
    its polygon's value (0 and ``undefined`` when not finite) and mesh face; the others 0, −1
    and defined. Returns the number of visible pixels."""
    n = 0
    for p in range(len(owner_tri)):
        o = owner_tri[p]
        if o >= 0:
            q = tri_pid[o]
            v = poly_value[q]
            ok = np.isfinite(v)
            image[p] = v if ok else 0
            undefined[p] = not ok
            owner[p] = poly_face[q]
            n += 1
        else:
            image[p] = 0
            undefined[p] = False
            owner[p] = -1
    return n


@_kernel(cost=lambda vis, *rest: 2 * len(vis))
def write_values(vis, values, face, image, owner, undefined):
    """image[vis] = values (0 and ``undefined`` where not finite), owner[vis] = face."""
    for m in range(len(vis)):
        p = vis[m]
        v = values[m]
        ok = np.isfinite(v)
        image[p] = v if ok else 0
        undefined[p] = not ok
        owner[p] = face[m]


# --- interpolate ---------------------------------------------------------------------------------

def _scanline_cost(xy, var, faces, counts, pid, *rest):
    """Steps of interpolating len(pid) pixels: per pixel, its polygon's vertices (the row's
    bounds) and its crossings; per scan line of a polygon, its edges and varyings (bounded
    by the pixels' count: at most one new scan line per pixel)."""
    return len(pid) * (2 * faces.shape[1] + 2 * max(var.shape[1], 1))


@_kernel(cost=_scanline_cost)
def scanline_interpolate(xy, var, faces, counts, pid, px, py, out):
    """out[i] = the varyings at (px[i], py[i]) in polygon pid[i] by the course's scan line
    (:func:`solver.raster.pipeline.scanline_interpolate` states the rule): per pixel, the
    nearest edge crossing on each side of the point (the slides' I4, I5: the weight along the
    edge by y), then along the span by x (I6); horizontal edges skipped; a sample just outside
    takes the nearest end, no crossing at all the first vertex's value.

    Why compiled: the numpy version made a dozen temporaries per edge for every pixel (most of
    a shaded figure). The crossings of a scan line (x and the varyings at each edge) are kept
    while the pixels stay on it in one polygon (pixels come row by row): each pixel then only
    picks its two ends; the same arithmetic on the same numbers, so the same bits."""
    K = faces.shape[1]
    C = var.shape[1]
    cross_x = np.empty(K)
    cross_v = np.empty((K, C))
    n_cross = 0
    last_p, last_y = -1, np.nan
    for i in range(len(pid)):
        p = pid[i]
        c = counts[p]
        y_lo, y_hi = np.inf, -np.inf
        for k in range(c):
            yk = xy[faces[p, k], 1]
            y_lo = min(y_lo, yk)
            y_hi = max(y_hi, yk)
        y = min(max(py[i], y_lo), y_hi)          # a sample just off a snapped edge
        if p != last_p or y != last_y:
            n_cross = _crossings(xy, var, faces, p, c, y, cross_x, cross_v)
            last_p, last_y = p, y
        _pick_ends(px[i], cross_x, cross_v, n_cross, var[faces[p, 0]], out[i])


@_helper()
def _crossings(xy, var, faces, p, c, y, cross_x, cross_v):
    """The edges of polygon p the scan line y crosses, in edge order: x (edge_x) and the
    varyings there (the weight of the edge's first vertex by y, then lerp); their number."""
    n = 0
    C = var.shape[1]
    for k in range(c):
        a = faces[p, k]
        b = faces[p, k + 1] if k + 1 < c else faces[p, 0]
        ya, yb = xy[a, 1], xy[b, 1]
        if ya == yb or not (min(ya, yb) <= y <= max(ya, yb)):
            continue                              # horizontal (0/0), or not crossed
        w = _edge_weight(y, ya, yb)              # weight of a, the slides' (y4 − y2)/(y1 − y2)
        cross_x[n] = _edge_x((xy[a, 0], ya), (xy[b, 0], yb), y)
        for ch in range(C):
            cross_v[n, ch] = _lerp(w, var[a, ch], var[b, ch])
        n += 1
    return n


@_helper()
def _pick_ends(x_p, cross_x, cross_v, n, first_vertex, out):
    """The span's ends for a point at x_p: the nearest crossing at or left of it (the first of
    equals) and at or right of it; a sample just outside takes the outermost crossing on that
    side, none at all the first vertex's value; then I6 = lerp by the span weight."""
    left, right, far_l, far_r = -1, -1, -1, -1
    best_l, best_r, lo, hi = -np.inf, np.inf, np.inf, -np.inf
    for k in range(n):
        x = cross_x[k]
        if x <= x_p and x > best_l:
            best_l, left = x, k
        if x >= x_p and x < best_r:
            best_r, right = x, k
        if x < lo:
            lo, far_l = x, k
        if x > hi:
            hi, far_r = x, k
    if left < 0:                                  # a sample just outside: the nearest end
        best_l, left = lo, far_l
    if right < 0:
        best_r, right = hi, far_r
    if left < 0 or right < 0:                     # no crossing at all: a vertex's value
        for ch in range(len(out)):
            out[ch] = first_vertex[ch]
        return
    s = 1.0
    if best_r > best_l:
        s = min(max(_span_weight(x_p, best_l, best_r), 0.0), 1.0)   # (x5 − x6)/(x5 − x4)
    for ch in range(len(out)):
        out[ch] = _lerp(s, cross_v[left, ch], cross_v[right, ch])
