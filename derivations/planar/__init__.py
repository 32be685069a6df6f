"""Tsai, Huang (and Zhu), "Estimating Three-Dimensional Motion Parameters of a Rigid
Planar Patch", Parts I-III (seed 001).  :mod:`.model` is the shared first-principles
model; one module per part derives that part's formulas from it.
"""
