"""Named wrong rules: each is the solver run with one wrong step (a convention flipped,
or a ``mistake`` the topic code knows). An answer that equals what a wrong rule gives
earns that rule's feedback: the student sees which step went wrong, not just "wrong".
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Mistake:
    name: str
    conventions: tuple          # (name, value) pairs passed to solve(conventions=...)
    vi: str
    en: str
    per_part: tuple = ()        # (part, vi, en): the wording for a part that has its own quantity
    slides: bool = False        # the slides' own formula, read as written: worth [grading] slides_credit

    def text(self, lang: str, part: str) -> str:
        """The feedback, naming the quantity of ``part`` when the rule words it per part."""
        from ..report.mathtext import plain_symbols      # feedback is plain text: N tại M, not N_M
        for name, vi, en in self.per_part:
            if name == part:
                return plain_symbols(vi if lang == "vi" else en, lang)
        return plain_symbols(self.vi if lang == "vi" else self.en, lang)

    def applies_to(self, problem) -> bool:
        """A convention-flip mistake is no mistake when the problem already uses that convention."""
        return any(problem.conventions.get(k) != v for k, v in self.conventions)


def _m(name, vi, en, per_part=(), slides=False, **conv):
    conv = conv or {"mistake": name}
    return Mistake(name, tuple(conv.items()), vi, en, tuple(per_part), slides)


MISTAKES: dict[str, tuple[Mistake, ...]] = {
    "vectors": (
        _m("length_squared", "Quên lấy căn bậc hai: |v| = √(x² + y² + z²), không phải x² + y² + z².",
           "You forgot the square root: |v| = √(x² + y² + z²), not x² + y² + z²."),
        _m("cos_unnormalized", "Quên chia cho |a||b|: cos θ = a·b / (|a| |b|).",
           "You forgot to divide by |a||b|: cos θ = a·b / (|a| |b|)."),
        _m("degrees_as_radians", "Góc đang tính bằng radian; câu hỏi cần độ (nhân 180/π).",
           "That angle is in radians; the question asks for degrees (multiply by 180/π)."),
        _m("cross_reversed", "Thứ tự tích có hướng bị đảo: đã tính b × a = −(a × b); câu hỏi là a × b.",
           "The cross product is in the wrong order: you computed b × a = −(a × b); the question asks for a × b."),
    ),
    "backface": (
        _m("reversed_order", "Thứ tự đỉnh bị đảo: N = 12 × 13 theo thứ tự đỉnh đã cho (bạn đã tính 13 × 12).",
           "Reversed vertex order: N = 12 × 13 in the listed order (you computed 13 × 12)."),
        _m("from_eye_with_ge", "V lấy từ mắt tới mặt nhưng vẫn dùng V·N ≥ 0: với V = v₁ − P phép thử đổi chiều (V·N ≤ 0).",
           "V taken from the eye to the face with the V·N ≥ 0 test: with V = v₁ − P the test flips (V·N ≤ 0)."),
        _m("eye_as_view", "V phải là P − v₁ (từ mặt tới mắt), không phải toạ độ của P.",
           "V must be P − v₁ (from the face to the eye), not P's coordinates."),
        _m("sign_misread", "Đọc nhầm dấu của V·N: mặt nhìn thấy khi V·N ≥ 0 và khuất khi V·N < 0.",
           "The sign of V·N was misread: a face is visible when V·N ≥ 0 and hidden when V·N < 0."),
    ),
    "lambert": (
        _m("unnormalized_normal", "Pháp tuyến chưa chuẩn hoá: cos θ = N·L / (|N| |L|).",
           "Unnormalized normal: cos θ = N·L / (|N| |L|)."),
        _m("reversed_order", "Thứ tự đỉnh bị đảo: N = AB × AC (bạn đã tính AC × AB).",
           "Reversed vertex order: N = AB × AC (you computed AC × AB)."),
        _m("missing_attenuation", "Thiếu hệ số 1/d² cho nguồn sáng điểm.",
           "Missing the 1/d² attenuation of the point light.", attenuation="none"),
        _m("unclamped", "cos θ < 0 (nguồn sáng phía sau mặt) phải lấy bằng 0: max(0, cos θ).",
           "A negative cos θ (light behind the surface) contributes 0: max(0, cos θ).", clamp=False),
        _m("light_reversed", "L lấy theo chiều tia sáng (cách viết trong bài giảng); L phải hướng từ mặt tới nguồn sáng.",
           "L was taken along the rays (the slides' wording); L points from the surface toward the light.",
           light_vector="along_rays"),
        _m("unnormalized_light", "L chưa chuẩn hoá: L = ℓ/|ℓ| là véc tơ đơn vị (cos θ = N·ℓ / (|N| |ℓ|)).",
           "L was not normalized: L = ℓ/|ℓ| is a unit vector (cos θ = N·ℓ / (|N| |ℓ|))."),
        _m("no_ambient", "Thiếu thành phần môi trường Ia·ka: I = Ia·ka + Σ Ij·kd·cos θj.",
           "The ambient term Ia·ka is missing: I = Ia·ka + Σ Ij·kd·cos θj."),
    ),
    "gouraud": (
        _m("mean_normal", "Công thức Σ/k của bài giảng: trung bình các pháp tuyến đơn vị không phải véc tơ đơn vị, cần chuẩn hoá lại.",
           "The slides' formula Σ/k: the average of unit normals is not a unit vector; renormalize it.",
           slides=True, vertex_normal="mean"),
        _m("swapped_weights", "Trọng số bị đảo: đỉnh gần hơn phải có trọng số lớn hơn (I4 = I1 (y4 − y2)/(y1 − y2) + …).",
           "Swapped weights: the nearer vertex gets the larger weight (I4 = I1 (y4 − y2)/(y1 − y2) + …)."),
        _m("unnormalized_normal", "Pháp tuyến chưa chuẩn hoá: cần pháp tuyến đơn vị của các mặt trước khi cộng, và pháp tuyến đỉnh đơn vị khi tính cos θ.",
           "Unnormalized normals: use unit face normals before summing, and a unit vertex normal in cos θ."),
        _m("unclamped", "cos θ < 0 phải lấy bằng 0.", "A negative cos θ contributes 0.", clamp=False),
        _m("no_ambient", "Thiếu thành phần môi trường Ia·ka trong cường độ tại đỉnh.",
           "The ambient term Ia·ka is missing from the vertex intensities."),
    ),
    "phong": (
        _m("ratio_as_weight", "Theo cách viết của bài giảng, tỉ số AP/PD được dùng làm trọng số: trọng số của A là PD/AD = 1/(1 + AP/PD).",
           "As the slides write it, the ratio AP/PD was used as the weight: the weight of A is PD/AD = 1/(1 + AP/PD).",
           per_part=(("n", "Theo cách viết của bài giảng, tỉ số BQ/QC được dùng làm trọng số: trọng số của B là QC/BC = 1/(1 + BQ/QC).",
                      "As the slides write it, the ratio BQ/QC was used as the weight: the weight of B is QC/BC = 1/(1 + BQ/QC)."),
                     ("x", "Theo cách viết của bài giảng, tỉ số MP/MQ được dùng làm trọng số: trọng số của P là MQ/PQ = 1/(1 + MP/MQ).",
                      "As the slides write it, the ratio MP/MQ was used as the weight: the weight of P is MQ/PQ = 1/(1 + MP/MQ).")),
           slides=True),
        _m("slides_typo", "Theo lỗi đánh máy trong bài giảng (x n N tại A): số hạng đầu phải là x m N tại A.",
           "You followed the slides' typo (x n N at A): the first term is x m N at A."),
        _m("no_renormalize", "Pháp tuyến nội suy tại M chưa được chuẩn hoá lại trước khi tính cos θ.",
           "The normal interpolated at M was not renormalized before computing cos θ."),
        _m("unnormalized_normal", "Pháp tuyến đỉnh chưa chuẩn hoá trước khi nội suy.",
           "The vertex normals were not normalized before interpolating."),
        _m("gouraud_for_phong", "Đây là giá trị của phương pháp Gouraud (nội suy cường độ); Phong nội suy pháp tuyến rồi mới tính I.",
           "That is the Gouraud value (intensities interpolated); Phong interpolates the normal, then computes I."),
        _m("no_ambient", "Thiếu thành phần môi trường Ia·ka: I = Ia·ka + Σ Ij·kd·cos θj.",
           "The ambient term Ia·ka is missing: I = Ia·ka + Σ Ij·kd·cos θj."),
    ),
    "zbuffer": (
        _m("larger_z_nearer", "Quy ước: z nhỏ hơn là gần hơn (vùng đệm độ sâu khởi tạo bằng max, thay khi z < Depth(x, y)).",
           "Convention: smaller z is nearer (the depth buffer starts at max; replace when z < Depth(x, y))."),
        _m("increment_sign", "Sai dấu số gia: z(x + 1, y) = z − A/C và z(x, y + 1) = z − B/C.",
           "Wrong sign of the increment: z(x + 1, y) = z − A/C and z(x, y + 1) = z − B/C."),
        _m("no_depth_test", "Thiếu phép so sánh độ sâu: mặt vẽ sau không phải lúc nào cũng che mặt vẽ trước.",
           "The depth test is missing: the surface drawn last does not always hide the earlier ones."),
    ),
    "depthsort": (
        _m("key_order_only", "Chỉ sắp theo khoá độ sâu là chưa đủ: cần các phép kiểm tra chồng lấp (và chia cắt).",
           "Sorting by the depth key alone is not enough: the overlap tests (and splits) are needed."),
        _m("nearest_first", "Thứ tự vẽ của thuật toán người thợ sơn là từ xa đến gần (z giảm dần), không phải từ gần đến xa.",
           "The painter's order is far to near (decreasing z), not near to far."),
        _m("max_key", "Khoá độ sâu của bài là z trung bình (bài giảng), không phải z lớn nhất.",
           "This problem's depth key is the average z (the slides), not the largest z.", sort_key="max"),
        _m("average_key", "Khoá độ sâu của bài là z lớn nhất (Newell), không phải z trung bình.",
           "This problem's depth key is the largest z (Newell), not the average z.", sort_key="average"),
    ),
}


def mistakes_for(problem) -> tuple[Mistake, ...]:
    return tuple(m for m in MISTAKES.get(problem.topic, ()) if m.applies_to(problem))
