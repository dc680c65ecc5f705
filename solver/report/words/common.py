"""Words shared by all topics (see solver.report.wording)."""

RULES = {
    "substituted": {"en": "{name}, as given", "vi": "{name}, theo giá trị cho trước", "formula": ""},
}

STATUS = {
    "max": {"en": "+∞", "vi": "+∞"},                   # the slides' Depth(x, y) = max: nothing drawn yet
    "background": {"en": "background", "vi": "nền"},
    "visible": {"en": "visible", "vi": "nhìn thấy"},
    "hidden": {"en": "hidden", "vi": "bị khuất"},
    "edge_on": {"en": "edge-on (parallel to the line of sight, V·N = 0)", "vi": "song song với tia nhìn (V·N = 0)"},
    "degenerate": {"en": "degenerate", "vi": "suy biến"},
}

REASONS: dict[str, dict[str, str]] = {
    "zero_vector": {"en": "the zero vector has no direction", "vi": "véc tơ không không có hướng"},
    "zero_vector_named": {"en": "{0} is the zero vector: the angle is undefined",
                          "vi": "{0} là véc tơ không: góc không xác định"},
    "collinear": {"en": "the points are collinear: they span no plane",
                  "vi": "các điểm thẳng hàng: không xác định mặt phẳng"},
    "collinear_face": {"en": "all vertices of face {0} are collinear: it has no normal",
                       "vi": "mọi đỉnh của mặt {0} thẳng hàng: mặt không có véc tơ pháp tuyến"},
    "depends_on_undefined": {"en": "{0} is undefined ({1})", "vi": "{0} không xác định ({1})"},
    "zero_normal": {"en": "the normal is the zero vector: it has no direction",
                    "vi": "véc tơ pháp tuyến là véc tơ không: không có hướng"},
}
