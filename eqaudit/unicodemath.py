"""SymPy-style LaTeX as plain Unicode for the terminal: ``r_{8}`` -> r₈, ``\\frac{a}{b}`` -> a/b."""
from __future__ import annotations

import re

_SUB = dict(zip("0123456789+-=()aehijklmnoprstuvx", "₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓ"))
_SUP = dict(zip("0123456789+-=()in", "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾ⁱⁿ"))
_SYMBOLS = {
    "alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "epsilon": "ε", "varepsilon": "ε", "zeta": "ζ",
    "eta": "η", "theta": "θ", "vartheta": "ϑ", "iota": "ι", "kappa": "κ", "lambda": "λ", "mu": "μ", "nu": "ν",
    "xi": "ξ", "pi": "π", "rho": "ρ", "sigma": "σ", "tau": "τ", "phi": "φ", "varphi": "φ", "chi": "χ",
    "psi": "ψ", "omega": "ω", "Gamma": "Γ", "Delta": "Δ", "Theta": "Θ", "Lambda": "Λ", "Xi": "Ξ", "Pi": "Π",
    "Sigma": "Σ", "Phi": "Φ", "Psi": "Ψ", "Omega": "Ω", "cdot": "·", "times": "×", "neq": "≠", "ne": "≠",
    "leq": "≤", "le": "≤", "geq": "≥", "ge": "≥", "pm": "±", "mp": "∓", "infty": "∞", "ldots": "…",
    "dots": "…", "cdots": "⋯", "in": "∈", "to": "→", "Rightarrow": "⇒", "Leftrightarrow": "⇔", "approx": "≈",
    "equiv": "≡", "partial": "∂", "prime": "′", "quad": " ", "qquad": "  ", ",": " ", ";": " ", "!": "",
    " ": " ", "{": "{", "}": "}", "%": "%", "_": "_", "$": "$",
}
_TOKEN = re.compile(r"\\[A-Za-z]+|\\.|[{}^_&]|\s+|[^\\{}^_&\s]")


def _script(text: str, table: dict[str, str], mark: str) -> str:
    if text and all(ch in table for ch in text):
        return "".join(table[ch] for ch in text)
    return f"{mark}{text}" if len(text) == 1 else f"{mark}({text})"


class _Reader:
    def __init__(self, latex: str):
        self.toks = [t for t in _TOKEN.findall(latex)]
        self.i = 0

    def peek(self):
        return self.toks[self.i] if self.i < len(self.toks) else None

    def take(self):
        t = self.peek()
        self.i += 1
        return t

    def group(self) -> str:
        """One argument: a braced group or a single token."""
        while self.peek() is not None and self.peek().isspace():
            self.take()
        if self.peek() == "{":
            self.take()
            return self.until("}")
        return self.atom()

    def until(self, stop: str | None) -> str:
        out = []
        while self.peek() is not None and self.peek() != stop:
            out.append(self.atom())
        self.take()
        return "".join(out)

    def atom(self) -> str:
        t = self.take()
        if t is None:
            return ""
        if t == "{":
            return self.until("}")
        if t.isspace():
            return " "
        if t == "_":
            return _script(self.group().strip(), _SUB, "_")
        if t == "^":
            return _script(self.group().strip(), _SUP, "^")
        if t == "&":
            return ", "
        if not t.startswith("\\"):
            return t
        name = t[1:]
        if name == "frac":
            num, den = self.group(), self.group()
            return f"{_paren(num)}/{_paren(den)}"
        if name == "sqrt":
            return "√" + _paren(self.group(), always=True)
        if name in ("left", "right", "big", "Big", "bigl", "bigr"):
            d = self.take() or ""
            return {"\\{": "{", "\\}": "}", ".": ""}.get(d, d)
        if name in ("operatorname", "text", "mathrm", "mathit", "mathbf", "mathbb", "mathcal", "bar", "hat", "tilde"):
            inner = self.group()
            return inner + {"bar": "\u0304", "hat": "\u0302", "tilde": "\u0303"}.get(name, "")
        if name == "begin":
            env = self.group()
            if env == "array":
                self.group()
            body = []
            while self.peek() is not None and self.peek() != "\\end":
                body.append(self.atom())
            self.take()
            self.group()
            rows = "".join(body).split("\\\\")
            return "; ".join(r.strip() for r in rows if r.strip())
        if name == "\\":
            return "\\\\"
        return _SYMBOLS.get(name, name)


def _paren(text: str, always: bool = False) -> str:
    text = text.strip()
    simple = re.fullmatch(r"[\w′'₀-₉ₐ-ₜ⁰-⁹α-ωΑ-Ω.]+", text)
    return text if (simple and not always) else f"({text})"


def latex_to_unicode(latex: str) -> str:
    """One formula in SymPy's LaTeX as a line of Unicode (subscripts, Greek, a/b, √(x))."""
    text = re.sub(r" {2,}", " ", _Reader(latex).until(None))
    return re.sub(r"([(\[]) | ([)\]])", r"\1\2", text).strip()


def text_to_unicode(text: str) -> str:
    """Prose with inline ``$…$`` math: each math part as Unicode, the prose unchanged."""
    return re.sub(r"\$([^$]+)\$", lambda m: latex_to_unicode(m.group(1)), text)
