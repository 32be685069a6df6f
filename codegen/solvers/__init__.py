"""The solvers, in generation order (one module per solver or per pair sharing a derivation)."""
from . import lzk_angle, lzk_depth, planar_motion, planar_pure, planar_small_motion, planar_three_views, planar_translation

SOLVERS = [lzk_depth.SOLVER, lzk_angle.SOLVER, planar_pure.FOUR, planar_pure.LSQ, planar_motion.SOLVER, planar_three_views.SOLVER, planar_small_motion.SOLVER, planar_translation.SOLVER]
