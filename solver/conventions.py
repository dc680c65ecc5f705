"""The conventions of course/NOTES.md: defaults (the slides' reading) and the alternatives.

Every topic lists the conventions it uses; a problem file may override any of them
in its ``[conventions]`` table, and the worked solution states each one in words
(wording in :mod:`solver.report.wording`).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Convention:
    default: object
    choices: tuple


CONVENTIONS: dict[str, Convention] = {
    "cross": Convention("right_handed", ("right_handed",)),
    "orientation": Convention("as_listed", ("as_listed", "outward")),
    "view_vector": Convention("to_eye", ("to_eye", "from_eye")),
    "edge_on": Convention("edge_on", ("edge_on", "hidden", "visible")),
    "light_vector": Convention("toward_light", ("toward_light", "along_rays")),
    "clamp": Convention(True, (True, False)),
    "attenuation": Convention("inverse_square", ("inverse_square", "none")),
    "vertex_normal": Convention("normalized_sum", ("normalized_sum", "mean")),
    "interpolation": Convention("scanline", ("scanline", "bilinear")),
    "phong_ratios": Convention("weights", ("weights", "segment_ratios")),
    "depth_test": Convention("<", ("<", "<=")),
    "sort_key": Convention("average", ("average", "max")),
}

_SHADING = ("light_vector", "clamp", "attenuation")

TOPIC_CONVENTIONS: dict[str, tuple[str, ...]] = {
    "vectors": ("cross",),
    "backface": ("cross", "orientation", "view_vector", "edge_on"),
    "lambert": _SHADING,
    "gouraud": _SHADING + ("vertex_normal", "interpolation"),
    "phong": _SHADING + ("phong_ratios",),
    "zbuffer": ("depth_test",),
    "depthsort": ("sort_key",),
}


def resolve(topic: str, overrides: dict) -> dict:
    """The full convention set of a topic: defaults with the problem's overrides.

    Raises KeyError(name) for a convention the topic does not have and
    ValueError(name) for a value outside its choices.
    """
    names = TOPIC_CONVENTIONS[topic]
    for name, value in overrides.items():
        if name not in names:
            raise KeyError(name)
        if value not in CONVENTIONS[name].choices or type(value) is not type(CONVENTIONS[name].default):
            raise ValueError(name)
    return {name: overrides.get(name, CONVENTIONS[name].default) for name in names}
