"""Claims of Part III (Tsai, Huang, "... III: Finite Point Correspondences and the Three-View Problem"), seed 001."""
from . import section3, section4

CLAIMS = section3.CLAIMS + section4.CLAIMS

DEFINITIONS = {
    "(1)": "the rigid motion x' = R x + Δ (Part II (1)): the model every scene draws",
    "(4)": "defines A and k from R, Δ and the plane (Part II (9), checked as th2.eq9); its layout is garbled in the seed",
    "(7)": "defines the reference pure parameters a_i^(0) by the map (3) (checked as th3.eq3)",
    "(8)": "defines A_0 from the a_i^(0)",
    "(10)": "defines G = A H, whose entries e_i, f_i, d_i Lemma I uses",
    "(17)": "the SVD of A_0 (a definition; its consequence (18) is th3.eq18)",
    "(42)": "the SVD of A_ij (a definition)",
    "(43)": "defines Λ_ij, the diagonal of (42)",
}
