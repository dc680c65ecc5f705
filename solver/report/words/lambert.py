"""Words of the Lambert topic, shared by Gouraud and Phong (see solver.report.wording)."""

RULES = {
    "given_normal": {"en": "Normal given by the problem", "vi": "Véc tơ pháp tuyến cho trước", "formula": ""},
    "face_centroid": {"en": "Surface point where the point lights are evaluated: the face's centroid",
                      "vi": "Điểm trên mặt để tính nguồn sáng điểm: trọng tâm của mặt",
                      "formula": "P = (Σ vᵢ) / k"},
    "normal_length": {"en": "Length of the normal{of}", "vi": "Độ dài véc tơ pháp tuyến{of}",
                      "formula": "|N{sub}| = √(Nₓ² + N_y² + N_z²)"},
    "unit_normal": {"en": "Unit normal{of}", "vi": "Véc tơ pháp tuyến đơn vị{of}",
                    "formula": "n̂{sub} = N{sub} / |N{sub}|", "subst": "{0} / {p1}"},
    "unit_normal_of_zero": {"en": "Unit normal{of}", "vi": "Véc tơ pháp tuyến đơn vị{of}",
                            "formula": "n̂{sub} = N{sub} / |N{sub}|"},
    "unit_normal_already": {"en": "The normal{of} is already a unit vector (|N{sub}| = 1): nothing to normalize",
                            "vi": "Véc tơ pháp tuyến{of} đã là véc tơ đơn vị (|N{sub}| = 1): không cần chuẩn hoá",
                            "formula": "n̂{sub} = N{sub}"},
    "light_direction_length": {"en": "Length of the direction ℓ of light {j}",
                               "vi": "Độ dài véc tơ hướng ℓ của nguồn sáng {j}",
                               "formula": "|ℓ| = √(ℓₓ² + ℓ_y² + ℓ_z²)"},
    "light_unit_direction": {"en": "Unit vector toward light {j} (far light: its direction)",
                             "vi": "Véc tơ đơn vị hướng tới nguồn sáng {j} (nguồn ở xa: theo hướng đã cho)",
                             "formula": "L = ℓ / |ℓ|", "subst": "{0} / {p1}"},
    "light_unit_along_rays": {"en": "Unit vector toward light {j}: opposite to the rays' direction",
                              "vi": "Véc tơ đơn vị hướng tới nguồn sáng {j}: ngược hướng tia sáng",
                              "formula": "L = −ℓ / |ℓ|", "subst": "−{0} / {p1}"},
    "to_point_light": {"en": "Vector from the surface point to point light {j}",
                       "vi": "Véc tơ từ điểm trên mặt tới nguồn sáng điểm {j}",
                       "formula": "PS = S − P", "subst": "{0} − {1}"},
    "light_distance": {"en": "Distance to light {j}", "vi": "Khoảng cách tới nguồn sáng {j}",
                       "formula": "d = |S − P|"},
    "light_unit_point": {"en": "Unit vector toward light {j}", "vi": "Véc tơ đơn vị hướng tới nguồn sáng {j}",
                         "formula": "L = PS / d", "subst": "{0} / {p1}"},
    "cos_incidence": {"en": "Cosine of the angle of incidence of light {j}",
                      "vi": "Cosin góc tới của nguồn sáng {j}",
                      "formula": "cos θ = n̂ · L"},
    "normal_dot_light": {"en": "Dot product of N with the direction ℓ toward light {j}",
                         "vi": "Tích vô hướng của N với hướng ℓ tới nguồn sáng {j}",
                         "formula": "N · ℓ = Nₓℓₓ + N_yℓ_y + N_zℓ_z"},
    "normal_dot_light_along_rays": {"en": "Dot product of N with −ℓ, the direction toward light {j}",
                                    "vi": "Tích vô hướng của N với −ℓ, hướng tới nguồn sáng {j}",
                                    "formula": "N · (−ℓ) = −(Nₓℓₓ + N_yℓ_y + N_zℓ_z)"},
    "normal_dot_point_light": {"en": "Dot product of N with PS, toward point light {j}",
                               "vi": "Tích vô hướng của N với PS, hướng tới nguồn sáng điểm {j}",
                               "formula": "N · PS = Nₓ PSₓ + N_y PS_y + N_z PS_z"},
    "cos_ratio": {"en": "Cosine of the angle of incidence of light {j}", "vi": "Cosin góc tới của nguồn sáng {j}",
                  "formula": "cos θ = N · ℓ / (|N| |ℓ|)", "subst": "{p0} / ({1} · {2})"},
    "cos_ratio_along_rays": {"en": "Cosine of the angle of incidence of light {j}", "vi": "Cosin góc tới của nguồn sáng {j}",
                             "formula": "cos θ = N · (−ℓ) / (|N| |ℓ|)", "subst": "{p0} / ({1} · {2})"},
    "cos_ratio_point": {"en": "Cosine of the angle of incidence of light {j}", "vi": "Cosin góc tới của nguồn sáng {j}",
                        "formula": "cos θ = N · PS / (|N| d)", "subst": "{p0} / ({1} · {2})"},
    "diffuse_directional_clamped": {"en": "Diffuse term of light {j}", "vi": "Thành phần khuếch tán của nguồn sáng {j}",
                                    "formula": "I_j k_d max(0, cos θ)", "subst": "{p0} · {p1} · max(0, {2})"},
    "diffuse_directional": {"en": "Diffuse term of light {j} (not clamped)",
                            "vi": "Thành phần khuếch tán của nguồn sáng {j} (không chặn dưới)",
                            "formula": "I_j k_d cos θ", "subst": "{p0} · {p1} · {p2}"},
    "diffuse_point_clamped": {"en": "Diffuse term of light {j}, attenuated by 1/d²",
                              "vi": "Thành phần khuếch tán của nguồn sáng {j}, suy giảm theo 1/d²",
                              "formula": "I_j k_d max(0, cos θ) / d²", "subst": "{p0} · {p1} · max(0, {2}) / ({3})²"},
    "diffuse_point": {"en": "Diffuse term of light {j}, attenuated by 1/d² (not clamped)",
                      "vi": "Thành phần khuếch tán của nguồn sáng {j}, suy giảm theo 1/d² (không chặn dưới)",
                      "formula": "I_j k_d cos θ / d²", "subst": "{p0} · {p1} · {p2} / ({3})²"},
    "ambient_term": {"en": "Ambient term", "vi": "Thành phần ánh sáng môi trường",
                     "formula": "I_a k_a", "subst": "{p0} · {p1}"},
    "intensity_sum": {"en": "Intensity", "vi": "Cường độ sáng",
                      "formula": "I = I_a k_a + Σ_j I_j k_d cos θ_j / d_j²"},
    "intensity_sum_specular": {"en": "Intensity, with the specular term", "vi": "Cường độ sáng, có thành phần phản xạ gương",
                               "formula": "I = I_a k_a + Σ_j (I_j k_d cos θ_j + k_s I_j (R_j · V)ˢ) / d_j²"},
}

NOTES = {
    "light_perpendicular": {"en": "cos θ = 0: light {0} grazes the surface and adds nothing",
                            "vi": "cos θ = 0: nguồn sáng {0} chiếu song song với mặt, không đóng góp"},
    "light_behind_clamped": {"en": "cos θ < 0: light {0} is behind the surface; clamped to 0 by convention",
                             "vi": "cos θ < 0: nguồn sáng {0} ở phía sau mặt; lấy bằng 0 theo quy ước"},
    "light_behind_unclamped": {"en": "cos θ < 0: light {0} is behind the surface; kept negative (clamp = false)",
                               "vi": "cos θ < 0: nguồn sáng {0} ở phía sau mặt; giữ giá trị âm (đề bài không chặn dưới cosin âm)"},
}

_WITHOUT = {
    "no_ambient": {"en": "no I_a k_a term: the problem gives no ambient light",
                   "vi": "không có số hạng I_a k_a: đề bài không cho ánh sáng môi trường"},
    "no_d2_far": {"en": "no division by d²: the lights are far away (only their direction is given)",
                  "vi": "không chia cho d²: nguồn sáng ở xa (chỉ cho hướng)"},
    "no_d2_none": {"en": "no division by d²: no distance attenuation, by convention",
                   "vi": "không chia cho d²: theo quy ước không suy giảm theo khoảng cách"},
}
# the note on the final I: which terms of the general formula are absent, and why
for _parts in (["no_ambient"], ["no_d2_far"], ["no_d2_none"], ["no_ambient", "no_d2_far"], ["no_ambient", "no_d2_none"]):
    NOTES["I_without." + "+".join(_parts)] = {lang: "; ".join(_WITHOUT[p][lang] for p in _parts) for lang in ("vi", "en")}

REASONS = {
    "zero_light_direction": {"en": "light {0} has the zero vector as its direction",
                             "vi": "hướng của nguồn sáng {0} là véc tơ không"},
    "light_at_surface": {"en": "point light {0} lies on the surface point: the distance is 0",
                         "vi": "nguồn sáng điểm {0} trùng với điểm trên mặt: khoảng cách bằng 0"},
}

CONVENTION = {
    ("light_vector", "toward_light"): {
        "en": "L is the unit vector from the surface toward the light (the slides' \"reflected ray\" corrected); a far light's direction points toward it.",
        "vi": "L là véc tơ đơn vị từ mặt hướng tới nguồn sáng (sửa \"tia phản xạ\" trong bài giảng); hướng của nguồn ở xa chỉ về phía nguồn."},
    ("light_vector", "along_rays"): {
        "en": "A far light's direction is the direction its rays travel: L = −direction / |direction|.",
        "vi": "Hướng của nguồn ở xa là hướng truyền của tia sáng: L = −hướng / |hướng|."},
    ("clamp", True): {
        "en": "A negative cosine (light behind the surface) contributes 0: max(0, cos θ).",
        "vi": "Cosin âm (nguồn sáng phía sau mặt) không đóng góp: max(0, cos θ)."},
    ("clamp", False): {
        "en": "Negative cosines are kept (not clamped).",
        "vi": "Giữ nguyên cosin âm (không chặn dưới)."},
    ("attenuation", "inverse_square"): {
        "en": "Point lights are attenuated by 1/d²; far (directional) lights are not.",
        "vi": "Nguồn sáng điểm suy giảm theo 1/d²; nguồn ở xa (định hướng) không suy giảm."},
    ("attenuation", "none"): {
        "en": "No distance attenuation.",
        "vi": "Không suy giảm theo khoảng cách."},
}
