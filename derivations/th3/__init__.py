"""Tsai & Huang, Part III (seed 001): four-point pure parameters, the camera rotation R0, three views.

Derived from :mod:`eqaudit.derivations.th2` (the Part II model); claims in ``claims/th3``.
"""
