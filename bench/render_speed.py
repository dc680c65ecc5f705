"""Frame times of the renderer against Mesa's llvmpipe (moderngl, headless EGL), in one run.

    python bench/render_speed.py [--quick] [--repeat R]

Scenes: N random triangles (N = 1k, 10k, 100k) at 512 x 512 and 1024 x 1024, given in window
coordinates (both renderers get the same float32-exact vertices), a smooth depth field, depth
test on, one flat intensity per triangle. Each triangle has a random centre in the viewport and
its vertices within r pixels of it, with r such that the triangles cover the image about twice
over (depth complexity 2: a mesh-like load; the 100k triangles at 512 x 512 are 5 pixels big).

A frame, for both: vertex data in, the picture and the depth buffer out as numpy arrays
(llvmpipe: buffer upload, clear, draw, finish, read back colour and depth; ours: render()).
The ratio is ours / llvmpipe (lower is better; the target is <= 2 at 10k / 512, <= 4 everywhere).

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

from solver.raster import Camera, Light, Mesh, Scene, ScreenCamera, render, uv_sphere  # noqa: E402


def best(fn, repeat: int) -> float:
    fn()                                   # warm up (allocations, caches, JIT of llvmpipe's shaders)
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def random_window_triangles(rng, n, W, H, coverage=2.0):
    # mean area of a triangle with vertices uniform in a disc of radius r is about 0.23 r²
    r = np.sqrt(coverage * W * H / n / 0.23)
    c = rng.uniform(0, 1, (n, 1, 2)) * [W, H]
    ang = rng.uniform(0, 2 * np.pi, (n, 3))
    rad = r * np.sqrt(rng.uniform(0, 1, (n, 3)))
    xy = c + np.stack([np.cos(ang), np.sin(ang)], -1) * rad[..., None]
    xy = np.clip(np.round(xy * 64) / 64, 0, [W, H])
    z = 0.5 + 0.3 * (xy[..., 0] / W - 0.5) + rng.uniform(-0.1, 0.1, (n, 1))
    z = np.round(z * 2 ** 16) / 2 ** 16
    return np.concatenate([xy, z[..., None]], -1)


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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="1k and 10k only")
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args(argv)
    rng = np.random.default_rng(12345)
    try:
        gl = Llvmpipe()
        print(f"reference: {gl.renderer()}")
    except Exception as err:   # noqa: BLE001
        gl = None
        print(f"reference: llvmpipe not available ({type(err).__name__}: {err}); ours only")
    print(f"{'size':>9} {'N':>7} {'ours ms':>9} {'llvmpipe ms':>12} {'(draw only)':>12} {'ratio':>6}")
    ns = (1000, 10000) if args.quick else (1000, 10000, 100000)
    for W in (512, 1024):
        for n in ns:
            win = random_window_triangles(rng, n, W, W)
            scene = window_scene(win, W, W)
            t_ours = best(lambda: render(scene, hidden="zbuffer", shading="flat", dtype=np.float32), args.repeat)
            line = f"{W:>4}x{W:<4} {n:>7} {t_ours * 1e3:>9.1f}"
            if gl is not None:
                draw, full, objs = gl.frame(win, W, W)
                t_gl = best(full, args.repeat)
                t_draw = best(draw, args.repeat)
                for o in objs:
                    o.release()
                line += f" {t_gl * 1e3:>12.1f} {t_draw * 1e3:>12.1f} {t_ours / t_gl:>6.2f}"
            print(line, flush=True)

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
    print(f"  a question that needs no picture (vectors): {t_skip * 1e6:.1f} µs to decide, nothing rasterized "
          f"(a problem figure, zbuffer-three-triangles-16: {t_fig * 1e3:.1f} ms)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
