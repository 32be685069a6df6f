"""``eqaudit extract PAPER``: the numbered displays and stated results of a paper's text.

Two inputs are read: the seeds' Markdown with LaTeX (``$$ ... $$`` displays, labels as
``\\tag{N}``, a trailing ``(N)`` inside the display or on a line of its own after it), and a
LaTeX source (``.tex``: ``equation``/``align``/``gather``/``multline``/``eqnarray``
environments numbered in order, ``\\tag`` and ``\\nonumber`` honoured; theorem-like
environments).  Every item keeps its lines (1-based, inclusive) and its LaTeX verbatim;
equations get a first transcription into eqaudit's plain syntax where SymPy's LaTeX parser
copes.  A text that restarts its numbering at (1) holds several papers (the parts of a
series); each item carries the index of its part.
"""
from __future__ import annotations

import re
import sys
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

from .formula import alias

STATEMENT_KINDS = ("theorem", "lemma", "proposition", "corollary", "claim", "result", "assumption", "definition")
_LABEL = r"\(\s*(\d+[a-z]?)\s*\)"
_TAG = re.compile(r"\\tag\{([^}]*)\}")
_TRAILING = re.compile(_LABEL + r"\s*\.?\s*$")
_LABEL_LINE = re.compile(r"^\s*(?:and|or|,)?\s*(?:\$\$)?\s*" + _LABEL + r"\s*(?:\$\$)?\s*$")
_STATEMENT = re.compile(r"^[#*\s]*(" + "|".join(STATEMENT_KINDS) + r")\s+([0-9]+(?:\.[0-9]+)*|[IVX]+)\b\W*",
                        re.IGNORECASE)
_INLINE_LABELLED = re.compile(r"^\s*,?\s*\$([^$]+)\$\s*" + _LABEL)
_HEADING = re.compile(r"^#+\s+(.*\S)")
_REFERENCES = re.compile(r"^[#*\s]*references\b", re.IGNORECASE)


@dataclass(frozen=True)
class Item:
    """One numbered display (``kind="equation"``) or stated result (``kind="statement"``)."""

    kind: str
    label: str            # "(18)" for an equation, "Theorem 2.1" for a statement
    lines: tuple[int, int]
    latex: str            # the printed text verbatim (the label removed from an equation)
    section: str = ""
    part: int = 0
    transcription: str | None = None

    @property
    def number(self) -> str:
        return self.label.strip("()") if self.kind == "equation" else ""


# ---------------------------------------------------------------- Markdown with LaTeX

def _displays(lines: list[str]) -> list[tuple[int, int, str]]:
    """``$$ ... $$`` blocks as (first line, last line, content), 1-based."""
    out, i = [], 0
    while i < len(lines):
        line = lines[i]
        start = line.find("$$")
        if start < 0:
            i += 1
            continue
        rest = line[start + 2:]
        end = rest.find("$$")
        if end >= 0:
            out.append((i + 1, i + 1, rest[:end].strip()))
            i += 1
            continue
        body, j = [rest], i + 1
        while j < len(lines) and "$$" not in lines[j]:
            body.append(lines[j])
            j += 1
        if j < len(lines):
            body.append(lines[j][:lines[j].find("$$")])
        out.append((i + 1, min(j, len(lines) - 1) + 1, "\n".join(body).strip()))
        i = j + 1
    return out


def _split_label(content: str) -> tuple[str, str | None]:
    """(content without its label, the label number or None)."""
    tags = _TAG.findall(content)
    if tags:
        return _TAG.sub("", content).strip(), tags[-1].strip()
    m = _TRAILING.search(content)
    if m:
        return content[:m.start()].rstrip(" .\\q"), m.group(1)
    return content, None


def _markdown(text: str) -> list[Item]:
    lines = text.splitlines()
    blocks = {first: (first, last, content) for first, last, content in _displays(lines)}
    items, pending, carry, section = [], [], None, ""
    n = 1
    while n <= len(lines):
        if n in blocks:
            first, last, content = blocks[n]
            body, number = _split_label(content)
            if carry and body and number is None:
                number, carry = carry, None
            if body:
                pending.append((first, last, body))
            if number is not None:
                if pending:
                    items.append(_equation(pending, number, last, section))
                    pending = []
                else:
                    carry = number
            n = last + 1
            continue
        line = lines[n - 1]
        m = _LABEL_LINE.match(line)
        inline = _INLINE_LABELLED.match(line)
        if m:
            if pending:
                items.append(_equation(pending, m.group(1), n, section))
                pending = []
            else:
                carry = m.group(1)
        elif inline:  # a display set inline, "$= ...$ (21)", or its continuation ",  $i = 1, 2, 3$  (16)"
            items.append(_equation(pending + [(n, n, inline.group(1).strip())], inline.group(2), n, section))
            pending = []
        elif line.strip():
            pending = []
            h = _HEADING.match(line)
            if h:
                section = h.group(1).strip("* ")
            s = _STATEMENT.match(line)
            if s:
                items.append(_statement(lines, n, s, section))
        n += 1
    return _parts(items, lines)


def _equation(blocks, number: str, last: int, section: str) -> Item:
    latex = " ".join(b[2] for b in blocks)
    return Item("equation", f"({number})", (blocks[0][0], last), latex, section)


def _statement(lines: list[str], n: int, match: re.Match, section: str) -> Item:
    """The statement's line and the paragraph that follows its name (at most 40 lines)."""
    kind, num = match.group(1).capitalize(), match.group(2)
    end, seen_text = n, bool(lines[n - 1][match.end():].strip())
    while end < len(lines) and end - n < 40:
        nxt = lines[end]
        if not nxt.strip():
            if seen_text:
                break
        else:
            seen_text = True
        end += 1
    text = "\n".join(lines[n - 1:end]).strip()
    return Item("statement", f"{kind} {num}", (n, end), text, section)


def _parts(items: list[Item], lines: list[str]) -> list[Item]:
    """Number the parts of a series: a part starts where the equation numbering restarts at (1).

    The new part begins after the previous part's reference list when there is one
    (so its title, abstract and introduction belong to it), else at the restarting display.
    """
    starts, highest = [], 0
    for it in items:
        number = re.match(r"\d+", it.number)
        if it.kind != "equation" or not number:
            continue
        value = int(number.group(0))
        if value == 1 and highest >= 5:
            starts.append(_after_references(lines, starts[-1] if starts else 1, it.lines[0]))
        highest = max(highest, value)
    out = []
    for it in items:
        part = sum(it.lines[0] >= s for s in starts)
        out.append(Item(it.kind, it.label, it.lines, it.latex, it.section, part, it.transcription))
    return out


def _after_references(lines: list[str], lo: int, hi: int) -> int:
    """The first line after the last reference list between lines ``lo`` and ``hi`` (else ``hi``)."""
    refs = [i for i in range(lo, hi) if _REFERENCES.match(lines[i - 1])]
    if not refs:
        return hi
    i = refs[-1] + 1
    while i < hi and (not lines[i - 1].strip() or re.match(r"^\s*(-|\[\d+\]|\d+\.)", lines[i - 1])
                      or lines[i - 1].startswith(" ")):
        i += 1
    return i


# ---------------------------------------------------------------- LaTeX source

_ENV = re.compile(r"\\begin\{(equation|align|gather|multline|eqnarray|flalign)(\*?)\}(.*?)\\end\{\1\2\}", re.DOTALL)
_THM = re.compile(r"\\begin\{(" + "|".join(STATEMENT_KINDS) + r")\}(\[[^\]]*\])?(.*?)\\end\{\1\}",
                  re.DOTALL | re.IGNORECASE)
_SECTION = re.compile(r"\\(?:sub)*section\*?\{([^}]*)\}")
_NONUMBER = re.compile(r"\\(?:nonumber|notag)\b")


def _tex(text: str) -> list[Item]:
    text_nc = re.sub(r"(?<!\\)%.*", lambda m: " " * len(m.group(0)), text)  # comments out, offsets kept

    def line_of(pos: int) -> int:
        return text_nc.count("\n", 0, pos) + 1

    sections = [(m.start(), m.group(1)) for m in _SECTION.finditer(text_nc)]

    def section_at(pos: int) -> str:
        return next((name for start, name in reversed(sections) if start <= pos), "")

    found, counter, counts = [], 0, {}
    for m in _ENV.finditer(text_nc):
        env, star, body = m.group(1), m.group(2), m.group(3)
        rows = [body] if env in ("equation", "multline") else re.split(r"\\\\", body)
        offset = m.start(3)
        for row in rows:
            start, offset = offset, offset + len(row) + 2
            if not row.strip():
                continue
            tag = _TAG.search(row)
            clean = re.sub(r"\\label\{[^}]*\}", "", _NONUMBER.sub("", _TAG.sub("", row))).strip()
            if tag:
                number = tag.group(1).strip()
            elif star or _NONUMBER.search(row):
                continue
            else:
                counter += 1
                number = str(counter)
            first = line_of(start + len(row) - len(row.lstrip()))
            found.append((m.start(), Item("equation", f"({number})", (first, line_of(start + len(row.rstrip()))),
                                          clean.replace("&", "").strip(), section_at(m.start()))))
    for m in _THM.finditer(text_nc):
        kind = m.group(1).capitalize()
        counts[kind] = counts.get(kind, 0) + 1
        found.append((m.start(), Item("statement", f"{kind} {counts[kind]}", (line_of(m.start()), line_of(m.end())),
                                      text[m.start():m.end()], section_at(m.start()))))
    return [it for _, it in sorted(found, key=lambda x: x[0])]


# ---------------------------------------------------------------- transcription

def transcribe(latex: str) -> str | None:
    """A first plain-syntax transcription by SymPy's LaTeX parser, or None where it does not cope."""
    if re.search(r"\\begin|\\left\[|\\quad|\\qquad|\\text|\\mathbf|\\triangle", latex) or latex.count("=") > 1:
        return None
    if re.search(r"\^\s*\{?\s*(?:\\mathsf\s*\{?\s*)?(?:T|\\top)\b", latex):  # a transpose, which the parser reads as a power
        return None
    src = latex.strip().rstrip(".,;")
    try:
        from sympy.parsing.latex import parse_latex
        expr = parse_latex(src)
    except Exception:  # the parser raises its own LaTeXParsingError (and more) on what it cannot read
        return None
    ren = {s: sp.Symbol(alias(s.name)) for s in expr.free_symbols}
    expr = expr.xreplace(ren)
    if isinstance(expr, sp.Eq):
        return f"{_plain(expr.lhs)} = {_plain(expr.rhs)}"
    return _plain(expr) if isinstance(expr, sp.Expr) else None


def _plain(expr) -> str:
    return str(expr).replace("**", "^")


# ---------------------------------------------------------------- entry points

def extract(path: Path, transcriptions: bool = True) -> list[Item]:
    """Every numbered display and stated result of the text at ``path`` (``.tex`` or Markdown).

    With ``transcriptions`` each equation is also tried with SymPy's LaTeX parser (slow: about
    0.05 s an equation).
    """
    text = path.read_text(encoding="utf-8", errors="replace")
    items = _tex(text) if path.suffix == ".tex" else _markdown(text)
    if not transcriptions:
        return items
    return [Item(i.kind, i.label, i.lines, i.latex, i.section, i.part,
                 transcribe(i.latex) if i.kind == "equation" else None) for i in items]


def stubs(items: list[Item], name: str, source: str) -> str:
    """A claims module with one stub claim per item (verdict ``unverifiable`` until its target is written)."""
    out = [f'"""Claim stubs of {source}, written by `eqaudit extract`.',
           "",
           "Each claim's target is a stub: replace `_todo` by a function that derives the statement from",
           "the model (docs/writing-claims.md), and complete `formula` where the transcription is missing.",
           '"""',
           "from eqaudit import Claim, PropertyTarget", "",
           f"SOURCE = {source!r}", f"SEED = {source!r}  # the text `eqaudit coverage` reads (next to this module)", "",
           "",
           "def _todo() -> PropertyTarget:",
           '    return PropertyTarget(missing="the derivation of this claim (not written yet)")',
           "", "", "CLAIMS = ["]
    seen: dict[str, int] = {}
    for it in items:
        key = (f"eq{it.number}" if it.kind == "equation"
               else re.sub(r"[^a-z0-9.]", "", it.label.lower()))
        if it.part:
            key = f"part{it.part + 1}.{key}"
        seen[key] = seen.get(key, 0) + 1
        if seen[key] > 1:
            key += f".{seen[key]}"
        out.append(f"    Claim(id={name + '.' + key!r}, source=SOURCE, label={it.label!r}, section={it.section!r},")
        out.append(f"          seed_lines={it.lines}, latex={_literal(it.latex)},")
        out.append(f"          formula={it.transcription!r}, target=_todo),")
    out.append("]")
    return "\n".join(out) + "\n"


def _literal(text: str) -> str:
    if '"' not in text and "\n" not in text and not text.endswith("\\"):
        return f'r"{text}"'
    return repr(text)


def _print(items: list[Item]) -> None:
    parts = {i.part for i in items}
    for it in items:
        where = f"lines {it.lines[0]}-{it.lines[1]}" if it.lines[0] != it.lines[1] else f"line {it.lines[0]}"
        head = f"{'part ' + str(it.part + 1) + ' ' if len(parts) > 1 else ''}{it.label:<14} {where}"
        print(head + (f"  [{it.section}]" if it.section else ""))
        for row in it.latex.splitlines() or [""]:
            print(f"    printed:     {row}")
        if it.kind == "equation":
            print(f"    transcribed: {it.transcription if it.transcription else '(the LaTeX parser does not cope)'}")
    eqs = sum(i.kind == "equation" for i in items)
    done = sum(i.transcription is not None for i in items)
    print(f"\n{eqs} numbered displays ({done} transcribed by the LaTeX parser), "
          f"{len(items) - eqs} stated results" + (f", in {len(parts)} parts" if len(parts) > 1 else ""))


def _run(args) -> int:
    path = Path(args.paper)
    if not path.is_file():
        print(f"eqaudit: no such file: {args.paper}", file=sys.stderr)
        return 2
    items = extract(path)
    if args.write:
        target = Path(args.write)
        if target.exists() and not args.force:
            print(f"eqaudit: {target} exists; choose another name or pass --force to overwrite", file=sys.stderr)
            return 2
        name = re.sub(r"\W", "_", target.stem)
        target.write_text(stubs(items, name, path.name))
        print(f"wrote {len(items)} claim stubs to {target}; next: eqaudit audit {target}")
        return 0
    _print(items)
    return 0


def add_parser(sub) -> None:
    p = sub.add_parser("extract", help="list a paper's numbered displays and stated results (Markdown or .tex)")
    p.add_argument("paper", help="the paper's text: Markdown with LaTeX (.txt, .md) or LaTeX source (.tex)")
    p.add_argument("--write", metavar="MODULE.py", help="write one claim stub per item into a new claims module")
    p.add_argument("--force", action="store_true", help="overwrite MODULE.py")
    p.set_defaults(func=_run)
