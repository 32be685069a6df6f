"""Li, Zang, Klette, "Reconstruction Formulas for Rotational Dynamic Stereo" (seed 000).

:mod:`.section2` -- the camera, world -> camera, the turntable, and the depth of
Theorem 2.1 (Appendix A); :mod:`.section3` -- the rotation angle from one
correspondence in the model of [5].
"""
