"""Words of the back-face topic (see solver.report.wording)."""

RULES: dict[str, dict[str, str]] = {
    # back-face ------------------------------------------------------------------
    "edge_vector": {"en": "Edge vector {from}{to}", "vi": "Véc tơ cạnh {from}{to}",
                    "formula": "{from}{to} = {to} − {from}", "subst": "{0} − {1}"},
    "face_normal_cross": {"en": "Normal of face {face} (cross product {a} × {b})",
                          "vi": "Véc tơ pháp tuyến của mặt {face} (tích có hướng {a} × {b})",
                          "formula": "N = {a} × {b}"},
    "face_normal": {"en": "Normal of face {face}", "vi": "Véc tơ pháp tuyến của mặt {face}",
                    "formula": "N = (v₂ − v₁) × (v₃ − v₁)"},
    "interior_point": {"en": "Interior reference point: the centroid of the solid's vertices",
                       "vi": "Điểm tham chiếu bên trong: trọng tâm các đỉnh của vật thể",
                       "formula": "c = (Σ vᵢ) / k"},
    "orient_outward": {"en": "Orient the normal of face {face} away from the interior",
                       "vi": "Định hướng pháp tuyến của mặt {face} ra phía ngoài vật thể",
                       "formula": "N := N if N · (v₁ − c) > 0, else −N",
                       "formula_vi": "N := N nếu N · (v₁ − c) > 0, ngược lại N := −N"},
    "view_vector_to_eye": {"en": "View vector of face {face}, from the face toward the eye",
                           "vi": "Véc tơ hướng nhìn của mặt {face}, từ mặt tới điểm nhìn",
                           "formula": "V = P − {v1}", "subst": "{0} − {1}"},
    "view_vector_from_eye": {"en": "View vector of face {face}, from the eye toward the face",
                             "vi": "Véc tơ hướng nhìn của mặt {face}, từ điểm nhìn tới mặt",
                             "formula": "V = {v1} − P", "subst": "{1} − {0}"},
    "view_vector_parallel_to_eye": {"en": "View vector (parallel view), toward the viewer",
                                    "vi": "Véc tơ hướng nhìn (chiếu song song), hướng về người quan sát",
                                    "formula": "V = −d", "subst": "−{0}"},
    "view_vector_parallel_from_eye": {"en": "View vector (parallel view), along the viewing direction",
                                      "vi": "Véc tơ hướng nhìn (chiếu song song), theo hướng nhìn",
                                      "formula": "V = d"},
    "backface_test.to_eye.edge_on": {"en": "Back-face test for face {face}", "vi": "Kiểm tra mặt sau cho mặt {face}",
                      "formula": "visible iff V · N ≥ 0 (the slides); V · N = 0: seen edge-on, still visible", "formula_vi": "nhìn thấy khi và chỉ khi V · N ≥ 0 (bài giảng); V · N = 0: mặt song song với tia nhìn, vẫn nhìn thấy"},
    "backface_test.to_eye.hidden": {"en": "Back-face test for face {face}", "vi": "Kiểm tra mặt sau cho mặt {face}",
                      "formula": "visible iff V · N > 0 (strict test)", "formula_vi": "nhìn thấy khi và chỉ khi V · N > 0 (kiểm tra chặt)"},
    "backface_test.to_eye.visible": {"en": "Back-face test for face {face}", "vi": "Kiểm tra mặt sau cho mặt {face}",
                      "formula": "visible iff V · N ≥ 0", "formula_vi": "nhìn thấy khi và chỉ khi V · N ≥ 0"},
    "backface_test.from_eye.edge_on": {"en": "Back-face test for face {face}", "vi": "Kiểm tra mặt sau cho mặt {face}",
                      "formula": "visible iff V · N ≤ 0; V · N = 0: seen edge-on, still visible", "formula_vi": "nhìn thấy khi và chỉ khi V · N ≤ 0; V · N = 0: mặt song song với tia nhìn, vẫn nhìn thấy"},
    "backface_test.from_eye.hidden": {"en": "Back-face test for face {face}", "vi": "Kiểm tra mặt sau cho mặt {face}",
                      "formula": "visible iff V · N < 0 (strict test)", "formula_vi": "nhìn thấy khi và chỉ khi V · N < 0 (kiểm tra chặt)"},
    "backface_test.from_eye.visible": {"en": "Back-face test for face {face}", "vi": "Kiểm tra mặt sau cho mặt {face}",
                      "formula": "visible iff V · N ≤ 0", "formula_vi": "nhìn thấy khi và chỉ khi V · N ≤ 0"},
    # the decision as one line after "V · N": 14 > 0 ⇒ mặt AED nhìn thấy
    "backface_decision": {"en": "{vn} ⇒ face {face} is {status}", "vi": "{vn} ⇒ mặt {face} {status}",
                          "formula": ""},
    "view_dot_normal": {"en": "V · N for face {face}", "vi": "Tích vô hướng V · N của mặt {face}",
                        "formula": "V · N = VₓNₓ + V_yN_y + V_zN_z"},
    "collect_faces": {"en": "Faces that are {which}", "vi": "Các mặt {which}", "formula": ""},
    "collect_flipped": {"en": "Faces whose vertex order was reversed", "vi": "Các mặt đã đảo thứ tự đỉnh",
                        "formula": ""},
}

NOTES: dict[str, dict[str, str]] = {
    "skipped_collinear": {"en": "the first three vertices are collinear: the first non-collinear triple is used",
                          "vi": "ba đỉnh đầu thẳng hàng: dùng bộ ba đỉnh không thẳng hàng đầu tiên"},
    "flipped_outward": {"en": "N pointed into the solid: reversed (the face was listed clockwise from outside)",
                        "vi": "N hướng vào trong vật thể: đã đảo chiều (mặt được liệt kê theo chiều kim đồng hồ nhìn từ ngoài)"},
    "degenerate_face": {"en": "face {0} has no normal: it is degenerate and cannot be tested",
                        "vi": "mặt {0} không có véc tơ pháp tuyến: mặt suy biến, không kiểm tra được"},
    "edge_on_face.edge_on": {"en": "V · N = 0: face {0} is seen exactly edge-on; by the slides' V · N ≥ 0 it counts as visible",
                             "vi": "V · N = 0: mặt {0} song song với tia nhìn; theo điều kiện V · N ≥ 0 của bài giảng, mặt được coi là nhìn thấy"},
    "edge_on_face.hidden": {"en": "V · N = 0: face {0} is seen exactly edge-on; the strict test counts it as hidden",
                            "vi": "V · N = 0: mặt {0} song song với tia nhìn; theo kiểm tra chặt, mặt bị coi là khuất"},
    "edge_on_face.visible": {"en": "V · N = 0: face {0} is seen exactly edge-on; it counts as visible",
                             "vi": "V · N = 0: mặt {0} song song với tia nhìn; mặt được coi là nhìn thấy"},
}

WARNINGS: dict[str, dict[str, str]] = {
    "normal_inward": {"en": "the normal of face {0} points into the solid: its vertices are listed clockwise seen from outside (use orientation = \"outward\" to re-orient)",
                      "vi": "pháp tuyến của mặt {0} hướng vào trong vật thể: các đỉnh được liệt kê theo chiều kim đồng hồ nhìn từ ngoài (muốn dùng mặt này như mặt ngoài thì phải định hướng lại pháp tuyến ra phía ngoài)"},
    "eye_inside": {"en": "the eye is inside the solid: every face is seen from its inner side, so back-face removal does not apply",
                   "vi": "điểm nhìn nằm bên trong vật thể: mọi mặt đều được nhìn từ phía trong, thuật toán loại bỏ mặt sau không áp dụng được"},
    "orientation_unknown": {"en": "the plane of face {0} passes through the interior reference point: its outward side cannot be told",
                            "vi": "mặt phẳng của mặt {0} đi qua điểm tham chiếu bên trong: không xác định được phía ngoài"},
}

CONVENTION: dict[tuple[str, object], dict[str, str]] = {
    ("orientation", "as_listed"): {
        "en": "Face normal N = (v₂ − v₁) × (v₃ − v₁), vertices in the listed order (the slides' 12 × 13).",
        "vi": "Véc tơ pháp tuyến N = (v₂ − v₁) × (v₃ − v₁), các đỉnh theo thứ tự đã cho (12 × 13 trong bài giảng)."},
    ("orientation", "outward"): {
        "en": "Face normals are re-oriented to point out of the solid; flipped faces are reported.",
        "vi": "Pháp tuyến các mặt được định hướng ra ngoài vật thể; các mặt bị đảo được liệt kê."},
    ("view_vector", "to_eye"): {
        "en": "View vector V = P − v₁, from the face toward the eye (parallel view: V = −direction).",
        "vi": "Véc tơ hướng nhìn V = P − v₁, từ mặt tới điểm nhìn (chiếu song song: V = −hướng nhìn)."},
    ("view_vector", "from_eye"): {
        "en": "View vector V = v₁ − P, from the eye toward the face: visible iff V · N ≤ 0.",
        "vi": "Véc tơ hướng nhìn V = v₁ − P, từ điểm nhìn tới mặt: nhìn thấy khi V · N ≤ 0."},
    ("edge_on", "edge_on"): {
        "en": "A face with V · N = 0 (the slides' cos θ ≥ 0 includes it) is visible and is also listed as seen edge-on.",
        "vi": "Mặt có V · N = 0 (điều kiện cos θ ≥ 0 của bài giảng gồm cả trường hợp này) vẫn nhìn thấy và được liệt kê thêm là song song với tia nhìn."},
    ("edge_on", "hidden"): {
        "en": "Strict test (Hearn & Baker): a face with V · N = 0 is hidden.",
        "vi": "Kiểm tra chặt (Hearn & Baker): mặt có V · N = 0 bị coi là khuất."},
    ("edge_on", "visible"): {
        "en": "A face with V · N = 0 counts as visible (the slides' ≥).",
        "vi": "Mặt có V · N = 0 được coi là nhìn thấy (dấu ≥ trong bài giảng)."},
}


