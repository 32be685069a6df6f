"""``eqaudit new NAME``: a runnable, commented claims module and a test that pins its verdicts.

The module audits the law of cosines twice, once as printed in any textbook and once with a
planted sign typo, against a triangle drawn at random exact rational points; the test pins
both verdicts.  ``eqaudit audit NAME.py`` runs it at once; the guide
(``docs/writing-claims.md``) explains every line.
"""
from __future__ import annotations

import re
import sys
from pathlib import Path

MODULE = '''"""Claims of {name}: replace this docstring with the paper's citation (authors, title, year).

Run the audit:       eqaudit audit {name}.py
Run one claim:       eqaudit audit {name}.py --only {name}.cosines
Pin the verdicts:    python -m pytest test_{name}.py
The guide:           docs/writing-claims.md in the eqaudit repository.
"""
import random

import sympy as sp

from eqaudit import Claim, Scene, Target, rational, symbols

# 1. The symbols the paper prints, with LaTeX-like names.  In a formula you type them plainly:
#    a_1 -> a1, a'_1 -> a1' (or a1p), \\theta -> theta.
a, b, c, theta, t = symbols(r"a b c \\theta t")

# 2. The model, from first principles: a triangle with the vertex C at the origin, the vertex B
#    at distance a on the x axis and the vertex A at distance b, at the angle theta from CB.
#    The angle enters as theta = 2 atan(t) with t rational, so cos and sin stay rational.
A = sp.Matrix([b * sp.cos(theta), b * sp.sin(theta)])
B = sp.Matrix([a, 0])
SIDE_C = sp.sqrt((A - B).dot(A - B))


def _draw(rng: random.Random) -> dict:
    """One admissible point as exact rationals: positive sides, 0 < theta < pi (t > 0)."""
    return {{a: rational(rng, 0.5, 3), b: rational(rng, 0.5, 3), t: rational(rng, 0.1, 3)}}


# 3. The scene: every parameter maps to itself; every other symbol a claim may use is the
#    model's expression in the parameters.  The hypotheses are what every drawn point satisfies.
SCENE = Scene("{name}.triangle", (a, b, t),
              {{a: a, b: b, t: t, theta: 2 * sp.atan(t), c: SIDE_C.subs(theta, 2 * sp.atan(t))}},
              _draw, hypotheses=("a > 0", "b > 0", "0 < theta < pi"))


# 4. The derivation: what the model says about c^2, computed by SymPy (not typed from the paper).
def _cosines() -> Target:
    derived = sp.expand(SIDE_C**2)  # |A - B|^2, expanded: the symbolic step reduces cos^2 + sin^2 itself
    return Target(derived=sp.Eq(c**2, derived), scene=SCENE)


# 5. The claims: the printed LaTeX verbatim, its transcription in the plain syntax, and the
#    function that builds the target (a function, so that loading the module stays fast).
CLAIMS = [
    Claim(id="{name}.cosines", source="any textbook", label="(1)", section="Triangles",
          latex=r"c^2 = a^2 + b^2 - 2ab\\cos\\theta", formula="c^2 = a^2 + b^2 - 2*a*b*cos(theta)",
          target=_cosines, hypotheses=("a, b > 0", "0 < \\\\theta < \\\\pi")),
    Claim(id="{name}.typo", source="a careless copy", label="(2)", section="Triangles",
          latex=r"c^2 = a^2 + b^2 + 2ab\\cos\\theta", formula="c^2 = a^2 + b^2 + 2*a*b*cos(theta)",
          target=_cosines, notes="A planted sign typo: the audit finds it and proposes the one-edit repair."),
]
'''

TEST = '''"""Pins the verdicts of {name}.py: a change of model, transcription or engine shows here."""
from pathlib import Path

from eqaudit.registry import load_module
from eqaudit.verdict import judge

PINNED = {{
    "{name}.cosines": "confirmed",
    "{name}.typo": "discrepancy",
}}


def test_verdicts_are_pinned():
    claims = load_module(str(Path(__file__).with_name("{name}.py")))
    assert {{c.id: judge(c).verdict for c in claims}} == PINNED
'''

NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


class ScaffoldError(ValueError):
    """A name that is not a module name, or a file that would be overwritten."""


def write(name: str, folder: Path, force: bool = False) -> list[Path]:
    """Write ``NAME.py`` and ``test_NAME.py`` into ``folder``; return their paths."""
    if not NAME.fullmatch(name):
        raise ScaffoldError(f"'{name}' is not a module name: use letters, digits and _ (e.g. smith2024)")
    files = {folder / f"{name}.py": MODULE.format(name=name), folder / f"test_{name}.py": TEST.format(name=name)}
    clash = [str(p) for p in files if p.exists()]
    if clash and not force:
        raise ScaffoldError(f"{', '.join(clash)} exists; choose another name or pass --force to overwrite")
    folder.mkdir(parents=True, exist_ok=True)
    for p, text in files.items():
        p.write_text(text)
    return list(files)


def _run(args) -> int:
    try:
        paths = write(args.name, Path(args.dir), args.force)
    except ScaffoldError as exc:
        print(f"eqaudit: {exc}", file=sys.stderr)
        return 2
    print("wrote " + "  ".join(map(str, paths)))
    print(f"next: eqaudit audit {paths[0]}   (then edit it: docs/writing-claims.md explains every step)")
    return 0


def add_parser(sub) -> None:
    p = sub.add_parser("new", help="write a runnable claims module NAME.py and test_NAME.py pinning its verdicts")
    p.add_argument("name", help="module name, also the claim id prefix (e.g. smith2024)")
    p.add_argument("--dir", default=".", help="folder to write into (default: the current folder)")
    p.add_argument("--force", action="store_true", help="overwrite existing files")
    p.set_defaults(func=_run)
