"""First-principles models for claims modules (public API).

* :mod:`eqaudit.models.rigid` -- rotations (quaternion, Cayley, Rodrigues / axis-angle) as exact rational draws;
* :mod:`eqaudit.models.camera` -- Tsai's camera: pixel mapping, radial distortion, central projection;
* :mod:`eqaudit.models.planar` -- a plane moved rigidly and seen by a central projection (the homography).

Each module's docstring states its conventions (active rotations acting on column vectors, the
direction of motion).  The seeds' derivations are built on these modules.
"""
