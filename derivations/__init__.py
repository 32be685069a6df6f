"""First-principles derivations: one package per paper, built on the public models of :mod:`eqaudit.models`.

A derivation builds each quantity from the model (camera, rigid motion, plane); it
never starts from the formula it audits.
"""
