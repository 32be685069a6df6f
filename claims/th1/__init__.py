"""Claims of Tsai & Huang, Part I (seed ``001_0e42c9827a20e409.txt``), in the paper's order."""
from . import example, section3

CLAIMS = section3.CLAIMS + example.CLAIMS
