"""First-principles derivations: shared models (:mod:`.models`) and one package per paper.

A derivation builds each quantity from the model (camera, rigid motion, plane); it
never starts from the formula it audits.
"""
