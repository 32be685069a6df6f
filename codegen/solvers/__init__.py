"""The solvers, in generation order: one module per solver, each exposing ``SOLVER``."""
from . import lzk_angle

SOLVERS = [lzk_angle.SOLVER]
