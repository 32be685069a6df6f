"""Claims of Part II (Tsai, Huang, Zhu, "... II: Singular Value Decomposition"), seed 001, in paper order."""
from . import section2, theorems

CLAIMS = section2.CLAIMS + theorems.CLAIMS
