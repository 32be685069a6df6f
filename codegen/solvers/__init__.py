"""The solvers, in generation order: one module per solver, each exposing ``SOLVER``."""
from . import lzk_angle, lzk_depth, planar_motion, planar_small_motion, planar_translation

SOLVERS = [lzk_depth.SOLVER, lzk_angle.SOLVER, planar_motion.SOLVER, planar_small_motion.SOLVER, planar_translation.SOLVER]
