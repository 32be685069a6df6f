"""The solvers, in generation order: one module per solver, each exposing ``SOLVER``."""
from . import lzk_angle, lzk_depth, planar_motion

SOLVERS = [lzk_depth.SOLVER, lzk_angle.SOLVER, planar_motion.SOLVER]
