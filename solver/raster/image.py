"""PNG output through Pillow: the intensity picture (tinted by face colours) and the depth buffer.

Intensities in the course have no fixed scale (23/4, 7.2, …), so a picture maps 0 … the
largest intensity drawn to black … white (``scale`` fixes it instead); negative intensities
(``clamp = false``) show as black, undefined pixels as magenta. The depth image shows the
nearest surface white and the farthest grey, the background black.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .pipeline import Frame

UNDEFINED_RGB = (1.0, 0.0, 1.0)


def to_rgb(frame: Frame, colors: np.ndarray | None = None, scale: float | None = None) -> np.ndarray:
    """H × W × 3 bytes."""
    drawn = frame.owner >= 0
    I = frame.image.astype(np.float64)
    if scale is None:
        top = I[drawn & ~frame.undefined].max(initial=0.0)
        scale = top if top > 0 else 1.0
    grey = np.clip(I / scale, 0.0, 1.0)
    rgb = np.repeat(grey[:, :, None], 3, axis=2)
    if colors is not None and drawn.any():
        rgb[drawn] *= np.asarray(colors, dtype=np.float64)[frame.owner[drawn]]
    rgb[frame.undefined] = UNDEFINED_RGB
    rgb[~drawn] = 0.0
    return np.round(rgb * 255).astype(np.uint8)


def depth_grey(frame: Frame) -> np.ndarray:
    """H × W bytes: near white (255) to far (64), background 0."""
    if frame.depth is None:
        raise ValueError("this frame has no depth buffer (painter's algorithm or none)")
    d = frame.depth.astype(np.float64)
    drawn = np.isfinite(d)
    out = np.zeros(d.shape, dtype=np.uint8)
    if drawn.any():
        lo, hi = d[drawn].min(), d[drawn].max()
        t = (d[drawn] - lo) / (hi - lo) if hi > lo else np.zeros(drawn.sum())
        out[drawn] = np.round(255 - 191 * t).astype(np.uint8)
    return out


def write_png(path: str | Path, frame: Frame, colors=None, scale=None) -> None:
    from PIL import Image
    Image.fromarray(to_rgb(frame, colors, scale), mode="RGB").save(path, format="PNG")


def write_depth_png(path: str | Path, frame: Frame) -> None:
    from PIL import Image
    Image.fromarray(depth_grey(frame), mode="L").save(path, format="PNG")
