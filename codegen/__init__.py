"""Code generation: verified C99 and NumPy solvers from the audited derivations.

:mod:`.printing` (SymPy -> C99 / NumPy with CSE), :mod:`.spec` (what a solver is),
:mod:`.solvers` (one module per solver), :mod:`.generate` (render / write / check
``generated/``), :mod:`.bindings` (ctypes access to the compiled library), :mod:`.cli`.
"""
