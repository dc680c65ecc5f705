"""Words of the depth-sorting topic (painter's algorithm, Newell–Newell–Sancha); see solver.report.wording."""

LISTED_MAX = 24     # as in solver.topics.depthsort: rules are spelled out for up to this many vertices


def _listed(k: int, sep: str = " + ") -> str:
    return sep.join(f"{{{i}}}" for i in range(k))


RULES: dict[str, dict[str, str]] = {
    # per polygon ----------------------------------------------------------------
    "ds_extents": {"en": "Polygon {poly}: vertices and extents", "vi": "Đa giác {poly}: các đỉnh và khoảng toạ độ",
                   "formula": "x ∈ [x_min, x_max], y ∈ [y_min, y_max], z ∈ [z_min, z_max]"},
    "ds_key.average": {"en": "Depth key of {poly}: the average z of its vertices",
                       "vi": "Khoá độ sâu của {poly}: z trung bình của các đỉnh",
                       "formula": "key({poly}) = (z₁ + … + z_k)/k, k = {k}",
                       "formula_vi": "khoá({poly}) = (z₁ + … + z_k)/k, k = {k}"},
    "ds_key.max": {"en": "Depth key of {poly}: the largest z of its vertices (Newell, Newell & Sancha)",
                   "vi": "Khoá độ sâu của {poly}: z lớn nhất trong các đỉnh (Newell, Newell & Sancha)",
                   "formula": "key({poly}) = max(z₁, …, z_k), k = {k}",
                   "formula_vi": "khoá({poly}) = max(z₁, …, z_k), k = {k}"},
    "ds_sorted": {"en": "Sort the polygons by key, far to near (decreasing z): the initial list",
                  "vi": "Sắp xếp các đa giác theo khoá, từ xa đến gần (z giảm dần): danh sách ban đầu",
                  "formula": "key(S₁) ≥ key(S₂) ≥ … (equal keys keep the listed order)",
                  "formula_vi": "khoá(S₁) ≥ khoá(S₂) ≥ … (khoá bằng nhau giữ thứ tự đã cho)"},
    "ds_plane": {"en": "Plane of {poly}: A·x + B·y + C·z + D = 0", "vi": "Mặt phẳng của {poly}: A·x + B·y + C·z + D = 0",
                 "formula": "(A, B, C) = (v₂ − v₁) × (v₃ − v₁), D = −(A·x₁ + B·y₁ + C·z₁), then scaled so that C ≥ 0",
                 "formula_vi": "(A, B, C) = (v₂ − v₁) × (v₃ − v₁), D = −(A·x₁ + B·y₁ + C·z₁), rồi nhân hệ số để C ≥ 0",
                 "subst": "v₁ = {0}, v₂ = {1}, v₃ = {2}"},
    "ds_side": {"en": "Position of the vertices of {U} relative to the plane of {V}",
                "vi": "Vị trí các đỉnh của {U} so với mặt phẳng của {V}",
                "formula": "s = {eq} at each vertex (s > 0: behind the plane, s < 0: in front of it, s = 0: on it)",
                "formula_vi": "s = {eq} tại mỗi đỉnh (s > 0: phía sau mặt phẳng, s < 0: phía trước, s = 0: nằm trên mặt phẳng)"},
    # one pair ---------------------------------------------------------------------
    "ds_z": {"en": "Depth extents of {P} and {Q}", "vi": "Khoảng độ sâu của {P} và {Q}",
             "formula": "no test is needed if z_max({Q}) ≤ z_min({P}) ({Q} wholly nearer)",
             "formula_vi": "không cần kiểm tra nếu z_max({Q}) ≤ z_min({P}) ({Q} nằm hoàn toàn gần hơn)",
             "subst": "z({P}) ∈ [{0}, {1}], z({Q}) ∈ [{2}, {3}]"},
    "ds_test1": {"en": "Test 1 for ({P}, {Q}): are the x-extents disjoint?",
                 "vi": "Kiểm tra 1 cho ({P}, {Q}): hai khoảng x có rời nhau không?",
                 "formula": "x_max({P}) ≤ x_min({Q}) or x_max({Q}) ≤ x_min({P})",
                 "formula_vi": "x_max({P}) ≤ x_min({Q}) hoặc x_max({Q}) ≤ x_min({P})",
                 "subst": "x({P}) ∈ [{0}, {1}], x({Q}) ∈ [{2}, {3}]"},
    "ds_test2": {"en": "Test 2 for ({P}, {Q}): are the y-extents disjoint?",
                 "vi": "Kiểm tra 2 cho ({P}, {Q}): hai khoảng y có rời nhau không?",
                 "formula": "y_max({P}) ≤ y_min({Q}) or y_max({Q}) ≤ y_min({P})",
                 "formula_vi": "y_max({P}) ≤ y_min({Q}) hoặc y_max({Q}) ≤ y_min({P})",
                 "subst": "y({P}) ∈ [{0}, {1}], y({Q}) ∈ [{2}, {3}]"},
    "ds_test3": {"en": "Test 3 for ({P}, {Q}): is {P} wholly behind the plane of {Q}?",
                 "vi": "Kiểm tra 3 cho ({P}, {Q}): {P} có nằm hoàn toàn phía sau mặt phẳng của {Q} không?",
                 "formula": "s ≥ 0 at every vertex of {P}", "formula_vi": "s ≥ 0 tại mọi đỉnh của {P}",
                 "subst": "s = {0}"},
    "ds_test4": {"en": "Test 4 for ({P}, {Q}): is {Q} wholly in front of the plane of {P}?",
                 "vi": "Kiểm tra 4 cho ({P}, {Q}): {Q} có nằm hoàn toàn phía trước mặt phẳng của {P} không?",
                 "formula": "s ≤ 0 at every vertex of {Q}", "formula_vi": "s ≤ 0 tại mọi đỉnh của {Q}",
                 "subst": "s = {0}"},
    "ds_test5": {"en": "Test 5 for ({P}, {Q}): are the projections onto the xy-plane disjoint?",
                 "vi": "Kiểm tra 5 cho ({P}, {Q}): hình chiếu của hai đa giác lên mặt phẳng xy có rời nhau không?",
                 "formula": "{P}′ and {Q}′ share no interior point (touching along an edge or at a vertex counts as disjoint)",
                 "formula_vi": "{P}′ và {Q}′ không có điểm trong chung (chỉ chạm nhau theo cạnh hoặc tại đỉnh được coi là rời nhau)",
                 "subst": "{P}′ = {0}, {Q}′ = {1}"},
    "ds_test3r": {"en": "Tests 1–5 all fail: {P} may hide {Q}. Can {Q} be drawn first? Test 3′: is {Q} wholly behind the plane of {P}?",
                  "vi": "Cả năm kiểm tra đều không thoả: {P} có thể che {Q}. Có thể vẽ {Q} trước không? Kiểm tra 3′: {Q} có nằm hoàn toàn phía sau mặt phẳng của {P} không?",
                  "formula": "s ≥ 0 at every vertex of {Q}", "formula_vi": "s ≥ 0 tại mọi đỉnh của {Q}",
                  "subst": "s = {0}"},
    "ds_test4r": {"en": "Test 4′ for ({P}, {Q}): is {P} wholly in front of the plane of {Q}?",
                  "vi": "Kiểm tra 4′ cho ({P}, {Q}): {P} có nằm hoàn toàn phía trước mặt phẳng của {Q} không?",
                  "formula": "s ≤ 0 at every vertex of {P}", "formula_vi": "s ≤ 0 tại mọi đỉnh của {P}",
                  "subst": "s = {0}"},
    # the list ---------------------------------------------------------------------
    "ds_move": {"en": "Reorder: move {Q} to the front of the list (it is drawn before {P}) and mark it",
                "vi": "Đổi thứ tự: đưa {Q} lên đầu danh sách (vẽ trước {P}) và đánh dấu {Q}",
                "formula": ""},
    "ds_cycle": {"en": "{Q} is already marked: the polygons overlap cyclically, so one of them must be split",
                 "vi": "{Q} đã được đánh dấu: các đa giác che nhau theo chu trình, phải chia cắt một đa giác",
                 "formula": ""},
    "ds_straddle": {"en": "Does {U} straddle the plane of {V} (vertices strictly on both sides)?",
                    "vi": "{U} có cắt ngang mặt phẳng của {V} không (có đỉnh ở cả hai phía)?",
                    "formula": "some s > 0 and some s < 0", "formula_vi": "có s > 0 và có s < 0",
                    "subst": "s = {0}"},
    "ds_split": {"en": "Split {U} along the plane of {V}: the points where its boundary meets the plane",
                 "vi": "Chia cắt đa giác {U} theo mặt phẳng của {V}: các điểm biên của {U} nằm trên mặt phẳng",
                 "formula": "on an edge ab with s(a)·s(b) < 0: p = a + t·(b − a), t = s(a)/(s(a) − s(b))",
                 "formula_vi": "trên cạnh ab có s(a)·s(b) < 0: p = a + t·(b − a), t = s(a)/(s(a) − s(b))",
                 "subst": "s = {0}"},
    "ds_piece_far": {"en": "Piece {piece}: the part of {U} behind the plane of {V} (s ≥ 0)",
                     "vi": "Mảnh {piece}: phần của {U} ở phía sau mặt phẳng của {V} (s ≥ 0)", "formula": ""},
    "ds_piece_near": {"en": "Piece {piece}: the part of {U} in front of the plane of {V} (s ≤ 0)",
                      "vi": "Mảnh {piece}: phần của {U} ở phía trước mặt phẳng của {V} (s ≤ 0)", "formula": ""},
    "ds_order": {"en": "The pieces take the place of {U} in the list (all marks are cleared)",
                 "vi": "Các mảnh thay thế {U} trong danh sách (xoá mọi dấu)", "formula": ""},
    "ds_draw": {"en": "{P} hides none of the polygons after it in the list: draw {P}. Polygons drawn so far",
                "vi": "{P} không che đa giác nào đứng sau nó trong danh sách: vẽ {P}. Các đa giác đã vẽ", "formula": ""},
    # answers ----------------------------------------------------------------------
    "ds_tests": {"en": "Summary: how each pair of polygons was settled", "vi": "Tóm tắt: cách phân định từng cặp đa giác",
                 "formula": ""},
    "ds_splits": {"en": "Summary: polygons split", "vi": "Tóm tắt: các đa giác bị chia cắt", "formula": ""},
    "ds_draw_order": {"en": "Draw order, far to near (after the tests and any splits)",
                      "vi": "Thứ tự vẽ, từ xa đến gần (sau các kiểm tra và chia cắt)", "formula": ""},
    "ds_key_check": {"en": "Check: is the order by key alone a correct painting order?",
                     "vi": "Kiểm tra lại: chỉ sắp xếp theo khoá có cho thứ tự vẽ đúng không?",
                     "formula": "wrong if, at a point inside both projections, a polygon drawn earlier is nearer (smaller z) than one drawn later",
                     "formula_vi": "sai nếu tại một điểm nằm trong cả hai hình chiếu, đa giác vẽ trước lại gần hơn (z nhỏ hơn) đa giác vẽ sau"},
    "ds_some_order_check": {"en": "Is any order of the given polygons correct, without splitting?",
                            "vi": "Có thứ tự nào của các đa giác đã cho là đúng mà không cần chia cắt không?",
                            "formula": "no if the relation \"must be drawn before\" has a cycle",
                            "formula_vi": "không nếu quan hệ \"phải vẽ trước\" có chu trình"},
    "ds_acceptable": {"en": "Constraints of every correct draw order (a < b: draw a before b)",
                      "vi": "Ràng buộc của mọi thứ tự vẽ đúng (a < b: vẽ a trước b)",
                      "formula": "a < b when a is behind b where their projections overlap, closed transitively",
                      "formula_vi": "a < b khi a ở phía sau b tại phần hình chiếu chồng lấp, lấy bao đóng bắc cầu"},
}

for _k in range(3, LISTED_MAX + 1):
    RULES[f"ds_extents.{_k}"] = {**RULES["ds_extents"], "subst": _listed(_k, ", ")}
    RULES[f"ds_key.average.{_k}"] = {**RULES["ds_key.average"], "subst": f"({_listed(_k)})/{_k}"}
    RULES[f"ds_key.max.{_k}"] = {**RULES["ds_key.max"], "subst": f"max({_listed(_k, ', ')})"}

NOTES: dict[str, dict[str, str]] = {
    "ds_key_ties": {"en": "equal keys ({0}): they keep the listed order",
                    "vi": "khoá bằng nhau ({0}): giữ thứ tự đã cho"},
    "ds_plane_edge_on": {"en": "C = 0: the plane of {0} contains the viewing direction (it is seen edge-on)",
                         "vi": "C = 0: mặt phẳng của {0} chứa hướng nhìn"},
    "ds_plane_scaled": {"en": "the cross product gives (A, B, C, D) = {0}, multiplied by {1} so that C > 0 with the smallest whole numbers (only the signs of s matter)",
                        "vi": "tích có hướng cho (A, B, C, D) = {0}, nhân với {1} để C > 0 và các hệ số là số nguyên nhỏ nhất (chỉ dấu của s là quan trọng)"},
    "ds_z_nearer": {"en": "{0} lies wholly in front of {1}: {1} cannot hide {0}",
                    "vi": "{0} nằm hoàn toàn phía trước {1}: {1} không thể che {0}"},
    "ds_settled": {"en": "test {0} settles the pair: {1} cannot hide {2}",
                   "vi": "kiểm tra {0} thoả: {1} không thể che {2}"},
    "ds_reverse": {"en": "test {0} holds: {2} cannot hide {1}, so {2} may be drawn first",
                   "vi": "kiểm tra {0} thoả: {2} không thể che {1}, nên có thể vẽ {2} trước"},
    "ds_plane_vertical": {"en": "the plane of {0} contains the viewing direction (C = 0): this test does not apply",
                          "vi": "mặt phẳng của {0} chứa hướng nhìn (C = 0): không áp dụng được kiểm tra này"},
    "ds_overlap_point": {"en": "the point {0} lies inside both projections",
                         "vi": "điểm {0} nằm trong cả hai hình chiếu"},
    "ds_no_area": {"en": "the projection of {0} has no area (its plane contains the viewing direction): {1} cannot hide {2}",
                   "vi": "hình chiếu của {0} có diện tích bằng 0 (mặt phẳng chứa hướng nhìn): {1} không thể che {2}"},
    "ds_separating_edge": {"en": "the line through {0} and {1} (an edge of {2}′) separates the projections: {3} cannot hide {4}",
                           "vi": "đường thẳng qua {0} và {1} (một cạnh của {2}′) tách rời hai hình chiếu: {3} không thể che {4}"},
    "ds_triangles_apart": {"en": "no triangle of {0}′ overlaps a triangle of {1}′: {0} cannot hide {1}",
                           "vi": "không tam giác nào của {0}′ chồng lấp một tam giác của {1}′: {0} không thể che {1}"},
    "ds_order_same": {"en": "the tests confirm the order by key", "vi": "các kiểm tra xác nhận thứ tự theo khoá"},
    "ds_order_changed": {"en": "the tests changed the order by key", "vi": "các kiểm tra đã thay đổi thứ tự theo khoá"},
    "ds_key_wrong": {"en": "no: {0} is drawn before {1}, but at {2} {0} is nearer (z = {3}) than {1} (z = {4}), so {1} would wrongly cover {0}",
                     "vi": "không: {0} được vẽ trước {1}, nhưng tại {2} {0} gần hơn (z = {3}) so với {1} (z = {4}), nên {1} sẽ che sai lên {0}"},
    "ds_key_right": {"en": "yes: no polygon drawn earlier is nearer than one drawn later where they overlap",
                     "vi": "có: tại phần chồng lấp, không đa giác vẽ trước nào gần hơn đa giác vẽ sau"},
    "ds_no_order": {"en": "no: {0}, each must be drawn before the next (a cycle), so a polygon must be split",
                    "vi": "không: {0}, mỗi đa giác phải được vẽ trước đa giác tiếp theo (một chu trình), nên phải chia cắt một đa giác"},
    "ds_some_order": {"en": "yes: only the order by key is wrong; reordering is enough",
                      "vi": "có: chỉ thứ tự theo khoá là sai; đổi thứ tự là đủ"},
    "ds_unique_order": {"en": "only the draw order above paints correctly", "vi": "chỉ có thứ tự vẽ trên là đúng"},
    "ds_orders": {"en": "{0} orders paint correctly (every order respecting these constraints): {1}",
                  "vi": "có {0} thứ tự vẽ đúng (mọi thứ tự thoả các ràng buộc này): {1}"},
}

REASONS: dict[str, dict[str, str]] = {
    "ds_wrong_rule_order": {"en": "this order, from a wrong rule, hides a nearer polygon behind a farther one",
                            "vi": "thứ tự này (theo quy tắc sai) để đa giác xa che đa giác gần"},
    "ds_split_nonconvex": {"en": "splitting the non-convex polygon {0} is not supported",
                           "vi": "chưa hỗ trợ chia cắt đa giác không lồi {0}"},
    "ds_no_straddle": {"en": "{0} does not straddle the plane of {1}: there is nothing to split",
                       "vi": "{0} không cắt ngang mặt phẳng của {1}: không có gì để chia cắt"},
    "ds_cycle_unsplittable": {"en": "the cycle {0} cannot be broken: none of its polygons straddles the plane of another",
                              "vi": "không phá được chu trình {0}: không đa giác nào trong đó cắt ngang mặt phẳng của đa giác khác"},
    "ds_loop_limit": {"en": "too many reorders and splits: the algorithm was stopped",
                      "vi": "quá nhiều lần đổi thứ tự và chia cắt: thuật toán đã dừng"},
}

WARNINGS: dict[str, dict[str, str]] = {
    "ds_key_order_wrong.average": {
        "en": "painting in order of average z is wrong here (the slides' limitation): {0} is drawn before {1}, yet at {2} {0} is nearer (z = {3}) than {1} (z = {4}); the tests give the corrected draw order",
        "vi": "vẽ theo thứ tự z trung bình là sai ở đây (hạn chế nêu trong bài giảng): {0} được vẽ trước {1}, nhưng tại {2} {0} gần hơn (z = {3}) so với {1} (z = {4}); các kiểm tra cho thứ tự vẽ đã sửa"},
    "ds_key_order_wrong.max": {
        "en": "painting in order of largest z is wrong here: {0} is drawn before {1}, yet at {2} {0} is nearer (z = {3}) than {1} (z = {4}); the tests give the corrected draw order",
        "vi": "vẽ theo thứ tự z lớn nhất là sai ở đây: {0} được vẽ trước {1}, nhưng tại {2} {0} gần hơn (z = {3}) so với {1} (z = {4}); các kiểm tra cho thứ tự vẽ đã sửa"},
    "ds_no_order": {"en": "no painting order of the given polygons is correct ({0}: each must be drawn before the next, a cycle): they pierce each other or overlap cyclically, so the algorithm splits a polygon",
                    "vi": "không có thứ tự vẽ nào của các đa giác đã cho là đúng ({0}: mỗi đa giác phải vẽ trước đa giác tiếp theo, một chu trình): chúng cắt xuyên nhau hoặc che nhau theo chu trình, nên thuật toán phải chia cắt đa giác"},
    "ds_edge_on": {"en": "polygon {0} is seen edge-on (its plane contains the viewing direction): it covers no area on screen",
                   "vi": "mặt phẳng của đa giác {0} chứa hướng nhìn: hình chiếu không có diện tích trên màn hình"},
}

# the answers to a test's question, each printed as a sentence ("Không.", "Không cần kiểm tra.")
VERBAL = {"ds.yes", "ds.no", "ds.z_nearer", "ds.z_test"}

STATUS: dict[str, dict[str, str]] = {
    "ds.yes": {"en": "yes", "vi": "có"},
    "ds.no": {"en": "no", "vi": "không"},
    "ds.z_nearer": {"en": "no test needed", "vi": "không cần kiểm tra"},
    "ds.z_test": {"en": "not settled by depth alone: apply tests 1–5",
                  "vi": "chưa phân định được chỉ bằng độ sâu: áp dụng các kiểm tra 1–5"},
}

_COMMON = {
    "en": ("The viewer looks along +z (parallel projection onto the xy-plane), smaller z is nearer, and polygons "
           "are painted far to near (decreasing z); equal keys keep the listed order. Newell's tests then correct "
           "the order; projections that only touch along an edge or at a vertex count as disjoint."),
    "vi": ("Người quan sát nhìn theo hướng +z (chiếu song song lên mặt phẳng xy), z nhỏ hơn là gần hơn, các đa giác "
           "được vẽ từ xa đến gần (z giảm dần); khoá bằng nhau giữ thứ tự đã cho. Sau đó các kiểm tra của Newell sửa "
           "thứ tự; hai hình chiếu chỉ chạm nhau theo cạnh hoặc tại đỉnh được coi là rời nhau."),
}

CONVENTION: dict[tuple[str, object], dict[str, str]] = {
    ("sort_key", "average"): {
        "en": "Depth sorting key: the average z of a polygon's vertices (the slides). " + _COMMON["en"],
        "vi": "Khoá sắp xếp theo chiều sâu: z trung bình của các đỉnh đa giác (như bài giảng). " + _COMMON["vi"]},
    ("sort_key", "max"): {
        "en": "Depth sorting key: the largest z of a polygon's vertices (Newell, Newell & Sancha; Hearn & Baker). " + _COMMON["en"],
        "vi": "Khoá sắp xếp theo chiều sâu: z lớn nhất trong các đỉnh đa giác (Newell, Newell & Sancha; Hearn & Baker). " + _COMMON["vi"]},
}


# The records of the parts `tests` and `splits` are worded codes: "P,Q: x-extents disjoint",
# "B split by plane of A: B.1 = [...]; B.2 = [...]" (the JSON keeps them as they are); a person
# reads them in their language.
_NAME = r"[^,:\s]+"
RECORDS: list[tuple[str, dict[str, str]]] = [
    (rf"(?P<P>{_NAME}),(?P<Q>{_NAME}): x-extents disjoint",
     {"en": "{P},{Q}: x-extents disjoint", "vi": "{P},{Q}: hai khoảng x rời nhau"}),
    (rf"(?P<P>{_NAME}),(?P<Q>{_NAME}): y-extents disjoint",
     {"en": "{P},{Q}: y-extents disjoint", "vi": "{P},{Q}: hai khoảng y rời nhau"}),
    (rf"(?P<P>{_NAME}),(?P<Q>{_NAME}): (?P<X>{_NAME}) behind plane of (?P<Y>{_NAME})",
     {"en": "{P},{Q}: {X} behind the plane of {Y}", "vi": "{P},{Q}: {X} nằm sau mặt phẳng của {Y}"}),
    (rf"(?P<P>{_NAME}),(?P<Q>{_NAME}): (?P<X>{_NAME}) in front of plane of (?P<Y>{_NAME})",
     {"en": "{P},{Q}: {X} in front of the plane of {Y}", "vi": "{P},{Q}: {X} nằm trước mặt phẳng của {Y}"}),
    (rf"(?P<P>{_NAME}),(?P<Q>{_NAME}): projections disjoint",
     {"en": "{P},{Q}: projections disjoint", "vi": "{P},{Q}: hai hình chiếu rời nhau"}),
    (rf"(?P<P>{_NAME}),(?P<Q>{_NAME}): (?P<X>{_NAME}) moved before (?P<Y>{_NAME})",
     {"en": "{P},{Q}: {X} moved before {Y}", "vi": "{P},{Q}: đưa {X} lên trước {Y}"}),
    (rf"(?P<P>{_NAME}),(?P<Q>{_NAME}): split",
     {"en": "{P},{Q}: split", "vi": "{P},{Q}: phải chia cắt"}),
    (rf"(?P<U>{_NAME}) split by plane of (?P<V>{_NAME}): (?P<rest>.*)",
     {"en": "{U} split by the plane of {V}: {rest}", "vi": "{U} bị chia cắt theo mặt phẳng của {V}: {rest}"}),
]
