"""Memory a frame needs, per pixel: shading and the PNG are done in blocks (issue 10).

Before the blocks, writing a 4096² Phong frame peaked at about 110 bytes a pixel in the PNG
conversion alone (float64 copies of the whole picture), 250 MB for this test's frame; the
frame's own buffers are 21 bytes a pixel (intensity 8, depth 8, owner 4, undefined 1)."""

import tracemalloc

from solver.raster import render
from solver.raster.image import write_png
from solver.raster.meshview import scene_for
from solver.raster.pipeline import SHADE_BLOCK
from solver.raster.scene import BYTES_PER_PIXEL


def test_a_large_phong_frame_and_its_png_stay_under_the_per_pixel_budget(tmp_path):
    size = (1536, 1536)
    scene = scene_for("sphere:64x32", size)
    render(scene, size=(64, 64), shading="phong")          # compile and warm outside the count
    tracemalloc.start()
    try:
        frame = render(scene, size=size, shading="phong")
        write_png(tmp_path / "f.png", frame, scene.mesh.colors)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    pixels = size[0] * size[1]
    # the frame (21 B a pixel), the visible pixels' indices, and two blocks of fixed size
    budget = 40 * pixels + 96 * 2**20
    assert peak < budget, f"{peak / pixels:.0f} bytes a pixel"
    assert BYTES_PER_PIXEL * pixels + 210 * 2**20 > peak      # the render limit counts no less
    assert frame.stats["visible_pixels"] > SHADE_BLOCK        # shaded in more than one block
