"""One judge per target kind, side by side: :mod:`.equation` (a derived equation or quantity),
:mod:`.polynomial` (a polynomial from elimination), :mod:`.property` (a statement that is not an
equation), :mod:`.root_formula` (a closed-form root checked against its polynomial).  Each turns a
claim and its target into a :class:`~eqaudit.result.Result`; :mod:`eqaudit.verdict` picks the judge.
"""
