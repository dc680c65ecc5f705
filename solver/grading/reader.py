"""One reader for every answer kind: tokens, clauses and their roles, then candidates.

A student writes ``Vậy I ≈ 2,10 (với cos θ₁ ≈ 0,93)``, ``mặt ACD bị khuất vì V·N = −9 < 0``,
``thấy ABC và ACD, còn lại khuất``, ``vẽ nền trước, sau đó S1 rồi S2``. A teacher reads
past the prose to the conclusion, and checks the claims of the working on the way. So:

1. **Tokens**, once: numbers and the operators between them, brackets, relations
   (= ≈ < > ≤ ≥, and the words là, bằng, xấp xỉ), separators, connectives (⇒ nên suy ra
   vậy; vì do bởi vì; rồi sau đó trước →), the problem's own names, the lecture's symbols
   (each topic declares them with its parts: ``Part.symbols``), the words of the topic
   (``WORDS``: verdicts, "not covered", the background), units, blanks, and prose.
   Longer phrases win (``không nhìn thấy`` is one token, not "không" + "nhìn thấy").
2. **Clauses**: a bracket holding words, a relation or a symbol is a *remark* (a
   *justification* after vì); the rest is cut at connectives and sentence stops: what
   follows vì/do is a *justification*, what comes before nên/⇒ is *working*, the other
   clauses are *main*. The answer kind takes its candidate from the last main clause
   that has one, or from the clause that names the asked quantity.
3. **Claims**: every ``symbol = value`` (``V·N = −6 < 0``, ``cos θ ≥ 0``) of any clause is
   kept with its offset, to be checked against the solution's step it names.

Nothing here evaluates text: numbers are read later by :mod:`solver.expr`. The lexicon of
a problem (its names, its topic's symbols and words, this module's language words) is
built once per problem. A new topic adds symbols and words to its declarations, never code here.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

from ..parts import symbol_key

# --- the language's own words (vi and en) ----------------------------------------------
THEN = ("⇒", "=>", "⟹", "nên", "suy ra", "do đó", "vì vậy", "vì thế", "vậy", "vậy nên", "cho nên", "kết luận",
        "hence", "thus", "therefore", "so")
BECAUSE = ("vì", "bởi vì", "bởi", "do", "tại vì", "vì rằng", "because", "since", "dù", "mặc dù", "although",
           "though", "even though", "với", "with", "khi", "trong đó", "where", "using", "dùng")
SEQ = ("→", "->", "⟶", "rồi", "sau đó", "tiếp theo", "tiếp đến", "cuối cùng", "trước", "trước tiên", "đầu tiên",
       "sau cùng", "then", "first", "next", "finally", "đến", "tới", "lần lượt")
AND = ("và", "and", "cùng", "cùng với", "&")
CONTRAST = ("còn", "nhưng", "but", "while", "whereas")
EXCEPT = ("trừ", "ngoại trừ", "except", "except for", "but not", "trừ mặt", "trừ các mặt")
ALL = ("tất cả", "tất cả các mặt", "tất cả mặt", "mọi mặt", "cả", "all", "all faces", "all the faces", "every face",
       "cả năm mặt", "cả bốn mặt", "cả sáu mặt")
RELATION_WORDS = {"là": "=", "bằng": "=", "xấp xỉ": "≈", "xấp xỉ bằng": "≈", "khoảng": "≈", "gần bằng": "≈",
                  "equals": "=", "is": "=", "is about": "≈", "about": "≈", "approximately": "≈",
                  # a sign said in words: "V·N âm" is V·N < 0
                  "âm": ("<", "0"), "dương": (">", "0"), "negative": ("<", "0"), "positive": (">", "0"),
                  "là số âm": ("<", "0"), "là số dương": (">", "0"), "nhỏ hơn 0": ("<", "0"), "lớn hơn 0": (">", "0")}
# a value after these is another quantity compared with the answer ("higher than Gouraud's 7.8")
COMPARED = ("than", "hơn", "so với", "compared to", "compared with", "so sánh với")
REST = ("còn lại", "các mặt còn lại", "mặt còn lại", "những mặt còn lại", "the rest", "the others", "others",
        "the other faces", "all others")
EMPTY = ("không có", "khong co", "ko co", "không mặt nào", "không có mặt nào", "không", "none", "no face", "no faces", "∅", "rỗng",
         "tập rỗng", "empty", "{}", "nothing", "chẳng có", "không có gì", "không có đa giác nào", "no surface")
UNDEFINED = ("không xác định", "khong xac dinh", "undefined", "không tồn tại", "kxđ", "nan", "vô nghĩa",
             "not defined", "does not exist", "không định nghĩa", "suy biến", "degenerate", "không có góc",
             "no angle", "không tính được", "cannot be computed")
ZERO_VECTOR = ("véc tơ không", "vec tơ không", "vectơ không", "vectơ 0", "véc tơ 0", "vec tơ 0", "zero vector",
               "the zero vector", "null vector", "vec to khong")
UNITS = {"đơn vị": "unit", "đvdd": "unit", "đv": "unit", "units": "unit", "unit": "unit", "đơn vị độ dài": "unit",
         "đơn vị cường độ": "unit", "độ": "deg", "deg": "deg", "degrees": "deg", "degree": "deg", "rad": "rad",
         "radian": "rad", "radians": "rad"}
# Words around an answer that say nothing a teacher checks (read past without a note).
FILLERS = ("cường độ", "cường độ sáng", "độ sáng", "độ sâu", "độ dài", "toạ độ", "độ lớn", "ta có", "ta được", "ta thấy", "đáp số", "đáp án", "kết quả", "lấy", "answer", "result", "we get", "take",
           "mặt", "các", "những", "gồm", "gồm có", "face", "faces", "polygon", "polygons", "đa giác", "surface",
           "surfaces", "the", "are", "thứ tự", "vẽ", "order", "plane", "mặt phẳng", "planes", "phẳng", "điểm",
           "tại", "của", "thì", "này", "đó", "ấy", "được", "có", "pixel", "điểm ảnh", "giá trị", "value", "theo",
           "chỉ", "only", "thứ tự vẽ", "thứ tự là", "at", "of", "for", "là các mặt", "mặt là")
BLANKS = ("bỏ trống", "không biết", "không làm", "chưa làm", "không trả lời", "bỏ qua", "pass", "skip", "n/a",
          "không rõ", "chưa biết", "em không biết", "em chưa làm", "i don't know", "don't know", "no answer")
_BLANK_MARKS = re.compile(r"[\s\-—–?.…_/x*]*")
FUNCTIONS = {"sqrt", "cbrt", "abs", "sin", "cos", "tan", "sind", "cosd", "tand", "asin", "acos", "atan",
             "arcsin", "arccos", "arctan", "asind", "acosd", "atand", "pi", "e", "i", "j", "k"}

# kinds of token
NUM, OP, OPEN, CLOSE, REL, SEP, STOP = "num", "op", "open", "close", "rel", "sep", "stop"
THEN_K, BECAUSE_K, SEQ_K, AND_K = "then", "because", "seq", "and"
SYM, NAME, VERDICT, UNIT, EMPTY_K, UNDEF, REST_K, FILLER, FUNC, VAR, WORD, OTHER = (
    "sym", "name", "verdict", "unit", "empty", "undef", "rest", "filler", "func", "var", "word", "other")
BLANK_K, CONTRAST_K, ALL_K, ZERO_K, EXCEPT_K, CUT = "blank", "contrast", "all", "zero", "except", "cut"
COMPARED_K = "compared"
MATH = {NUM, OP, OPEN, CLOSE, FUNC, VAR, OTHER}


@dataclass(frozen=True)
class Tok:
    kind: str
    text: str
    start: int
    end: int
    meaning: object = None        # sym: (declarations, index); name/verdict/unit/rel: what it stands for


@dataclass(frozen=True)
class Clause:
    role: str                     # "main" | "working" | "justification" | "remark"
    toks: tuple[Tok, ...]

    @property
    def start(self) -> int:
        return self.toks[0].start if self.toks else 0


@dataclass(frozen=True)
class Claim:
    """``V·N = −6 < 0``: the symbol as written and what it stands for, the value claimed
    (text and offset, "" for a relation alone) and a relation to a bound (``("<", "0")``)."""
    symbol: str
    parts: tuple                  # the topic's declarations the symbol names
    index: str                    # a written index (cos θ₁ → "1"), or ""
    names: tuple                  # the problem's names written with it (V·N của ACD → ("ACD",))
    value: str
    offset: int
    relation: tuple | None
    role: str
    text: str                     # the claim as written
    clause: int = 0               # which clause of the reading holds it


@dataclass(frozen=True)
class Reading:
    text: str
    clauses: tuple[Clause, ...]
    claims: tuple[Claim, ...]
    blank: bool = False
    prose: tuple[str, ...] = ()   # words read past that the lexicon does not know
    names: dict | None = None     # the problem's names (by name key)
    guessed: tuple = ()           # (as written, read as): a verdict word read despite a slip


# --- the lexicon of a problem ------------------------------------------------------------

@dataclass
class Lexicon:
    pattern: re.Pattern
    words: dict                   # lower-cased phrase -> (kind, meaning)
    symbols: dict                 # symbol_key -> declarations
    indexed: dict                 # symbol_key of a base symbol of a part with stars -> declarations
    names: dict                   # name key -> the problem's name
    first: frozenset = frozenset()   # the characters a phrase or symbol may start with
    vocab: dict | None = None     # its words by their form without accents (built when first needed)
    odd: re.Pattern | None = None  # the problem's names a word does not spell (a face "x=1.5")
    verdict_words: frozenset = frozenset()   # the single words of the topic's verdict phrases (khuất, thấy, nền)


def _phrase_regex(phrase: str, case: bool, index: bool = False) -> str:
    """A phrase as a pattern: blanks as any blanks (at least one between two words), · . *
    as one product dot, a digit as itself or its subscript, an optional underscore, word
    edges kept; ``index``: a symbol that may carry an index (cos θ₁, d1, I_A)."""
    out = []
    for k, ch in enumerate(phrase):
        if ch.isspace():
            between_words = k and phrase[k - 1].isalnum() and k + 1 < len(phrase) and phrase[k + 1].isalnum()
            out.append(r"\s+" if between_words and not case else r"\s*")
        elif ch in "·.*⋅":
            out.append(r"\s*[·.*⋅]\s*")
        elif ch == "_":
            out.append("_?")
        elif ch in "0123456789":
            out.append(f"[{ch}{'₀₁₂₃₄₅₆₇₈₉'[int(ch)]}]")
        elif ch in "₀₁₂₃₄₅₆₇₈₉":
            out.append(f"[{'0123456789'['₀₁₂₃₄₅₆₇₈₉'.index(ch)]}{ch}]")
        else:
            out.append(re.escape(ch))
    body = "".join(out)
    if not case:
        body = f"(?i:{body})"
    if index:
        body += r"(?:_[A-Za-z0-9]+|[0-9₀-₉]+)?"
    lead = r"(?<!\w)" if phrase[:1].isalnum() else ""
    tail = r"(?!\w)" if phrase[-1:].isalnum() or index else ""
    return f"{lead}{body}{tail}"


def _key(text: str) -> str:
    return " ".join(text.lower().split())


def name_key(name: str) -> str:
    """P2, p2, P_2 and P₂ are one name (and P.1, P_1 one piece)."""
    return name.translate(_SUBSCRIPTS).lower().replace("_", "").replace(".", "").replace("-", "")


_SUBSCRIPTS = str.maketrans("₀₁₂₃₄₅₆₇₈₉", "0123456789")


_LEX_CACHE: dict = {}


def lexicon(problem) -> Lexicon:
    """The problem's lexicon (cached per problem object)."""
    key = (getattr(problem, "id", None), id(problem))
    hit = _LEX_CACHE.get(key)
    if hit is not None and hit[0] is problem:
        return hit[1]
    if len(_LEX_CACHE) > 2000:
        _LEX_CACHE.clear()
    lex = _build(problem)
    _LEX_CACHE[key] = (problem, lex)
    return lex


def _topic_tables(problem):
    if problem is None:
        return (), {}
    from ..topics import topic_module
    module = topic_module(problem.topic)
    return getattr(module, "ANSWER_PARTS", ()), getattr(module, "WORDS", {})


def problem_names(problem) -> dict:
    """Every name an answer may use: faces, points, surfaces, polygons, the background."""
    if problem is None:
        return {}
    gv = problem.given
    names = {}
    for key in ("faces", "surfaces", "planes", "polygons", "points", "intensities", "normals"):
        if isinstance(gv.get(key), dict):
            for n in gv[key]:
                if n:
                    names[name_key(str(n))] = str(n)
    for n in gv.get("names") or ():
        names[name_key(str(n))] = str(n)
    for key, value in gv.items():      # the given vectors a, b: names, not numbers
        if isinstance(value, tuple) and len(key) <= 2 and key.isalpha():
            names.setdefault(name_key(key), key)
    return names


_TOPIC_CACHE: dict = {}


def _build(problem) -> Lexicon:
    """The topic's part of the lexicon (compiled once per topic) with the problem's names."""
    topic = getattr(problem, "topic", None)
    shared = _TOPIC_CACHE.get(topic)
    if shared is None:
        shared = _TOPIC_CACHE[topic] = _topic_lexicon(problem)
    pattern, words, symbols, indexed, first, verdict_words = shared
    names = problem_names(problem)
    for face, verts in ((problem.given.get("faces") or {}).items() if problem is not None else ()):
        for ring in (list(verts), list(reversed(verts))):     # a face by any rotation or reversal of its vertices
            for k in range(len(ring)):
                names.setdefault(name_key("".join(ring[k:] + ring[:k])), face)
    odd = sorted((n for n in names.values() if not re.fullmatch(r"\w+", n)), key=len, reverse=True)
    # a name a word does not spell (a face "x=1.5"): matched as a phrase of its own (small:
    # the topic's pattern is compiled once and shared)
    odd_re = re.compile("|".join(_phrase_regex(n, False) for n in odd)) if odd else None
    return Lexicon(pattern, words, symbols, indexed, names, first | {n[:1] for n in odd}, odd=odd_re,
                   verdict_words=verdict_words)


def _topic_lexicon(problem):
    parts, topic_words = _topic_tables(problem)
    words: dict = {}

    def add(phrases, kind, meaning=None):
        for p in phrases:
            words.setdefault(_key(p), (kind, meaning if meaning is not None else _key(p)))
    # the topic's words first: its meaning of a phrase wins over the language's
    for meaning, phrases in topic_words.items():
        kind = UNDEF if meaning == "undefined" else VERDICT
        add(phrases, kind, meaning)
    add(BLANKS, BLANK_K)
    add(THEN, THEN_K)
    add(BECAUSE, BECAUSE_K)
    add(SEQ, SEQ_K)
    add(AND, AND_K)
    add(REST, REST_K)
    add(CONTRAST, CONTRAST_K)
    add(ALL, ALL_K)
    add(EXCEPT, EXCEPT_K)
    add(ZERO_VECTOR, ZERO_K)
    add(COMPARED, COMPARED_K)
    add(EMPTY, EMPTY_K)
    add(UNDEFINED, UNDEF, "undefined")
    for w, u in UNITS.items():
        words.setdefault(_key(w), (UNIT, u))
    for w, r in RELATION_WORDS.items():
        words.setdefault(_key(w), (REL, r))
    add(FILLERS, FILLER)
    symbols, indexed = {}, {}
    for decl in parts:
        for s in decl.symbols:
            if decl not in symbols.setdefault(symbol_key(s), []):
                symbols[symbol_key(s)].append(decl)
            if "*" in decl.pattern and decl not in indexed.setdefault(symbol_key(s), []):
                indexed[symbol_key(s)].append(decl)
    sym_alts = sorted({s for decl in parts for s in decl.symbols}, key=len, reverse=True)
    sym_re = "|".join(_phrase_regex(s, True, index=symbol_key(s) in indexed) for s in sym_alts)
    phrases = sorted(words, key=len, reverse=True)
    word_re = "|".join(_phrase_regex(w, False) for w in phrases)
    alternatives = ([f"(?P<sym>{sym_re})"] if sym_re else []) + ([f"(?P<word>{word_re})"] if word_re else [])
    pattern = re.compile("|".join(alternatives) or r"(?!x)x")
    first = frozenset(c for p in list(phrases) + sym_alts for c in (p[:1], p[:1].lower(), p[:1].upper()))
    # a verdict word a student may mistype: a word of the topic's phrases that is no word of the
    # language (không, mặt, được are not guessed at) and long enough to tell apart
    verdict_words = frozenset(w for phrases in topic_words.values() for p in phrases for w in _key(p).split()
                              if len(_accentless(w)) >= 3 and w.isalpha()
                              and words.get(w, (VERDICT,))[0] in (VERDICT, UNDEF))
    return pattern, words, symbols, indexed, first, verdict_words


# --- tokens ------------------------------------------------------------------------------

_NUMBER = re.compile(r"\d+(?:[.,]\d+)?(?:[eE][+-]?\d+)?|[.,]\d+")
_SUPERSCRIPT = "⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺"
_VULGAR = "½⅓⅔¼¾⅕⅖⅗⅘⅙⅚⅐⅛⅜⅝⅞⅑⅒"
_OPS = "+-−–*·×÷/^√∛%°²³⋅∙'|" + _SUPERSCRIPT
_RELATIONS = ("<=", ">=", "≤", "≥", "<", ">", "==", "=", "≈", "≅", "≃", "≠", "~")
_WORD = re.compile(r"[^\W\d_](?:[^\W_]|[\u0300-\u036f₀-₉'′])*(?:_(?:[^\W_]|[\u0300-\u036f])+)*")
_NAME_LIKE = re.compile(r"[A-Z](?:[A-Z]*|[A-Za-z]?[0-9₀-₉']+|_[0-9A-Za-z]+)(?:[-,][A-Z])*")


def tokenize(text: str, lex: Lexicon | None) -> tuple[Tok, ...]:
    toks: list[Tok] = []
    i, n = 0, len(text)
    while i < n:
        ch = text[i]
        if ch.isspace():
            if ch == "\n":
                toks.append(Tok(STOP, ch, i, i + 1))
            i += 1
            continue
        if lex is not None and lex.odd is not None and (i == 0 or not text[i - 1].isalnum()):
            m = lex.odd.match(text, i)
            if m and m.end() > i:
                toks.append(Tok(NAME, m.group(), i, m.end(), lex.names.get(name_key(m.group()))))
                i = m.end()
                continue
        if lex is not None and ch in lex.first and (i == 0 or not (text[i - 1].isalpha() or text[i - 1] == "_")):
            m = lex.pattern.match(text, i)
            if m and m.end() > i:
                tok = _lexicon_token(m, lex, text)
                if tok is not None and tok.kind == NAME and re.match(r"\.\d", text[tok.end:tok.end + 2]):
                    tok = None          # P.1: a piece of P, read whole below
                if tok is not None:
                    toks.append(tok)
                    i = m.end()
                    continue
        tok = _plain_token(text, i, lex)
        toks.append(tok)
        i = tok.end
    return tuple(toks)


def _lexicon_token(m: re.Match, lex: Lexicon, text: str) -> Tok | None:
    s, a, b = m.group(), m.start(), m.end()
    if m.lastgroup == "sym":
        base, index = _split_index(s, lex)
        decls = lex.symbols.get(symbol_key(base)) if not index else lex.indexed.get(symbol_key(base))
        if not decls:
            return None
        rest = text[b:].lstrip()
        if base.strip().lower() in FUNCTIONS and rest.startswith("("):
            return None          # cos(…) is the function
        return Tok(SYM, s, a, b, (tuple(decls), index))
    if name_key(s) in lex.names and re.fullmatch(r"\w+", s):
        return Tok(NAME, s, a, b, lex.names.get(name_key(s)))     # the problem's own names come first
    key = _key(s)
    found = lex.words.get(key)
    if found is not None:
        kind, meaning = found
        return Tok(kind, s, a, b, meaning)
    nk = name_key(s)
    if nk in lex.names:
        return Tok(NAME, s, a, b, lex.names[nk])
    return None


def _split_index(s: str, lex: Lexicon) -> tuple[str, str]:
    """``cos θ₁`` → ("cos θ", "1"); a symbol declared as written keeps no index (I₄)."""
    if symbol_key(s) in lex.symbols:
        return s, ""
    m = re.match(r"(.+?)(?:_([A-Za-z0-9]+)|([0-9₀-₉]+))$", s)
    if not m:
        return s, ""
    idx = (m.group(2) or m.group(3)).translate(str.maketrans("₀₁₂₃₄₅₆₇₈₉", "0123456789"))
    return m.group(1), idx


def _plain_token(text: str, i: int, lex) -> Tok:
    ch = text[i]
    m = _NUMBER.match(text, i)
    if m and ch != ",":
        return Tok(NUM, m.group(), i, m.end())
    if ch in _VULGAR:
        return Tok(NUM, ch, i, i + 1)
    for r in _RELATIONS:
        if text.startswith(r, i):
            if r in ("<", ">") and text.startswith(("<-", "->"), i):
                break
            return Tok(REL, r, i, i + len(r), {"<=": "≤", ">=": "≥", "==": "=", "~": "≈"}.get(r, r))
    for arrow, kind in (("=>", THEN_K), ("⇒", THEN_K), ("⟹", THEN_K), ("->", SEQ_K), ("→", SEQ_K), ("⟶", SEQ_K)):
        if text.startswith(arrow, i):
            return Tok(kind, arrow, i, i + len(arrow))
    if ch in "([{":
        return Tok(OPEN, ch, i, i + 1)
    if ch in ")]}":
        return Tok(CLOSE, ch, i, i + 1)
    if ch in ",;":
        return Tok(SEP, ch, i, i + 1)
    if ch == "…" or text.startswith("..", i):           # an ellipsis: "I = Ia·ka + … = 1,75" leaves terms out
        j = i + 1
        while j < len(text) and text[j] in ".…":
            j += 1
        return Tok(WORD, text[i:j], i, j)
    if ch == "." and (i + 1 >= len(text) or text[i + 1].isspace()):
        return Tok(STOP, ch, i, i + 1)
    if ch == "." and i and text[i - 1].isalpha() and i + 1 < len(text) and text[i + 1].isalpha():
        return Tok(OP, ch, i, i + 1)                      # Ia.ka: a product of names
    if ch in ":!?":
        return Tok(STOP, ch, i, i + 1)
    if ch == "π":
        return Tok(FUNC, ch, i, i + 1)
    if ch in _OPS:
        j = i + 1
        if ch in _SUPERSCRIPT:
            while j < len(text) and text[j] in _SUPERSCRIPT:
                j += 1
        return Tok(OP, text[i:j], i, j)
    m = _WORD.match(text, i)
    if m:
        piece = re.compile(r"(?:\.\d+)+(?!\w)").match(text, m.end()) if _NAME_LIKE.fullmatch(m.group()) else None
        if piece:                      # a piece of a polygon: P.1
            w = text[i:piece.end()]
            return Tok(NAME, w, i, piece.end(), (lex.names.get(name_key(w)) if lex is not None else None))
        w = m.group()
        if w.lower() in FUNCTIONS and (len(w) > 1 or w in "eijk"):
            return Tok(FUNC, w, i, m.end())
        if lex is not None and name_key(w) in lex.names:
            return Tok(NAME, w, i, m.end(), lex.names[name_key(w)])
        nm = _NAME_LIKE.fullmatch(w)
        if nm:
            return Tok(NAME, w, i, m.end(), None)           # a name the problem does not have
        if len(w) == 1 and w.isascii():
            return Tok(VAR, w, i, m.end())
        return Tok(WORD, w, i, m.end())
    return Tok(OTHER, ch, i, i + 1)


# --- clauses -----------------------------------------------------------------------------

_REMARKABLE = {WORD, REL, THEN_K, BECAUSE_K, VERDICT, UNIT, SYM, EMPTY_K, UNDEF, REST_K, STOP, FILLER, SEQ_K, AND_K,
               "contrast", "all", "except", "blank"}


MAX_DEPTH = 40      # brackets nested deeper are left to the expression parser, which refuses them


def _groups(toks) -> list:
    """Top-level items: a token, or a bracket group (a list of its tokens, brackets included)."""
    out, stack = [], []
    for t in toks:
        if t.kind == OPEN and len(stack) >= MAX_DEPTH:
            return list(toks)
        if t.kind == OPEN:
            stack.append([t])
        elif t.kind == CLOSE and stack:
            g = stack.pop()
            g.append(t)
            (stack[-1] if stack else out).append(g) if stack else out.append(g)
            if stack:
                stack[-1].pop()          # appended twice above when nested: keep one
                stack[-1].append(g)
        elif stack:
            stack[-1].append(t)
        else:
            out.append(t)
    for g in stack:                      # unclosed: its tokens stay in line (expr says "unclosed")
        first, *rest = _flat(g)
        out.extend([Tok(OTHER, first.text, first.start, first.end, "unclosed"), *rest])
    return out


def _flat(item) -> list:
    if isinstance(item, Tok):
        return [item]
    out = []
    for x in item:
        out.extend(_flat(x))
    return out


def _is_remark(group, names_kind: bool) -> bool:
    """A bracket holding words, a relation, a symbol or a verdict: read as a remark.
    For names, a bracket of numbers after a name (``A (7,5)``) is its key: a remark too."""
    inner = _flat(group)[1:-1]
    if any(t.kind not in MATH and t.kind not in (SEP, NAME) for t in inner):
        return True
    if names_kind and not any(t.kind == NAME for t in inner):
        return True
    return False


def clauses(toks, names_kind: bool = False) -> tuple[Clause, ...]:
    """The clauses of a token stream, each with its role."""
    out: list[Clause] = []
    current: list[Tok] = []
    pending: list[Clause] = []            # remarks, placed after the clause they stand in
    role = "main"

    def close(next_role: str, promote: bool = False):
        nonlocal current, role, pending
        if current:
            out.append(Clause(role, tuple(current)))
        out.extend(pending)
        pending = []
        if promote:      # a clause before nên/⇒ is working, unless it is a justification
            for k in range(len(out) - 1, -1, -1):
                if out[k].role == "main":
                    out[k] = Clause("working", out[k].toks)
                    break
                if out[k].role != "remark":
                    break
        current, role = [], next_role

    items = _groups(toks)
    for k, item in enumerate(items):
        if isinstance(item, list):
            if _is_remark(item, names_kind):
                inner = _flat(item)[1:-1]
                first = inner[0].kind if inner else None
                sub_role = "justification" if first == BECAUSE_K else "remark"
                pending.extend(Clause("justification" if sub_role == "justification" or c.role == "justification"
                                      else "remark", c.toks) for c in clauses(inner, names_kind))
                if current:          # what was before the remark does not run on into what follows it
                    current.append(Tok(CUT, "", item[0].start, item[0].start))
            else:
                current.extend(_flat(item))
            continue
        t = item
        if t.kind == BECAUSE_K:
            close("justification")
        elif t.kind == THEN_K or (t.kind == SEQ_K and not names_kind):
            close("main", promote=True) if role == "main" else close("main")
            if role == "main" and out and out[-1].role == "justification":
                pass
        elif t.kind == SEP and _claim_follows(items, k, names_kind):
            close(role)
        elif t.kind == STOP:
            close("main")
        else:
            current.append(t)
    close("main")
    return tuple(out)


def _claim_follows(items, k: int, names_kind: bool = False) -> bool:
    """``I₄ = 6; I₅ = 5,5``: a separator before ``symbol =`` ends a clause; so does one before
    ``word =`` (``…; Ip = 4,9375``: a name the topic does not declare) where values are asked."""
    nxt = items[k + 1:k + 3]
    if len(nxt) != 2 or not all(isinstance(x, Tok) for x in nxt) or nxt[1].kind != REL:
        return False
    return nxt[0].kind == SYM or (not names_kind and nxt[0].kind in (NAME, WORD, VAR) and nxt[1].meaning in _EQ)


# --- claims ------------------------------------------------------------------------------

_EQ = {"=", "≈", "≅", "≃"}
_INEQ = {"<", ">", "≤", "≥", "≠"}


def chain(toks) -> list[list[Tok]]:
    """A clause's members, cut at = and ≈ (an inequality stays in its member)."""
    out, cur = [], []
    for t in toks:
        if t.kind == REL and t.meaning in _EQ:
            out.append(cur)
            cur = []
        else:
            cur.append(t)
    out.append(cur)
    return out


def _head_symbol(member) -> Tok | None:
    """The symbol a member names: the member is a symbol with at most names and fillers."""
    syms = [t for t in member if t.kind == SYM]
    if len(syms) != 1:
        return None
    if any(t.kind in MATH - {OPEN, CLOSE} and t.kind != VAR for t in member if t is not syms[0]):
        return None
    return syms[0]


def split_inequality(member) -> tuple[list[Tok], tuple | None]:
    """``−6 < 0`` → (tokens of −6, ("<", "0"))."""
    for k, t in enumerate(member):
        if t.kind == REL and t.meaning in _INEQ:
            bound = member[k + 1:]
            nums = [b for b in bound if b.kind in MATH]
            if nums:
                return member[:k], (t.meaning, "".join(b.text for b in nums))
            return member[:k], None
    return member, None


def span(text: str, toks) -> tuple[str, int]:
    if not toks:
        return "", 0
    return text[toks[0].start:toks[-1].end], toks[0].start


def claims_of(text: str, clause: Clause, at: int = 0) -> list[Claim]:
    """Every ``symbol = value`` of a clause (the value: the last member of its chain, before an
    inequality or the next symbol), ``symbol < bound`` and ``symbol âm``: ``z₂ = 2 < z₁ = 3``
    holds two claims."""
    toks = clause.toks
    out = []
    k = 0
    while k < len(toks):
        head = toks[k]
        j = k + 1
        while j < len(toks) and toks[j].kind in (NAME, FILLER, OPEN, CLOSE) and head.kind == SYM:
            j += 1                  # V·N của ACD =, z(S1) =
        if head.kind != SYM or j >= len(toks) or toks[j].kind != REL:
            k += 1
            continue
        names = tuple(t.meaning or t.text for t in toks[k + 1:j] if t.kind == NAME)
        value_toks, rel, m = [], None, j
        while m < len(toks) and toks[m].kind == REL and toks[m].meaning in _EQ:
            n = m + 1
            if n + 1 < len(toks) and toks[n].kind == SYM and toks[n + 1].kind == REL and toks[n + 1].meaning in _EQ:
                m = n + 1           # I₄ = I_A = 8: the symbol in the middle is one more name for the value
                continue
            run = []
            while n < len(toks) and toks[n].kind not in (REL, SYM) and (toks[n].kind in MATH or toks[n].kind == NAME
                                                                        or toks[n].kind == SEP
                                                                        and any(t.kind == OPEN for t in run)):
                run.append(toks[n])
                n += 1
            if run:
                value_toks = run
            m = n
        if m < len(toks) and toks[m].kind == REL and toks[m].meaning not in _EQ:
            r = toks[m]
            if isinstance(r.meaning, tuple):                  # V·N âm
                rel, m = r.meaning, m + 1
            else:
                n = m + 1
                bound = []
                while n < len(toks) and toks[n].kind in MATH:
                    bound.append(toks[n])
                    n += 1
                if bound:
                    rel = (r.meaning, "".join(t.text for t in bound))
                m = n if bound else m + 1
        if value_toks or rel:
            decls, index = head.meaning
            value, v_at = span(text, _trim(value_toks)) if value_toks else ("", 0)
            end = toks[m - 1].end if m > k else head.end
            out.append(Claim(head.text, decls, index, names, value, v_at, rel, clause.role,
                             text[head.start:end].strip(), at))
        k = max(m, k + 1)
    return out


def _glued(t: Tok, toks, k: int) -> bool:
    """A name or an unknown word written against a number (``6O°``, ``2.1ÿ``), or a word
    written as a call (``factorial(…)``), is part of the arithmetic: a typo, not prose."""
    if t.kind not in (NAME, WORD) or (t.kind == NAME and not t.text.isascii()):
        return False
    before = toks[k - 1] if k else None
    after = toks[k + 1] if k + 1 < len(toks) else None
    touches = {NUM, OP} if t.kind == NAME else {NUM}
    return (before is not None and before.end == t.start and before.kind in touches) or \
        (after is not None and after.start == t.end and (after.kind in touches and after.text not in "'"
                                                         or after.kind == OPEN))


def math_runs(toks, seps: bool = False) -> list[list[Tok]]:
    """Maximal runs of tokens that read as arithmetic (numbers, operators, brackets, functions,
    single letters); a separator joins a run when ``seps`` (a vector without brackets)."""
    runs, cur, depth = [], [], 0
    for k, t in enumerate(toks):
        joins = t.kind in MATH or (t.kind == SEP and (seps or depth > 0)) or _glued(t, toks, k)
        if joins:
            cur.append(t)
            depth += (t.kind == OPEN) - (t.kind == CLOSE)
        else:
            if cur:
                runs.append(cur)
            cur, depth = [], 0
    if cur:
        runs.append(cur)
    # a lone trailing sign or separator is no value, nor a piece cut from a bracket (−(b × a))
    return [r for r in (_trim(r) for r in runs) if r and _balanced(r)]


def _balanced(run) -> bool:
    """No bracket left open (a stray ")" stays: the expression parser points at it)."""
    depth = 0
    for t in run:
        depth += (t.kind == OPEN) - (t.kind == CLOSE)
    return depth <= 0


def _trim(run):
    while run and run[-1].kind == SEP:
        run = run[:-1]
    while run and run[0].kind == SEP:
        run = run[1:]
    if not any(t.kind in (NUM, FUNC, VAR, OTHER, NAME, WORD) for t in run):
        return []           # brackets and operators only: what is left of a formula of names
    if run[0].kind == OP and run[0].text in "/*·×^⋅∙":
        return []           # a fragment after a remark: "/ 7,8 (Gouraud)"
    return run


def comparisons(reading: Reading) -> list[tuple[str, str, str, str]]:
    """Comparisons of two bare numbers (``vì 2 > 3``), each as (as written, left, relation,
    right): a reason a teacher checks by eye. Only where a clause or its part starts with the
    first number (after a number, a symbol or "=" it is a claim's bound, checked with the claim)."""
    out = []
    for c in reading.clauses:
        toks = c.toks
        for k, t in enumerate(toks):
            if t.kind != REL or t.meaning not in _INEQ or isinstance(t.meaning, tuple):
                continue
            left, j = [], k - 1
            while j >= 0 and toks[j].kind in (NUM, OP) and not (toks[j].kind == OP and toks[j].text in "°'"):
                left.insert(0, toks[j])
                j -= 1
            if not left or (j >= 0 and toks[j].kind not in (BECAUSE_K, SEP, THEN_K, AND_K, CUT)):
                continue
            right, j2 = [], k + 1
            while j2 < len(toks) and toks[j2].kind in (NUM, OP):
                right.append(toks[j2])
                j2 += 1
            if right and any(x.kind == NUM for x in left) and any(x.kind == NUM for x in right):
                l_text, _ = span(reading.text, left)
                r_text, _ = span(reading.text, right)
                out.append((reading.text[left[0].start:right[-1].end], l_text, t.meaning, r_text))
    return out


# --- printed forms a teacher reads without effort ------------------------------------------

_NUMBER_WORDS = {
    "một": 1, "hai": 2, "ba": 3, "bốn": 4, "tư": 4, "năm": 5, "lăm": 5, "sáu": 6, "bảy": 7, "tám": 8,
    "chín": 9, "mười": 10, "zero": 0, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
    "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14, "fifteen": 15,
    "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19, "twenty": 20, "mươi": None, "nửa": 0.5, "half": 0.5,
    # typed without accents, where no other word is spelt so (nam, sau, tam are words too)
    "mot": 1, "bon": 4, "bay": 7, "chin": 9, "muoi": None}
_DECIMAL_WORDS = ("phẩy", "phay", "point")
_DIGIT_WORD = "(?:" + "|".join(sorted(list(_NUMBER_WORDS) + ["không", "khong"], key=len, reverse=True)) + ")"
# "ba phẩy năm", "năm phẩy bảy lăm", "two point five": the digits after the decimal comma in words
_DECIMAL_PHRASE = re.compile(rf"(?<!\w)({_DIGIT_WORD}(?:\s+{_DIGIT_WORD})*)\s+(?:{'|'.join(_DECIMAL_WORDS)})\s+"
                             rf"({_DIGIT_WORD}(?:\s+{_DIGIT_WORD})*)(?!\w)", re.IGNORECASE)
_NUMBER_PHRASE = re.compile(r"(?<!\w)(?:(?:" + "|".join(sorted((w for w in _NUMBER_WORDS), key=len, reverse=True))
                            + r")(?:\s+|$))+", re.IGNORECASE)
_REWRITES = (
    (re.compile(r"^'(?=\S)"), ""),                                      # a spreadsheet's text mark: '3
    (re.compile(r"(?<!\w)(?:ko|k|kh|khg|hok|hông|k0)(?=\s+[^\W\d_])", re.IGNORECASE), "không"),
    (re.compile(r"(?<!\w)(?:đc|dc|đk|dk)(?!\w)", re.IGNORECASE), "được"),
    (re.compile(r"(?<!\w)(?:căn bậc hai của|căn bậc 2 của|căn bậc hai|căn bậc 2|căn|can)\s*(?=[\d(])", re.IGNORECASE), "√"),
    (re.compile(r"(?<!\w)sqrt\s*(?=\d)"), "√"),                           # sqrt 3, sqrt27
    (re.compile(r"(?<=\d)\s*phần\s*(?=\d)"), "/"),                        # 4 phần 9
    (re.compile(r"(?<=\d):(?=\d)"), "/"),                                  # 4:9
    (re.compile(r"(?<![\d.,/])(\d+)\s+(\d+)/(\d+)(?![\d.,/])"), r"(\1 + \2/\3)"),   # 1 3/4
    (re.compile(r"(\d+(?:[.,]\d+)?)\s*(?:°|độ)\s*(\d+(?:[.,]\d+)?)\s*(?:′|'|phút)"), r"(\1 + \2/60)°"),   # 63°36′
    # "." as the product dot, as Vietnamese writes a.b for a·b, where it cannot be a decimal
    # point: spaced between operands (9 . 0,25), before a bracket (5.(−2)), after one ((1; 1; 1).10⁻⁴⁰)
    (re.compile(r"(?<=[\d)])\s+\.\s+(?=[\d(√−\-])"), " · "),
    (re.compile(r"(?<=[\d)])\.(?=\()|(?<=\))\.(?=[\d(√])"), "·"),
)


_SIGN_WORD = re.compile(r"(?<!\w)(?:âm|minus|negative)\s*(?=[\d√(π]|[.,]\d)", re.IGNORECASE)


def _words_value(words: list[str]):
    """The number a run of number words says ("hai mươi ba" 23, "mười bốn" 14), or None."""
    cur = None
    for w in words:
        v = 0 if w in ("không", "khong") else _NUMBER_WORDS.get(w)
        if w in ("mươi", "muoi"):
            cur = (cur or 1) * 10
        elif w == "mười":
            cur = 10 if cur is None else cur * 10
        elif cur is not None and cur >= 10 and v is not None and v < 10:
            cur += v
        elif cur is None:
            cur = v
        else:
            return None          # "hai ba": not one number
    return cur


def _decimal_words(m: re.Match) -> str:
    """``ba phẩy năm`` 3,5; ``năm phẩy bảy lăm`` 5,75 (digit by digit); ``tám phẩy mười bốn`` 8,14."""
    whole = _words_value(m.group(1).lower().split())
    after = m.group(2).lower().split()
    if any(w in ("mươi", "mười", "muoi") for w in after):
        decimals = _words_value(after)
        digits = None if decimals is None else f"{decimals:g}"
    else:
        values = [0 if w in ("không", "khong") else _NUMBER_WORDS.get(w) for w in after]
        digits = "".join(str(v) for v in values) if all(isinstance(v, int) and 0 <= v <= 9 for v in values) else None
    if whole is None or digits is None or not float(whole).is_integer():
        return m.group()
    return f"{int(whole)},{digits}"


def _number_words(text: str) -> str:
    """An answer written in words only: "bốn", "mười bốn", "hai mươi ba", "three", "ba phẩy năm"."""
    def value(m):
        total = _words_value(m.group().lower().split())
        if total is None:
            return m.group()
        out = f"{total:g}".replace(".", ",")
        return out + (" " if m.group().endswith(" ") else "")
    return _NUMBER_PHRASE.sub(value, _DECIMAL_PHRASE.sub(_decimal_words, text))


def _base(ch: str) -> str:
    return "d" if ch in "đĐ" else unicodedata.normalize("NFD", ch)[0]


def _accentless(text: str) -> str:
    return "".join(_base(c) for c in text)


_TELEX_VOWELS = {"aa": "â", "aw": "ă", "ee": "ê", "oo": "ô", "ow": "ơ", "uw": "ư", "dd": "đ"}
_TONES = {"s": "\u0301", "f": "\u0300", "r": "\u0309", "x": "\u0303", "j": "\u0323"}


def _telex(word: str, anywhere: bool = False) -> str | None:
    """A word typed in Telex with the input method off (khuaats, nhifn, canhj), or None;
    ``anywhere``: the tone key typed before the word's last vowel too (thaasy for thấy)."""
    w = word.lower()
    tone = ""
    for k in range(1, len(w)):
        if w[k] in _TONES and any(c in "aeiouy" for c in w[:k]) and (
                anywhere or not (k + 1 < len(w) and w[k + 1] in "aeiouy")):
            tone, w = _TONES[w[k]], w[:k] + w[k + 1:]
            break
    for k, v in _TELEX_VOWELS.items():
        w = w.replace(k, v)
    m = re.search(r"[aeiouyâăêôơư]+", w)
    if tone and m:
        vowels = m.group()
        # the tone sits on a vowel with a mark, else on the second of two when a consonant ends the word
        at = m.start() + (1 if len(vowels) > 1 and (m.end() < len(w) or len(vowels) > 2) else 0)
        for k, c in enumerate(vowels):
            if c in "âăêôơư":
                at = m.start() + k
        w = unicodedata.normalize("NFC", w[:at + 1] + tone + w[at + 1:])
    return w if w != word.lower() else None


_VOCAB_CACHE: dict = {}


def _vocabulary(lex) -> dict:
    """Each word of the lexicon's phrases by its form without accents, when that form is no word
    itself and stands for one word only (nen is nên or nền: left alone)."""
    vocab = lex.vocab
    if vocab is None:
        vocab = _VOCAB_CACHE.get(id(lex.words))      # a topic's words are shared by its problems
        if vocab is not None and vocab["of"] is lex.words:
            lex.vocab = vocab
            return vocab
        forms: dict = {}
        for phrase in lex.words:
            for w in phrase.split():
                forms.setdefault(_accentless(w), set()).add(w)
        # short words too when they are the language's connectives (vi is vì, roi rồi)
        joins = {w for p in BECAUSE + THEN + SEQ + AND for w in p.split()}
        vocab = {k: next(iter(v)) for k, v in forms.items() if len(v) == 1 and k not in v
                 and (len(k) >= 4 or (len(k) >= 2 and next(iter(v)) in joins))}
        for k, v in forms.items():      # vi: vì, not the vị of "đơn vị" (a word of a phrase only)
            alone = [w for w in v if w in lex.words]
            if len(v) > 1 and k not in v and len(alone) == 1 and alone[0] in joins and len(k) >= 2:
                vocab[k] = alone[0]
        vocab["known"] = {w for v in forms.values() for w in v}
        vocab["forms"] = forms
        vocab["of"] = lex.words
        _VOCAB_CACHE[id(lex.words)] = vocab
        lex.vocab = vocab
    return vocab


def _phrases(vocab: dict):
    """(pattern, map) of the lexicon's phrases of several words by their form without accents,
    when one phrase only has it; built when first needed (most answers have no such phrase)."""
    found = vocab.get("phrases")
    if found is None:
        plain: dict = {}
        for phrase in vocab["of"]:
            if " " in phrase:
                plain.setdefault(_accentless(phrase), set()).add(phrase)
        plain = {k: next(iter(v)) for k, v in plain.items() if len(v) == 1}
        found = vocab["phrases"] = (re.compile(r"(?<!\w)(?:" + "|".join(
            re.escape(k) for k in sorted(plain, key=len, reverse=True)) + r")(?!\w)") if plain else None, plain)
    return found


def normalize(text: str, lex, changed: list | None = None) -> str:
    """The printed forms of numbers and words a teacher reads without effort, rewritten as the
    reader knows them: number words, √ written "căn" or "sqrt 3", a mixed number, a ratio, degrees
    and minutes, "ko"/"đc", and Vietnamese typed without its accents or in Telex. Identity on
    text that has none of them (so offsets stay those of the text as typed)."""
    out = text
    for pattern, rep in _REWRITES:
        out = pattern.sub(rep, out)
    if not any(c.isdigit() for c in out) and len([w for w in re.findall(r"[^\W\d_]+", out)
                                                   if w.lower() not in _NUMBER_WORDS
                                                   and w.lower() not in _DECIMAL_WORDS]) <= 2:
        out = _number_words(out)           # an answer in words: "bốn", "bằng mười bốn"
    out = _SIGN_WORD.sub("−", out)         # âm 6, minus 6: the sign said in words (V·N âm alone is V·N < 0)
    if lex is not None and re.search(r"[A-Za-z]{2,}", out):
        vocab = _vocabulary(lex)
        known = vocab["known"]

        def fix(m):
            w = m.group()
            if w.lower() in known or w.lower() in FUNCTIONS or name_key(w) in lex.names or _NAME_LIKE.fullmatch(w):
                return w
            for anywhere in (False, True):
                t = _telex(w, anywhere) if w.isascii() else None
                if t is not None and t in known:
                    return t
            plain = _accentless(w.lower())
            if not w.isascii() and sum(_base(c) != c.lower() for c in w) < 2:
                return w            # a Vietnamese word as written (chỗ); thâý has its tone misplaced
            return vocab.get(plain) or (plain if plain in known and plain != w.lower() and len(plain) >= 3 else w)

        def fixed(m):
            w = fix(m)
            if changed is not None and w.lower() != m.group().lower():
                changed.append((m.group(), w))       # (as typed, as read): khuaats → khuất
            return w
        out = re.sub(r"[^\W\d_]+", fixed, out)
        out = _plain_phrases(out, vocab, changed)
    return out


_TWO_WORDS = re.compile(r"[^\W\d_]{2}\s+[^\W\d_]{2}")


def _plain_phrases(text: str, vocab: dict, changed: list | None) -> str:
    """A phrase of the lexicon typed without its accents, or partly so (``ko thay``, read
    ``không thay``, is ``không thấy``; ``ngoai da giac`` is ``ngoài đa giác``)."""
    if not _TWO_WORDS.search(text):
        return text
    pattern, plain = _phrases(vocab)
    low = text.lower()
    if pattern is None or len(low) != len(text):
        return text
    out, at = [], 0
    for m in pattern.finditer(_accentless(low)):
        phrase = plain[m.group()]
        written = text[m.start():m.end()]
        if " ".join(written.lower().split()) != phrase and len(written) == len(phrase):
            out.append(text[at:m.start()] + phrase)
            at = m.end()
            if changed is not None:
                changed.append((written, phrase))
    return "".join(out) + text[at:] if out else text


def _within_one(a: str, b: str) -> bool:
    """One letter added, dropped, changed, or two neighbours swapped (khuaat, khuta, khuet)."""
    if a == b:
        return True
    if abs(len(a) - len(b)) > 1:
        return False
    if len(a) == len(b):
        diff = [k for k in range(len(a)) if a[k] != b[k]]
        return len(diff) == 1 or (len(diff) == 2 and diff[1] == diff[0] + 1
                                  and a[diff[0]] == b[diff[1]] and a[diff[1]] == b[diff[0]])
    short, long_ = (a, b) if len(a) < len(b) else (b, a)
    k = next((k for k in range(len(short)) if short[k] != long_[k]), len(short))
    return short[k:] == long_[k + 1:]


def _one_meaning(words: set, lex) -> str | None:
    """The one word a set of candidates stands for (khuat and khuất are one), written with its
    marks; None when they mean different things."""
    if not words or len({lex.words.get(w, (None, _accentless(w)))[1] for w in words}) != 1:
        return None
    return max(sorted(words), key=lambda w: sum(_base(c) != c for c in w))


def guess_verdicts(text: str, lex, loose: bool) -> tuple[str, tuple]:
    """A verdict word written with a slip, read as the topic's verdict word a teacher reads in
    it: (the text with it rewritten, the words guessed as (written, read)). Only the topic's
    verdict words are guessed at, each word compared without its tone marks:

    - always, a word with a Vietnamese mark whose letters are a verdict word's, and no other
      word's of the lexicon (``khuât``, ``thây``: a mark slipped);
    - ``loose`` (when nothing else reads as an answer): a word within one slip of the verdict
      words of one meaning only, of 4 letters or more (5 unaccented: "than" is English) (``khuaat``,
      ``visble``), or a word whose letters are a verdict word's and another word's too (``nen`` is
      nên or nền; where nothing else reads, it is the verdict word nền).
    A word of the lexicon, a name or a function is never guessed at."""
    targets = lex.verdict_words if lex is not None else ()
    if not targets or not re.search(r"[^\W\d_]{3}", text):
        return text, ()
    vocab = _vocabulary(lex)
    known = vocab["known"]
    plain_targets = {}
    for w in targets:
        plain_targets.setdefault(_accentless(w), set()).add(w)
    guessed = []

    def fix(m):
        w = m.group()
        lw = w.lower()
        if lw in known or lw in FUNCTIONS or name_key(w) in lex.names or _NAME_LIKE.fullmatch(w):
            return w
        plain = _accentless(lw)
        same = plain_targets.get(plain, set())
        shared = vocab["forms"].get(plain, set()) - same
        if same and (loose or (not w.isascii() and not shared)):
            found = _one_meaning(same, lex)
        elif loose and len(plain) >= (5 if w.isascii() else 4):     # than, that are English, not thay
            found = _one_meaning({t for p, ts in plain_targets.items() if len(p) >= 4 and _within_one(plain, p)
                                  for t in ts}, lex)
        else:
            return w
        if found is None:
            return w
        guessed.append((w, found))
        return found
    out = re.sub(r"[^\W\d_]+", fix, text)
    return out, tuple(guessed)


# --- the whole reading -------------------------------------------------------------------

def too_deep(text: str) -> bool:
    depth = 0
    for ch in text:
        if ch in "([{":
            depth += 1
            if depth > MAX_DEPTH:
                return True
        elif ch in ")]}":
            depth -= 1
    return False


def is_blank(text: str) -> bool:
    t = _key(text).strip(" .!")
    return bool(_BLANK_MARKS.fullmatch(t)) or t in {_key(b) for b in BLANKS}


def read(text: str, lex: Lexicon | None, names_kind: bool = False, guess: str = "") -> Reading:
    """The reading of a cleaned answer (NFC, no control characters): its printed forms
    normalised, its tokens, its clauses with their roles, its claims and its prose.
    ``guess``: "verdicts" reads a verdict word with a slipped mark, "loose" one within one
    slip too (see :func:`guess_verdicts`)."""
    if is_blank(text):
        return Reading(text, (), (), blank=True)
    changed: list = []
    text = normalize(unicodedata.normalize("NFC", text), lex, changed)
    guessed = ()
    if guess:
        text, guessed = guess_verdicts(text, lex, guess == "loose")
        # a verdict word typed in Telex or with its tone misplaced (khuaats, thâý) is read, and shown
        guessed = tuple((w, r) for w, r in changed if r.lower() in lex.verdict_words
                        and (not w.isascii() or _accentless(w.lower()) != _accentless(r.lower()))) + guessed
    toks = tokenize(text, lex)
    cls = clauses(toks, names_kind)
    found = []
    for k, c in enumerate(cls):
        found.extend(claims_of(text, c, k))
    prose = []
    for c in cls:       # each clause's prose as written, from its first unknown word to its last
        words = [t for t in c.toks if t.kind == WORD and t.text.strip(".…")]    # an ellipsis is no prose
        if words:
            prose.append(text[words[0].start:words[-1].end])
    return Reading(text, cls, tuple(found), prose=tuple(prose), names=lex.names if lex is not None else None,
                   guessed=guessed)


# --- candidates: what each answer kind takes ----------------------------------------------

class Blank(Exception):
    """The answer says the student did not answer ("không biết làm câu này")."""


def as_variable(t: Tok) -> Tok:
    """x, y, z of a plane's equation, even where the topic declares z as a symbol."""
    return Tok(VAR, t.text, t.start, t.end) if t.text in ("x", "y", "z") and t.kind in (SYM, NAME) else t


class NoCandidate(Exception):
    """No candidate of the asked kind (``reason``), or two that disagree."""

    def __init__(self, offset: int, reason: str):
        super().__init__(reason)
        self.offset, self.reason = offset, reason


@dataclass(frozen=True)
class Taken:
    """The candidate a kind took: its text and offset, the other members of its chain (to
    agree with it), the symbols written before it, the claims to check, the unit written and
    what the reader was unsure of."""
    answer: str
    offset: int
    members: tuple = ()
    names: tuple = ()
    claims: tuple = ()
    unit: str = ""
    review: tuple = ()
    others: tuple = ()            # further candidates of the same clause: (text, offset)
    members_of: tuple = ()        # the names a set answer lists (a claim without a name is said of each)
    alternatives: tuple = ()      # other readings of the answer: (what was read as shown, another, it as shown)
    comparisons: tuple = ()       # comparisons of bare numbers (as written, left, relation, right): vì 2 > 3


def _names_asked(head: Tok | None, declared) -> bool:
    return head is not None and declared is not None and declared in head.meaning[0]


def _clause_value(text: str, clause: Clause, seps: bool):
    """(head symbol, candidate runs, other members, unit) of a clause read as a value."""
    members = chain(clause.toks)
    head = _head_symbol(members[0]) if len(members) > 1 else None
    k = len(members) - 1        # the last member with a value: "(6; 2; −5) = b × a" is (6; 2; −5)
    while k > 0 and not math_runs(split_inequality(members[k])[0], seps):
        k -= 1
    last, _ = split_inequality(members[k])
    runs = math_runs(last, seps)
    if len(runs) > 1 and any(t.kind == COMPARED_K for t in last):
        kept = [r for r in runs if not _compared_with(last, r)]
        runs = kept or runs
    others = []
    for m in members[:k]:
        if m is members[0] and head is not None:
            continue
        mr = math_runs(split_inequality(m)[0], seps)
        if len(mr) == 1:
            others.append(span(text, mr[0]))
    end = runs[-1][-1].end if runs else 0
    unit = next((t.meaning for t in last if t.kind == UNIT and t.start >= end), "")
    return head, runs, tuple(others), unit


def _compared_with(toks, run) -> bool:
    """A run written after "than", "hơn", "so với" (words or names between): a value compared
    with the answer, not a candidate ("8,14, higher than Gouraud's 7,8")."""
    j = next((k for k, t in enumerate(toks) if t is run[0]), 0) - 1
    while j >= 0 and toks[j].kind in (WORD, NAME, FILLER, OTHER, UNIT, OP) and toks[j].text not in "+-−*/·×":
        j -= 1
    return j >= 0 and toks[j].kind == COMPARED_K


_ALTERNATIVE = ("hoặc", "hay", "or")


def _not_hedged(clause, answer: str) -> None:
    """"4/9 hoặc không xác định": a value offered with "undefined" as its alternative, in the
    conclusion, is two answers (a remark "(không xác định nếu a = 0)" is not)."""
    if any(t.text.lower() in _ALTERNATIVE for t in clause.toks):
        undef = next((t for t in clause.toks if t.kind == UNDEF), None)
        if undef is not None:
            raise NoCandidate(undef.start, f"two different answers: {answer} and {undef.text}")


def take_value(reading: Reading, declared, seps: bool = False) -> Taken:
    """A number or a vector: from the clause that names the asked quantity, else from the
    last main clause that has a value (then working, then the justification or remark)."""
    text = reading.text
    read = [(c, *_clause_value(text, c, seps), k) for k, c in enumerate(reading.clauses)]
    with_value = [r for r in read if r[2]]
    chosen = None
    for r in reversed(with_value):
        if _names_asked(r[1], declared) and r[0].role in ("main", "working"):
            chosen = r
            break
    if chosen is not None and chosen[0].role == "working":
        # "N = AD × AE = (−1; −1; −1), đảo lại ⇒ (1; 1; 1)": the bare value concluded from it is the answer
        later = [r for r in with_value if r[5] > chosen[5] and r[0].role == "main" and r[1] is None]
        if later:
            chosen = later[-1]
    if chosen is None and not any(r[0].role == "main" for r in with_value):
        said = next((t for c in reading.clauses if c.role == "main" for t in c.toks if t.kind in (UNDEF, EMPTY_K)), None)
        if said is not None:      # "(0; 0; 0) nên mặt suy biến": the conclusion says it does not exist
            claims = tuple(c for c in reading.claims if not (declared is not None and declared in c.parts))
            return Taken("không xác định", said.start, claims=claims, review=_prose_review(reading))
    for role in ("main", "working", "justification", "remark"):
        if chosen is None:
            chosen = next((r for r in reversed(with_value) if r[0].role == role), None)
    if chosen is None:
        chosen = next((r for r in reversed(with_value) if _names_asked(r[1], declared)), None)
    if chosen is None:
        undef = next((t for c in reading.clauses for t in c.toks if t.kind in (UNDEF, EMPTY_K)), None)
        if undef is not None:
            claims = tuple(c for c in reading.claims if not (declared is not None and declared in c.parts))
            return Taken("không xác định", undef.start, claims=claims, review=_prose_review(reading))
        raise NoCandidate(_first_unread(reading), "")
    clause, head, runs, members, unit, index = chosen
    answer, at = span(text, runs[-1])
    if clause.role == "main":
        _not_hedged(clause, answer)
    if not unit:       # a unit in brackets right after the value: 1,11 (rad)
        after = next((c for c in reading.clauses if c.role == "remark" and c.toks
                      and c.toks[0].start > runs[-1][-1].end
                      and not text[runs[-1][-1].end:c.toks[0].start].strip(" (")), None)
        if after is not None and all(t.kind == UNIT for t in after.toks):
            unit = after.toks[0].meaning
    others = tuple(span(text, r) for r in runs[:-1])
    names = (head.text,) if head is not None else ()
    claims = tuple(c for c in reading.claims if c.clause != index and not (declared is not None and declared in c.parts))
    return Taken(answer, at, members, names, claims, unit, _prose_review(reading), others)


def _first_unread(reading: Reading) -> int:
    starts = [c.toks[0].start for c in reading.clauses if c.toks]
    return min(starts, default=0)


def _prose_review(reading: Reading) -> tuple:
    """What the teacher should look at: the words read past, the words read as a verdict word."""
    out = ()
    if reading.guessed:
        out = (("guessed", ", ".join(f"{w} → {r}" for w, r in reading.guessed[:3])),)
    if not reading.prose:
        return out
    words = " … ".join(reading.prose[:3])
    return (("prose", words[:80] + ("…" if len(words) > 80 else "")),) + out


def _segment() -> dict:
    return {"names": [], "verdicts": [], "rest": False, "empty": False, "toks": [], "except": False}


def _segments(toks) -> list[dict]:
    """Name lists cut at separators: each with its names, verdicts, "the rest" and "none"."""
    segs, cur, excepting = [], _segment(), False
    for t in toks:
        if t.kind in (SEP, AND_K, STOP, SEQ_K, REL, EXCEPT_K):
            segs.append(cur)
            excepting = excepting or t.kind == EXCEPT_K
            cur = _segment()
            cur["except"] = excepting
            continue
        cur["toks"].append(t)
        if t.kind == ALL_K:
            cur["rest"] = True
        if t.kind == NAME:
            cur["names"].append(t)
        elif t.kind == VERDICT:
            cur["verdicts"].append(t.meaning)
        elif t.kind == REST_K:
            cur["rest"] = True
        elif t.kind in (EMPTY_K, UNDEF) or (t.kind == NUM and t.text == "0"):
            cur["empty"] = True          # "không mặt nào", "0 mặt"
    segs.append(cur)
    return [s for s in segs if s["toks"]]


def _inherit(segs: list[dict], postfix: bool) -> None:
    """A segment without a verdict word takes its neighbour's: the one after it when verdicts
    are written after the names ("ABE, AED thấy"), else the one before ("thấy ABE, AED")."""
    order = list(reversed(segs)) if postfix else segs
    last = None
    for s in order:
        if s["verdicts"]:
            last = s["verdicts"]
        elif last is not None:
            s["verdicts"] = last
    for s in reversed(order):
        if s["verdicts"]:
            last = s["verdicts"]
        elif last is not None:
            s["verdicts"] = last


def _postfix(segs: list[dict]) -> bool:
    both = [s for s in segs if s["names"] and any(t.kind == VERDICT for t in s["toks"])]
    return bool(both) and all(s["toks"].index(s["names"][-1]) < max(
        k for k, t in enumerate(s["toks"]) if t.kind == VERDICT) for s in both)


def _grouped_segments(reading: Reading) -> list[dict]:
    """The segments of the main clauses, a verdict spread within its group (a clause, or a
    part of it between ";"), then to the groups after a label ("thấy: …"), then across ";".
    A contrast (còn, nhưng, " / ") or a new sentence stops a verdict from spreading."""
    parts = []                              # (segments, hard boundary before, label)
    hard = True
    text = reading.text
    for c in reading.clauses:
        if c.role not in ("main", "working"):
            continue
        cur = []
        for t in c.toks:
            slash = t.kind == OP and t.text == "/" and text[t.start - 1:t.start].isspace()
            if (t.kind == SEP and t.text == ";") or t.kind == CONTRAST_K or slash:
                parts.append((_segments(cur), hard, False))
                cur, hard = [], t.kind != SEP
            else:
                cur.append(t)
        colon = text[c.toks[-1].end:].lstrip().startswith(":") if c.toks else False
        parts.append((_segments(cur), hard, colon))
        hard = not colon
    groups = [p for p in parts if p[0]]
    label = None
    for g, h, is_label in groups:
        _inherit(g, _postfix(g))
        if h and not is_label:
            label = None
        if is_label and all(not s["names"] for s in g) and any(s["verdicts"] for s in g):
            label = next(s["verdicts"] for s in g if s["verdicts"])
            continue
        if label is not None and not any(s["verdicts"] for s in g):
            for s in g:
                s["verdicts"] = label
    soft = []                              # groups joined by ";" share their verdicts
    for g, h, _ in groups:
        if h or not soft:
            soft.append([])
        soft[-1].extend(g)
    for run in soft:
        _inherit(run, _postfix(run))
    return [s for run in soft for s in run]


def _stray(toks) -> None:
    """A character that is neither a letter, a digit nor a mark of the list, inside a list of names."""
    for t in toks:
        if t.kind == OTHER:
            raise NoCandidate(t.start, "unclosed bracket" if t.meaning == "unclosed"
                              else f"unexpected character {t.text!r} in a name")


def take_set(reading: Reading, about: str, also: dict, everything: tuple) -> tuple[list[Tok], bool]:
    """A set of names for the verdict ``about`` (``also``: the verdicts that count as another:
    an edge-on face is visible): (the names, whether the student said "none")."""
    toks = [t for c in reading.clauses if c.role in ("main", "working") for t in c.toks]
    _stray(toks)
    segs = _grouped_segments(reading)
    said = any(s["verdicts"] for s in segs)
    ok = {about} | {m for m, also_is in also.items() if about in also_is}

    explicit = any(set(s["verdicts"]) & ok for s in segs)

    def counts(s):
        if not said or not about:
            return True
        # said of others only: the faces left without a verdict are the asked ones
        return bool(set(s["verdicts"]) & ok) or (not explicit and not s["verdicts"] and bool(s["names"]))
    picked = [s for s in segs if counts(s)]
    names = [t for s in picked if not s["rest"] and not s["except"] for t in s["names"]]
    only_except = any(s["except"] for s in segs) and not names and not any(s["rest"] for s in segs)
    if any(s["rest"] for s in picked) or only_except:      # "trừ BCE và ADCB" alone: all the others
        excluded = [s for s in segs if s["except"]] if any(s["except"] for s in segs) else \
            [s for s in segs if s not in picked or not s["rest"]]
        named = {name_key(t.meaning or t.text) for s in excluded for t in s["names"]}
        names += [Tok(NAME, f, 0, 0, f) for f in everything if name_key(f) not in named]
    empty = not names and any(s["empty"] for s in picked)
    if not names and not empty:
        if said and any(s["names"] for s in segs):
            raise NoCandidate(0, "the faces named are not said to be " + about.replace("_", "-"))
        raise NoCandidate(_first_unread(reading), "")
    return names, empty


def take_sequence(reading: Reading) -> list[Tok]:
    """An order: the names of the main clauses in the order written (each once: a name said
    again in a later sentence is no new place); written with "<" between them it lists the
    keys increasing (S < T < G is G, T, S far to near)."""
    names: list[Tok] = []
    seen, rels = set(), []
    mains = [c for c in reading.clauses if c.role in ("main", "working")]
    colons = [t.start for c in reading.clauses for t in c.toks if t.kind == NAME]
    lead_end = max((m.start() for m in re.finditer(":", reading.text) if any(p > m.start() for p in colons)),
                   default=-1)
    for c in mains:
        _stray(c.toks)
        if c.toks and c.toks[-1].end <= lead_end:
            continue            # "chia P bởi mặt phẳng Q: P.1, Q, P.2": what comes before ':' leads in
        for t in _spelled_out(c.toks, reading):
            if t.kind == NAME or (t.kind == VERDICT and t.meaning == "background"):
                key = name_key(t.meaning or t.text)
                if key not in seen:
                    seen.add(key)
                    names.append(t)
            elif t.kind == REL and names:
                rels.append(t.meaning)
    if not names:
        raise NoCandidate(_first_unread(reading), "")
    names = _restated(reading, mains, names)
    if rels and all(r in ("<", "≤") for r in rels) and len(rels) >= len(names) - 1:
        names.reverse()
    return names


def _restated(reading: Reading, mains, names: list[Tok]) -> list[Tok]:
    """The order said again in full at the end (``tách P thành P.1 và P.2; vẽ P.1, Q, P.2``):
    the last part after a ";" or a sentence's end that lists two names or more, when every name
    before it is there too or is the polygon its pieces come from (P of P.1)."""
    parts, cur = [], []
    for c in mains:
        for t in c.toks:
            if (t.kind == SEP and t.text == ";") or t.kind == STOP:
                parts.append(cur)
                cur = []
            elif t.kind == NAME:
                cur.append(t)
        parts.append(cur)
        cur = []
    parts = [p for p in parts if p]
    if len(parts) < 2 or len(parts[-1]) < 2:
        return names
    last = {name_key(t.meaning or t.text) for t in parts[-1]}
    pieces = {name_key(t.text.split(".")[0]) for t in parts[-1] if "." in t.text}
    if not all(name_key(t.meaning or t.text) in last or name_key(t.text) in pieces for p in parts[:-1] for t in p):
        return names
    out, seen = [], set()
    for t in parts[-1]:
        key = name_key(t.meaning or t.text)
        if key not in seen:
            seen.add(key)
            out.append(t)
    return out


def _spelled_out(toks, reading: Reading) -> list[Tok]:
    """Names run together (GTS, for G, T, S) read one by one when each letter is a name."""
    known = getattr(reading, "names", None) or {}
    out = []
    for t in toks:
        letters = [(k, c) for k, c in enumerate(t.text) if c not in "-,"]
        if t.kind == NAME and t.meaning is None and len(letters) > 1 and known and \
                all(name_key(c) in known for _, c in letters):
            out.extend(Tok(NAME, c, t.start + k, t.start + k + 1, known[name_key(c)]) for k, c in letters)
        else:
            out.append(t)
    return out


def take_one_name(reading: Reading) -> tuple[Tok, tuple]:
    """One name (the surface seen at a pixel): the first of the main clauses; two names
    listed as alternatives disagree; a word for "none", "not covered" or the background
    stands for the background."""
    for role in (("main", "working"), ("remark", "justification")):
        toks = [t for c in reading.clauses if c.role in role for t in c.toks]
        _stray(toks)
        named = _merged_names([t for t in toks if t.kind in (NAME, NUM) or (t.kind == VERDICT and t.meaning == "background")])
        if named and role[0] == "main" and any(t.kind == UNDEF for t in toks):
            blank = next(t for t in toks if t.kind == UNDEF)    # "ngoài cả P và Q": no surface covers it
            return Tok(VERDICT, blank.text, blank.start, blank.end, "background"), _prose_review(reading)
        if named:
            first = named[0]
            key = name_key(first.meaning or first.text)
            rivals = [t for t in named[1:] if name_key(t.meaning or t.text) != key]
            if rivals:
                between = toks[toks.index(first) + 1:toks.index(rivals[0])]
                if all(t.kind in (SEP, AND_K, FILLER) or t.text.lower() in ("hoặc", "or", "hay") for t in between):
                    raise NoCandidate(rivals[0].start, f"two different answers: {first.text} and {rivals[0].text}")
                return first, (("two_readings", f"{first.text} / {rivals[0].text}"),)
            return first, _prose_review(reading)
        blank = next((t for t in toks if t.kind in (EMPTY_K, UNDEF)), None)
        if blank is not None:
            return Tok(VERDICT, blank.text, blank.start, blank.end, "background"), _prose_review(reading)
    raise NoCandidate(_first_unread(reading), "")


def _merged_names(toks) -> list[Tok]:
    """Names, a name written apart from its number joined to it (P 2 is P2)."""
    out = []
    for t in toks:
        if t.kind == NUM and out and out[-1].kind == NAME and out[-1].meaning is None and t.start - out[-1].end <= 1:
            prev = out.pop()
            out.append(Tok(NAME, prev.text + t.text, prev.start, t.end, None))
        elif t.kind != NUM:
            out.append(t)
    return out


def take_verdict(reading: Reading, also: dict) -> tuple[str, Tok, tuple]:
    """A verdict word: those of the main clauses (else of the working, the remarks and the
    justification); two that say different things disagree (edge-on and visible agree)."""
    for roles in (("main",), ("working", "remark"), ("justification",)):
        found = [t for c in reading.clauses if c.role in roles for t in c.toks if t.kind == VERDICT
                 and t.meaning != "background"]
        if not found:
            continue
        meanings = {t.meaning for t in found}
        for m, also_is in also.items():
            if m in meanings:
                meanings -= set(also_is)
        if len(meanings) > 1:
            a, b = found[0], next(t for t in found if t.meaning != found[0].meaning)
            raise NoCandidate(b.start, f"two different verdicts: {a.text} and {b.text}")
        meaning = meanings.pop()
        tok = next(t for t in found if t.meaning == meaning)
        return meaning, tok, _prose_review(reading)
    raise NoCandidate(_first_unread(reading), "")
