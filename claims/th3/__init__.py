"""Claims of Part III (Tsai, Huang, "... III: Finite Point Correspondences and the Three-View Problem"), seed 001."""
from . import section3, section4

CLAIMS = section3.CLAIMS + section4.CLAIMS
