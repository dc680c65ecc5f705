"""The small raster renderer behind the figures: scenes, the staged rasterizer, shaders, PNG.

>>> from solver.raster import Scene, Camera, Light, uv_sphere, render
>>> scene = Scene(uv_sphere(16, 8), Camera(eye=(0, 0, 4), target=(0, 0, 0)), size=(32, 32),
...               lights=(Light(1.0, direction=(0, 0, 1)),))
>>> frame = render(scene)
>>> bool(frame.owner[16, 16] >= 0), bool(frame.owner[0, 0] == -1)
(True, True)
"""

from .pipeline import Frame, render
from .scene import (Camera, Light, Mesh, RenderError, Scene, ScreenCamera, Specular, builtin_mesh, cube,
                    load_obj, torus, uv_sphere)

__all__ = ["Camera", "Frame", "Light", "Mesh", "RenderError", "Scene", "ScreenCamera", "Specular",
           "builtin_mesh", "cube", "load_obj", "render", "torus", "uv_sphere"]
