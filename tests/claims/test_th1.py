"""Tsai & Huang Part I: every th1 verdict pinned, and the key findings asserted."""
from __future__ import annotations

import pytest
import sympy as sp

from eqaudit.derivations.planar import part1 as p

VERDICTS = {
    "th1.eq9": "confirmed",
    "th1.eq10": "confirmed",
    "th1.eq11": "confirmed",
    "th1.eq12.a1": "confirmed",
    "th1.eq12.a2": "confirmed",
    "th1.eq12.a3": "confirmed",
    "th1.eq12.a6": "confirmed",
    "th1.eq12.a7": "confirmed",
    "th1.eq12.a8": "discrepancy",
    "th1.eq12.lost": "unverifiable",
    "th1.eq12.first_order": "confirmed",
    "th1.eq13": "confirmed",
    "th1.eq16": "confirmed",
    "th1.eq14": "discrepancy",
    "th1.eq15.d6": "confirmed",
    "th1.eq15.d5": "confirmed",
    "th1.eq15.d4": "discrepancy",
    "th1.eq15.d3": "confirmed",
    "th1.eq15.d2": "confirmed",
    "th1.eq15.d1": "confirmed",
    "th1.eq15.d0": "confirmed",
    "th1.eq17.dy": "confirmed",
    "th1.eq17.cbar.1": "confirmed",
    "th1.eq17.cbar.2": "confirmed",
    "th1.eq17.b": "confirmed",
    "th1.eq17.a": "confirmed",
    "th1.eq17.phi1.1": "confirmed_up_to",
    "th1.eq17.phi1.2": "confirmed_up_to",
    "th1.eq17.phi2.1": "confirmed_up_to",
    "th1.eq17.phi2.2": "confirmed_up_to",
    "th1.eq17.phi3.1": "confirmed_up_to",
    "th1.eq17.phi3.2": "confirmed_up_to",
    "th1.eq18.dx": "discrepancy",
    "th1.eq18.dy": "discrepancy",
    "th1.eq18.a.1": "discrepancy",
    "th1.eq18.a.2": "discrepancy",
    "th1.eq18.b.1": "discrepancy",
    "th1.eq18.b.2": "discrepancy",
    "th1.eq18.c.1": "discrepancy",
    "th1.eq18.c.2": "discrepancy",
}


def test_every_th1_claim_is_pinned(claims):
    assert sorted(c for c in claims if c.startswith("th1.")) == sorted(VERDICTS)


@pytest.mark.parametrize("claim_id", list(VERDICTS))
def test_verdict(results, claim_id):
    assert results[claim_id].verdict == VERDICTS[claim_id], results[claim_id].summary


def test_a8_repair_restores_the_missing_1_over_F(results):
    r = results["th1.eq12.a8"]
    assert any("by $F$" in e for e in r.repairs)
    assert r.counterexample and r.counterexample["model"] != r.counterexample["published"]


def test_d4_needs_a10_squared(results):
    assert results["th1.eq15.d4"].repairs == ["multiply $4 a_{10} a_{50}$ by $a_{10}$"]
    assert results["th1.eq14"].repairs == ["coefficient of $\\Delta{x}''^{4}$: multiply $4 a_{10} a_{50}$ by $a_{10}$"]


def test_sextic_is_irreducible_degree_six_in_the_h_combinations():
    var, coeffs = p.sextic_h()
    assert len(coeffs) == 7 and coeffs[6] != 0
    assert len(p.eliminant_factors()) == 1 and sp.degree(p.eliminant_factors()[0][0], var) == 6
    assert {s.name for c in coeffs for s in c.free_symbols} <= {"h_2", "h_3", "h_6", "a_{10}", "a_{50}"}
    h2, h3, h6, a10, a50 = p.h2, p.h3, p.h6, p.a10, p.a50
    assert sp.expand(coeffs[4] - (-h3**2 * (a50 + 5 * a10) + a10 * (2 * h6**2 - h2**2) - 3 * h2 * h3 * h6
                                  + 4 * a10**2 * a50)) == 0


def test_phi_in_17_has_the_opposite_sign(results):
    for k in ("phi1.1", "phi1.2", "phi2.1", "phi2.2", "phi3.1", "phi3.2"):
        assert results[f"th1.eq17.{k}"].up_to == "sign"


def test_pure_translation_closed_form():
    pt = p.pure_translation()
    assert sp.cancel(pt[p.dxpp] - p.a2 / (p.F * p.a8)) == 0
    assert sp.cancel(pt[p.dypp] - p.a4 / (p.F * p.a7)) == 0


def test_eq18_printed_forms_fail_without_single_edit_repair(results):
    for k in ("dx", "dy", "a.1", "a.2", "b.1", "b.2", "c.1", "c.2"):
        r = results[f"th1.eq18.{k}"]
        assert r.counterexample is not None and not r.repairs
