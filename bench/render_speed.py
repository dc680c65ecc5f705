"""Frame times of the renderer against Mesa's llvmpipe (moderngl, headless EGL), in one run.

    python bench/render_speed.py [--quick] [--repeat R]

Scenes: N random triangles (N = 1k, 10k, 100k) at 512 x 512 and 1024 x 1024, given in window
coordinates (both renderers get the same float32-exact vertices), a smooth depth field, depth
test on, one flat intensity per triangle. Each triangle has a random centre in the viewport and
its vertices within r pixels of it, with r such that the triangles cover the image about twice
over (depth complexity 2: a mesh-like load; the 100k triangles at 512 x 512 are 5 pixels big).
Vertices are not kept inside the viewport: the triangles near its border cross a side, and
2 % of them have a vertex in front of the near plane (window z < 0), so both renderers clip
them (the table gives the share crossing a side and the near plane).

A frame, for both: vertex data in, the picture and the depth buffer out as numpy arrays
(llvmpipe: buffer upload, clear, draw, finish, read back colour and depth; ours: render()).
llvmpipe runs twice: on all cores (its default) and on one thread (LP_NUM_THREADS=1, in a
subprocess, as the variable is read when the driver loads); ours runs on one thread, its
kernels compiled (the steady state: a small call would otherwise run interpreted, see
solver/raster/kernels.py; compiled ahead of the timed frames by the warm-up).
The ratio is ours / llvmpipe on all cores (lower is better; the target is <= 2 at 10k / 512,
<= 4 everywhere).

Then the savings of skipping what a scene does not need (ours only):
back-face culling before covering (a closed sphere), one intensity per face (flat vs Gouraud vs
Phong), no depth buffer when the painter's order is exact, and nothing rasterized for a problem
whose question needs no picture.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from solver.raster import Camera, Light, Mesh, Scene, ScreenCamera, kernels, render, uv_sphere  # noqa: E402


def best(fn, repeat: int) -> float:
    fn()                                   # warm up (allocations, caches, JIT of llvmpipe's shaders)
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


NEAR_SHARE = 0.02          # triangles with a vertex in front of the near plane


def random_window_triangles(rng, n, W, H, coverage=2.0, near_share=NEAR_SHARE):
    # mean area of a triangle with vertices uniform in a disc of radius r is about 0.23 r²
    r = np.sqrt(coverage * W * H / n / 0.23)
    c = rng.uniform(0, 1, (n, 1, 2)) * [W, H]
    ang = rng.uniform(0, 2 * np.pi, (n, 3))
    rad = r * np.sqrt(rng.uniform(0, 1, (n, 3)))
    xy = c + np.stack([np.cos(ang), np.sin(ang)], -1) * rad[..., None]
    xy = np.round(xy * 64) / 64            # not clamped: triangles at the border cross a side
    z = 0.5 + 0.3 * (xy[..., 0] / W - 0.5) + rng.uniform(-0.1, 0.1, (n, 1))
    near = rng.uniform(0, 1, n) < near_share
    z[near, 0] = -rng.uniform(0.05, 0.5, int(near.sum()))    # in front of the near plane z = 0
    z = np.round(z * 2 ** 16) / 2 ** 16
    return np.concatenate([xy, z[..., None]], -1)


def crossing_shares(win, W, H) -> tuple[float, float]:
    """Shares of the triangles crossing a side of the viewport, and the near plane."""
    x, y, z = win[..., 0], win[..., 1], win[..., 2]
    out = (x < 0) | (x > W) | (y < 0) | (y > H)
    return float((out.any(1) & ~out.all(1)).mean()), float(((z < 0).any(1) & ~(z < 0).all(1)).mean())


def scene_rng(W: int, n: int):
    """The same triangles in every process (the one-thread llvmpipe run is a subprocess)."""
    return np.random.default_rng([12345, W, n])


def window_scene(win, W, H):
    pts = win.reshape(-1, 3).copy()
    pts[:, 1] *= -1
    mesh = Mesh.triangles(pts, np.arange(len(pts)).reshape(-1, 3))
    return Scene(mesh, ScreenCamera(1.0, 0.0, 0.0), size=(W, H), cull=False, ambient=(1.0, 1.0))


class Llvmpipe:
    VS = """#version 330
in vec4 in_pos; in float in_id; flat out float v_id;
void main() { gl_Position = in_pos; v_id = in_id; }"""
    FS = """#version 330
flat in float v_id; out vec4 colour;
void main() { colour = vec4(v_id, 0.0, 0.0, 1.0); }"""

    def __init__(self):
        import moderngl
        self.mgl = moderngl
        self.ctx = moderngl.create_standalone_context(backend="egl")
        self.prog = self.ctx.program(vertex_shader=self.VS, fragment_shader=self.FS)

    def renderer(self):
        return self.ctx.info.get("GL_RENDERER", "?")

    def frame(self, win, W, H):
        c = np.empty(win.shape[:-1] + (4,), dtype="f4")
        c[..., 0] = win[..., 0] / (W / 2) - 1
        c[..., 1] = win[..., 1] / (H / 2) - 1
        c[..., 2] = win[..., 2] * 2 - 1
        c[..., 3] = 1
        ids = np.repeat(np.arange(len(win), dtype="f4") + 1, 3)[:, None]
        data = np.hstack([c.reshape(-1, 4), ids]).astype("f4").tobytes()
        ctx, mgl = self.ctx, self.mgl
        vbo = ctx.buffer(reserve=len(data))
        vao = ctx.vertex_array(self.prog, [(vbo, "4f 1f", "in_pos", "in_id")])
        fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer((W, H), 4, dtype="f4")],
                              depth_attachment=ctx.depth_renderbuffer((W, H)))
        fbo.use()
        ctx.viewport = (0, 0, W, H)
        ctx.enable(mgl.DEPTH_TEST)
        out = {}

        def draw():
            vbo.write(data)
            fbo.clear(0.0, 0.0, 0.0, 0.0, 1.0)
            vao.render(mgl.TRIANGLES)
            ctx.finish()

        def full():
            draw()
            out["c"] = np.frombuffer(fbo.read(components=4, dtype="f4"), "f4")
            out["d"] = np.frombuffer(fbo.read(attachment=-1, components=1, dtype="f4"), "f4")
        return draw, full, (vao, vbo, fbo)


def gl_times(sizes, repeat: int) -> dict:
    """llvmpipe's full and draw-only frame times (s) for each (W, n), in this process."""
    gl = Llvmpipe()
    out = {"renderer": gl.renderer()}
    for W, n in sizes:
        win = random_window_triangles(scene_rng(W, n), n, W, W)
        draw, full, objs = gl.frame(win, W, W)
        out[f"{W},{n}"] = (best(full, repeat), best(draw, repeat))
        for o in objs:
            o.release()
    return out


def gl_times_one_thread(sizes, repeat: int) -> dict | None:
    """The same in a subprocess with LP_NUM_THREADS=1 (llvmpipe reads it when it loads)."""
    import json
    import os
    import subprocess
    env = dict(os.environ, LP_NUM_THREADS="1")
    spec = json.dumps([list(s) for s in sizes])
    run = subprocess.run([sys.executable, __file__, "--gl-only", spec, "--repeat", str(repeat)],
                         env=env, capture_output=True, text=True, timeout=1800)
    if run.returncode != 0:
        print(f"llvmpipe on one thread failed: {run.stderr.strip()[-300:]}")
        return None
    return json.loads(run.stdout)


def main(argv=None) -> int:
    import json
    import os
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="1k and 10k only")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--gl-only", metavar="JSON", help=argparse.SUPPRESS)   # the one-thread subprocess
    args = ap.parse_args(argv)
    if args.gl_only:
        print(json.dumps(gl_times([tuple(s) for s in json.loads(args.gl_only)], args.repeat)))
        return 0
    ns = (1000, 10000) if args.quick else (1000, 10000, 100000)
    sizes = [(W, n) for W in (512, 1024) for n in ns]
    try:
        gl = Llvmpipe()
        print(f"reference: {gl.renderer()}, on all {os.cpu_count()} cores and on one thread")
    except Exception as err:   # noqa: BLE001
        gl = None
        print(f"reference: llvmpipe not available ({type(err).__name__}: {err}); ours only")
    print(f"{'size':>9} {'N':>7} {'side %':>7} {'near %':>7} {'ours ms':>8} {'llvmpipe ms':>12} {'(draw)':>8} "
          f"{'1 thread ms':>12} {'ratio':>6} {'ratio 1t':>9}")
    for W, n in sizes:        # the three back to back on each scene: the machine's load changes
        win = random_window_triangles(scene_rng(W, n), n, W, W)
        side, near = crossing_shares(win, W, W)
        scene = window_scene(win, W, W)
        with kernels.mode("compiled"):
            t_ours = best(lambda: render(scene, hidden="zbuffer", shading="flat", dtype=np.float32), args.repeat)
        line = f"{W:>4}x{W:<4} {n:>7} {100 * side:>7.1f} {100 * near:>7.1f} {t_ours * 1e3:>8.1f}"
        if gl is not None:
            draw, full, objs = gl.frame(win, W, W)
            t_gl, t_draw = best(full, args.repeat), best(draw, args.repeat)
            for o in objs:
                o.release()
            one = gl_times_one_thread([(W, n)], args.repeat)
            t_one = one[f"{W},{n}"][0] if one else float("nan")
            line += (f" {t_gl * 1e3:>12.1f} {t_draw * 1e3:>8.1f} {t_one * 1e3:>12.1f} {t_ours / t_gl:>6.2f}"
                     f" {t_ours / t_one:>9.2f}")
        print(line, flush=True)
    with kernels.mode("compiled"):
        savings(args)
    return 0


def savings(args) -> None:
    """What skipping saves (ours only, kernels compiled)."""
    rng = np.random.default_rng(12345)
    print("\nsavings (ours):")
    sphere = Scene(uv_sphere(256, 128), Camera((0.0, 0.0, 3.0), (0, 0, 0), fov=45.0), size=(512, 512),
                   lights=(Light(1.0, direction=(1.0, 1.0, 2.0)),))
    # flat shading, so the comparison isolates what culling saves (covering and depth work);
    # per-pixel shading costs the same either way, since the same pixels end up visible
    on = best(lambda: render(sphere, cull_faces=True, shading="flat"), args.repeat)
    off = best(lambda: render(sphere, cull_faces=False, shading="flat"), args.repeat)
    print(f"  back-face culling, closed sphere of {sphere.mesh.face_count} triangles at 512x512 (flat): "
          f"on {on * 1e3:.1f} ms, off {off * 1e3:.1f} ms: {off / on:.2f}x faster")
    for shading in ("flat", "gouraud", "phong"):
        t = best(lambda: render(sphere, shading=shading), args.repeat)
        print(f"  {shading:>8} shading, same sphere: {t * 1e3:.1f} ms")
    n, W = 10000, 512
    win = random_window_triangles(rng, n, W, W)
    win[..., 2] = np.repeat(np.linspace(0.9, 0.1, n)[:, None], 3, axis=1)     # listed far to near
    scene = window_scene(win, W, W)
    zb = best(lambda: render(scene, hidden="zbuffer"), args.repeat)
    painter = best(lambda: render(scene, hidden="none"), args.repeat)
    same = (render(scene, hidden="zbuffer").owner == render(scene, hidden="none").owner).all()
    print(f"  {n} triangles listed far to near (the painter's order is exact) at {W}x{W}: depth buffer "
          f"{zb * 1e3:.1f} ms, painter's order without depths {painter * 1e3:.1f} ms: {zb / painter:.2f}x faster"
          f" (same picture: {bool(same)})")
    from solver import load_problem
    from solver.raster.problems import needs_picture, scene_from_problem
    vec = load_problem(ROOT / "problems" / "vectors-slides-operations.toml")
    zbp = load_problem(ROOT / "problems" / "zbuffer-three-triangles-16.toml")
    t_skip = best(lambda: needs_picture(vec), args.repeat)
    t_fig = best(lambda: render(scene_from_problem(zbp)), args.repeat)
    with kernels.mode("interpreted"):
        t_fig_py = best(lambda: render(scene_from_problem(zbp)), args.repeat)
    print(f"  a question that needs no picture (vectors): {t_skip * 1e6:.1f} µs to decide, nothing rasterized "
          f"(a problem figure, zbuffer-three-triangles-16: {t_fig * 1e3:.1f} ms compiled, "
          f"{t_fig_py * 1e3:.1f} ms interpreted)")


if __name__ == "__main__":
    sys.exit(main())
