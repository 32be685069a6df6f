"""LaTeX to MathML for the web report, with the sub-expressions where two formulas differ marked.

Every formula is converted by latex2mathml (the engine's formulas are SymPy's LaTeX, the printed
ones the paper's verbatim LaTeX), so both sides of a comparison are trees of one converter and
can be diffed node by node: the differences are found on the MathML expression trees, never on
the text.  Conversions are memoised on disk next to the result cache (a pure function of the
LaTeX and of this converter), so a cached audit renders the page in a fraction of a second.
"""
from __future__ import annotations

import difflib
import hashlib
import html
import json
import re
import xml.etree.ElementTree as ET
from pathlib import Path

from latex2mathml import converter as _l2m

XMLNS = "http://www.w3.org/1998/Math/MathML"
RENDERER = ("mathml.py", "webpage.py", "unicodemath.py")  # the sources the memoised HTML depends on
MARK = "eq-diff"
_SEQUENCES = {"math", "mrow", "mtd", "mstyle", "mtable", "mtr", "mpadded", "mphantom"}
_TOKENS = {"mi", "mn", "mo", "mtext", "ms", "mspace"}
_SCRIPTS = {"msub", "msup", "msubsup"}
_OPEN, _CLOSE = {"(", "[", "{"}, {")", "]", "}"}
_BREAKS = {"=", "+", "−", "-", "<", ">", "≤", "≥", "≠", "⇔", "⇒"}
_COMMAND = re.compile(r"\\(?:operatorname|text|mathrm|mathit|mathbf|mathcal|mathbb)\{[^{}]*\}|\\[A-Za-z]+")
_PROSE = re.compile(r"(?<![A-Za-z])[A-Za-z]{2,}\)?[ ,]+\(?[A-Za-z]{2,}(?![A-Za-z])")
INLINE = re.compile(r"\$([^$]+)\$")


def is_symbol(name: str) -> bool:
    """Whether ``name`` (a counterexample's coordinate) is a symbol's name rather than words."""
    return bool(re.fullmatch(r"[A-Za-z\\][\w{}'\\^]*", name))


def is_prose(text: str) -> bool:
    """Whether ``text`` is an English sentence (with at most inline ``$…$`` math), not a formula."""
    return bool(_PROSE.search(_COMMAND.sub(" ", INLINE.sub(" ", text))))


class Converter:
    """latex2mathml with an on-disk memo in ``folder``: ``formulas.json`` (LaTeX -> [serialised
    MathML, width], ["", 0] when it does not convert) and ``fragments.json`` (rendered HTML by a
    hash of what it renders).  The formulas are read only when a fragment has to be rendered."""

    def __init__(self, folder: Path | None = None):
        self.folder = folder
        self._memo: dict[str, list] | None = None if folder is not None else {}
        self.fragments: dict[str, str] = _load(folder / "fragments.json") if folder is not None else {}
        self.used: set[str] = set()
        self.dirty = set()

    @property
    def memo(self) -> dict[str, list]:
        if self._memo is None:
            self._memo = _load(self.folder / "formulas.json")
        return self._memo

    def fragment(self, key: str, render) -> str:
        """``render()``, memoised under ``key`` (a hash of everything the fragment shows)."""
        self.used.add(key)
        if key not in self.fragments:
            self.fragments[key] = render()
            self.dirty.add("fragments")
        return self.fragments[key]

    @staticmethod
    def memo_name() -> str:
        """Name of the memo folder: changes with latex2mathml's version and the renderer's sources."""
        from importlib.metadata import version
        h = hashlib.sha256(version("latex2mathml").encode())
        for name in RENDERER:
            h.update(Path(__file__).with_name(name).read_bytes())
        h = h.hexdigest()[:16]
        return f"mathml-{h}"

    def _entry(self, latex: str) -> list:
        """[serialised MathML without the ``display`` attribute, its width]; ["", 0] if it does not convert."""
        if latex not in self.memo:
            try:
                root = _l2m.convert_to_element(_prepare(latex), xmlns=XMLNS)
            except Exception:  # the converter raises its own zoo of exceptions on LaTeX it cannot read
                root = None
            if root is not None:
                root.attrib.pop("xmlns", None)  # an HTML page needs none; plain tags to compare
                root.attrib.pop("display", None)
                for el in root.iter():
                    if el.text:
                        el.text = html.unescape(el.text)
            self.memo[latex] = ["", 0] if root is None else [to_html(root), width(root)]
            self.dirty.add("formulas")
        return self.memo[latex]

    def converts(self, latex: str) -> bool:
        return bool(self._entry(latex)[0])

    def wide(self, latex: str, limit: float) -> bool:
        return self._entry(latex)[1] > limit

    def html(self, latex: str, display: bool = True) -> str:
        """The MathML of ``latex`` as HTML text, straight from the memo (it must convert)."""
        return self._entry(latex)[0].replace("<math", f'<math display="{"block" if display else "inline"}"', 1)

    def tree(self, latex: str, display: bool = True) -> ET.Element | None:
        """A fresh MathML tree of ``latex`` (None when latex2mathml cannot convert it)."""
        s = self._entry(latex)[0]
        if not s:
            return None
        root = ET.fromstring(s)
        root.set("display", "block" if display else "inline")
        return root

    def converted(self, latexes) -> dict[str, list]:
        """The memo entries of ``latexes`` (converted now where missing), to merge into another memo."""
        return {x: self._entry(x) for x in latexes}

    def prefetch(self, latexes, jobs: int) -> None:
        """Convert the strings not yet in the memo, in ``jobs`` forked processes when there are many."""
        todo = sorted({x for x in latexes if x and x not in self.memo})
        if jobs > 1 and len(todo) > 64:
            import multiprocessing
            with multiprocessing.get_context("fork").Pool(jobs) as pool:
                parts = pool.map(_convert_many, [todo[i::jobs] for i in range(jobs)])
            for part in parts:
                self.memo.update(part)
            self.dirty.add("formulas")
        for x in todo:
            self._entry(x)

    def save(self) -> None:
        """Write what changed (fragments not used by this page are dropped)."""
        if self.folder is None:
            return
        if set(self.fragments) - self.used:
            self.fragments = {k: v for k, v in self.fragments.items() if k in self.used}
            self.dirty.add("fragments")
        for name in sorted(self.dirty):
            data = self.fragments if name == "fragments" else self.memo
            try:
                self.folder.mkdir(parents=True, exist_ok=True)
                tmp = self.folder / f"{name}.tmp"
                tmp.write_text(json.dumps(data, ensure_ascii=False), encoding="utf-8")
                tmp.replace(self.folder / f"{name}.json")
            except OSError:  # a read-only cache folder costs time on the next run, nothing else
                pass
        self.dirty.clear()


def _load(path: Path) -> dict:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def _convert_many(latexes: list[str]) -> dict[str, list]:
    conv = Converter()
    return {x: conv._entry(x) for x in latexes}


def _prepare(latex: str) -> str:
    """Work around latex2mathml's limits: ``x''^6`` (primes then a power) becomes ``x''{}^6``."""
    return re.sub(r"('+)\^", r"\1{}^", latex.strip().rstrip("."))


def _unwrap(el: ET.Element) -> ET.Element:
    while el.tag == "mrow" and len(el) == 1:
        el = el[0]
    return el


class _Keys:
    """Structural keys of subtrees (tag, text, children; single-child rows see through)."""

    def __init__(self):
        self.memo: dict[int, tuple] = {}

    def __call__(self, el: ET.Element) -> tuple:
        el = _unwrap(el)
        k = self.memo.get(id(el))
        if k is None:
            k = (el.tag, (el.text or "").strip(), tuple(self(c) for c in el))
            self.memo[id(el)] = k
        return k


def _atomic(el: ET.Element) -> bool:
    """A token, or a script on a token (r₈, x², d'ₓ): marked whole rather than in parts."""
    return el.tag in _TOKENS or (el.tag in _SCRIPTS and len(el) > 0 and _unwrap(el[0]).tag in _TOKENS)


def diff(a: ET.Element, b: ET.Element) -> tuple[list[ET.Element], list[ET.Element]]:
    """The smallest subtrees of ``a`` and of ``b`` where the two formulas differ.

    Rows are aligned as sequences (so an inserted or dropped term marks only itself), nodes of
    one kind and arity are compared child by child, anything else is marked whole.
    """
    keys, ma, mb = _Keys(), [], []

    def walk(x, y):
        if keys(x) == keys(y):
            return
        x, y = _unwrap(x), _unwrap(y)
        if x.tag == y.tag and not (_atomic(x) and _atomic(y)):
            cx, cy = list(x), list(y)
            if x.tag in _SEQUENCES:
                sm = difflib.SequenceMatcher(None, [keys(c) for c in cx], [keys(c) for c in cy], autojunk=False)
                for op, i1, i2, j1, j2 in sm.get_opcodes():
                    if op == "equal":
                        continue
                    if op == "replace" and i2 - i1 == j2 - j1:
                        for p, q in zip(cx[i1:i2], cy[j1:j2]):
                            walk(p, q)
                    else:
                        ma.extend(cx[i1:i2])
                        mb.extend(cy[j1:j2])
                return
            if cx and len(cx) == len(cy):
                for p, q in zip(cx, cy):
                    walk(p, q)
                return
        ma.append(x)
        mb.append(y)

    walk(a, b)
    return ma, mb


def mark(elements) -> None:
    for el in elements:
        el.set("class", MARK)


def mark_run(where: tuple[ET.Element, int, int]) -> None:
    """Mark the siblings ``where`` names (``find_term``'s answer) as one highlighted row."""
    row, i, j = where
    run = list(row)[i:j]
    if len(run) == 1:
        mark(run)
        return
    wrapped = ET.Element("mrow", {"class": MARK})
    for el in run:
        row.remove(el)
        wrapped.append(el)
    row.insert(i, wrapped)


def leaves(el: ET.Element) -> int:
    return sum(1 for x in el.iter() if x.tag in _TOKENS)


def marks_most(tree: ET.Element, marked: list[ET.Element], share: float = 0.35) -> bool:
    """Whether ``marked`` covers more than ``share`` of ``tree``'s tokens: two forms that differ
    throughout, where marking would point at nothing."""
    return sum(leaves(e) for e in marked) > share * leaves(tree)


def mark_like(tree: ET.Element, marked: list[ET.Element], source: ET.Element) -> int:
    """Mark in ``tree`` the subtrees equal to the ``marked`` ones of ``source`` (an operator alone,
    or a subtree that occurs more often in ``tree`` than in ``source``, is not carried over).
    Returns how many were marked."""
    keys = _Keys()
    wanted = {keys(e) for e in marked if _unwrap(e).tag != "mo"}
    if not wanted:
        return 0

    def count(root):
        n: dict[tuple, int] = {}
        for el in root.iter():
            k = keys(el)
            if k in wanted and el is _unwrap(el):
                n[k] = n.get(k, 0) + 1
        return n

    in_source, in_tree = count(source), count(tree)
    done = 0
    for el in tree.iter():
        k = keys(el)
        if k in wanted and el is _unwrap(el) and in_tree[k] <= in_source.get(k, 0) and el.get("class") != MARK:
            el.set("class", MARK)
            done += 1
    return done


def find_term(tree: ET.Element, term: ET.Element) -> tuple[ET.Element, int, int] | None:
    """Where ``term`` (a MathML tree) occurs in ``tree``: (row, start, end) of a run of siblings."""
    keys = _Keys()
    body = _unwrap(term[0]) if term.tag == "math" and len(term) == 1 else term
    want = [keys(c) for c in body] if body.tag == "mrow" else [keys(body)]
    for row in tree.iter():
        kids = [keys(c) for c in row]
        for i in range(len(kids) - len(want) + 1):
            if kids[i:i + len(want)] == want:
                return row, i, i + len(want)
    return None


def replace_term(tree: ET.Element, where: tuple[ET.Element, int, int], new: ET.Element | None) -> None:
    """Put ``new`` (marked) in place of the siblings ``where`` names; ``None`` deletes them."""
    row, i, j = where
    old = list(row)[i:j]
    for el in old:
        row.remove(el)
    if new is not None:
        body = _unwrap(new[0]) if new.tag == "math" and len(new) == 1 else new
        if body.tag == "mrow":
            wrapped = body
        else:
            wrapped = ET.Element("mrow")
            wrapped.append(body)
        wrapped.set("class", MARK)
        row.insert(i, wrapped)


def width(el: ET.Element) -> float:
    """Rough rendered width in characters (fractions as wide as their wider part)."""
    tag = el.tag
    if tag in _TOKENS:
        return len((el.text or "").strip()) or 0.5
    kids = [width(c) for c in el]
    if tag == "mfrac":
        return max(kids, default=0) + 1
    if tag in _SCRIPTS:
        return (kids[0] + 0.7 * sum(kids[1:])) if kids else 0
    if tag in ("msqrt", "mroot"):
        return sum(kids) + 1.5
    if tag == "mtable":
        return max(kids, default=0)
    if tag == "mtr":
        return sum(kids) + 2 * len(kids)
    return sum(kids)


def break_lines(root: ET.Element, limit: float = 90) -> list[ET.Element]:
    """A wide display formula as several ``<math>`` lines, broken before a top-level ``=``, ``+``
    or ``−`` so each line stays within ``limit`` characters where the formula allows it."""
    body = _unwrap(root[0]) if len(root) == 1 else root
    if width(root) <= limit or body.tag != "mrow" or len(body) < 3:
        return [root]
    lines, current, w, depth = [], [], 0.0, 0
    for el in list(body):
        base = _unwrap(el[0]) if el.tag in _SCRIPTS and len(el) else el  # a bracket may carry a script: ]^T
        we, op = width(el), (base.text or "").strip() if base.tag == "mo" else ""
        if current and w + we > limit and op in _BREAKS and depth == 0:
            lines.append(current)
            current, w = [], 0.0
        depth += (op in _OPEN) - (op in _CLOSE)  # brackets printed as loose tokens: never break inside
        current.append(el)
        w += we
    lines.append(current)
    out = []
    for n, line in enumerate(lines):
        m = ET.Element("math", {"display": "block", "class": "eq-line" if n else "eq-line eq-first"})
        row = ET.SubElement(m, "mrow")
        row.extend(line)
        out.append(m)
    return out


def to_html(el: ET.Element) -> str:
    """Serialise for an HTML5 page (MathML is recognised by the ``<math>`` element, no namespace)."""
    out: list[str] = []
    _write(el, out)
    return "".join(out)


def _write(el: ET.Element, out: list[str]) -> None:
    attrs = "".join(f' {k}="{html.escape(v)}"' for k, v in el.attrib.items())
    out.append(f"<{el.tag}{attrs}>")
    if el.text:
        out.append(html.escape(el.text, quote=False))
    for c in el:
        _write(c, out)
        if c.tail:
            out.append(html.escape(c.tail, quote=False))
    out.append(f"</{el.tag}>")
