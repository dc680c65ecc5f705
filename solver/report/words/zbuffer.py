"""Words of the depth-buffer topic (see solver.report.wording).

Terms of the slides: vùng đệm độ sâu (depth buffer, Depth(x, y)), vùng đệm khung (frame buffer,
Frame(x, y), which the slides write Fresh(x, y)), mặt phẳng (plane), độ sâu (depth), điểm ảnh (pixel), dòng quét
(scan line). The slides' "max" is printed +∞ where it is a value, and their "background" is
"nền" in Vietnamese.
"""

_TEST = {"<": "<", "<=": "≤"}

RULES: dict[str, dict[str, str]] = {
    "zb.plane_given": {"en": "Plane of surface {surface} (given)", "vi": "Mặt phẳng của mặt {surface} (cho trước)",
                    "formula": "Ax + By + Cz + D = 0: (A, B, C, D)"},
    "zb.plane_through": {"en": "Plane of surface {surface} through its vertices {p1}, {p2}, {p3}",
                      "vi": "Mặt phẳng chứa mặt {surface}, đi qua các đỉnh {p1}, {p2}, {p3}",
                      "formula": "(A, B, C) = N, D = −(A·x + B·y + C·z) at vertex {p1}",
                      "formula_vi": "(A, B, C) = N, D = −(A·x + B·y + C·z) tại đỉnh {p1}",
                      "subst": "{sub}"},
    "zb.dzdx": {"en": "Depth increment of {surface} along a scan line (x → x + 1)",
                     "vi": "Số gia độ sâu của mặt {surface} dọc dòng quét (x → x + 1)",
                     "formula": "Δz/Δx = −A/C", "subst": "{sub}"},
    "zb.dzdy": {"en": "Depth increment of {surface} from one scan line to the next (y → y + 1)",
                     "vi": "Số gia độ sâu của mặt {surface} khi chuyển sang dòng quét kế tiếp (y → y + 1)",
                     "formula": "Δz/Δy = −B/C", "subst": "{sub}"},
    "zb.depth_at_pixel": {"en": "Depth of surface {surface} at pixel ({x}, {y})",
                       "vi": "Độ sâu của mặt {surface} tại điểm ảnh ({x}; {y})",
                       "formula": "z = −(A·x + B·y + D)/C", "subst": "{sub}"},
    "zb.depth_outside": {"en": "Depth of surface {surface} at pixel ({x}, {y})",
                      "vi": "Độ sâu của mặt {surface} tại điểm ảnh ({x}; {y})", "formula": ""},
    "zb.buffers_init": {"en": "Initialize the depth buffer and the frame buffer, x = {xs}, y = {ys}",
                     "vi": "Khởi tạo vùng đệm độ sâu và vùng đệm khung, x = {xs}, y = {ys}",
                     "formula": "(Depth(x, y), Frame(x, y)) := (+∞, {background})",
                     "formula_vi": "(Depth(x, y), Frame(x, y)) := (+∞, nền)"},
    "zb.scan_line": {"en": "Surface {surface}, scan line y = {y}: depths at x = {xs}",
                  "vi": "Mặt {surface}, dòng quét y = {y}: độ sâu tại x = {xs}",
                  "formula": "at the first pixel x₀: z(x₀, y) = −(A·x₀ + B·y + D)/C, then z(x + 1, y) = z(x, y) + Δz/Δx",
                  "formula_vi": "tại điểm ảnh đầu x₀: z(x₀, y) = −(A·x₀ + B·y + D)/C, rồi z(x + 1, y) = z(x, y) + Δz/Δx",
                  "subst": "{sub}"},
    "zb.depth_table": {"en": "Depth buffer after all surfaces: Depth(x, y), rows y = {ys}, x = {xs}",
                    "vi": "Vùng đệm độ sâu sau khi xử lý mọi mặt: Depth(x, y), hàng y = {ys}, x = {xs}",
                    "formula": ""},
    "zb.frame_table": {"en": "Frame buffer after all surfaces: Frame(x, y), rows y = {ys}, x = {xs}",
                    "vi": "Vùng đệm khung sau khi xử lý mọi mặt: Frame(x, y), hàng y = {ys}, x = {xs}",
                    "formula": ""},
}

for _op, _sym in _TEST.items():
    RULES[f"zb.visible_at_pixel.{_op}"] = {
        "en": "Visible surface at pixel ({x}, {y}): the depth test in drawing order",
        "vi": "Mặt nhìn thấy tại điểm ảnh ({x}; {y}): so sánh độ sâu theo thứ tự vẽ",
        "formula": f"Depth := max; then for each surface in turn: if z {_sym} Depth: Depth := z, Frame := the surface",
        "formula_vi": f"Depth := max; lần lượt với mỗi mặt: nếu z {_sym} Depth thì Depth := z, Frame := mặt đó"}
    RULES[f"zb.depth_test_row.{_op}"] = {
        "en": "Depth test of {surface} on scan line y = {y} (the row of Frame after it)",
        "vi": "So sánh độ sâu của mặt {surface} trên dòng quét y = {y} (hàng Frame sau khi cập nhật)",
        "formula": f"if z {_sym} Depth(x, y): Depth(x, y) := z, Frame(x, y) := {{surface}}",
        "formula_vi": f"nếu z {_sym} Depth(x, y): Depth(x, y) := z, Frame(x, y) := {{surface}}"}
    RULES[f"zb.run.{_op}"] = {
        "en": "The depth-buffer algorithm over x = {xs}, y = {ys} ({n} pixels, summarized)",
        "vi": "Thuật toán vùng đệm độ sâu trên x = {xs}, y = {ys} ({n} điểm ảnh, tóm tắt)",
        "formula": f"for each surface, scan line and pixel: if z {_sym} Depth(x, y): Depth(x, y) := z, Frame(x, y) := surface",
        "formula_vi": f"với mỗi mặt, mỗi dòng quét, mỗi điểm ảnh: nếu z {_sym} Depth(x, y): Depth(x, y) := z, Frame(x, y) := mặt"}

NOTES: dict[str, dict[str, str]] = {
    "zb.plane_equation": {"en": "plane: {0}", "vi": "mặt phẳng: {0}"},
    "zb.incremental": {"en": "incremental form: z = z({0}, {1}) + {2} = {3} + {4} = {5}",
                          "vi": "theo công thức gia số: z = z({0}, {1}) + {2} = {3} + {4} = {5}"},
    "zb.pixel_trace": {"en": "{0}  (✓: Depth, Frame updated; ✗: unchanged; —: no depth here)",
                    "vi": "{0}  (✓: cập nhật Depth, Frame; ✗: giữ nguyên; —: mặt không có độ sâu tại đây)"},
    "zb.row_test": {"en": "{0}; now Depth(x, {1}) = {2}",
                 "vi": "{0}; lúc này Depth(x, {1}) = {3}"},
    "zb.depth_grid": {"en": "the table, rows by y:{0}", "vi": "bảng, theo hàng y:{0}"},
    "zb.frame_grid": {"en": "the table, rows by y (· = {1}):{0}", "vi": "bảng, theo hàng y (· = {1}):{0}"},
    "zb.table_summary": {"en": "{0} × {1} pixels: larger than 16 × 16, not drawn as a grid here",
                      "vi": "{0} × {1} điểm ảnh: lớn hơn 16 × 16, không vẽ thành bảng ở đây"},
    "zb.run_summary": {"en": "pixels covered, per surface in drawing order: {0}; pixels shown at the end: {1}",
                    "vi": "số điểm ảnh mỗi mặt phủ, theo thứ tự vẽ: {0}; số điểm ảnh hiển thị cuối cùng: {1}"},
}

REASONS: dict[str, dict[str, str]] = {
    "zb.edge_on_plane": {"en": "C = 0: the plane of {0} contains the viewing direction (seen edge-on), so z is not a function of x and y",
                      "vi": "C = 0: mặt phẳng của {0} song song với hướng nhìn, z không phải là hàm của x và y"},
    "zb.outside_surface": {"en": "pixel ({1}, {2}) is outside surface {0}",
                        "vi": "điểm ảnh ({1}; {2}) nằm ngoài mặt {0}"},
}

WARNINGS: dict[str, dict[str, str]] = {
    "zb.edge_on_surface": {"en": "surface {0} is seen edge-on (C = 0): it has no depth z(x, y) and draws nothing",
                        "vi": "mặt {0} song song với hướng nhìn (C = 0): không có độ sâu z(x, y) và không được vẽ"},
    "zb.no_pixels": {"en": "surface {0} covers no pixel of the raster",
                  "vi": "mặt {0} không phủ điểm ảnh nào của lưới"},
    "zb.tie_kept": {"en": "exact depth tie (z = Depth) between {1} and {2} at {4} pixel(s), {0}: with the test z < Depth, {2} (drawn first) is kept",
                       "vi": "độ sâu bằng nhau (z = Depth) giữa {1} và {2} tại {4} điểm ảnh, {3}: với phép so sánh z < Depth, giữ {2} (vẽ trước)"},
    "zb.tie_replaced": {"en": "exact depth tie (z = Depth) between {1} and {2} at {4} pixel(s), {0}: with the test z ≤ Depth, {1} (drawn later) replaces {2}",
                           "vi": "độ sâu bằng nhau (z = Depth) giữa {1} và {2} tại {4} điểm ảnh, {3}: với phép so sánh z ≤ Depth, {1} (vẽ sau) thay cho {2}"},
}

_COMMON = {
    "en": ("Plane Ax + By + Cz + D = 0, (A, B, C) = N = (v₂ − v₁) × (v₃ − v₁); depth z = −(Ax + By + D)/C, "
           "z(x + 1, y) = z − A/C, z(x, y + 1) = z − B/C. The viewer looks along +z: smaller z is nearer. "
           "Depth(x, y) starts at max (+∞), Frame(x, y) (the frame buffer; the slides write Fresh) at the background; pixel (x, y) is sampled at the point "
           "(x, y), and a point on a polygon's edge belongs to it. In a scan line's comparisons ✓ marks a pixel "
           "updated, ✗ one left unchanged. "),
    "vi": ("Mặt phẳng Ax + By + Cz + D = 0, (A, B, C) = N = (v₂ − v₁) × (v₃ − v₁); độ sâu z = −(Ax + By + D)/C, "
           "z(x + 1, y) = z − A/C, z(x, y + 1) = z − B/C. Người quan sát nhìn theo hướng +z: z càng nhỏ càng gần. "
           "Depth(x, y) khởi tạo bằng max (+∞), Frame(x, y) — vùng đệm khung (bài giảng ghi Fresh) — bằng màu nền; điểm ảnh (x, y) được lấy "
           "mẫu tại điểm (x, y), điểm nằm trên cạnh đa giác thuộc về đa giác đó. Khi so sánh trên một dòng quét, ✓ là "
           "điểm ảnh được cập nhật, ✗ là giữ nguyên. "),
}

CONVENTION: dict[tuple[str, object], dict[str, str]] = {
    ("depth_test", "<"): {
        "en": _COMMON["en"] + "Surfaces are drawn in the given order; one replaces the stored one iff z < Depth(x, y) "
                              "(the slides): on an exact tie the surface drawn first stays.",
        "vi": _COMMON["vi"] + "Các mặt được vẽ theo thứ tự đã cho; mặt mới thay mặt cũ khi và chỉ khi z < Depth(x, y) "
                              "(như bài giảng): khi độ sâu bằng nhau, mặt vẽ trước được giữ."},
    ("depth_test", "<="): {
        "en": _COMMON["en"] + "Surfaces are drawn in the given order; one replaces the stored one iff z ≤ Depth(x, y): "
                              "on an exact tie the surface drawn later wins.",
        "vi": _COMMON["vi"] + "Các mặt được vẽ theo thứ tự đã cho; mặt mới thay mặt cũ khi và chỉ khi z ≤ Depth(x, y): "
                              "khi độ sâu bằng nhau, mặt vẽ sau được chọn."},
}
