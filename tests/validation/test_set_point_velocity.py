#!/usr/bin/python3
"""set_point.set_point_velocity against a closed form: flow cases made from an exact Forchheimer
law g(U) = a U + b U^2 (Ergun's at a 6 mm bead bed's porosity), at three velocities and bed
heights, give back the root of a U + b U^2 = set point / 0.535 m; with the law's curvature off
(cases from a steeper law at one velocity) the answer moves, so the check can fail. set_point_flow
turns that velocity into the pot's flow and JPU by the unit's definition, (F/A)(h/dP)^0.6 with F in
m3/min, A in m2, h in mm and dP in mm H2O, for a bed with its other reading and one without."""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", ".."))
from validation.correlations import air, ergun  # noqa: E402
from validation.bead_runs import set_point_flow  # noqa: E402
from validation.set_point import set_point_velocity  # noqa: E402
from validation.published import SET_POINT  # noqa: E402

mu, rho = air()
d, eps, H = 0.00594, 0.38, 0.535
a = ergun(1.0, eps, d, mu, 0.0)            # viscous coefficient: Ergun with no inertia, at 1 m/s
b = ergun(1.0, eps, d, mu, rho) - a        # inertial one
law = lambda u: a * u + b * u * u  # noqa: E731
cases = [dict(superficial_velocity_m_per_s=u, bed_height_m=h, dp_bed_Pa=law(u) * h)
         for u, h in ((1.41, 0.541), (2.01, 0.541), (2.08, 0.543))]
g = SET_POINT / H
exact = (-a + math.sqrt(a * a + 4 * b * g)) / (2 * b)
got = set_point_velocity(cases, H)
failures = []
ok = abs(got / exact - 1) < 1e-9
print(("ok   " if ok else "FAIL ") + f"exact law: U = {got:.6f} m/s, closed form {exact:.6f} m/s")
failures += [] if ok else ["exact"]
skew = [dict(c) for c in cases]
skew[2]["dp_bed_Pa"] *= 1.05
moved = abs(set_point_velocity(skew, H) / exact - 1) > 1e-3
print(("ok   " if moved else "FAIL ") + "a case off the law moves the answer")
failures += [] if moved else ["skew"]
D = 0.140
area = math.pi * D * D / 4
flow_exact = 60 * exact * area
jpu_exact = flow_exact / area * (535.0 / 1000.0) ** 0.6
for label, run in (("three cases", dict(pub=cases[0], alt=cases[1], set=cases[2])),
                   ("no other reading", dict(pub=cases[0], alt=cases[0], set=cases[2]))):
    u, flow, jpu = set_point_flow(run, D)
    ok = abs(u / exact - 1) < 1e-9 and abs(flow / flow_exact - 1) < 1e-9 and abs(jpu / jpu_exact - 1) < 1e-9
    print(("ok   " if ok else "FAIL ") + f"set_point_flow, {label}: {flow:.4f} m3/min (expected {flow_exact:.4f}), "
          f"JPU {jpu:.2f} (expected {jpu_exact:.2f})")
    failures += [] if ok else [label]
sys.exit(1 if failures else 0)
