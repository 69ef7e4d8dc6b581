"""Checks of the paper's numbers against each other: rows it contradicts.

A reported number that cannot hold together with the paper's other numbers
for the same run is reported by the scorecard, not scored
(``data-reference/paper_numbers.csv``, column ``role``: ``contradicted``, with
the computation in ``role_reason``). The computations are here so that a test
can redo them from the CSV's own values (tests/python/test_data_reference.py).

Stress–dilatancy. In triaxial compression the peak stress ratio and the
dilatancy at the peak are tied to each other by the grains' friction:

* Rowe (1962): R = σ1/σ3 = K·(1 + tan ψ), K = tan²(45° + φf/2), with the
  friction angle φf between the interparticle friction φμ and φcv.
* Taylor's energy correction in triaxial variables (as in Cam clay):
  η = q/p = M_cv + dεv/dεq, with M = 6 sin φ/(3 − sin φ), dεq = dε1 − dεv/3
  (dilation positive, so dεv/dεq = tan ψ/(1 + tan ψ/3)).
"""

from __future__ import annotations

import math


def stress_ratio(phi_deg: float) -> float:
    """σ1/σ3 of a mobilised friction angle φ (Mohr–Coulomb)."""
    s = math.sin(math.radians(phi_deg))
    return (1.0 + s) / (1.0 - s)


def friction_angle_of_ratio(ratio: float) -> float:
    """φ (deg) whose σ1/σ3 is `ratio`."""
    return math.degrees(math.asin((ratio - 1.0) / (ratio + 1.0)))


def rowe_k(phi_max_deg: float, psi_deg: float) -> float:
    """Rowe's K = R_max/(1 + tan ψ) of a peak φmax reached while dilating at ψ."""
    return stress_ratio(phi_max_deg) / (1.0 + math.tan(math.radians(psi_deg)))


def rowe_phi_max(k: float, psi_deg: float) -> float:
    """φmax (deg) that Rowe's relation gives for a K and a dilatancy ψ."""
    return friction_angle_of_ratio(k * (1.0 + math.tan(math.radians(psi_deg))))


def _m_of_phi(phi_deg: float) -> float:
    s = math.sin(math.radians(phi_deg))
    return 6.0 * s / (3.0 - s)


def taylor_phi_max(phi_cr_deg: float, psi_deg: float) -> float:
    """φmax (deg) of Taylor's energy correction η = M_cv + dεv/dεq."""
    t = math.tan(math.radians(psi_deg))
    eta = _m_of_phi(phi_cr_deg) + t / (1.0 + t / 3.0)
    return math.degrees(math.asin(3.0 * eta / (6.0 + eta)))
