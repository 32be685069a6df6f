"""Tsai, Huang & Zhu, Part II (seed 001): motion from the SVD of A, Theorems I-III.

Derived from :mod:`eqaudit.models.planar`; claims in ``claims/th2``.
"""
