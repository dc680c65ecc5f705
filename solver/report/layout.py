"""Each topic's page: its statement, its sections of steps, its answers as a student writes them.

The lecture's names and symbols are used throughout (I₄, N_M, z(x, y), Frame(x, y)); part
paths (``faces.AED.VdotN``) never reach a reader. Topics without an entry here get the
shared defaults: the problem's given data, one section of steps, one line per answer.
"""

from __future__ import annotations

import re


from ..derivation import Table as RasterTable, Undefined
from . import format as fmt
from .blocks import LABELS, answer_line, exact_forms, raster_tables, root_reason, step_block, value_text
from .document import Math, Para, Section, StepBlock, Table, Text
from .wording import vi_tuples

_WORDS = {
    "given": {"vi": "Cho", "en": "Given"},
    "find": {"vi": "Tính", "en": "Find"},
    "eye": {"vi": "điểm nhìn", "en": "the eye at"},
    "view_direction": {"vi": "hướng nhìn (chiếu song song)", "en": "the viewing direction (parallel view)"},
    "backface_ask": {"vi": "Dùng thuật toán loại bỏ mặt sau, tính V · N cho từng mặt và cho biết các mặt nhìn thấy.",
                     "en": "Using back-face removal, compute V · N for each face and say which faces are visible."},
    "vertices": {"vi": "các đỉnh", "en": "vertices"},
    "faces": {"vi": "các mặt", "en": "faces"},
    "face": {"vi": "Mặt", "en": "Face"},
    "conclusion": {"vi": "Kết luận", "en": "Verdict"},
    "visible_faces": {"vi": "Các mặt nhìn thấy", "en": "Visible faces"},
    "hidden_faces": {"vi": "Các mặt bị khuất", "en": "Hidden faces"},
    "edge_on_faces": {"vi": "Các mặt song song với tia nhìn (V · N = 0, vẫn tính là nhìn thấy theo bài giảng)",
                      "en": "Faces seen edge-on (V · N = 0; visible by the lecture's rule)"},
    "flipped_faces": {"vi": "Các mặt đã đảo thứ tự đỉnh", "en": "Faces whose vertex order was reversed"},
    "first_face": {"vi": "Tính chi tiết cho mặt {0}", "en": "Worked in full for face {0}"},
    "other_faces": {"vi": "Các mặt còn lại tính tương tự; kết quả của mọi mặt ở bảng trong phần Đáp số.",
                    "en": "The other faces are computed the same way; the table under Answers gives every face."},
    "none": {"vi": "không có", "en": "none"},
    "eye_inside": {"vi": "Điểm nhìn nằm bên trong vật thể: mọi mặt đều được nhìn từ phía trong, nên kết luận của thuật toán loại bỏ mặt sau không có ý nghĩa ở đây.",
                   "en": "The eye is inside the solid: every face is seen from its inner side, so the back-face verdicts do not apply here."},
    "light_far": {"vi": "nguồn sáng ở xa cường độ {I} theo hướng {d} (hướng tới nguồn)",
                  "en": "a far light of intensity {I} in direction {d} (toward the light)"},
    "light_far_rays": {"vi": "nguồn sáng ở xa cường độ {I}, tia sáng truyền theo hướng {d}",
                       "en": "a far light of intensity {I} whose rays travel along {d}"},
    "light_point": {"vi": "nguồn sáng điểm cường độ {I} đặt tại {p}",
                    "en": "a point light of intensity {I} at {p}"},
    "triangle": {"vi": "mặt {0} với", "en": "face {0} with"},
    "normal_given": {"vi": "một mặt có véc tơ pháp tuyến", "en": "a face with normal"},
    "at_point": {"vi": "xét tại điểm", "en": "taken at the point"},
    "lambert_ask": {"vi": "Tính cường độ sáng I của mặt theo mô hình Lambert.",
                    "en": "Find the intensity I of the face by Lambert's model."},
    "ambient": {"vi": "ánh sáng môi trường", "en": "ambient light"},
    "lights": {"vi": "nguồn sáng", "en": "lights"},
    "polygon_screen": {"vi": "đa giác {0} trên màn hình với", "en": "the polygon {0} on the screen with"},
    "intensities": {"vi": "cường độ tại các đỉnh", "en": "vertex intensities"},
    "vertex_normals": {"vi": "pháp tuyến tại các đỉnh", "en": "vertex normals"},
    "mesh": {"vi": "lưới gồm các mặt {0} với các đỉnh", "en": "a mesh of faces {0} with vertices"},
    "shaded_face": {"vi": "mặt cần tô: {0}, chiếu lên màn hình theo (x, y)", "en": "the face shaded: {0}, projected to the screen as (x, y)"},
    "gouraud_ask": {"vi": "Tính cường độ sáng tại {0} bằng kỹ thuật tô bóng Gouraud.",
                    "en": "Find the intensity at {0} by Gouraud shading."},
    "phong_ask": {"vi": "Tính cường độ sáng tại M bằng kỹ thuật tô bóng Phong.",
                  "en": "Find the intensity at M by Phong shading."},
    "phong_point": {"vi": "điểm", "en": "the point"},
    "phong_ratios": {"vi": "M xác định bởi các trọng số", "en": "M given by the weights"},
    "specular": {"vi": "thành phần phản xạ gương", "en": "a specular term"},
    "viewer": {"vi": "hướng từ mặt tới người quan sát", "en": "direction toward the viewer"},
    "zb_surfaces": {"vi": "các mặt", "en": "the surfaces"},
    "zb_planes": {"vi": "các mặt phẳng", "en": "the planes"},
    "zb_pixels": {"vi": "Tính độ sâu z tại các điểm ảnh {0} và cho biết mặt nhìn thấy tại mỗi điểm ảnh (z nhỏ hơn là gần hơn).",
                  "en": "Find the depth z at pixels {0} and the surface seen at each (smaller z is nearer)."},
    "zb_raster": {"vi": "Dùng thuật toán vùng đệm độ sâu trên lưới điểm ảnh x = {0}…{1}, y = {2}…{3} (z nhỏ hơn là gần hơn), vẽ theo thứ tự {4}: lập bảng Depth(x, y) và Frame(x, y).",
                  "en": "Run the depth-buffer algorithm on pixels x = {0}…{1}, y = {2}…{3} (smaller z is nearer), drawing in the order {4}: give the tables Depth(x, y) and Frame(x, y)."},
    "zb_planes_only": {"vi": "Viết phương trình mặt phẳng của mỗi mặt và các số gia độ sâu theo x và y.",
                       "en": "Give each surface's plane equation and the depth increments along x and y."},
    "ds_polygons": {"vi": "các đa giác", "en": "the polygons"},
    "ds_polygon": {"vi": "Đa giác", "en": "Polygon"},
    "ds_extents": {"vi": "Khoảng toạ độ và khoá độ sâu của các đa giác", "en": "Extents and depth keys of the polygons"},
    "ds_pair": {"vi": "Cặp ({0}, {1}): các kiểm tra (như đã trình bày ở cặp đầu tiên)",
                "en": "Pair ({0}, {1}): the tests (as worked for the first pair)"},
    "ds_ask": {"vi": "Dùng thuật toán sắp xếp theo độ sâu (khoá: {0}), cho biết thứ tự theo khoá và thứ tự vẽ cuối cùng (xa trước, gần sau; tách đa giác nếu cần).",
               "en": "Using depth sorting (key: {0}), give the order by key and the final drawing order (far first; split polygons where needed)."},
    "ds_key_average": {"vi": "z trung bình", "en": "average z"},
    "ds_key_max": {"vi": "z lớn nhất", "en": "maximum z"},
    "vectors_ask": {"vi": "Tính {0}.", "en": "Find {0}."},
    "angle": {"vi": "góc θ giữa a và b (độ)", "en": "the angle θ between a and b (degrees)"},
    "and": {"vi": "và", "en": "and"},
    "asked": {"vi": "Chỉ cần tính: {0}.", "en": "Only these are asked: {0}."},
    "sorted": {"vi": "Thứ tự theo khoá (xa → gần)", "en": "Order by key (far → near)"},
    "draw_order": {"vi": "Thứ tự vẽ", "en": "Drawing order"},
    "first_line": {"vi": "Dòng quét đầu tiên của mỗi mặt được trình bày đầy đủ; các dòng còn lại tính tương tự, kết quả ở bảng cuối.",
                   "en": "The first scan line of each surface is shown in full; the others are computed the same way and their results are in the final tables."},
    "depth_table": {"vi": "Bảng độ sâu Depth(x, y)", "en": "Depth buffer Depth(x, y)"},
    "table_below": {"vi": "Bảng ở phần Đáp số.", "en": "The table is under Answers."},
    "unit_normals": {"vi": "Véc tơ pháp tuyến {0} đã là véc tơ đơn vị (độ dài 1): n̂ = N, không cần chuẩn hoá.",
                     "en": "The normal {0} is already a unit vector (length 1): n̂ = N, nothing to normalize."},
    "frame_table": {"vi": "Vùng đệm khung Frame(x, y)", "en": "Frame buffer Frame(x, y)"},
}


def w(key: str, lang: str, *args, **kw) -> str:
    return vi_tuples(_WORDS[key][lang], lang).format(*args, **kw)


# --- numbers and points as the problem gives them ---------------------------------------

given_number = fmt.given_number      # 0,25 rather than 1/4, as the file gives it


def coords(v, lang: str) -> str:
    sep = "; " if lang == "vi" else ", "
    return "(" + sep.join(given_number(c, lang) for c in v) + ")"


def _and(lang: str) -> str:
    """Between the equalities of a statement: "I_A = 0,35; I_B = 0,9" in Vietnamese, where a
    comma would run into the decimal commas."""
    return "; " if lang == "vi" else ", "


def points_text(points: dict, lang: str) -> str:
    return ", ".join(f"{name}{coords(p, lang)}" for name, p in points.items())


def _lights(lights, lang: str, along_rays: bool = False) -> str:
    out = []
    for light in lights:
        if light.position is not None:
            out.append(w("light_point", lang, I=given_number(light.intensity, lang), p=coords(light.position, lang)))
        else:
            key = "light_far_rays" if along_rays else "light_far"
            out.append(w(key, lang, I=given_number(light.intensity, lang), d=coords(light.direction, lang)))
    return "; ".join(out)


def _shading_data(g: dict, lang: str, conventions=None) -> list[str]:
    parts = []
    if g.get("lights"):
        along = (conventions or {}).get("light_vector") == "along_rays"
        parts.append(_lights(g["lights"], lang, along))
    if g.get("kd") is not None:
        parts.append(_m(f"k_d = {given_number(g['kd'], lang)}"))
    if g.get("ambient"):
        Ia, ka = g["ambient"]
        parts.append(f"{w('ambient', lang)} " + _m(f"I_a = {given_number(Ia, lang)}{_and(lang)}k_a = {given_number(ka, lang)}"))
    spec = g.get("specular")
    if spec:
        viewer = spec.get("viewer") or spec.get("viewer_position")
        parts.append(f"{w('specular', lang)} " + _m(f"k_s = {given_number(spec['ks'], lang)}{_and(lang)}"
                     f"s = {given_number(spec['shininess'], lang)}") + f", {w('viewer', lang)} {coords(viewer, lang)}")
    return parts


# --- statements ----------------------------------------------------------------------

def statement(problem, lang: str) -> list:
    """The problem restated from its data (or the file's own ``statement``)."""
    if problem.statement:
        return [Para((Text(problem.statement[lang]),))]
    maker = _STATEMENTS.get(problem.topic)
    out = [_para(s) for s in maker(problem, lang)] if maker else []
    if problem.ask and problem.topic != "vectors":
        n_lights = len(problem.given.get("lights") or ()) or 1
        asked = [_word_label(part, lang) or part_label(problem, part, n_lights) for part in problem.wanted_parts()]
        out.append(Para((Text(w("asked", lang, "; ".join(asked))),)))
    return out


def _word_label(part: str, lang: str) -> str | None:
    """Parts named in words rather than symbols (lists of faces or polygons)."""
    key = {"visible": "visible_faces", "hidden": "hidden_faces", "edge_on": "edge_on_faces",
           "flipped": "flipped_faces", "sorted": "sorted", "draw_order": "draw_order"}.get(part)
    return w(key, lang) if key else None


_OPEN, _CLOSE = "⟦", "⟧"


def _m(text: str) -> str:
    """Marks a formula inside a sentence (typeset as math, not as words)."""
    return f"{_OPEN}{text}{_CLOSE}"


def _para(sentence: str) -> Para:
    """A sentence with ⟦formula⟧ marks as a paragraph of words and math."""
    parts = []
    for k, piece in enumerate(re.split(f"[{_OPEN}{_CLOSE}]", sentence)):
        if piece:
            parts.append(Math(piece) if k % 2 else Text(piece))
    return Para(tuple(parts))


def _sentence(lang: str, items: list[str]) -> str:
    return w("given", lang) + " " + "; ".join(i for i in items if i) + "."


def _st_vectors(p, lang):
    g = p.given
    names = [w("angle", lang) if part == "angle_deg" else part_label(p, part) for part in p.parts()]
    listed = ", ".join(names[:-1]) + f" {w('and', lang)} {names[-1]}" if len(names) > 1 else names[0]
    return [_sentence(lang, [_m(f"a = {coords(g['a'], lang)}, b = {coords(g['b'], lang)}")]), w("vectors_ask", lang, listed)]


def _st_backface(p, lang):
    g = p.given
    faces = ", ".join(g["faces"])
    view = (f"{w('eye', lang)} P{coords(g['eye'], lang)}" if g.get("eye") is not None
            else f"{w('view_direction', lang)} " + _m(f"d = {coords(g['view_direction'], lang)}"))
    return [_sentence(lang, [f"{w('vertices', lang)} {points_text(g['points'], lang)}",
                             f"{w('faces', lang)} {faces}", view]), w("backface_ask", lang)]


def _st_lambert(p, lang):
    g = p.given
    if g.get("points"):
        face = g.get("face") or ""
        names = face if isinstance(face, str) else "".join(face)
        shown = {n: g["points"][n] for n in g["points"]}
        items = [f"{w('triangle', lang, names)} {points_text(shown, lang)}"]
    else:
        items = [f"{w('normal_given', lang)} " + _m(f"N = {coords(g['normal'], lang)}")]
    if g.get("at") is not None:
        items.append(f"{w('at_point', lang)} {coords(g['at'], lang)}")
    return [_sentence(lang, items + _shading_data(g, lang, p.conventions)), w("lambert_ask", lang)]


def _gouraud_points(g, lang) -> str:
    pts = g["points"]
    if list(pts) == [""]:
        return f"P{coords(pts[''], lang)}"
    return points_text(pts, lang)


def _st_gouraud(p, lang):
    g = p.given
    items = []
    if g.get("mesh"):
        items.append(f"{w('mesh', lang, ', '.join(g['mesh']))} {points_text(g['all_points'], lang)}")
        shaded = "".join(g["polygon"])
        items.append(w("shaded_face", lang, shaded))
    else:
        items.append(f"{w('polygon_screen', lang, ''.join(g['polygon']))} {points_text(g['polygon'], lang)}")
    if g.get("intensities"):
        items.append(w("intensities", lang) + " " + _and(lang).join(
            _m(f"I_{n} = {given_number(v, lang)}") for n, v in g["intensities"].items()))
    if g.get("normals"):
        items.append(w("vertex_normals", lang) + " " + ", ".join(
            _m(f"N_{n} = {coords(v, lang)}") for n, v in g["normals"].items()))
    return [_sentence(lang, items + _shading_data(g, lang, p.conventions)), w("gouraud_ask", lang, _gouraud_points(g, lang))]


def _st_phong(p, lang):
    g = p.given
    items = [f"{w('polygon_screen', lang, ''.join(g['polygon']))} {points_text(g['polygon'], lang)}",
             w("vertex_normals", lang) + " " + ", ".join(_m(f"N_{n} = {coords(v, lang)}") for n, v in g["normals"].items())]
    items += _shading_data(g, lang, p.conventions)
    if g.get("point") is not None:
        items.append(f"{w('phong_point', lang)} M{coords(g['point'], lang)}")
    elif g.get("ratios"):
        r = g["ratios"]
        items.append(w("phong_ratios", lang) + " " + _and(lang).join(_m(f"{k} = {given_number(r[k], lang)}") for k in ("m", "n", "x")))
    return [_sentence(lang, items), w("phong_ask", lang)]


def _plane_text(plane, lang: str) -> str:
    """A plane as the lecture writes it: 2x + y + 3z − 12 = 0."""
    terms = []
    for c, var in zip(plane, ("x", "y", "z", "")):
        if c == 0:
            continue
        mag = fmt.exact(abs(c), lang)
        if var:
            mag = var if mag == "1" else (f"({mag})" if any(ch in mag for ch in " /") else mag) + var
        terms.append(("−" if c < 0 else "+", mag))
    if not terms:
        return "0 = 0"
    head = ("−" if terms[0][0] == "−" else "") + terms[0][1]
    return " ".join([head] + [f"{sign} {t}" for sign, t in terms[1:]]) + " = 0"


def _st_zbuffer(p, lang):
    g = p.given
    surfaces = []
    for name, s in g["surfaces"].items():
        if s.get("labels"):
            pts = dict(zip(s["labels"], s["verts"]))
            surfaces.append(f"{name} = {''.join(s['labels'])}: {points_text(pts, lang)}")
        elif s.get("verts"):
            surfaces.append(f"{name}: " + ", ".join(coords(v, lang) for v in s["verts"]))
        else:
            surfaces.append(f"{name}: " + _m(_plane_text(s['plane'], lang)))
    kind = "zb_planes" if all(not s.get("verts") for s in g["surfaces"].values()) else "zb_surfaces"
    out = [_sentence(lang, [w(kind, lang) + " " + "; ".join(surfaces)])]
    if g.get("raster"):
        (x0, x1), (y0, y1) = g["raster"]
        out.append(w("zb_raster", lang, x0, x1, y0, y1, ", ".join(g["order"])))
    elif g.get("pixels"):
        out.append(w("zb_pixels", lang, ", ".join(coords(v, lang) for v in g["pixels"].values())))
    else:
        out.append(w("zb_planes_only", lang))
    return out


def _st_depthsort(p, lang):
    g = p.given
    polys = "; ".join(f"{n}: " + ", ".join(coords(v, lang) for v in verts) for n, verts in g["polygons"].items())
    key = w("ds_key_max" if p.conventions.get("sort_key") == "max" else "ds_key_average", lang)
    return [_sentence(lang, [w("ds_polygons", lang) + " " + polys]), w("ds_ask", lang, key)]


_STATEMENTS = {"vectors": _st_vectors, "backface": _st_backface, "lambert": _st_lambert,
               "gouraud": _st_gouraud, "phong": _st_phong, "zbuffer": _st_zbuffer,
               "depthsort": _st_depthsort}


# --- labels: a part as the lecture names it ------------------------------------------

_SUBSCRIPT = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


def _sub(name: str) -> str:
    """A subscript: digits as Unicode subscripts, names after an underscore."""
    return name.translate(_SUBSCRIPT) if name.isdigit() else "_" + (name if len(name) == 1 else "{" + name + "}")


def part_label(problem, part: str, n_lights: int = 1) -> str:
    """The lecture's symbol for an answer part (``L.1`` → L, or L₁ with several lights)."""
    topic = problem.topic
    head, _, rest = part.partition(".")
    light = (lambda s: s if n_lights == 1 else s + _sub(rest))
    if topic == "vectors":
        return {"len_a": "|a|", "len_b": "|b|", "sum": "a + b", "dot": "a · b", "cross": "a × b",
                "cos": "cos(a, b)", "angle_deg": "θ"}.get(part, part)
    if topic == "lambert":
        table = {"N": "N", "n": "n̂", "L": light("L"), "d": light("d"), "cos": light("cos θ"),
                 "ambient": "I_a k_a", "diffuse": _diffuse_label(problem, rest, n_lights), "I": "I"}
        return table.get(head, part)
    if topic == "gouraud":
        return _gouraud_label(part)
    if topic == "phong":
        if head in ("cos", "specular") and rest:
            k = _sub(rest) if n_lights > 1 else ""
            return f"cos θ{k}" if head == "cos" else f"k_s I{k} (R{k} · V)ˢ"
        return {"m": "m", "n": "n", "x": "x", "N_P": "N_P", "N_Q": "N_Q", "N_M": "N_M", "n_M": "n̂_M",
                "cos": "cos θ", "specular": "k_s I (R · V)ˢ", "I": "I_M", "I_gouraud": "I_M (Gouraud)"}.get(part, part)
    if topic == "zbuffer":
        return _zbuffer_label(part)
    if topic == "depthsort":
        key = "z_max" if problem.conventions.get("sort_key") == "max" else "z̄"
        return f"{key}({rest})" if head == "key" else part
    return part


def _diffuse_label(problem, j: str, n_lights: int) -> str:
    """The diffuse term of light j as the solution computes it: I_j k_d max(0, cos θ_j), over
    d_j² for a point light (unless the problem turns attenuation off)."""
    k = _sub(j) if j and n_lights > 1 else ""
    cos = f"cos θ{k}" if problem.conventions.get("clamp") is False else f"max(0, cos θ{k})"
    term = f"I{_sub(j) if j else ''} k_d {cos}"
    lights = problem.given.get("lights") or ()
    light = lights[int(j) - 1] if j.isdigit() and 0 < int(j) <= len(lights) else None
    point = light is not None and light.position is not None
    if point and problem.conventions.get("attenuation") != "none":
        term += f"/d{k or _sub(j)}²"
    return term


def _gouraud_label(part: str) -> str:
    bits = part.split(".")
    head = bits[0]
    if head in ("vertex_normal", "vertex_I"):
        return ("N" if head == "vertex_normal" else "I") + _sub(bits[1])
    point = bits[-1] if head in ("left", "right") and len(bits) == 3 else (bits[1] if head == "I" and len(bits) == 2 else "P")
    at = "" if point == "P" else f" ({point})"
    if head in ("left", "right"):
        index = "₄" if head == "left" else "₅"
        return ("x" if bits[1] == "x" else "I") + index + at
    if head == "I":
        return "I" + _sub(point)
    return part


def _zbuffer_label(part: str) -> str:
    head, _, rest = part.partition(".")
    if head == "plane":
        return rest
    if head == "dzdx":
        return f"Δz/Δx ({rest})"
    if head == "dzdy":
        return f"Δz/Δy ({rest})"
    if head == "z":
        surface, _, pixel = rest.rpartition(".")
        return f"z{_sub(surface)}({pixel.replace(',', ', ')})"
    if head == "visible":
        return f"Frame({rest.replace(',', ', ')})"
    return {"depth": "Depth(x, y)", "frame": "Frame(x, y)"}.get(part, part)


# --- sections of steps --------------------------------------------------------------

def sections(solution, lang: str) -> list[Section]:
    maker = _SECTIONS.get(solution.problem.topic, _sections_default)
    return maker(solution, lang)


def _blocks(steps, lang) -> list:
    """The steps' blocks; the normals given already of length 1 are said once, in one sentence,
    not as two steps each (|N_A| = 1, then "no need to normalize")."""
    unit = [s for s in steps if s.rule.split("@")[0] == "unit_normal_already"]
    lengths = {s.name + "_len" for s in unit}
    out: list = []
    said = False
    for s in steps:
        if s in unit or s.name in lengths and s.value == 1:
            if not said:
                names = ", ".join(u.params.get("of", "").strip() or "N" for u in unit)
                out.append(Para((Text(w("unit_normals", lang, names)),)))
                said = True
            continue
        out.extend(step_block(s, lang))
    return out


def _visible(solution):
    """The steps a reader sees: not the hidden decisions, and not the steps that are undefined
    only because an input is (the root cause is shown once, where it arises)."""
    return [s for s in solution.steps if not s.internal and not _inherited_undefined(s.value)]


def _inherited_undefined(value) -> bool:
    return isinstance(value, Undefined) and value.code == "depends_on_undefined"


def _sections_default(solution, lang):
    return [Section(LABELS[lang]["solution"], tuple(_blocks(_visible(solution), lang)))]


def _face_of(step) -> str | None:
    if not step.name.startswith("faces."):
        return None
    return step.params.get("face") or step.name.split(".")[1]


def _sections_backface(solution, lang):
    steps = _visible(solution)
    faces = list(solution.problem.given["faces"])
    shown = [f for f in faces if f"faces.{f}.N" in solution.answers or any(_face_of(s) == f for s in steps)]
    shared = [s for s in steps if _face_of(s) is None and not s.rule.startswith("collect")]
    out = []
    if shared:
        out.append(Section(LABELS[lang]["solution"], tuple(_blocks(shared, lang))))
    for face in _worked_faces(solution, shown):
        out.append(Section(w("first_face", lang, face), tuple(_blocks([s for s in steps if _face_of(s) == face], lang))))
    if len(faces) > 1 and out:
        blocks = out[-1].blocks + (Para((Text(w("other_faces", lang)),)),)
        out[-1] = Section(out[-1].title, blocks)
    return out


def _worked_faces(solution, faces: list) -> list:
    """The faces worked in full: the first, and the first whose normal is a lesson of its own —
    a degenerate face (collinear vertices: no normal, its own verdict) and a face whose first
    three vertices are collinear (the normal from the next triple); the table gives the rest."""
    out = faces[:1]
    for special in (lambda f: _face_value(solution, f, "status") == "degenerate",
                    lambda f: _face_note(solution, f) == "skipped_collinear"):
        face = next((f for f in faces if special(f)), None)
        if face is not None and face not in out:
            out.append(face)
    return out


def _face_note(solution, face: str):
    try:
        return solution.step(f"faces.{face}.N").note
    except StopIteration:
        return None


def _face_value(solution, face: str, what: str):
    try:
        return solution.step(f"faces.{face}.{what}").value
    except StopIteration:
        return None


def _backface_table(solution, lang) -> Table | None:
    faces = [f for f in solution.problem.given["faces"] if _face_value(solution, f, "VdotN") is not None
             or _face_value(solution, f, "status") is not None]
    if not faces:
        return None
    parallel = solution.problem.given.get("eye") is None
    from_eye = solution.problem.conventions.get("view_vector") == "from_eye"
    v_head = ("V = d" if from_eye else "V = −d") if parallel else ("V = v₁ − P" if from_eye else "V = P − v₁")
    header = ((Text(w("face", lang)),), (Math("N"),), (Math(v_head),), (Math("V · N"),), (Text(w("conclusion", lang)),))
    rows = []
    for f in faces:
        cells = []
        for what in ("N", "V", "VdotN"):
            v = _face_value(solution, f, what)
            if isinstance(v, Undefined):          # the reason is said once, under the table
                cells.append((Text(LABELS[lang]["undefined"]),))
            else:
                cells.append((Math(value_text(v, lang)),) if v is not None else (Text("—"),))
        status = _face_value(solution, f, "status")
        verdict = fmt.exact(status, lang) if isinstance(status, str) else (value_text(status, lang) if status is not None else "—")
        rows.append(((Text(f),),) + tuple(cells) + ((Text(verdict),),))
    return Table(header, tuple(rows))


_SCAN = re.compile(r"^(scan|test)\.(.+)\.(\d+)$")


def _sections_zbuffer(solution, lang):
    """Every step, but of the traced algorithm only each surface's first scan line; a remark
    after the last one shown says where the other lines are (the final tables)."""
    first_row: dict[str, str] = {}
    blocks, last_scan, skipped = [], None, False
    for s in _visible(solution):
        m = _SCAN.match(s.name)
        if m:
            surface, row = m.group(2), m.group(3)
            if first_row.setdefault(surface, row) != row:
                skipped = True
                continue
        if isinstance(s.value, RasterTable) and s.name in solution.answers:
            # the final Depth and Frame tables are the answers: printed once, under Answers
            step = step_block(s, lang)[0]
            blocks.append(StepBlock(step.title, step.lines + (Text(w("table_below", lang)),), step.note, step.given))
        else:
            blocks.extend(step_block(s, lang))
        if m:
            last_scan = len(blocks)
    if skipped:
        blocks.insert(last_scan, Para((Text(w("first_line", lang)),)))
    return [Section(LABELS[lang]["solution"], tuple(blocks))]


_PAIR_STEP = re.compile(r"^(z|t[1-5]r?|side)\.(.+)\|(.+)$")
_EXTENT = re.compile(r"^(ext|key)\.(.+)$")


def _sections_depthsort(solution, lang):
    """Extents and keys as one table; the first pair's tests in full, every later pair as one
    block of its tests' verdicts (the same tests, already shown once); moves, splits and the
    drawing order in full."""
    steps = _visible(solution)
    originals = list(solution.problem.given["polygons"])
    table = _extent_table(solution, originals, lang)
    blocks: list = [table] if table else []
    first_pair, pair, group = None, None, []

    def flush():
        if group:
            blocks.append(_pair_block(pair, group, lang))
            group.clear()
    for st in steps:
        m = _EXTENT.match(st.name)
        if m and m.group(2) in originals and table:
            continue
        pair_test = _PAIR_STEP.match(st.name) and not st.name.startswith("side.")
        key = (st.params.get("P"), st.params.get("Q")) if pair_test else None
        if st.name.startswith(("side.", "plane.")) and pair is not None:
            key = pair                                  # a plane or side test belongs to the pair under test
        if key is not None and key[0] is not None:
            if first_pair is None:
                first_pair = key
            if key == first_pair:
                blocks.extend(step_block(st, lang))
                continue
            if key != pair:
                flush()
                pair = key
            group.append(st)
            continue
        flush()
        pair = None
        blocks.extend(step_block(st, lang))
    flush()
    return [Section(LABELS[lang]["solution"], tuple(blocks))]


def _extent_table(solution, names, lang) -> Table | None:
    rows = []
    for n in names:
        try:
            ext, key = solution.step(f"ext.{n}").value, solution.step(f"key.{n}").value
        except StopIteration:
            return None
        cells = [(Text(n),)] + [(Math(f"[{fmt.exact(lo, lang)}; {fmt.exact(hi, lang)}]"),) for lo, hi in ext]
        rows.append(tuple(cells) + ((Math(fmt.exact(key, lang)),),))
    key = "z_max" if solution.problem.conventions.get("sort_key") == "max" else "z̄"
    header = ((Text(w("ds_polygon", lang)),), (Math("x"),), (Math("y"),), (Math("z"),), (Math(key),))
    return Table(header, tuple(rows), w("ds_extents", lang))


def _pair_block(pair, steps, lang):
    from .document import StepBlock
    from .steps import step_view
    lines, notes = [], []
    for st in steps:
        view = step_view(st, lang)
        if st.name.startswith("plane.") and isinstance(st.value, tuple):
            lines.append(Math(f"{view['title'].split(':')[0]}: {_plane_text(st.value, lang)}"))
        elif st.name.startswith("side."):
            lines.append(Math(f"{view['title']}: s = {view['result']}"))
        else:
            lines.append(Math(f"{view['title']} — {view['result']}"))
        if view["note"]:
            notes.append(view["note"])
    title = w("ds_pair", lang, pair[0], pair[1])
    return StepBlock(title, tuple(lines), "; ".join(notes) or None)


_SECTIONS = {"backface": _sections_backface, "zbuffer": _sections_zbuffer, "depthsort": _sections_depthsort}


# --- answers ------------------------------------------------------------------------

_NOT_ANSWERS = {"tests", "splits", "acceptable"}


def answers(solution, lang: str) -> list:
    maker = _ANSWERS.get(solution.problem.topic, _answers_default)
    return maker(solution, lang)


def _answers_default(solution, lang):
    p = solution.problem
    n_lights = len(p.given.get("lights") or ()) or 1
    out, shown = [], []
    undefined = _undefined_groups(solution, lang, n_lights)
    for part in solution.parts:
        if part not in solution.answers or part in _NOT_ANSWERS:
            continue
        value = solution.answers[part]
        label = part_label(p, part, n_lights)
        if isinstance(value, Undefined):
            line = undefined.pop(part, None)
            if line is not None:
                out.append(line)
            continue
        if _word_label(part, lang) and isinstance(value, list):
            out.append(Para((Text(f"{_word_label(part, lang)}: {', '.join(value) if value else w('none', lang)}."),)))
        elif isinstance(value, RasterTable):
            out += raster_tables(value, lang, caption=w("depth_table" if part == "depth" else "frame_table", lang))
        elif p.topic == "zbuffer" and part.startswith("plane.") and isinstance(value, tuple):
            out.append(Para((Math(f"{label}: {_plane_text(value, lang)}"),)))
        else:
            out.append(answer_line(label, value, lang, angle=_is_angle(p, part)))
            shown.append((label, value))
    return out + exact_forms(shown, lang)


def _is_angle(problem, part: str) -> bool:
    """True for a part the topic declares an angle in degrees (printed with its °)."""
    from ..parts import Kind, find_part
    from ..topics import topic_module
    declared = find_part(getattr(topic_module(problem.topic), "ANSWER_PARTS", ()), part)
    return declared is not None and declared.kind is Kind.ANGLE


def _undefined_groups(solution, lang, n_lights) -> dict:
    """One answer line per root cause: "n, L, cos θ, I: không xác định (…)", keyed by the
    first part it covers."""
    groups: dict[str, list] = {}
    for part in solution.parts:
        value = solution.answers.get(part)
        if isinstance(value, Undefined) and part not in _NOT_ANSWERS:
            groups.setdefault(root_reason(value, lang), []).append(part)
    lines = {}
    for reason, parts in groups.items():
        labels = ", ".join(part_label(solution.problem, q, n_lights) for q in parts)
        lines[parts[0]] = Para((Math(labels), Text(f": {LABELS[lang]['undefined']} ({reason})")))
    return lines


def _answers_backface(solution, lang):
    out: list = []
    table = _backface_table(solution, lang)
    if table is not None:
        out.append(table)
        out += exact_forms([(f"{name} ({f})", _face_value(solution, f, what)) for f in solution.problem.given["faces"]
                            for what, name in (("N", "N"), ("V", "V"), ("VdotN", "V · N"))], lang)
    for part, key in (("visible", "visible_faces"), ("hidden", "hidden_faces"),
                      ("edge_on", "edge_on_faces"), ("flipped", "flipped_faces")):
        faces = solution.answers.get(part)
        if faces is None or (part in ("edge_on", "flipped") and not faces):
            continue
        out.append(Para((Text(f"{w(key, lang)}: {', '.join(faces) if faces else w('none', lang)}."),)))
    out += _face_notes(solution, lang)
    if any(code == "eye_inside" for code, _ in solution.warnings):
        out.append(Para((Text(w("eye_inside", lang)),)))
    return out


_FACE_NOTES = ("skipped_collinear", "flipped_outward", "degenerate_face")


def _face_notes(solution, lang) -> list:
    """What the table cannot say: a face solved from another vertex triple, re-oriented, or
    with no normal."""
    from .wording import note_text
    out = []
    for st in solution.steps:
        face = _face_of(st)
        if face and st.note in _FACE_NOTES:
            out.append(Para((Text(f"{w('face', lang)} {face}: {note_text(st.note, lang, st.note_params)}."),)))
    return out


_ANSWERS = {"backface": _answers_backface}
