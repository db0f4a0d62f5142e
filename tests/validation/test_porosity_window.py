#!/usr/bin/python3
"""bead_porosity.needed_porosity, flask_porosity_in_pot and common_shift_window against independent
expectations: Ergun evaluated forward at the porosity found gives back the pressure drop asked for; a
pressure drop outside Ergun's range is refused by name; the flask porosity carried to its own flask is
unchanged and carried to the 140 mm pot matches Zou & Yu's wall term worked by hand; and a porosity
change inside the common window puts every bed's forward Ergun within 10 % of its measured value,
while one just outside it leaves some bed out (so the window is neither too wide nor too narrow); the
report's sentence names the band, or the beds that leave none; and the sentence on the 3 mm / 6 mm gap
says the beds fill the beads as the flasks do only when their porosity difference is the flasks' within
half the rows' gap."""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", ".."))
from validation.correlations import air, ergun  # noqa: E402
from validation.bead_porosity import (common_shift_window, flask_gap_sentence, flask_porosity_in_pot, needed_porosity,  # noqa: E402
                           window_sentence)
from validation.published import FLASK_D  # noqa: E402

mu, rho = air(p=101325.0 - 9806.65 / 2)
H = 0.535
failures = []


def report(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


for v, d, dp in ((1.41, 0.003, 9806.65), (2.01, 0.00594, 9806.65), (0.5, 0.004, 500.0)):
    eps = needed_porosity(v, d, mu, rho, dp, H)
    back = ergun(v, eps, d, mu, rho) * H
    report(abs(back / dp - 1) < 1e-9, f"needed_porosity round trip: {v} m/s, d {d * 1e3:g} mm: eps {eps:.5f}, "
           f"Ergun back {back:.3f} Pa for {dp} Pa")

try:
    needed_porosity(1.41, 0.003, mu, rho, 1e12, H)
    report(False, "a pressure drop beyond Ergun's range is refused")
except ValueError as e:
    report("needed_porosity" in str(e) and "1e+12" in str(e), f"a pressure drop beyond Ergun's range is refused: {e}")

report(abs(flask_porosity_in_pot("3mm", FLASK_D) - (1 - 1540 / 2500)) < 1e-12,
       "the flask porosity carried to the flask itself is the measured one (1 - 1540/2500)")
# Zou & Yu loose: 0.400 + 0.010 (exp(10.686 d/D) - 1); from d/D = 3/60 to 3/140, by hand
by_hand = (1 - 1540 / 2500) - 0.010 * (math.exp(10.686 * 0.003 / 0.060) - math.exp(10.686 * 0.003 / 0.140))
got = flask_porosity_in_pot("3mm", 0.140)
report(abs(got - by_hand) < 5e-4 and got < 1 - 1540 / 2500,
       f"3 mm flask porosity carried to the 140 mm pot: {got:.5f} (Zou & Yu by hand {by_hand:.5f}), less wall, denser")

# Three beds whose Ergun at their own porosity misses the measured 9806 Pa by different amounts.
rows = []
for bed, v, d, eps in (("a", 1.41, 0.003, 0.366), ("b", 2.01, 0.00594, 0.369), ("c", 1.44, 0.00477, 0.337)):
    rows.append(dict(bed=bed, velocity=v, d32=d, eps=eps, measured=9806.0))
low, high, windows = common_shift_window(rows, mu, rho, H)


def all_within(change):
    return all(abs(ergun(r["velocity"], r["eps"] + change, r["d32"], mu, rho) * H / r["measured"] - 1) <= 0.10 + 1e-9
               for r in rows)


report(low <= high, f"a common window exists for these beds: {low:+.5f} to {high:+.5f}")
report(all(all_within(c) for c in (low, 0.5 * (low + high), high)),
       "inside the window every bed's forward Ergun is within 10 % of measured")
report(not all_within(low - 2e-4) and not all_within(high + 2e-4),
       "just outside the window some bed's forward Ergun is more than 10 % off")
# a bed far looser than the others leaves no common change
rows.append(dict(bed="d", velocity=1.41, d32=0.003, eps=0.40, measured=9806.0))
low2, high2, _ = common_shift_window(rows, mu, rho, H)
report(low2 > high2, f"with a bed 0.034 looser than the first no common change exists ({low2:+.4f} > {high2:+.4f})")
# the report's sentence names the band, or the two beds that leave none (the loose bed d needs the most
# densifying, so it sets the upper end; a, the densest, the lower)
said = window_sentence(low, high, windows, 1.0)
report(said.startswith("One change") and "all 3 beds" in said, f"window sentence, band: {said}")
said2 = window_sentence(*common_shift_window(rows, mu, rho, H), 1.0)
report(said2.startswith("No one change") and "the a bed needs at least" in said2 and "the d bed at most" in said2,
       f"window sentence, none: {said2}")
# The 3 mm / 6 mm gap, worked by hand: the flasks carried to the pot say the 6 mm bed is 0.0034 looser
# (0.3829 - 0.3795) and the two rows need 0.3781 and 0.3691, i.e. changes from the carried porosities of
# -0.0014 and -0.0138, 0.0124 apart. Beds 0.0031 apart agree with the flasks (off by 0.0003 < 0.0062):
# their changes are +0.0127 and +0.0006, 0.0121 apart.
carried = {"3mm": 0.3795, "6mm": 0.3829}
need = {"3mm": 0.3781, "6mm": 0.3691}
said3 = flask_gap_sentence({"3mm": 0.3654, "6mm": 0.3685}, carried, need)
report("0.0031 looser than the simulated 3 mm" in said3 and "0.0034 looser than the 3 mm one" in said3
       and "as the measured flasks do (within 0.0003)" in said3 and "+0.0127 and +0.0006" in said3
       and "stay 0.0121 apart" in said3 and "(0.0124)" in said3, f"gap sentence, beds as the flasks: {said3}")
# a 6 mm bed 0.0080 denser than the 3 mm one is 0.0114 off the flasks' +0.0034, more than 0.0062
said4 = flask_gap_sentence({"3mm": 0.3700, "6mm": 0.3620}, carried, need)
report("0.0080 denser than the simulated 3 mm" in said4 and "differ by 0.0114" in said4
       and "do not fill one bead relative to the other" in said4, f"gap sentence, beds unlike the flasks: {said4}")
# the limit is half the rows' gap (0.0062): 0.0060 off agrees, 0.0064 off does not
report("as the measured flasks do" in flask_gap_sentence({"3mm": 0.3654, "6mm": 0.3654 + 0.0034 + 0.0060}, carried, need)
       and "do not fill" in flask_gap_sentence({"3mm": 0.3654, "6mm": 0.3654 + 0.0034 + 0.0064}, carried, need),
       "gap sentence: the limit sits at half the rows' gap")
# one bed alone: "the one bed", not "all 1 beds"
one = window_sentence(*common_shift_window(rows[:1], mu, rho, H), 1.0)
report("bring the one bed within 10 %" in one, f"window sentence, one bed: {one}")
sys.exit(1 if failures else 0)
