"""set_point.set_point_velocity against a closed form: flow cases made from an exact Forchheimer
law g(U) = a U + b U^2 (Ergun's at a 6 mm bead bed's porosity), at three velocities and bed
heights, give back the root of a U + b U^2 = set point / 0.535 m; with the law's curvature off
(cases from a steeper law at one velocity) the answer moves, so the check can fail. set_point_flow
turns that velocity into the pot's flow and JPU by the unit's definition, (F/A)(h/dP)^0.6 with F in
m3/min, A in m2, h in mm and dP in mm H2O, for a bed with its other reading and one without."""
import math

import pytest

from validation.bead_runs import set_point_flow
from validation.correlations import air, ergun
from validation.published import SET_POINT
from validation.set_point import set_point_velocity

mu, rho = air()
d, eps, H = 0.00594, 0.38, 0.535
a = ergun(1.0, eps, d, mu, 0.0)            # viscous coefficient: Ergun with no inertia, at 1 m/s
b = ergun(1.0, eps, d, mu, rho) - a        # inertial one


def law(u):
    return a * u + b * u * u


CASES = [dict(superficial_velocity_m_per_s=u, bed_height_m=h, dp_bed_Pa=law(u) * h)
         for u, h in ((1.41, 0.541), (2.01, 0.541), (2.08, 0.543))]
g = SET_POINT / H
EXACT = (-a + math.sqrt(a * a + 4 * b * g)) / (2 * b)
D = 0.140
AREA = math.pi * D * D / 4
FLOW_EXACT = 60 * EXACT * AREA
JPU_EXACT = FLOW_EXACT / AREA * (535.0 / 1000.0) ** 0.6


def test_exact_law_gives_the_closed_form_root():
    got = set_point_velocity(CASES, H)
    assert abs(got / EXACT - 1) < 1e-9, f"U = {got:.6f} m/s, closed form {EXACT:.6f} m/s"


def test_a_case_off_the_law_moves_the_answer():
    skew = [dict(c) for c in CASES]
    skew[2]["dp_bed_Pa"] *= 1.05
    got = set_point_velocity(skew, H)
    assert abs(got / EXACT - 1) > 1e-3, f"U = {got:.6f} m/s with a case 5 % off, closed form {EXACT:.6f} m/s"


@pytest.mark.parametrize("run", [dict(pub=CASES[0], alt=CASES[1], set=CASES[2]),
                                 dict(pub=CASES[0], alt=CASES[0], set=CASES[2])],
                         ids=["three-cases", "no-other-reading"])
def test_set_point_flow_gives_the_pots_flow_and_jpu(run):
    u, flow, jpu = set_point_flow(run, D)
    assert abs(u / EXACT - 1) < 1e-9 and abs(flow / FLOW_EXACT - 1) < 1e-9 and abs(jpu / JPU_EXACT - 1) < 1e-9, \
        f"U {u:.6f} m/s (expected {EXACT:.6f}), {flow:.4f} m3/min (expected {FLOW_EXACT:.4f}), " \
        f"JPU {jpu:.2f} (expected {JPU_EXACT:.2f})"
