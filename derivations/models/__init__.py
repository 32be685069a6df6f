"""Models shared by the papers: rotations and rigid motion, the camera."""
