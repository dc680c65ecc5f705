"""The study's document, from the numbers of one run, in English or Vietnamese.

Every number shown is read from the run's results; the conclusions are sentences filled in
from those numbers (a comparison's direction is worded from its measured value).
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np

from bench import report
from bench.report import Document, Figure, Section, Table, num, pct, svg_of

TEXT = {
    "title": {"en": "cgsolve: run time against error", "vi": "cgsolve: thời gian chạy và sai số"},
    "fig_in_html": {"en": "plot in benchmark.html", "vi": "đồ thị trong benchmark.vi.html"},
    "summary": {"en": "Headline numbers", "vi": "Các con số chính"},
    "machine": {"en": "The machine it ran on", "vi": "Máy chạy đo"},
    "regen": {"en": "How to regenerate", "vi": "Cách tạo lại báo cáo"},
    "typical": {"en": "typical", "vi": "điển hình"},
    "adversarial": {"en": "adversarial", "vi": "khó (đối kháng)"},
    "exact": {"en": "exact (sympy)", "vi": "chính xác (sympy)"},
    "bounded": {"en": "bounded float (solver)", "vi": "số thực có cận sai số (bộ giải)"},
    "float64": {"en": "plain float64 (numpy)", "vi": "float64 thuần (numpy)"},
    "float32": {"en": "float32 (numpy)", "vi": "float32 (numpy)"},
}
TOPIC = {"vectors": {"en": "vectors", "vi": "véc tơ"}, "backface": {"en": "back-face removal", "vi": "loại bỏ mặt sau"},
         "zbuffer": {"en": "depth buffer", "vi": "vùng đệm độ sâu"}, "depthsort": {"en": "depth sort", "vi": "sắp xếp độ sâu"},
         "lambert": {"en": "Lambert", "vi": "Lambert"}, "gouraud": {"en": "Gouraud", "vi": "Gouraud"},
         "phong": {"en": "Phong", "vi": "Phong"}}
KIND_VI = {
    "typical": "điển hình", "nearly perpendicular": "gần vuông góc", "coordinates at 1e15": "tọa độ cỡ 10¹⁵",
    "nearly parallel": "gần song song", "eye within 1e-15 of a face plane": "mắt cách mặt phẳng của mặt cỡ 10⁻¹⁵",
    "eye exactly in a face plane": "mắt nằm đúng trên mặt phẳng của mặt", "nearly collinear face": "mặt gần thẳng hàng",
    "nearly parallel planes": "hai mặt phẳng gần song song", "exact depth tie": "độ sâu bằng nhau đúng",
    "coefficients at 1e15": "hệ số cỡ 10¹⁵", "z at 1e15, features of 0.1": "z cỡ 10¹⁵, chênh lệch 0,1",
    "keys within 1e-15": "khóa chênh nhau cỡ 10⁻¹⁵", "exact key ties": "khóa bằng nhau đúng",
    "grazing light (1e-16)": "ánh sáng sượt (10⁻¹⁶)", "scan line within 1e-15 of a vertex": "đường quét cách đỉnh cỡ 10⁻¹⁵",
    "nearly zero interpolated normal": "pháp tuyến nội suy gần bằng 0",
}
VARIANT = {"carried": {"en": "carried (one anchor)", "vi": "cộng dồn (một điểm neo)"},
           "re-anchored": {"en": "re-anchored per line", "vi": "neo lại mỗi dòng"},
           "direct": {"en": "direct formula", "vi": "công thức trực tiếp"}}
SHADING = {"flat": {"en": "flat", "vi": "phẳng"}, "gouraud": {"en": "Gouraud", "vi": "Gouraud"},
           "phong": {"en": "Phong", "vi": "Phong"}}
METHOD_KEYS = ("exact", "bounded", "float64", "float32")
PART_TEXT = {"plane.T1": {"en": "the plane of T1", "vi": "mặt phẳng của T1"},
             "key.T": {"en": "the depth key of T", "vi": "khóa độ sâu của T"},
             "vertex_normal.A": {"en": "the vertex normal at A", "vi": "pháp tuyến tại đỉnh A"},
             "faces.x=1.status": {"en": "the status of face x=1", "vi": "trạng thái của mặt x=1"},
             "N_M": {"en": "the interpolated normal N_M", "vi": "pháp tuyến nội suy N_M"}}


def part_text(part: str, lang: str) -> str:
    return PART_TEXT.get(part, {}).get(lang, part)


def t(key: str, lang: str) -> str:
    return TEXT[key][lang]


def kind(label: str, lang: str) -> str:
    return KIND_VI.get(label, label) if lang == "vi" else label


def L(en: str, vi: str, lang: str) -> str:
    return vi if lang == "vi" else en


# --- finding 1 -------------------------------------------------------------------------------------

def finding1(rows: list, lang: str) -> Section:
    s = Section(L("1. Four ways to compute, per topic", "1. Bốn cách tính, theo từng chủ đề", lang))
    n = rows[0]["n"] if rows else 0
    smaller = sorted({(TOPIC[r["topic"]][lang], r["n"]) for r in rows if r["n"] != n})
    note_en = "".join(f" ({name}: {k} each, its exact run being the slowest)" for name, k in smaller)
    note_vi = "".join(f" ({name}: mỗi lô {k} bài, vì lần chạy chính xác của nó chậm nhất)" for name, k in smaller)
    s.blocks.append(L(
        f"What was run: for each topic, a batch of {n} typical random problems and a batch of {n} adversarial "
        f"ones{note_en} (kinds below, in turn), each solved four ways: exactly by the solver (sympy; the reference), by the "
        "solver's error-bounded float path (the run grading uses: steps it cannot decide, and values whose bound "
        "is loose, are taken from an exact run), by plain float64 numpy code vectorized over the whole batch "
        "(no bounds), and by the same numpy code in float32. Problems are TOML texts read by the solver's own "
        "loader; numpy reads the same decimals (nearest floats). Time per problem: the batch's CPU time (of the process: the machine is shared) divided "
        "by its size (the exact run one problem at a time: solve() with every step recorded; the bounded run as one "
        "batch, derive_many(): problems of one structure go through one traced float run whose operations are then "
        "run over numpy arrays of every problem's numbers, with the same roundings and bounds, and a problem whose "
        "decisions differ from the traced one's is solved apart; it gives the same derivations as derive() one problem "
        "at a time, timed too; both best of 3, taken in turn, each batch cold; numpy the whole batch at once, best of 3). Relative error: "
        "|value − exact| / |exact| over every compared value, capped at 1 (a nonzero result for an exact 0 counts "
        "1); the second error column divides by max(|exact|, 1), the bounded path's stated guarantee (relative "
        "above 1, absolute below). A wrong decision: a face's status, the surface seen at a pixel, the depth-sort "
        "order, or whether the clamp max(0, cos θ) zeroed the intensity, different from the exact one. A value of the "
        "wrong sign: a compared value (or vector component) whose sign differs from the exact one's; printed beside a "
        "verdict, it contradicts it.",
        f"Đã chạy: với mỗi chủ đề, một lô {n} bài ngẫu nhiên điển hình và một lô {n} bài khó{note_vi} (các loại ở bảng "
        "dưới, lần lượt), mỗi bài tính theo bốn cách: chính xác bằng bộ giải (sympy; làm chuẩn), bằng đường số "
        "thực có cận sai số của bộ giải (đường mà việc chấm bài dùng: bước nào không quyết định được, hoặc giá trị "
        "có cận lỏng, thì lấy từ lần chạy chính xác), bằng mã numpy float64 thuần tính cả lô một lượt (không có "
        "cận), và bằng cùng mã numpy đó với float32. Bài toán là văn bản TOML đọc bằng bộ nạp của bộ giải; numpy "
        "đọc cùng các số thập phân (số thực gần nhất). Thời gian mỗi bài: thời gian CPU của cả lô (của tiến trình: máy dùng chung) chia cho số bài (bộ "
        "giải chạy chính xác từng bài một: solve() ghi mọi bước; lần chạy có cận chạy cả lô, derive_many(): các bài cùng "
        "cấu trúc đi qua một lần chạy số thực được ghi lại, rồi các phép tính của nó được chạy trên mảng numpy chứa số "
        "của mọi bài, cùng cách làm tròn và cùng cận, bài nào có quyết định khác với bài được ghi thì được giải riêng; "
        "kết quả giống hệt derive() từng bài một, cũng được đo; cả hai lấy lần nhanh nhất trong 3 lần chạy xen kẽ, mỗi lần "
        "chưa biết gì về cấu trúc; numpy cả lô một lượt, lấy lần nhanh nhất trong 3 lần). Sai số tương đối: |giá trị − chính xác| / |chính xác| trên mọi "
        "giá trị được so, chặn trên bởi 1 (kết quả khác 0 khi đáp số đúng bằng 0 tính là 1); cột sai số thứ hai "
        "chia cho max(|chính xác|; 1), đúng bảo đảm mà đường có cận nêu ra (tương đối khi lớn hơn 1, tuyệt đối "
        "khi nhỏ hơn). Quyết định sai: trạng thái của một mặt, mặt nhìn thấy tại một điểm ảnh, thứ tự sắp xếp độ "
        "sâu, hay việc max(0; cos θ) có đưa cường độ về 0 hay không, khác với kết quả chính xác. Giá trị sai dấu: một "
        "giá trị được so (hay một thành phần véc tơ) có dấu khác dấu của giá trị chính xác; in cạnh một kết luận, nó mâu "
        "thuẫn với kết luận đó.", lang))
    kinds = {}
    for r in rows:
        if r["batch"] == "adversarial":
            kinds[r["topic"]] = r["kinds"]
    s.blocks.append(Table([L("topic", "chủ đề", lang), L("adversarial kinds", "các loại bài khó", lang)],
                          [[TOPIC[k][lang], "; ".join(kind(x, lang) for x in v)] for k, v in kinds.items()]))
    head = [L("topic", "chủ đề", lang), L("batch", "lô", lang)] + [t(m, lang) for m in METHOD_KEYS] + [
        L("bounded, one problem at a time", "có cận, từng bài một", lang),
        L("bounded: from one tape", "có cận: lấy từ một lần ghi", lang),
        L("bounded: exact fallback", "có cận: phải tính chính xác", lang)]
    body = []
    for r in rows:
        m = r["methods"]
        body.append([TOPIC[r["topic"]][lang], t(r["batch"], lang)] + [num(m[k]["us_per_problem"], lang) for k in METHOD_KEYS]
                    + [num(m["bounded"].get("us_one_at_a_time", m["bounded"]["us_per_problem"]), lang),
                       pct(m["bounded"].get("from_tape", 0.0), lang), pct(m["bounded"]["fallback_rate"], lang)])
    s.blocks.append(Table(head, body, L("Time per problem (µs)", "Thời gian mỗi bài (µs)", lang)))
    head = [L("topic", "chủ đề", lang), L("batch", "lô", lang)]
    head += [L(f"max rel. error: {t(k, lang)}", f"sai số tương đối lớn nhất: {t(k, lang)}", lang) for k in METHOD_KEYS[1:]]
    head += [L(f"max error / max(|exact|, 1): {t(k, lang)}", f"sai số / max(|chính xác|; 1): {t(k, lang)}", lang) for k in METHOD_KEYS[1:]]
    body = [[TOPIC[r["topic"]][lang], t(r["batch"], lang)] + [num(r["methods"][k]["max_rel_err"], lang) for k in METHOD_KEYS[1:]]
            + [num(r["methods"][k]["max_err_floor1"], lang) for k in METHOD_KEYS[1:]] for r in rows]
    s.blocks.append(Table(head, body, L("Errors against the exact answers", "Sai số so với đáp số chính xác", lang)))
    head = [L("topic", "chủ đề", lang), L("batch", "lô", lang)]
    head += [L(f"wrong decisions: {t(k, lang)}", f"quyết định sai: {t(k, lang)}", lang) for k in METHOD_KEYS[1:]]
    head += [L(f"values of the wrong sign: {t(k, lang)}", f"giá trị sai dấu: {t(k, lang)}", lang) for k in METHOD_KEYS[1:]]
    body = []
    for r in rows:
        m = r["methods"]
        dec = [f"{m[k]['wrong_decisions']} / {m[k]['decisions']}" if m[k]["decisions"] else "—" for k in METHOD_KEYS[1:]]
        flips = [f"{m[k]['sign_flips']} / {m[k]['signed_values']}" for k in METHOD_KEYS[1:]]
        body.append([TOPIC[r["topic"]][lang], t(r["batch"], lang)] + dec + flips)
    s.blocks.append(Table(head, body, L("Wrong decisions, and values of the wrong sign (of those compared)",
                                        "Quyết định sai, và giá trị sai dấu (trên số được so)", lang)))
    body = []
    for r in rows:
        for label, k in r.get("by_kind", {}).items():
            if r["batch"] != "adversarial":
                continue
            dec = [f"{k[m]['wrong_decisions']} / {k[m]['decisions']}" if k[m]["decisions"] else "—" for m in METHOD_KEYS[1:]]
            body.append([TOPIC[r["topic"]][lang], kind(label, lang), num(k["n"], lang), pct(k["fallback_rate"], lang)] + dec
                        + [num(k[m]["max_rel_err"], lang) for m in ("float64", "float32")]
                        + [f"{k[m]['sign_flips']} / {k[m]['signed_values']}" for m in ("bounded", "float64")])
    if body:
        head = [L("topic", "chủ đề", lang), L("adversarial kind", "loại bài khó", lang), L("problems", "số bài", lang),
                L("bounded: exact fallback", "có cận: phải tính chính xác", lang)]
        head += [L(f"wrong decisions: {t(m, lang)}", f"quyết định sai: {t(m, lang)}", lang) for m in METHOD_KEYS[1:]]
        head += [L(f"max rel. error: {t(m, lang)}", f"sai số tương đối lớn nhất: {t(m, lang)}", lang) for m in ("float64", "float32")]
        head += [L(f"values of the wrong sign: {t(m, lang)}", f"giá trị sai dấu: {t(m, lang)}", lang) for m in ("bounded", "float64")]
        s.blocks.append(Table(head, body, L("The adversarial batch, kind by kind", "Lô bài khó, theo từng loại", lang)))
    s.blocks.append(Figure(plot1(rows, lang), L(
        "Left: time per problem, typical batch (log scale). Right: largest error divided by max(|exact|, 1), adversarial "
        "batch (0 drawn at 10⁻¹⁸; the relative errors, which reach 1 near exact zeros for every float method, are in the tables).",
        "Trái: thời gian mỗi bài, lô điển hình (thang logarit). Phải: sai số lớn nhất chia cho max(|chính xác|; 1), lô khó "
        "(0 vẽ ở 10⁻¹⁸; sai số tương đối, lên tới 1 gần các đáp số bằng 0 với mọi cách tính bằng số thực, có trong các bảng).", lang)))
    s.blocks.append(conclusion1(rows, lang))
    return s


def plot1(rows, lang):
    topics = [r["topic"] for r in rows if r["batch"] == "typical"]
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.4))
    x = np.arange(len(topics))
    w = 0.2
    for j, k in enumerate(METHOD_KEYS):
        times = [r["methods"][k]["us_per_problem"] for r in rows if r["batch"] == "typical"]
        axes[0].bar(x + (j - 1.5) * w, times, w, label=t(k, lang))
    axes[0].set_yscale("log")
    axes[0].set_ylabel(L("µs per problem", "µs mỗi bài", lang))
    for j, k in enumerate(METHOD_KEYS[1:]):
        errs = [max(r["methods"][k]["max_err_floor1"], 1e-18) for r in rows if r["batch"] == "adversarial"]
        axes[1].bar(x + (j - 1) * 0.27, errs, 0.27, label=t(k, lang), color=f"C{j + 1}")
    axes[1].set_yscale("log")
    axes[1].set_ylim(1e-18, 3)
    axes[1].set_ylabel(L("max error / max(|exact|, 1)", "sai số / max(|chính xác|; 1)", lang))
    for ax in axes:
        ax.set_xticks(x, [TOPIC[k][lang] for k in topics], rotation=30, ha="right")
        ax.grid(axis="y", alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[1].legend(fontsize=7)
    return svg_of(fig)


def conclusion1(rows, lang) -> str:
    typ = [r for r in rows if r["batch"] == "typical"]
    adv = [r for r in rows if r["batch"] == "adversarial"]

    def total(rs, k, key="wrong_decisions"):
        return sum(r["methods"][k][key] for r in rs)

    bounded_wrong = total(rows, "bounded")
    decisions_adv = total(adv, "float64", "decisions")
    f64_wrong, f32_wrong = total(adv, "float64"), total(adv, "float32")
    f64_typ_wrong, f32_typ_wrong = total(typ, "float64"), total(typ, "float32")
    fb_typ = max(r["methods"]["bounded"]["fallback_rate"] for r in typ)
    fb_adv = [r["methods"]["bounded"]["fallback_rate"] for r in adv]
    worst_bounded = max(r["methods"]["bounded"]["max_err_floor1"] for r in rows)
    worst_f64 = max(r["methods"]["float64"]["max_rel_err"] for r in adv)
    speed_vs_exact = [r["methods"]["exact"]["us_per_problem"] / r["methods"]["bounded"]["us_per_problem"] for r in typ]
    cost_vs_f64 = [r["methods"]["bounded"]["us_per_problem"] / r["methods"]["float64"]["us_per_problem"] for r in typ]
    slow_adv = [r["methods"]["bounded"]["us_per_problem"] / r["methods"]["exact"]["us_per_problem"] for r in adv]
    one_vs_exact = [r["methods"]["exact"]["us_per_problem"] / r["methods"]["bounded"].get("us_one_at_a_time", r["methods"]["bounded"]["us_per_problem"])
                    for r in typ]
    batched = {TOPIC[r["topic"]]["en"]: r["methods"]["exact"]["us_per_problem"] / r["methods"]["bounded"]["us_per_problem"] for r in typ}
    batched_vi = {TOPIC[r["topic"]]["vi"]: v for r, v in zip(typ, batched.values())}
    per_topic_en = "; ".join(f"{k} {num(v, 'en')}×" for k, v in batched.items())
    per_topic_vi = "; ".join(f"{k} {num(v, 'vi')} lần" for k, v in batched_vi.items())
    med = lambda xs: float(np.median(xs))  # noqa: E731
    en = (f"Conclusion: the bounded float path took {bounded_wrong} wrong decisions in all batches; plain float64 took "
          f"{f64_wrong} of {decisions_adv} on the adversarial batch ({f64_typ_wrong} on the typical one) and float32 "
          f"{f32_wrong} ({f32_typ_wrong} typical). The largest error of plain float64 on the adversarial batch is "
          f"{num(worst_f64, 'en')} relative; the bounded path's values stay within {num(worst_bounded, 'en')} of the exact "
          f"ones (relative above 1, absolute below). On typical problems the bounded path fell back to exact for at "
          f"most {pct(fb_typ, 'en')} of a batch and is a median {num(med(speed_vs_exact), 'en')}× faster than exact as a batch "
          f"({per_topic_en}), {num(med(one_vs_exact), 'en')}× one problem at a "
          "time; "
          f"it costs a median {num(med(cost_vs_f64), 'en')}× the time of vectorized plain float64 (one problem at a "
          f"time in Python against a whole batch in numpy). On adversarial batches it fell back for "
          f"{pct(min(fb_adv), 'en')} to {pct(max(fb_adv), 'en')} of problems and its time is then "
          f"{num(min(slow_adv), 'en')}× to {num(max(slow_adv), 'en')}× the exact path's (the float attempt plus the exact "
          "run): that is what the bounds cost, and the wrong decisions above are what plain floats get wrong.")
    vi = (f"Kết luận: đường số thực có cận không quyết định sai lần nào ({bounded_wrong}) trên mọi lô; float64 thuần sai "
          f"{f64_wrong} trên {decisions_adv} quyết định ở lô khó ({f64_typ_wrong} ở lô điển hình), float32 sai {f32_wrong} "
          f"({f32_typ_wrong} ở lô điển hình). Sai số tương đối lớn nhất của float64 thuần ở lô khó là {num(worst_f64, 'vi')}; "
          f"giá trị của đường có cận cách đáp số chính xác không quá {num(worst_bounded, 'vi')} (tương đối khi lớn hơn 1, "
          f"tuyệt đối khi nhỏ hơn). Với bài điển hình, đường có cận phải tính chính xác cho nhiều nhất {pct(fb_typ, 'vi')} số "
          f"bài của một lô và nhanh hơn đường chính xác {num(med(speed_vs_exact), 'vi')} lần (trung vị) khi chạy cả lô "
          f"({per_topic_vi}), {num(med(one_vs_exact), 'vi')} lần khi "
          "chạy từng bài một; nó tốn gấp "
          f"{num(med(cost_vs_f64), 'vi')} lần (trung vị) thời gian của float64 thuần tính cả lô (từng bài bằng Python so với "
          f"cả lô bằng numpy). Ở lô khó, nó phải tính chính xác cho {pct(min(fb_adv), 'vi')} đến {pct(max(fb_adv), 'vi')} số "
          f"bài và khi đó tốn {num(min(slow_adv), 'vi')} đến {num(max(slow_adv), 'vi')} lần thời gian của đường chính xác "
          "(lần thử bằng số thực cộng lần chạy chính xác): đó là cái giá của các cận; các quyết định sai ở trên là điều số "
          "thực thuần làm sai.")
    flips = sum(r["methods"]["bounded"]["sign_flips"] for r in rows)
    flips_f64 = sum(r["methods"]["float64"]["sign_flips"] for r in rows)
    where = sorted({TOPIC[r["topic"]][lang] for r in rows if r["methods"]["bounded"]["sign_flips"]})
    if flips:
        en += (f" But {flips} values of the bounded path have the wrong sign ({', '.join(where)}; plain float64: {flips_f64}): "
               "values within their absolute guarantee of an exact value near 0, printed with the opposite sign, so a float "
               "worked solution can show a number that contradicts its (right) verdict; the values shown with a decision "
               "taken from the exact run should come from that run too.")
        vi += (f" Tuy vậy, {flips} giá trị của đường có cận bị sai dấu ({', '.join(where)}; float64 thuần: {flips_f64}): đó là "
               "những giá trị nằm trong bảo đảm sai số tuyệt đối quanh một đáp số chính xác gần 0 nhưng in ra với dấu ngược "
               "lại, nên lời giải bằng số thực có thể in một con số mâu thuẫn với kết luận (đúng) của nó; các giá trị in cạnh "
               "một quyết định lấy từ lần chạy chính xác cũng nên lấy từ lần chạy đó.")
    else:
        en += (f" No value of the bounded path has the wrong sign (plain float64: {flips_f64}): a value whose error bound "
               "contains 0 is taken from the exact run, as a decision is.")
        vi += (f" Không giá trị nào của đường có cận bị sai dấu (float64 thuần: {flips_f64}): giá trị nào có cận sai số "
               "chứa 0 thì được lấy từ lần chạy chính xác, như một quyết định.")
    # the float attempt's cost on a hard problem: the bounded path's time beyond the exact one, against
    # the same topic's float attempt on typical problems (no fallback there)
    attempt = {r["topic"]: r["methods"]["bounded"]["us_per_problem"] for r in typ}
    excess = [(r["methods"]["bounded"]["us_per_problem"] - r["methods"]["exact"]["us_per_problem"]) / attempt[r["topic"]]
              for r in adv if r["topic"] in attempt]
    if excess:
        en += (f" On the adversarial batches the bounded path's time beyond the exact path's is at most "
               f"{num(max(excess), 'en')}× the same topic's float attempt on the typical batch.")
        vi += (f" Ở lô khó, thời gian đường có cận tốn thêm so với đường chính xác nhiều nhất bằng {num(max(excess), 'vi')} "
               "lần thời gian lần thử bằng số thực của cùng chủ đề ở lô điển hình.")
    if bounded_wrong:
        en = en.replace("Conclusion:", "Conclusion (a defect to fix: the bounded path must never decide wrong):")
        vi = vi.replace("Kết luận:", "Kết luận (một lỗi cần sửa: đường có cận không được quyết định sai):")
    return vi if lang == "vi" else en


# --- finding 2 -------------------------------------------------------------------------------------

def finding2(f2: dict, lang: str) -> Section:
    A, B, C, D = f2["plane"]
    plane = {lg: f"{'' if A == 1 else A}x + {B}y + {num(C, lg)}z − {num(-D, lg)} = 0" for lg in ("en", "vi")}
    s = Section(L("2. Incremental depth along a scan line", "2. Độ sâu tính tăng dần dọc đường quét", lang))
    s.blocks.append(L(
        f"What was run: the plane {plane['en']} (z from 5 down to about 4.67; A/C is not a binary "
        f"fraction), a raster of {f2['lines']} scan lines of L pixels for L = 10 … 10⁶, depths by the slides' increment "
        "z(x+1, y) = z − A/C, carried across lines with z(0, y+1) = z(0, y) − B/C or re-anchored at each line's start by "
        "the direct formula, and by the direct formula z = −(Ax + By + D)/C at every pixel; in float32 and float64. "
        "The reference is the exact depth: its numerator is an exact integer, so one division rounds it correctly "
        "(within 1.1×10⁻¹⁶ relative). That is also why the direct formula in float64 shows no error at all here. "
        f"Time per pixel: compiled loops (numba) writing a line buffer, best of 3 over {num(f2['timing_pixels'], 'en')} pixels.",
        f"Đã chạy: mặt phẳng {plane['vi']} (z giảm từ 5 xuống khoảng 4,67; A/C không phải phân số nhị "
        f"phân), một lưới {f2['lines']} đường quét mỗi đường L điểm ảnh với L = 10 … 10⁶, độ sâu tính theo công thức tăng dần "
        "của bài giảng z(x+1, y) = z − A/C, hoặc cộng dồn qua các dòng với z(0, y+1) = z(0, y) − B/C, hoặc neo lại đầu mỗi "
        "dòng bằng công thức trực tiếp, và bằng công thức trực tiếp z = −(Ax + By + D)/C tại mọi điểm ảnh; với float32 và "
        "float64. Chuẩn so sánh là độ sâu chính xác: tử số là số nguyên chính xác nên một phép chia làm tròn đúng (sai "
        "tương đối không quá 1,1×10⁻¹⁶). Cũng vì thế công thức trực tiếp với float64 ở đây không có sai số nào. Thời gian "
        f"mỗi điểm ảnh: vòng lặp biên dịch (numba) ghi vào bộ đệm một dòng, lấy lần nhanh nhất trong 3 lần trên "
        f"{num(f2['timing_pixels'], 'vi')} điểm ảnh.", lang))
    lengths = sorted({r["length"] for r in f2["errors"]})
    head = [L("arithmetic", "số học", lang), L("method", "cách tính", lang)] + [f"L = {num(x, lang)}" for x in lengths]
    body = []
    for dtype in ("float32", "float64"):
        for v in ("carried", "re-anchored", "direct"):
            errs = {r["length"]: r["max_abs"] for r in f2["errors"] if r["dtype"] == dtype and r["variant"] == v}
            body.append([dtype, VARIANT[v][lang]] + [num(errs[x], lang) for x in lengths])
    s.blocks.append(Table(head, body, L("Max |z − exact| over the raster", "|z − chính xác| lớn nhất trên lưới", lang)))
    body = [[r["dtype"], VARIANT[r["variant"]][lang], num(r["ns_per_pixel"], lang)] for r in f2["timing"]]
    s.blocks.append(Table([L("arithmetic", "số học", lang), L("method", "cách tính", lang), L("ns per pixel", "ns mỗi điểm ảnh", lang)],
                          body, L("Time per pixel", "Thời gian mỗi điểm ảnh", lang)))
    fig, ax = plt.subplots(figsize=(6, 3.4))
    for dtype, style in (("float32", "-"), ("float64", "--")):
        for j, v in enumerate(("carried", "re-anchored", "direct")):
            pts = [(r["length"], r["max_abs"]) for r in f2["errors"] if r["dtype"] == dtype and r["variant"] == v and r["max_abs"] > 0]
            if pts:
                ax.plot(*zip(*pts), style, marker="o", ms=3, color=f"C{j}", label=f"{dtype}, {VARIANT[v][lang]}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(L("scan line length L (pixels)", "độ dài đường quét L (điểm ảnh)", lang))
    ax.set_ylabel(L("max |z − exact|", "|z − chính xác| lớn nhất", lang))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    s.blocks.append(Figure(svg_of(fig), L("Error growth against length (zero errors are not drawn: float64 direct).",
                                          "Sai số tăng theo độ dài (sai số bằng 0 không vẽ: float64 trực tiếp).", lang)))
    e = {(r["dtype"], r["variant"], r["length"]): r for r in f2["errors"]}
    top = max(lengths)
    growth = e[("float32", "re-anchored", top)]["max_abs"] / max(e[("float32", "re-anchored", 1000)]["max_abs"], 1e-300)
    tm = {(r["dtype"], r["variant"]): r["ns_per_pixel"] for r in f2["timing"]}
    saving = max(1 - tm[(d, "re-anchored")] / tm[(d, "direct")] for d in ("float32", "float64"))
    if saving <= 0:
        inc_en, inc_vi = ("the increment is not faster than the direct formula here, so its error buys nothing",
                          "ở đây cách tăng dần không nhanh hơn công thức trực tiếp, nên sai số của nó không đổi được gì")
    else:
        inc_en = f"the increment saves at most {pct(saving, 'en')} of the time, at the price of that error"
        inc_vi = f"cách tăng dần tiết kiệm nhiều nhất {pct(saving, 'vi')} thời gian, đổi lấy sai số đó"
    s.blocks.append(L(
        f"Conclusion: the increment's error grows in proportion to the line's length (float32, re-anchored: "
        f"{num(e[('float32', 're-anchored', 1000)]['max_abs'], 'en')} at 1,000 pixels, {num(e[('float32', 're-anchored', top)]['max_abs'], 'en')} "
        f"at 10⁶, ×{num(growth, 'en')}; relative {num(e[('float32', 're-anchored', top)]['max_rel'], 'en')}), while the direct formula's "
        f"stays at one rounding ({num(e[('float32', 'direct', top)]['max_abs'], 'en')} in float32). Re-anchoring per line removes only "
        f"what is carried from line to line (float32 carried {num(e[('float32', 'carried', top)]['max_abs'], 'en')} against "
        f"{num(e[('float32', 're-anchored', top)]['max_abs'], 'en')} at 10⁶ over {f2['lines']} lines); along a line it changes nothing. "
        f"float64 increments reach {num(e[('float64', 're-anchored', top)]['max_abs'], 'en')} at 10⁶. Compiled, the direct formula costs "
        f"{num(tm[('float32', 'direct')], 'en')} ns per pixel in float32 against {num(tm[('float32', 're-anchored')], 'en')} for the increment "
        f"({num(tm[('float64', 'direct')], 'en')} against {num(tm[('float64', 're-anchored')], 'en')} in float64): " + inc_en + "; the solver's float path uses z₀ + k·Δz (no accumulation) and its depth-buffer verdicts "
        "are exact (finding 1).",
        f"Kết luận: sai số của cách tăng dần tỉ lệ với độ dài đường quét (float32, neo lại mỗi dòng: "
        f"{num(e[('float32', 're-anchored', 1000)]['max_abs'], 'vi')} ở 1 000 điểm ảnh, {num(e[('float32', 're-anchored', top)]['max_abs'], 'vi')} "
        f"ở 10⁶, gấp {num(growth, 'vi')} lần; tương đối {num(e[('float32', 're-anchored', top)]['max_rel'], 'vi')}), còn công thức trực tiếp "
        f"chỉ sai một lần làm tròn ({num(e[('float32', 'direct', top)]['max_abs'], 'vi')} với float32). Neo lại mỗi dòng chỉ bỏ được phần "
        f"sai số mang từ dòng này sang dòng khác (float32 cộng dồn {num(e[('float32', 'carried', top)]['max_abs'], 'vi')} so với "
        f"{num(e[('float32', 're-anchored', top)]['max_abs'], 'vi')} ở 10⁶ qua {f2['lines']} dòng); dọc một dòng thì không đổi gì. Với "
        f"float64, cách tăng dần sai tới {num(e[('float64', 're-anchored', top)]['max_abs'], 'vi')} ở 10⁶. Khi biên dịch, công thức trực "
        f"tiếp tốn {num(tm[('float32', 'direct')], 'vi')} ns mỗi điểm ảnh với float32 so với {num(tm[('float32', 're-anchored')], 'vi')} của "
        f"cách tăng dần ({num(tm[('float64', 'direct')], 'vi')} so với {num(tm[('float64', 're-anchored')], 'vi')} với float64): " + inc_vi + "; đường số thực của bộ giải dùng z₀ + k·Δz (không cộng "
        "dồn) và các kết luận của vùng đệm độ sâu là chính xác (phần 1).", lang))
    return s


# --- finding 3 -------------------------------------------------------------------------------------

def finding3(f3: dict, lang: str) -> Section:
    s = Section(L("3. Shading quality against cost", "3. Chất lượng tô bóng và chi phí", lang))
    Lx, Ly, Lz = f3["light"]
    s.blocks.append(L(
        f"What was run: a UV sphere of radius 1 (vertices on the sphere, the sphere's own normals at the vertices) "
        f"rendered at {f3['size']} × {f3['size']} with an orthographic camera, one far light toward ({Lx:g}, {Ly:g}, {Lz:g}), "
        "kd = 1, flat, Gouraud and Phong shading, as the tessellation grows. Reference: Lambert's law per pixel on the "
        "true sphere under the pixel's centre, in float64; checked exactly (sympy) on a sample of pixels, where it is "
        f"off by at most {num(f3['reference_error'], 'en')}. Errors over the pixels both cover; time: best of 3 frames.",
        f"Đã chạy: một mặt cầu UV bán kính 1 (đỉnh nằm trên mặt cầu, pháp tuyến tại đỉnh là pháp tuyến thật của mặt "
        f"cầu) vẽ ở {f3['size']} × {f3['size']} với camera chiếu song song, một nguồn sáng ở xa theo hướng ({Lx:g}; {Ly:g}; {Lz:g}), "
        "kd = 1, tô bóng phẳng, Gouraud và Phong, khi lưới tam giác mịn dần. Chuẩn so sánh: định luật Lambert tại từng "
        "điểm ảnh trên mặt cầu thật dưới tâm điểm ảnh, tính bằng float64; kiểm tra chính xác (sympy) trên một mẫu điểm "
        f"ảnh, lệch không quá {num(f3['reference_error'], 'vi')}. Sai số lấy trên các điểm ảnh cả hai cùng phủ; thời gian: lần "
        "nhanh nhất trong 3 khung hình.", lang))
    head = [L("triangles", "số tam giác", lang), L("shading", "tô bóng", lang), "RMSE", L("max error", "sai số lớn nhất", lang),
            L("ms per frame", "ms mỗi khung", lang)]
    body = [[num(r["triangles"], lang), SHADING[r["shading"]][lang], num(r["rmse"], lang), num(r["max"], lang), num(r["ms"], lang)]
            for r in f3["rows"]]
    s.blocks.append(Table(head, body, L("Image error against the per-pixel reference (intensity 0…1)",
                                        "Sai số ảnh so với chuẩn từng điểm ảnh (cường độ 0…1)", lang)))
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.4))
    for j, sh in enumerate(("flat", "gouraud", "phong")):
        rs = [r for r in f3["rows"] if r["shading"] == sh]
        axes[0].plot([r["triangles"] for r in rs], [r["rmse"] for r in rs], marker="o", ms=3, color=f"C{j}", label=f"{SHADING[sh][lang]} RMSE")
        axes[0].plot([r["triangles"] for r in rs], [r["max"] for r in rs], ":", marker=".", color=f"C{j}", label=f"{SHADING[sh][lang]} max")
        axes[1].plot([r["triangles"] for r in rs], [r["ms"] for r in rs], marker="o", ms=3, color=f"C{j}", label=SHADING[sh][lang])
    for ax in axes:
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(L("triangles", "số tam giác", lang))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_ylabel(L("error", "sai số", lang))
    axes[1].set_ylabel(L("ms per frame", "ms mỗi khung", lang))
    s.blocks.append(Figure(svg_of(fig), L("Left: error against tessellation. Right: time per frame.",
                                          "Trái: sai số theo độ mịn của lưới. Phải: thời gian mỗi khung hình.", lang)))
    by = {(r["shading"], r["segments"]): r for r in f3["rows"]}
    segs = sorted({r["segments"] for r in f3["rows"]})
    lo, hi = segs[-3], segs[-1]

    def order(sh):     # error ~ h^p with h ~ 1/segments: p from the last two doublings
        return math.log2(by[(sh, lo)]["rmse"] / by[(sh, hi)]["rmse"]) / math.log2(hi / lo)

    top = {sh: by[(sh, hi)] for sh in ("flat", "gouraud", "phong")}
    match = next((r for r in sorted(f3["rows"], key=lambda r: r["triangles"]) if r["shading"] == "flat"
                  and r["rmse"] <= by[("gouraud", segs[2])]["rmse"]), None)
    match_en = (f"flat shading needs {num(match['triangles'], 'en')} triangles to match Gouraud's RMSE at {num(by[('gouraud', segs[2])]['triangles'], 'en')}"
                if match else f"flat shading never matches Gouraud's RMSE at {num(by[('gouraud', segs[2])]['triangles'], 'en')} triangles here")
    match_vi = (f"tô bóng phẳng cần {num(match['triangles'], 'vi')} tam giác mới bằng RMSE của Gouraud với {num(by[('gouraud', segs[2])]['triangles'], 'vi')}"
                if match else f"tô bóng phẳng ở đây không lần nào bằng RMSE của Gouraud với {num(by[('gouraud', segs[2])]['triangles'], 'vi')} tam giác")
    ref_g = by[("gouraud", segs[2])]
    if match:
        cheaper = match["ms"] < ref_g["ms"]
        cost_en = (f"For the same RMSE, flat shading on the finer mesh takes {num(match['ms'], 'en')} ms against Gouraud's "
                   f"{num(ref_g['ms'], 'en')} ms: " + ("more triangles shaded flat are the cheaper way to that quality here."
                                                       if cheaper else "Gouraud is the cheaper way to that quality here."))
        cost_vi = (f"Với cùng RMSE, tô phẳng trên lưới mịn hơn mất {num(match['ms'], 'vi')} ms so với {num(ref_g['ms'], 'vi')} ms "
                   "của Gouraud: " + ("ở đây, thêm tam giác và tô phẳng là cách rẻ hơn để đạt chất lượng đó."
                                      if cheaper else "ở đây, Gouraud là cách rẻ hơn để đạt chất lượng đó."))
    else:
        cost_en = cost_vi = ""
    s.blocks.append(L(
        f"Conclusion: RMSE falls about as segments^−{num(order('flat'), 'en')} for flat, ^−{num(order('gouraud'), 'en')} for Gouraud and "
        f"^−{num(order('phong'), 'en')} for Phong; at {num(top['flat']['triangles'], 'en')} triangles: flat {num(top['flat']['rmse'], 'en')}, "
        f"Gouraud {num(top['gouraud']['rmse'], 'en')}, Phong {num(top['phong']['rmse'], 'en')} (max {num(top['flat']['max'], 'en')}, "
        f"{num(top['gouraud']['max'], 'en')}, {num(top['phong']['max'], 'en')}); {match_en}. Per frame, flat costs "
        f"{num(top['flat']['ms'], 'en')} ms, Gouraud {num(top['gouraud']['ms'], 'en')} ms and Phong {num(top['phong']['ms'], 'en')} ms at the "
        "finest mesh. " + cost_en,
        f"Kết luận: RMSE giảm cỡ (số đoạn)^−{num(order('flat'), 'vi')} với tô phẳng, ^−{num(order('gouraud'), 'vi')} với Gouraud và "
        f"^−{num(order('phong'), 'vi')} với Phong; với {num(top['flat']['triangles'], 'vi')} tam giác: phẳng {num(top['flat']['rmse'], 'vi')}, "
        f"Gouraud {num(top['gouraud']['rmse'], 'vi')}, Phong {num(top['phong']['rmse'], 'vi')} (lớn nhất {num(top['flat']['max'], 'vi')}; "
        f"{num(top['gouraud']['max'], 'vi')}; {num(top['phong']['max'], 'vi')}); {match_vi}. Mỗi khung hình, tô phẳng tốn "
        f"{num(top['flat']['ms'], 'vi')} ms, Gouraud {num(top['gouraud']['ms'], 'vi')} ms và Phong {num(top['phong']['ms'], 'vi')} ms ở lưới mịn "
        "nhất. " + cost_vi, lang))
    return s


# --- finding 4 -------------------------------------------------------------------------------------

def finding4(f4: dict, lang: str) -> Section:
    s = Section(L("4. Skipping what is not needed", "4. Bỏ qua những gì không cần", lang))
    s.blocks.append(L(
        "What was run: bundled problems solved with every part asked and with one part asked (sympy's cache cleared "
        "before each try, best of 5); a closed sphere of 65,024 triangles at 512 × 512 with and without back-face "
        "culling (flat shading); 10,000 random triangles listed far to near (so the listed order is an exact painter's "
        "order) with the depth buffer and without any depths; a question that needs no picture.",
        "Đã chạy: các bài có sẵn, giải khi hỏi mọi phần và khi chỉ hỏi một phần (xóa bộ nhớ đệm của sympy trước mỗi lần, "
        "lấy lần nhanh nhất trong 5 lần); một mặt cầu kín 65 024 tam giác ở 512 × 512 có và không loại bỏ mặt sau (tô "
        "phẳng); 10 000 tam giác ngẫu nhiên liệt kê từ xa đến gần (nên thứ tự liệt kê đúng là thứ tự của thuật toán họa "
        "sĩ) với vùng đệm độ sâu và không tính độ sâu nào; một câu hỏi không cần hình.", lang))
    path = {"exact": L("exact", "chính xác", lang), "bounded float": L("bounded float", "số thực có cận", lang)}
    body = [[r["title"][lang], part_text(r["part"], lang), path[r["path"]], num(r["all_ms"], lang), num(r["one_ms"], lang),
             num(r["all_ms"] / r["one_ms"], lang) + "×"] for r in f4["one_part"]]
    s.blocks.append(Table([L("problem", "bài", lang), L("part asked", "phần được hỏi", lang), L("path", "đường tính", lang),
                           L("all parts, ms", "mọi phần, ms", lang), L("one part, ms", "một phần, ms", lang),
                           L("saving", "tiết kiệm", lang)], body, L("One part asked against all parts", "Hỏi một phần so với mọi phần", lang)))
    c, p, n = f4["culling"], f4["painter"], f4["no_picture"]
    yes = lambda b: L("yes", "có", lang) if b else L("NO", "KHÔNG", lang)  # noqa: E731
    body = [[L("back-face culling, closed sphere", "loại bỏ mặt sau, mặt cầu kín", lang), num(c["off_ms"], lang), num(c["on_ms"], lang),
             num(c["off_ms"] / c["on_ms"], lang) + "×", yes(c["same"])],
            [L("painter's order exact: no depth buffer", "thứ tự họa sĩ đúng: không cần vùng đệm độ sâu", lang), num(p["zbuffer_ms"], lang),
             num(p["none_ms"], lang), num(p["zbuffer_ms"] / p["none_ms"], lang) + "×", yes(p["same"])]]
    s.blocks.append(Table([L("what is skipped", "bỏ qua gì", lang), L("with it, ms", "có làm, ms", lang), L("skipped, ms", "bỏ qua, ms", lang),
                           L("saving", "tiết kiệm", lang), L("same picture", "cùng hình", lang)], body,
                          L("Renderer", "Bộ vẽ", lang)))
    best = max(f4["one_part"], key=lambda r: r["all_ms"] / r["one_ms"])
    worst = min(f4["one_part"], key=lambda r: r["all_ms"] / r["one_ms"])
    s.blocks.append(L(
        f"Conclusion: asking one part saves {num(worst['all_ms'] / worst['one_ms'], 'en')}× ({part_text(worst['part'], 'en')}) to "
        f"{num(best['all_ms'] / best['one_ms'], 'en')}× ({part_text(best['part'], 'en')}); culling a closed mesh saves "
        f"{num(c['off_ms'] / c['on_ms'], 'en')}× with the same picture; an exact painter's order without depths saves "
        f"{num(p['zbuffer_ms'] / p['none_ms'], 'en')}× (same picture: {yes(p['same'])}); deciding that a vector question needs no "
        f"picture takes {num(n['decide_us'], 'en')} µs and nothing is rasterized (a small problem figure would take "
        f"{num(n['figure_ms'], 'en')} ms).",
        f"Kết luận: chỉ hỏi một phần tiết kiệm từ {num(worst['all_ms'] / worst['one_ms'], 'vi')} lần ({part_text(worst['part'], 'vi')}) "
        f"đến {num(best['all_ms'] / best['one_ms'], 'vi')} lần ({part_text(best['part'], 'vi')}); loại bỏ mặt sau của lưới kín tiết kiệm "
        f"{num(c['off_ms'] / c['on_ms'], 'vi')} lần mà hình không đổi; thứ tự họa sĩ đúng mà không tính độ sâu tiết kiệm "
        f"{num(p['zbuffer_ms'] / p['none_ms'], 'vi')} lần (cùng hình: {yes(p['same'])}); việc quyết định rằng một câu hỏi véc tơ không cần "
        f"hình mất {num(n['decide_us'], 'vi')} µs và không vẽ gì (một hình nhỏ của bài sẽ mất {num(n['figure_ms'], 'vi')} ms).", lang))
    return s


# --- finding 5 -------------------------------------------------------------------------------------

def finding5(results: dict, lang: str) -> Section:
    s = Section(L("5. The renderer against llvmpipe, the grader against a naive baseline",
                  "5. Bộ vẽ so với llvmpipe, bộ chấm so với cách chấm ngây thơ", lang))
    r = results["render"]
    s.blocks.append(L(
        f"The renderer: `{r['command']}` (random triangles, ours against Mesa's llvmpipe through moderngl in the same "
        f"run; ratio = ours / llvmpipe, lower is better), {num(r['seconds'], 'en')} s. Its output, as it printed it:",
        f"Bộ vẽ: `{r['command']}` (tam giác ngẫu nhiên, bộ vẽ của dự án so với llvmpipe của Mesa qua moderngl trong cùng "
        f"một lần chạy; tỉ số = của dự án / llvmpipe, càng nhỏ càng tốt), {num(r['seconds'], 'vi')} giây.", lang))
    out = r["stdout"] if r["ok"] else r["stdout"] + "\n" + r["stderr"]
    table = render_table(out, lang) if lang == "vi" else None
    if table is not None:
        s.blocks.append(table)
        s.blocks.append("Các phép đo tiết kiệm mà chương trình này in thêm (loại bỏ mặt sau, cách tô bóng, thứ tự họa sĩ, "
                        "câu hỏi không cần hình) có trong bản tiếng Anh; phần 4 đo lại chúng ở trên.")
    elif lang == "vi":
        s.blocks.append("Chương trình đo này chỉ in bằng tiếng Anh và định dạng của nó không đọc được thành bảng; xem "
                        "kết quả nguyên văn trong bản tiếng Anh (benchmark.html).")
    else:
        s.blocks.append(("pre", out))
    g = results["grade"]
    G = g.get("numbers")
    if not G:
        s.blocks.append(("pre", g["stdout"] + "\n" + g["stderr"]))
        return s
    if "variant_exam" not in G:               # numbers of an older run of the benchmark
        s.blocks.append(("pre", g["stdout"]))
        return s
    s.blocks.append(L(
        f"The grader: `{g['command'].split(' --json')[0]}`, {num(g['seconds'], 'en')} s. Each file graded end to end as "
        "cgsolve grade does (read CSV, grade, write graded.csv; and with the class report and every sheet), ours with "
        "--jobs 1 and 2 against the grader's full path (every variant searched again, every named mistake a whole re-run, "
        "one process); graded.csv and the report are the same bytes for all, or the run stops. Wall seconds, best of "
        f"{G['repeat']}, load average {num(G['load_before'], 'en')} before and {num(G['load_after'], 'en')} after (2 cores).",
        f"Bộ chấm: `{g['command'].split(' --json')[0]}`, {num(g['seconds'], 'vi')} giây. Mỗi tệp được chấm trọn như cgsolve "
        "grade (đọc CSV, chấm, ghi graded.csv; và cả báo cáo lớp với phiếu của từng sinh viên), của dự án với --jobs 1 và 2, "
        "so với đường chấm đầy đủ (dựng lại mọi đề từ số đề, mỗi lỗi sai có tên chạy lại cả bài, một tiến trình); graded.csv "
        "và báo cáo giống nhau từng byte ở mọi lần chạy, nếu không thì phép đo dừng. Giây thực, lần nhanh nhất trong "
        f"{G['repeat']}, tải trung bình {num(G['load_before'], 'vi')} trước và {num(G['load_after'], 'vi')} sau (2 nhân).", lang))
    labels = {"repeated": L("answers repeated", "đáp án lặp lại", lang),
              "distinct": L("every answer distinct", "mọi đáp án khác nhau", lang),
              "variant_exam": L("a variant exam", "đề thi nhiều đề", lang)}
    runs = {"baseline": L("full path", "đường đầy đủ", lang), "jobs1": "--jobs 1", "jobs2": "--jobs 2"}
    body = []
    for key, label in labels.items():
        c = G[key]
        for run, what in runs.items():
            for suffix, rep in (("", L("grade", "chấm", lang)), ("_report", L("grade + report", "chấm + báo cáo", lang))):
                r = c["runs"][run + suffix]
                ratio = num(c["speedup"][run + suffix], lang) + "×" if run != "baseline" else ""
                body.append([f"{label}: {num(c['cells'], lang)}", what, rep, num(r["seconds"], lang), num(r["cells_per_s"], lang),
                             num(r["ms_per_cell"], lang), ratio])
    s.blocks.append(Table([L("file: cells", "tệp: ô", lang), L("path", "đường", lang), L("work", "việc", lang),
                           L("seconds", "giây", lang), L("cells/s", "ô/giây", lang), L("ms/cell", "ms/ô", lang),
                           L("× full path", "× đường đầy đủ", lang)], body,
                          L("The grader's fast and full paths on the same rows", "Đường nhanh và đường đầy đủ trên cùng các dòng", lang)))
    return s


RENDER_HEAD_VI = {"size": "kích thước", "N": "N", "ours ms": "dự án, ms", "llvmpipe ms": "llvmpipe, ms",
                  "(draw only)": "(chỉ vẽ), ms", "ratio": "tỉ số"}


def render_table(text: str, lang: str):
    """render_speed.py's frame-time table as a Table with Vietnamese headings, or None when its
    header has a column this reader does not know (the script is free to change)."""
    import re
    lines = text.splitlines()
    head_i = next((i for i, line in enumerate(lines) if "ratio" in line and "N" in line), None)
    if head_i is None:
        return None
    head = re.split(r"\s{2,}", lines[head_i].strip())
    if not all(h in RENDER_HEAD_VI for h in head):
        return None
    rows = []
    for line in lines[head_i + 1:]:
        cells = line.split()
        if not cells or not re.fullmatch(r"\d+x\d+", cells[0]) or len(cells) != len(head):
            break
        rows.append([cells[0].replace("x", " × ")] + [num(float(c), lang) if "." in c else num(int(c), lang) for c in cells[1:]])
    return Table([RENDER_HEAD_VI[h] for h in head], rows, "Thời gian mỗi khung hình") if rows else None


# --- the document ----------------------------------------------------------------------------------

def machine_section(results: dict, lang: str) -> Section:
    m = results["machine"]
    libs = ", ".join(f"{k} {v}" for k, v in m["libraries"].items())
    s = Section(t("machine", lang))
    mem = num(m["memory_gb"], lang) if m.get("memory_gb") else "?"
    s.blocks.append(Table([L("item", "mục", lang), L("value", "giá trị", lang)], [
        [L("processor", "bộ xử lý", lang), m["cpu"]],
        [L("cores (usable)", "số lõi (dùng được)", lang), f"{m['cores']} ({m.get('usable_cores', '?')})"],
        [L("memory", "bộ nhớ", lang), f"{mem} GiB"],
        [L("system", "hệ thống", lang), m["platform"]],
        ["Python", m["python"]], [L("libraries", "thư viện", lang), libs],
        [L("code (git commit)", "mã nguồn (git commit)", lang), m["commit"]],
        [L("run started / finished (UTC)", "bắt đầu / kết thúc (UTC)", lang), f"{results['started']} / {results['finished']}"],
        [L("load average at start / end (1, 5, 15 min)", "tải trung bình lúc đầu / cuối (1, 5, 15 phút)", lang),
         f"{' '.join(num(x, lang) for x in results['load_start'])} / {' '.join(num(x, lang) for x in results['load_end'])}"],
        [L("whole run", "toàn bộ lần chạy", lang), f"{num(results.get('total_seconds', 0.0), lang)} s"],
    ]))
    s.blocks.append(L(
        "The machine is shared: other sessions were building and testing on the same two cores during the run (the load "
        "averages above). Every ratio in this report compares runs made in the same run, one after the other; absolute "
        "times are those of a busy machine and can be slower than on an idle one. Timings take the best of several tries "
        "where a finding says so.",
        "Máy dùng chung: trong lúc đo, các phiên làm việc khác cũng biên dịch và chạy kiểm thử trên cùng hai lõi (xem tải "
        "trung bình ở trên). Mọi tỉ số trong báo cáo so sánh các lần đo trong cùng một lần chạy, nối tiếp nhau; thời gian "
        "tuyệt đối là của một máy đang bận và có thể chậm hơn trên máy rảnh. Thời gian lấy lần nhanh nhất trong vài lần thử "
        "ở những phần có nói rõ.", lang))
    return s


def summary(results: dict, lang: str) -> Section:
    s = Section(t("summary", lang))
    rows = results["f1"]
    adv = [r for r in rows if r["batch"] == "adversarial"]
    f64 = sum(r["methods"]["float64"]["wrong_decisions"] for r in adv)
    f32 = sum(r["methods"]["float32"]["wrong_decisions"] for r in adv)
    dn = sum(r["methods"]["float64"]["decisions"] for r in adv)
    bw = sum(r["methods"]["bounded"]["wrong_decisions"] for r in rows)
    e2 = {(r["dtype"], r["variant"], r["length"]): r["max_abs"] for r in results["f2"]["errors"]}
    top = max(r["length"] for r in results["f2"]["errors"])
    f3 = {(r["shading"], r["segments"]): r for r in results["f3"]["rows"]}
    hi = max(r["segments"] for r in results["f3"]["rows"])
    G = results["grade"].get("numbers") or {}
    items = [
        L(f"Wrong decisions on the adversarial batches: bounded float path {bw}, plain float64 {f64}, float32 {f32} (of {dn}).",
          f"Số quyết định sai ở các lô khó: đường có cận {bw}, float64 thuần {f64}, float32 {f32} (trên {dn}).", lang),
        L(f"Incremental depth over 10⁶ pixels: float32 error {num(e2[('float32', 're-anchored', top)], 'en')} against "
          f"{num(e2[('float32', 'direct', top)], 'en')} for the direct formula.",
          f"Độ sâu tăng dần qua 10⁶ điểm ảnh: sai số float32 {num(e2[('float32', 're-anchored', top)], 'vi')} so với "
          f"{num(e2[('float32', 'direct', top)], 'vi')} của công thức trực tiếp.", lang),
        L(f"Sphere, {num(f3[('flat', hi)]['triangles'], 'en')} triangles: RMSE flat {num(f3[('flat', hi)]['rmse'], 'en')}, Gouraud "
          f"{num(f3[('gouraud', hi)]['rmse'], 'en')}, Phong {num(f3[('phong', hi)]['rmse'], 'en')}.",
          f"Mặt cầu {num(f3[('flat', hi)]['triangles'], 'vi')} tam giác: RMSE phẳng {num(f3[('flat', hi)]['rmse'], 'vi')}, Gouraud "
          f"{num(f3[('gouraud', hi)]['rmse'], 'vi')}, Phong {num(f3[('phong', hi)]['rmse'], 'vi')}.", lang),
    ]
    if G and "variant_exam" in G:
        v = G["variant_exam"]["runs"]
        items.append(L(
            f"Grading a variant exam: {num(v['jobs1']['ms_per_cell'], 'en')} ms a cell with --jobs 1, "
            f"{num(v['jobs2']['ms_per_cell'], 'en')} with --jobs 2, {num(v['baseline']['ms_per_cell'], 'en')} on the full path.",
            f"Chấm một đề thi nhiều đề: {num(v['jobs1']['ms_per_cell'], 'vi')} ms một ô với --jobs 1, "
            f"{num(v['jobs2']['ms_per_cell'], 'vi')} với --jobs 2, {num(v['baseline']['ms_per_cell'], 'vi')} trên đường đầy đủ.", lang))
    s.blocks.extend(items)
    return s


def regen(results: dict, lang: str) -> Section:
    s = Section(t("regen", lang))
    s.blocks.append(L(
        "`python -m bench` (from the repository's root, in an environment with `pip install -e '.[test,bench]'`) runs "
        "everything and writes reports/benchmark.html, .md (English), .vi.html, .vi.md (Vietnamese) and benchmark.json "
        "(the raw numbers). `python -m bench --quick` is a smaller smoke run; `python -m bench --from-json FILE` rewrites "
        "the report from saved numbers without measuring again.",
        "`python -m bench` (chạy từ thư mục gốc của kho mã, trong môi trường đã `pip install -e '.[test,bench]'`) chạy toàn "
        "bộ và ghi reports/benchmark.html, .md (tiếng Anh), .vi.html, .vi.md (tiếng Việt) và benchmark.json (số liệu gốc). "
        "`python -m bench --quick` là một lần chạy nhỏ để thử; `python -m bench --from-json TỆP` viết lại báo cáo từ số liệu "
        "đã lưu mà không đo lại.", lang))
    return s


def document(results: dict, lang: str) -> Document:
    secs = [summary(results, lang), machine_section(results, lang), finding1(results["f1"], lang), finding2(results["f2"], lang),
            finding3(results["f3"], lang), finding4(results["f4"], lang), finding5(results, lang), regen(results, lang)]
    return Document(t("title", lang), lang, secs)


__all__ = ["document", "report", "t"]
