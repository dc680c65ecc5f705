"""The grader's feedback, in Vietnamese and English."""

from __future__ import annotations

FEEDBACK: dict[str, dict[str, str]] = {
    "correct": {"en": "correct", "vi": "đúng"},
    "correct_exact": {"en": "correct (exact)", "vi": "đúng (chính xác)"},
    "correct_multiple": {"en": "correct: any positive multiple of the normal is a normal",
                         "vi": "đúng: mọi bội dương của véc tơ pháp tuyến đều là véc tơ pháp tuyến"},
    "opposite_orientation": {"en": "opposite orientation: this normal points the other way (check the vertex order)",
                             "vi": "ngược hướng: véc tơ pháp tuyến này hướng ngược lại (kiểm tra thứ tự đỉnh)"},
    "wrong": {"en": "incorrect", "vi": "sai"},
    "wrong_value": {"en": "incorrect: expected {expected}", "vi": "sai: đáp số là {expected}"},
    "too_few_digits": {"en": "right value, but give more significant figures (relative tolerance {rtol})",
                       "vi": "giá trị đúng nhưng cần thêm chữ số có nghĩa (sai số tương đối {rtol})"},
    "digits_wrong": {"en": "the digits you wrote are not all right: expected {expected}",
                     "vi": "các chữ số đã viết chưa đúng hết: đáp số là {expected}"},
    "exact_required": {"en": "right value, but this part asks for the exact form, e.g. {expected}",
                       "vi": "giá trị đúng nhưng câu này yêu cầu dạng chính xác, ví dụ {expected}"},
    "undefined_expected": {"en": "this quantity is undefined: {reason}", "vi": "đại lượng này không xác định: {reason}"},
    "undefined_given": {"en": "this quantity exists: expected {expected}", "vi": "đại lượng này xác định: đáp số là {expected}"},
    "wrong_dims": {"en": "expected a vector of {n} components", "vi": "cần véc tơ có {n} thành phần"},
    "component_wrong": {"en": "component {i} is wrong: expected {expected}", "vi": "thành phần thứ {i} sai: đáp số là {expected}"},
    "set_partial": {"en": "missing: {missing}; extra: {extra}", "vi": "thiếu: {missing}; thừa: {extra}"},
    "order_acceptable": {"en": "correct: an acceptable order", "vi": "đúng: một thứ tự chấp nhận được"},
    "order_partial": {"en": "first wrong position: {pos} (expected {expected})",
                      "vi": "vị trí sai đầu tiên: {pos} (đáp số {expected})"},
    "order_items": {"en": "the order must list exactly: {expected}", "vi": "thứ tự phải gồm đúng: {expected}"},
    "table_partial": {"en": "{wrong} of {total} cells wrong; first at x = {x}, y = {y} (expected {expected})",
                      "vi": "{wrong}/{total} ô sai; ô đầu tiên tại x = {x}, y = {y} (đáp số {expected})"},
    "table_shape": {"en": "the table must have {rows} rows of {cols} cells (rows by y)",
                    "vi": "bảng phải có {rows} dòng, mỗi dòng {cols} ô (dòng theo y)"},
    "label_wrong": {"en": "incorrect: expected {expected}", "vi": "sai: đáp số là {expected}"},
    "ecf": {"en": "follows correctly from your earlier answer to {part} (error carried forward)",
            "vi": "đúng theo đáp số trước đó của bạn cho {part} (tính tiếp từ lỗi trước)"},
    "missing": {"en": "no answer", "vi": "chưa trả lời"},
    "invalid": {"en": "cannot read the answer: {reason} at character {pos}: {pointer}",
                "vi": "không đọc được đáp số: {reason} tại ký tự {pos}: {pointer}"},
    "unknown_problem": {"en": "unknown problem {problem}", "vi": "không có bài toán {problem}"},
    "unknown_part": {"en": "problem {problem} has no part {part}", "vi": "bài toán {problem} không có câu {part}"},
    "not_graded": {"en": "this part is not graded automatically", "vi": "câu này không được chấm tự động"},
    "misconception": {"en": "{message}", "vi": "{message}"},
}


def feedback(code: str, lang: str, **params) -> str:
    return FEEDBACK[code][lang].format(**{k: str(v) for k, v in params.items()})
