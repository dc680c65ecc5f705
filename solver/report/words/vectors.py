"""Words of the vectors topic (see solver.report.wording)."""

CONVENTION = {
    ("cross", "right_handed"): {
        "en": "Right-handed axes: a × b = (a₂b₃ − a₃b₂, −(a₁b₃ − a₃b₁), a₁b₂ − a₂b₁), the slides' 2×2 determinants.",
        "vi": "Hệ toạ độ bàn tay phải: a × b = (a₂b₃ − a₃b₂, −(a₁b₃ − a₃b₁), a₁b₂ − a₂b₁), theo các định thức 2×2 trong bài giảng."},
}

RULES = {
    "length": {"en": "Length of vector {v}", "vi": "Độ dài véc tơ {v}",
               "formula": "|{v}| = √(x² + y² + z²)"},
    "vector_sum": {"en": "Sum of the two vectors", "vi": "Cộng hai véc tơ",
                   "formula": "a + b = (a₁ + b₁, a₂ + b₂, a₃ + b₃)"},
    "dot": {"en": "Dot product", "vi": "Tích vô hướng", "formula": "a · b = a₁b₁ + a₂b₂ + a₃b₃"},
    "cross": {"en": "Cross product (right-handed axes)", "vi": "Tích có hướng (hệ toạ độ bàn tay phải)",
              "formula": "a × b = (a₂b₃ − a₃b₂, −(a₁b₃ − a₃b₁), a₁b₂ − a₂b₁)"},
    "cos_angle": {"en": "Cosine of the angle between a and b", "vi": "Cosin góc giữa a và b",
                  "formula": "cos θ = a · b / (|a| |b|)"},
    "angle_from_cos": {"en": "Angle in degrees", "vi": "Góc (độ)", "formula": "θ = arccos(cos(a, b)) · 180/π",
                       "unit": "°"},
}
