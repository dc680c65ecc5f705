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


BAND_PIXELS = 1 << 18   # pixels converted at once: a frame's colour arithmetic in float64 costs
                        # ~100 bytes a pixel, so a large frame is converted band by band, not whole


def to_rgb(frame: Frame, colors: np.ndarray | None = None, scale: float | None = None) -> np.ndarray:
    """H × W × 3 bytes."""
    if scale is None:
        lit = (frame.owner >= 0) & ~frame.undefined
        top = float(frame.image[lit].max(initial=0.0)) if lit.any() else 0.0
        scale = top if top > 0 else 1.0
    H, W = frame.image.shape
    out = np.empty((H, W, 3), dtype=np.uint8)
    palette = None if colors is None else np.asarray(colors, dtype=np.float64)
    band = max(1, BAND_PIXELS // max(W, 1))
    for r in range(0, H, band):
        rows = slice(r, r + band)
        out[rows] = _rgb_band(frame.image[rows], frame.owner[rows], frame.undefined[rows], palette, scale)
    return out


def _rgb_band(image, owner, undefined, palette, scale) -> np.ndarray:
    drawn = owner >= 0
    grey = np.clip(image.astype(np.float64) / scale, 0.0, 1.0)
    rgb = np.repeat(grey[:, :, None], 3, axis=2)
    if palette is not None and drawn.any():
        rgb[drawn] *= palette[owner[drawn]]
    rgb[undefined] = UNDEFINED_RGB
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
