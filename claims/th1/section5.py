"""Part I, Section V "Discussions": the three results it lists (and the abstract's root count).

Derivations: :mod:`eqaudit.derivations.th1.summary`, :mod:`eqaudit.derivations.th1.roots`.
"""
from __future__ import annotations

from eqaudit import Claim, PropertyTarget
from eqaudit.derivations.th1 import roots as rt, summary as sm

SOURCE = "001_0e42c9827a20e409.txt"
SECTION = "V. Discussions"


def _claim(key, label, latex, check, **kw):
    return Claim(id=f"th1.{key}", source=SOURCE, label=label, section=SECTION, latex=latex, formula=None,
                 target=lambda: PropertyTarget(check=check), try_latex_parser=False, **kw)


CLAIMS = [
    _claim("sec5.result1", "V, 1)", r"The fact that we can define 8 pure parameters  $a_1, a_2, \ldots, a_8$  which are "
                                    "unique for any given mapping from the 2-space (X,Y) … onto the 2-space (X',Y')",
           sm.uniqueness_check, seed_lines=(378, 378)),
    _claim("sec5.result2", "V, 2) and abstract",
           "A method of determining the actual motion parameters … which requires the solution of a 6th-order "
           "polynomial of one variable only. Aside from a scaling factor in the translation parameters, the number of "
           "real solutions never exceeds two.", rt.at_most_two_check, seed_lines=(379, 379),
           notes="The abstract states the same: 'Aside from a scaling factor for the translation parameters the number "
                 "of real solutions never exceeds two.' The sextic's degree 6 is derived in th1.eq14.",
           hypotheses=("first-order rigid model (12)",)),
    _claim("sec5.result3", "V, 3)", "A method of determining the 8 pure parameters  $a_1$ ,  $a_2$ , …,  $a_8$  from the "
                                    "two given image frames. This requires the solution of a set of linear equations "
                                    "only. … if one can identify 8 or more corresponding point pairs in the two image "
                                    "frames [2], then the a<sub>i</sub>'s can be determined from Eqs. (10) by solving a "
                                    "set of linear equations.",
           sm.linear_check, seed_lines=(380, 382), composed="result 3) with the remark after the list"),
]
