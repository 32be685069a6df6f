"""Tsai & Huang, "Estimating Three-Dimensional Motion Parameters of a Rigid Planar Patch" (Part I, seed 001):
the pure parameters, the sextic in Δx'', back-substitution, pure translation, the Lie-group view.

Derived from :mod:`eqaudit.models.planar`; claims in ``claims/th1``.
"""
