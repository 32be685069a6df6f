"""Claims of Tsai & Huang, Part I (seed ``001_0e42c9827a20e409.txt``), in the paper's order."""
from . import example, section2, section3, section4, section5

CLAIMS = section2.CLAIMS + section3.CLAIMS + example.CLAIMS + section4.CLAIMS + section5.CLAIMS

DEFINITIONS = {
    "(8)": "the plane of the patch at t1 (a definition; every scene draws a plane not through the camera)",
    "(19)": "defines the operators X_j of the Lie algebra (checked through (20), th1.eq20)",
}
