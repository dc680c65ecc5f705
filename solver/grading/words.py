"""The grader's feedback, in Vietnamese and English."""

from __future__ import annotations

import re

FEEDBACK: dict[str, dict[str, str]] = {
    "correct": {"en": "correct", "vi": "đúng"},
    "correct_exact": {"en": "correct (exact)", "vi": "đúng (chính xác)"},
    "correct_multiple": {"en": "correct: any positive multiple of the normal is a normal",
                         "vi": "đúng: mọi bội dương của véc tơ pháp tuyến đều là véc tơ pháp tuyến"},
    "correct_plane_multiple": {"en": "correct: any nonzero multiple of (A, B, C, D) is the same plane",
                               "vi": "đúng: mọi bội khác 0 của (A, B, C, D) đều là cùng một mặt phẳng"},
    "correct_zero_normal": {"en": "correct: the cross product is the zero vector, so the face has no normal",
                            "vi": "đúng: tích có hướng bằng véc tơ 0 nên mặt không có véc tơ pháp tuyến"},
    "opposite_orientation": {"en": "opposite orientation: this normal points the other way (check the vertex order)",
                             "vi": "ngược hướng: véc tơ pháp tuyến này hướng ngược lại (kiểm tra thứ tự đỉnh)"},
    "wrong": {"en": "incorrect", "vi": "sai"},
    "wrong_value": {"en": "incorrect: expected {expected}", "vi": "sai: đáp số là {expected}"},
    "too_few_digits": {"en": "right value, but rounded too coarsely: give {decimals} decimals or {sig_figs} significant figures",
                       "vi": "giá trị đúng nhưng làm tròn quá thô: cần {decimals} chữ số thập phân hoặc {sig_figs} chữ số có nghĩa"},
    "last_digit_wrong": {"en": "the last digit is wrong (a rounding slip): expected {expected}",
                         "vi": "làm tròn sai ở chữ số cuối: đáp số là {expected}"},
    "radians_for_degrees": {"en": "right angle, but in radians: this part asks for degrees ({degrees}°)",
                            "vi": "góc đúng nhưng tính bằng radian: câu này cần số đo độ ({degrees}°)"},
    "digits_wrong": {"en": "the digits you wrote are not all right: expected {expected}",
                     "vi": "các chữ số đã viết chưa đúng hết: đáp số là {expected}"},
    "exact_required": {"en": "right value, but this part asks for the exact form, e.g. {expected}",
                       "vi": "giá trị đúng nhưng câu này yêu cầu dạng chính xác, ví dụ {expected}"},
    "undefined_expected": {"en": "this quantity is undefined: {reason}", "vi": "đại lượng này không xác định: {reason}"},
    "undefined_given": {"en": "this quantity exists: expected {expected}", "vi": "đại lượng này xác định: đáp số là {expected}"},
    "wrong_dims": {"en": "expected a vector of {n} components", "vi": "cần véc tơ có {n} thành phần"},
    "component_wrong": {"en": "component {i} is wrong: expected {expected}", "vi": "thành phần thứ {i} sai: đáp số là {expected}"},
    "length_wrong": {"en": "the right direction but not the right length: expected {expected}",
                     "vi": "đúng hướng nhưng sai độ dài: đáp số là {expected}"},
    "signs_wrong": {"en": "every component has the wrong sign: expected {expected}",
                    "vi": "mọi thành phần đều sai dấu: đáp số là {expected}"},
    "set_partial": {"en": "missing: {missing}; extra: {extra}", "vi": "thiếu: {missing}; thừa: {extra}"},
    "order_acceptable": {"en": "correct: an acceptable order", "vi": "đúng: một thứ tự chấp nhận được"},
    "order_partial": {"en": "first wrong position: {pos} (expected {expected})",
                      "vi": "vị trí sai đầu tiên: {pos} (đáp số {expected})"},
    "order_wrong_pair": {"en": "this order paints a wrong picture: {front} is drawn before {behind}, but {behind} lies behind {front} "
                                "where they overlap, so {behind} would cover it; {behind} must be drawn first",
                         "vi": "thứ tự này vẽ sai hình: {front} được vẽ trước {behind}, nhưng {behind} nằm sau {front} ở phần chồng lên nhau, "
                               "nên {behind} sẽ vẽ đè lên {front}; phải vẽ {behind} trước"},
    "order_reversed": {"en": "sorted the wrong way round, near to far (increasing z): the order goes far to near "
                              "(decreasing z): {expected}",
                       "vi": "sắp ngược chiều, từ gần đến xa (z tăng dần): thứ tự phải từ xa đến gần (z giảm dần): {expected}"},
    "order_missing": {"en": "the order is right but leaves out {missing}", "vi": "thứ tự đúng nhưng thiếu {missing}"},
    "order_any": {"en": "correct: every order draws the same picture here", "vi": "đúng: ở đây thứ tự nào cũng vẽ ra cùng một hình"},
    "order_items": {"en": "the order must list exactly: {expected}", "vi": "thứ tự phải gồm đúng: {expected}"},
    "table_partial": {"en": "{wrong} of {total} cells wrong; first at x = {x}, y = {y} (expected {expected})",
                      "vi": "{wrong}/{total} ô sai; ô đầu tiên tại x = {x}, y = {y} (đáp số {expected})"},
    "correct_top_first": {"en": "correct (read from the top row, the largest y first)",
                          "vi": "đúng (đọc từ dòng trên cùng, y lớn nhất trước)"},
    "table_partial_top_first": {"en": "read from the top row (the largest y first): {wrong} of {total} cells wrong; "
                                      "first at x = {x}, y = {y} (expected {expected})",
                                "vi": "đọc từ dòng trên cùng (y lớn nhất trước): {wrong}/{total} ô sai; "
                                      "ô đầu tiên tại x = {x}, y = {y} (đáp số {expected})"},
    "table_shape": {"en": "the table must have {rows} rows of {cols} cells (rows by y)",
                    "vi": "bảng phải có {rows} dòng, mỗi dòng {cols} ô (dòng theo y)"},
    "label_wrong": {"en": "incorrect: expected {expected}", "vi": "sai: đáp số là {expected}"},
    "early_rounding": {"en": "rounded too early: this value follows from {parts} rounded before the last step; "
                              "keep more digits until the end",
                       "vi": "làm tròn sớm: giá trị này tính từ {parts} đã làm tròn trước bước cuối; "
                             "hãy giữ nhiều chữ số hơn đến cuối"},
    "ecf": {"en": "follows correctly from your earlier answer to {part} (error carried forward)",
            "vi": "đúng theo đáp số trước đó của bạn cho {part} (tính tiếp từ lỗi trước)"},
    "missing": {"en": "no answer", "vi": "chưa trả lời"},
    "problem_file_error": {"en": "cannot grade: the problem file {file} is broken: {reason}",
                           "vi": "không chấm được: tệp bài toán {file} bị lỗi (xem: cgsolve solve {file})"},
    "duplicate_id": {"en": "cannot grade: two problem files have the id {problem}: {files}",
                     "vi": "không chấm được: hai tệp bài toán cùng mã {problem}: {files}"},
    "invalid": {"en": "cannot read the answer: {reason} at character {pos}: {pointer}",
                "vi": "không đọc được đáp số: {reason} tại ký tự {pos}: {pointer}"},
    "unknown_problem": {"en": "unknown problem {problem}", "vi": "không có bài toán {problem}"},
    "variant_edited": {"en": "cannot grade: the variant file {file} is not variant {seed} of {problem} as the exam "
                             "made it (was it edited?): remove it, and the variant is rebuilt from its seed",
                       "vi": "không chấm được: tệp {file} không phải đề số {seed} của bài {problem} như khi ra đề "
                             "(tệp đã bị sửa?): xoá tệp này thì đề được dựng lại từ số đề"},
    "variant_without_original": {"en": "cannot grade: the variant file {file} is checked against its problem "
                                       "{problem}, which is not in the problems folder",
                                 "vi": "không chấm được: tệp đề {file} được đối chiếu với bài gốc {problem}, "
                                       "nhưng thư mục bài toán không có bài này"},
    "too_many_variants": {"en": "cannot grade: the class file names more than {limit} variants of {problem} "
                                "(an exam gives each student one)",
                          "vi": "không chấm được: tệp của lớp có hơn {limit} biến thể của bài {problem} "
                                "(mỗi sinh viên một biến thể)"},
    "unknown_part": {"en": "problem {problem} has no part {part}", "vi": "bài toán {problem} không có câu {part}"},
    "not_graded": {"en": "this part is not graded automatically", "vi": "câu này không được chấm tự động"},
    "misconception": {"en": "{message}", "vi": "{message}"},
    "misconception_possible": {"en": "possibly: {message}", "vi": "có thể: {message}"},
    "misnamed": {"en": "you wrote {written} =, another quantity: this part asks for {part}",
                 "vi": "bạn viết {written} =, là một đại lượng khác: câu này hỏi {part}"},
    "first_wrong_step": {"en": "the first wrong step is {part}", "vi": "bước sai đầu tiên là {part}"},
    "steps_before_right": {"en": "the steps before it ({parts}) are right: the slip is in this step",
                           "vi": "các bước trước ({parts}) đúng: lỗi nằm ở bước này"},
    "impossible_low": {"en": "impossible: {name} cannot be below {lo}", "vi": "không thể: {name} không thể nhỏ hơn {lo}"},
    "impossible_high": {"en": "impossible: {name} cannot exceed {hi}", "vi": "không thể: {name} không thể lớn hơn {hi}"},
    "working_slip": {"en": "the final value {answer} is right, but a step of your working is not: {member} does not equal it",
                     "vi": "giá trị cuối {answer} đúng, nhưng một bước trong lời giải chưa đúng: {member} không bằng giá trị đó"},
    "last_step_wrong": {"en": "your working {member} is right, but the value you concluded, {answer}, does not equal it: expected {expected}",
                        "vi": "phần tính {member} đúng, nhưng kết quả {answer} không bằng nó: đáp số là {expected}"},
    "working_disagrees": {"en": "the members of your chain disagree: {member} does not equal {answer}; expected {expected}",
                          "vi": "các vế trong chuỗi bằng nhau không khớp: {member} không bằng {answer}; đáp số là {expected}"},
    "reading": {"en": "correct: {message}", "vi": "đúng: {message}"},
    "wrong_reason": {"en": "right conclusion, wrong reason: {claim} is not right ({name} is {value})",
                     "vi": "kết luận đúng nhưng lý do sai: {claim} chưa đúng ({name} là {value})"},
    "false_comparison": {"en": "right conclusion, wrong reason: {claim} is false",
                         "vi": "kết luận đúng nhưng lý do sai: {claim} là sai"},
    "claim_wrong": {"en": "{claim} is not right either ({name} is {value})",
                    "vi": "{claim} cũng chưa đúng ({name} là {value})"},
    "review_prose": {"en": "words read past: «{words}»", "vi": "đã đọc bỏ qua: «{words}»"},
    "review_guessed": {"en": "read as the nearest word of the lecture: {words}",
                       "vi": "đã đọc theo từ gần nhất của bài giảng: {words}"},
    "review_yes_no": {"en": "a yes or no read as the verdict: {words}", "vi": "đã đọc câu trả lời có/không thành kết luận: {words}"},
    "review_ordinal": {"en": "an ordinal read as the problem's surface: {words}",
                       "vi": "đã đọc số thứ tự thành mặt của bài: {words}"},
    "review_commas": {"en": "commas read as: {words}", "vi": "đã đọc các dấu phẩy thành: {words}"},
    "review_two_readings": {"en": "two readings: {words}", "vi": "hai cách đọc: {words}"},
    "review_unknown_names": {"en": "not a face of the problem: {words}", "vi": "không phải mặt của bài: {words}"},
    "review_unmapped": {"en": "a claim not matched to any step: «{claim}»",
                        "vi": "khẳng định không ứng với bước nào: «{claim}»"},
    "internal_error": {"en": "this answer could not be graded (internal error {name}); please report it",
                       "vi": "không chấm được câu trả lời này (lỗi nội bộ {name}); xin hãy báo lại"},
}


# The parser's reasons (English, from solver.expr and grading.answers) in Vietnamese.
_REASONS_VI = [
    (r"unexpected character (.+) in a name", r"ký tự không hợp lệ \1 trong tên"),
    (r"unexpected character (.+)", r"ký tự không hợp lệ \1"),
    (r"unknown name in the order (.+)", r"tên không có trong bài \1"),
    (r"unknown name (.+)", r"tên không xác định \1"),
    (r"unknown face (.+)", r"không có mặt \1"),
    (r"not a verdict: expected .+", "không phải kết luận: cần nhìn thấy, khuất, theo cạnh hoặc suy biến"),
    (r"expected a number", "không thấy số nào: câu này cần một số"),
    (r"expected a vector, e\.g\. (.+)", r"câu này cần một véc tơ, ví dụ \1"),
    (r"expected a plane: .+", "câu này cần một mặt phẳng: Ax + By + Cz + D = 0 hoặc (A; B; C; D)"),
    (r"expected face names, e\.g\. (.+)", r"câu này cần tên các mặt, ví dụ \1"),
    (r"expected an order of names, e\.g\. (.+)", r"câu này cần một thứ tự tên, ví dụ \1"),
    (r"expected a surface name", "câu này cần tên một mặt"),
    (r"expected a table: .+", "câu này cần một bảng: các dòng gồm số hoặc tên mặt"),
    (r"two different answers: (.+) and (.+)", r"hai đáp số khác nhau: \1 và \2"),
    (r"two different verdicts: (.+) and (.+)", r"hai kết luận khác nhau: \1 và \2"),
    (r"the faces named are not said to be (.+)", r"các mặt đã nêu không được nói là \1"),
    (r"not the equation of a plane: .+", "không phải phương trình mặt phẳng: Ax + By + Cz + D = 0"),
    (r"empty side of the equation", "một vế của phương trình trống"),
    (r"unknown surface (.+)", r"không có mặt \1"),
    (r"syntax error", "lỗi cú pháp"),
    (r"division by zero", "chia cho 0"),
    (r"division of a vector by zero", "chia véc tơ cho 0"),
    (r"power too large", "luỹ thừa quá lớn"),
    (r"(?:answer )?too long: (\d+) characters \(limit (\d+)\)", r"quá dài: \1 ký tự (giới hạn \2)"),
    (r"too long: more than (\d+) symbols", r"quá dài: hơn \1 ký hiệu"),
    (r"invisible or control character (U\+[0-9A-F]+) is not allowed", r"không cho phép ký tự ẩn hoặc ký tự điều khiển \1"),
    (r"NUL character is not allowed", "không cho phép ký tự NUL"),
    (r"two numbers in a row: missing operator\?", "hai số liền nhau: thiếu phép toán?"),
    (r"(\w+) needs parentheses: (.+)", r"\1 cần dấu ngoặc: \2"),
    (r"(\w+) takes exactly one argument", r"\1 nhận đúng một đối số"),
    (r"ambiguous commas: .*separate the (\d+) components with ';', e\.g\. (.+)",
     r"dấu phẩy không rõ nghĩa: không phân biệt được dấu phẩy thập phân với dấu phân cách; hãy ngăn cách \1 thành phần bằng ';', ví dụ \2"),
    (r"expected (\d+) components, found (\d+)", r"cần \1 thành phần, có \2"),
    (r"a vector is written in brackets, e\.g\. (.+)", r"véc tơ phải viết trong ngoặc, ví dụ \1"),
    (r"square root of a negative number", "căn bậc hai của số âm"),
    (r"not a real number.*", "không phải số thực"),
    (r"parentheses nested deeper than (\d+)", r"dấu ngoặc lồng quá sâu (hơn \1 mức)"),
    (r"expression nested too deeply", "biểu thức lồng quá sâu"),
    (r"expression too large.*", "biểu thức quá lớn"),
    (r"empty (?:expression|answer|table|component)", "đáp số trống"),
    (r"number too large|number has too many digits|number too large \(too many digits\)", "số quá lớn"),
    (r"value cannot be evaluated precisely", "không tính được giá trị với độ chính xác cần thiết"),
    (r"exponent (.+) is too large", r"số mũ \1 quá lớn"),
    (r"angle too large", "góc quá lớn"),
    (r"unclosed bracket", "thiếu dấu đóng ngoặc"),
    (r"a component cannot be 'undefined'", "một thành phần không thể là 'không xác định'"),
    (r"after a vector only /k or \*k may follow", "sau véc tơ chỉ được viết /k hoặc *k"),
    (r"(\w+) needs an argument between -1 and 1", r"\1 cần đối số trong khoảng [-1; 1]"),
    (r"outside the function's domain", "ngoài miền xác định của hàm"),
    (r"not text", "không phải văn bản"),
    (r"cannot read the vector: write it as \(x; y; z\) or xi \+ yj \+ zk",
     "không đọc được véc tơ: hãy viết (x; y; z) hoặc xi + yj + zk"),
]


def reason(text: str, lang: str) -> str:
    """A parse error's reason in the grader's language."""
    if lang != "vi":
        return text
    for pattern, vi in _REASONS_VI:
        m = re.fullmatch(pattern, text)
        if m:
            return m.expand(vi)
    return text


VERDICT_WORDS = {
    "correct": {"en": "correct", "vi": "đúng"}, "partial": {"en": "partial", "vi": "đúng một phần"},
    "incorrect": {"en": "incorrect", "vi": "sai"}, "invalid": {"en": "invalid", "vi": "không đọc được"},
    "missing": {"en": "missing", "vi": "chưa trả lời"}, "error": {"en": "error", "vi": "lỗi"},
}


def verdict_word(verdict: str, lang: str) -> str:
    """A verdict as a reader of ``lang`` reads it (the CSV keeps the contract's English keyword)."""
    return VERDICT_WORDS.get(verdict, {}).get(lang, verdict)


def _shown(v, lang: str) -> str:
    """A parameter as the reader's language writes it (0,001 in Vietnamese)."""
    if isinstance(v, float) and lang == "vi":
        return f"{v:g}".replace(".", ",")
    return f"{v:g}" if isinstance(v, float) else str(v)


def feedback(code: str, lang: str, **params) -> str:
    return FEEDBACK[code][lang].format(**{k: _shown(v, lang) for k, v in params.items()})
