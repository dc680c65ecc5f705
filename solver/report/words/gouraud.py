"""Words of the Gouraud topic (see solver.report.wording)."""

RULES = {
    "vertex_normal_single": {"en": "Normal at vertex {v}: it belongs to one face, whose unit normal it takes",
                             "vi": "Pháp tuyến tại đỉnh {v}: đỉnh thuộc một mặt, lấy pháp tuyến đơn vị của mặt đó",
                             "formula": "n̂_{v} = {faces}"},
    "vertex_normal_sum_vector": {"en": "Sum of the unit normals of the {k} faces at vertex {v}",
                                 "vi": "Tổng các pháp tuyến đơn vị của {k} mặt chung đỉnh {v}",
                                 "formula": "S_{v} = {faces}"},
    "vertex_sum_length": {"en": "Length of the sum at vertex {v}", "vi": "Độ dài của tổng tại đỉnh {v}",
                          "formula": "|S_{v}| = √(Sₓ² + S_y² + S_z²)"},
    "vertex_normal_sum": {"en": "Normal at vertex {v}: the sum normalized",
                          "vi": "Pháp tuyến tại đỉnh {v}: chuẩn hoá tổng",
                          "formula": "n̂_{v} = S_{v} / |S_{v}|", "subst": "{0} / {p1}"},
    "vertex_normal_mean": {"en": "Normal at vertex {v}: the slides' average Σ/k (not renormalized)",
                           "vi": "Pháp tuyến tại đỉnh {v}: trung bình Σ/k theo bài giảng (không chuẩn hoá lại)",
                           "formula": "n_{v} = S_{v} / k", "subst": "{0} / {2}"},
    "scanline_span.interior": {"en": "The scan line y = {y} through {P} crosses {left} (left) and {right} (right)",
                               "vi": "Dòng quét y = {y} qua {P} cắt {left} (trái) và {right} (phải)",
                               "formula": "y = y_{P}"},
    "scanline_span.edge": {"en": "The scan line y = {y} through {P}: {P} lies on edge {edge}",
                           "vi": "Dòng quét y = {y} qua {P}: {P} nằm trên cạnh {edge}", "formula": "y = y_{P}"},
    "scanline_span.vertex": {"en": "The scan line y = {y} through {P}: {P} is vertex {v}",
                             "vi": "Dòng quét y = {y} qua {P}: {P} trùng với đỉnh {v}", "formula": "y = y_{P}"},
    "scanline_span.outside": {"en": "The scan line y = {y} through {P}: {P} lies outside the polygon",
                              "vi": "Dòng quét y = {y} qua {P}: {P} nằm ngoài đa giác", "formula": "y = y_{P}"},
    "edge_crossing_x": {"en": "Where the scan line y = {y} crosses edge {edge}",
                        "vi": "Giao điểm của dòng quét y = {y} với cạnh {edge}",
                        "formula": "{xs} = x_{U} + (x_{W} − x_{U}) (y − y_{U}) / (y_{W} − y_{U})",
                        "subst": "{0} + ({2} − {p0})·({y} − {p1})/({3} − {p1})"},
    "on_horizontal_edge": {"en": "The point lies on the horizontal edge {edge}", "vi": "Điểm nằm trên cạnh nằm ngang {edge}",
                           "formula": "{xs} = x_P"},
    "edge_interp_y": {"en": "Intensity on edge {edge} at the scan line ({side} end)",
                      "vi": "Cường độ trên cạnh {edge} tại dòng quét (đầu {side})",
                      "formula": "{label} = I_{U} (y − y_{W})/(y_{U} − y_{W}) + I_{W} (y_{U} − y)/(y_{U} − y_{W})",
                      "subst": "{p0} · ({tP} − {p3})/({2} − {p3}) + {p1} · ({2} − {tP})/({2} − {p3})"},
    "edge_interp_x": {"en": "Intensity along the horizontal edge {edge} (y₁ = y₂: interpolate by x)",
                      "vi": "Cường độ dọc cạnh nằm ngang {edge} (y₁ = y₂: nội suy theo x)",
                      "formula": "{label} = I_{U} (x − x_{W})/(x_{U} − x_{W}) + I_{W} (x_{U} − x)/(x_{U} − x_{W})",
                      "subst": "{p0} · ({tP} − {p3})/({2} − {p3}) + {p1} · ({2} − {tP})/({2} − {p3})"},
    "span_interp": {"en": "Intensity at the point, along the span (the slides' I6)",
                    "vi": "Cường độ tại điểm, nội suy dọc đoạn quét (I6 trong bài giảng)",
                    "formula": "I6 = I4 (x5 − x6)/(x5 − x4) + I5 (x6 − x4)/(x5 − x4)",
                    "subst": "{p0} · ({3} − {xP})/({3} − {p2}) + {p1} · ({xP} − {p2})/({3} − {p2})"},
    "gouraud_at_vertex": {"en": "The point is a vertex: its intensity is the vertex's",
                          "vi": "Điểm trùng với một đỉnh: cường độ bằng cường độ tại đỉnh", "formula": ""},
    "gouraud_on_edge": {"en": "The point lies on an edge: its intensity is the edge's",
                        "vi": "Điểm nằm trên một cạnh: cường độ bằng cường độ nội suy trên cạnh", "formula": ""},
    "gouraud_point": {"en": "Intensity at the point", "vi": "Cường độ tại điểm", "formula": ""},
    "degenerate_span_x": {"en": "The span shrinks to the point: x of its {side} end",
                          "vi": "Đoạn quét suy biến thành một điểm: hoành độ đầu {side}", "formula": ""},
    "degenerate_span_I": {"en": "The span shrinks to the point: intensity of its {side} end",
                          "vi": "Đoạn quét suy biến thành một điểm: cường độ đầu {side}", "formula": ""},
    "bilinear": {"en": "Bilinear interpolation in the axis-aligned rectangle",
                 "vi": "Nội suy song tuyến trong hình chữ nhật song song trục",
                 "formula": "I = (1−u)(1−v) I₀₀ + u(1−v) I₁₀ + (1−u)v I₀₁ + uv I₁₁"},
}

NOTES = {
    "mean_not_unit": {"en": "the slides' Σ/k = S/{0} has length |S|/{0} = {1} ≠ 1: it is not a unit vector, hence the division by |S|",
                      "vi": "Σ/k = S/{0} trong bài giảng có độ dài |S|/{0} = {1} ≠ 1: không phải véc tơ đơn vị, nên phải chia cho |S|"},
    "mean_kept_not_unit": {"en": "its length is |S|/{0} = {1} ≠ 1: not a unit vector, used as it is (convention vertex_normal = mean)",
                           "vi": "độ dài |S|/{0} = {1} ≠ 1: không phải véc tơ đơn vị, vẫn dùng như bài giảng (pháp tuyến đỉnh là trung bình Σ/k)"},
    "on_vertex": {"en": "{0} coincides with vertex {1}", "vi": "{0} trùng với đỉnh {1}"},
    "on_edge": {"en": "{0} lies on an edge: no span is needed", "vi": "{0} nằm trên cạnh: không cần đoạn quét"},
}

REASONS = {
    "point_outside": {"en": "{0} lies outside the polygon", "vi": "{0} nằm ngoài đa giác"},
    "vertex_normal_zero": {"en": "the face normals at vertex {0} cancel out: the sum is the zero vector",
                           "vi": "các pháp tuyến tại đỉnh {0} triệt tiêu nhau: tổng là véc tơ không"},
    "bilinear_needs_rectangle": {"en": "bilinear interpolation needs an axis-aligned rectangle",
                                 "vi": "nội suy song tuyến cần hình chữ nhật song song với trục toạ độ"},
}

CONVENTION = {
    ("vertex_normal", "normalized_sum"): {
        "en": "Vertex normal = normalize(Σ unit face normals) (the slides' Σ/k is not a unit vector).",
        "vi": "Pháp tuyến đỉnh = chuẩn hoá(Σ pháp tuyến đơn vị các mặt) (Σ/k trong bài giảng không phải véc tơ đơn vị)."},
    ("vertex_normal", "mean"): {
        "en": "Vertex normal = (Σ unit face normals)/k as in the slides, used without renormalizing.",
        "vi": "Pháp tuyến đỉnh = (Σ pháp tuyến đơn vị)/k như bài giảng, không chuẩn hoá lại."},
    ("interpolation", "scanline"): {
        "en": "Interpolation by the slides' scan-line formulas: I4, I5 on the two edges crossed, then I6 along the span.",
        "vi": "Nội suy theo dòng quét như bài giảng: I4, I5 trên hai cạnh bị cắt, rồi I6 dọc đoạn quét."},
    ("interpolation", "bilinear"): {
        "en": "Bilinear interpolation (axis-aligned rectangles only).",
        "vi": "Nội suy song tuyến (chỉ cho hình chữ nhật song song trục)."},
}
