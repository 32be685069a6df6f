"""Claims of Li, Zang, Klette (seed ``000_12f33fbe4c2ed754.txt``), in the paper's order."""
from . import section2, appendix_a, section3

CLAIMS = section2.CLAIMS + appendix_a.CLAIMS + section3.CLAIMS
