"""Words of the Phong topic (see solver.report.wording)."""

RULES = {
    "given_weight": {"en": "Weight {w} as given", "vi": "Trọng số {w} cho trước", "formula": ""},
    "weight_from_segment_ratio": {"en": "Weight {w} from the slides' segment ratio r (AP/PD = r ⇒ weight of A = 1/(1 + r))",
                                  "vi": "Trọng số {w} từ tỉ số đoạn r trong bài giảng (AP/PD = r ⇒ trọng số của A = 1/(1 + r))",
                                  "formula": "{w} = 1 / (1 + r)", "subst": "1 / (1 + {0})"},
    "weight_on_edge_y": {"en": "Weight {w} of {U} on edge {U}{W} at the scan line",
                         "vi": "Trọng số {w} của {U} trên cạnh {U}{W} tại dòng quét",
                         "formula": "{w} = {X}{W}/{U}{W} = (y_M − y_{W}) / (y_{U} − y_{W})",
                         "subst": "({0} − {p2}) / ({1} − {p2})"},
    "weight_on_edge_x": {"en": "Weight {w} of {U} on the horizontal edge {U}{W}",
                         "vi": "Trọng số {w} của {U} trên cạnh nằm ngang {U}{W}",
                         "formula": "{w} = {X}{W}/{U}{W} = (x_M − x_{W}) / (x_{U} − x_{W})",
                         "subst": "({0} − {p2}) / ({1} − {p2})"},
    "weight_between": {"en": "Weight x of P between P and Q (x = MQ/PQ)", "vi": "Trọng số x của P trên đoạn PQ (x = MQ/PQ)",
                       "formula": "x = MQ/PQ = (x_Q − x_M) / (x_Q − x_P)", "subst": "({0} − {p1}) / ({0} − {p2})"},
    "weight_on_scanline": {"en": "Weight", "vi": "Trọng số", "formula": ""},
    "normal_interp": {"en": "Interpolated normal at {X}", "vi": "Véc tơ pháp tuyến nội suy tại {X}",
                      "formula": "N_{X} = {w} {u} + (1 − {w}) {v}", "subst": "{p0}·{p1} + (1 − {p0})·{p2}"},
    "unit_interpolated_normal": {"en": "Renormalize the interpolated normal", "vi": "Chuẩn hoá véc tơ pháp tuyến nội suy",
                                 "formula": "n̂_M = N_M / |N_M|", "subst": "{0} / |{0}|"},
    "position_interp": {"en": "Position on the surface (same weights)", "vi": "Vị trí trên mặt (cùng trọng số)",
                        "formula": ""},
    "viewer_unit": {"en": "Unit vector toward the viewer", "vi": "Véc tơ đơn vị hướng tới người quan sát",
                    "formula": "V = v / |v|"},
    "viewer_unit_position": {"en": "Unit vector from M toward the viewer", "vi": "Véc tơ đơn vị từ M tới người quan sát",
                             "formula": "V = (E − M) / |E − M|"},
    "reflect": {"en": "Reflected direction of light {j}", "vi": "Hướng phản xạ của nguồn sáng {j}",
                "formula": "R = 2 (n̂ · L) n̂ − L"},
    "reflect_dot_viewer": {"en": "Dot product of the reflected direction of light {j} with V",
                           "vi": "Tích vô hướng của hướng phản xạ của nguồn sáng {j} với V",
                           "formula": "R · V = RₓVₓ + R_yV_y + R_zV_z"},
    "specular_term": {"en": "Specular term of light {j}", "vi": "Thành phần phản xạ gương của nguồn sáng {j}",
                      "formula": "k_s I_j max(0, R · V)ˢ", "subst": "{p0} · {p1} · ({2})^{3}"},
    "intensity_interp": {"en": "Gouraud intensity at {X}, for comparison (same weights)",
                         "vi": "Cường độ Gouraud tại {X} để so sánh (cùng trọng số)",
                         "formula": "{sym} = {w} I_{U} + (1 − {w}) I_{W}", "subst": "{p0}·{p1} + (1 − {p0})·{p2}"},
}

NOTES = {
    "m_on_vertex": {"en": "M is a vertex: the weight is 1", "vi": "M trùng với một đỉnh: trọng số bằng 1"},
    "m_on_edge": {"en": "M lies on an edge: P = Q = M, x = 1", "vi": "M nằm trên cạnh: P = Q = M, x = 1"},
    "specular_light_behind": {"en": "light {0} is behind the surface: no highlight",
                              "vi": "nguồn sáng {0} ở phía sau mặt: không có phản xạ gương"},
    "specular_away": {"en": "R · V ≤ 0: the reflection of light {0} points away from the viewer",
                      "vi": "R · V ≤ 0: tia phản xạ của nguồn sáng {0} không hướng về người quan sát"},
}

REASONS = {
    "interpolated_normal_zero": {"en": "the interpolated normal is the zero vector (the vertex normals cancel): no direction to shade with",
                                 "vi": "véc tơ pháp tuyến nội suy là véc tơ không (các pháp tuyến đỉnh triệt tiêu): không tô bóng được"},
    "zero_weight": {"en": "the weight is 0: the segment ratio is undefined", "vi": "trọng số bằng 0: tỉ số đoạn không xác định"},
    "ratio_minus_one": {"en": "the segment ratio {0} = −1 puts the point at infinity: 1/(1 + r) is undefined",
                        "vi": "tỉ số đoạn {0} = −1 đưa điểm ra vô cùng: 1/(1 + r) không xác định"},
    "zero_viewer": {"en": "the viewer direction is the zero vector", "vi": "hướng nhìn là véc tơ không"},
}

WARNINGS = {
    "weight_outside": {"en": "weight {0} is outside [0, 1]: the point lies outside its segment (extrapolation)",
                       "vi": "trọng số {0} nằm ngoài [0, 1]: điểm nằm ngoài đoạn thẳng (ngoại suy)"},
}

CONVENTION = {
    ("phong_ratios", "weights"): {
        "en": "m, n, x are weights (errata): m = PD/AD is the weight of A in N_P = m N_A + (1 − m) N_D; x = MQ/PQ.",
        "vi": "m, n, x là trọng số (đính chính): m = PD/AD là trọng số của A trong N_P = m N_A + (1 − m) N_D; x = MQ/PQ."},
    ("phong_ratios", "segment_ratios"): {
        "en": "m, n, x are the slides' segment ratios AP/PD, BQ/QC, MP/MQ: the weights are 1/(1 + ratio).",
        "vi": "m, n, x là tỉ số đoạn AP/PD, BQ/QC, MP/MQ như bài giảng: trọng số là 1/(1 + tỉ số)."},
}
