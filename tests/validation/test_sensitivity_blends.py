"""The synthetic blends of the sensitivity study against what their names promise: the same total
mass, the Sauter mean lower one class finer and higher one class coarser, the spread in log size
smaller when narrowed and larger when widened, and the extra 0.5-2 mm share where it was put."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
from validation.sensitivity import sieve_variants  # noqa: E402

# The base blend's sieve table (granulation/blends/base_case.toml), coarsest first, pan last, and
# its classes' bounds in mm (top 10 mm, pan down to 0.125 mm).
MASS = [51.00, 39.64, 7.85, 1.23, 0.18, 0.08]
BOUNDS = [10.0, 4.75, 2.0, 1.0, 0.5, 0.25, 0.125]
MEANS = [0.5 * (BOUNDS[k] + BOUNDS[k + 1]) for k in range(len(MASS))]


def sauter(mass):
    return sum(mass) / sum(m / d for m, d in zip(mass, MEANS))


def log_spread(mass):
    w = [m / sum(mass) for m in mass]
    mu = sum(x * math.log(d) for x, d in zip(w, MEANS))
    return math.sqrt(sum(x * (math.log(d) - mu) ** 2 for x, d in zip(w, MEANS)))


V = sieve_variants(MASS)


def test_every_variant_keeps_the_total_mass_and_no_negative_class():
    for name, m in V.items():
        assert len(m) == len(MASS)
        assert abs(sum(m) - sum(MASS)) < 1e-9, name
        assert min(m) >= 0, name


def test_class_shifts_move_the_sauter_mean():
    assert sauter(V["finer"]) < sauter(MASS) < sauter(V["coarser"])


def test_narrower_and_wider_change_the_spread_in_log_size():
    assert log_spread(V["narrower"]) < log_spread(MASS) < log_spread(V["wider"])


def test_extra_fines_land_in_the_half_to_two_millimetre_classes():
    for pct in (5, 10):
        m = V[f"fines+{pct}"]
        share = (m[2] + m[3]) / sum(m)
        total = sum(MASS)
        assert abs(share - (MASS[2] + MASS[3] + pct * total / 100) / (total * (1 + pct / 100))) < 1e-12
    assert sauter(V["fines+10"]) < sauter(V["fines+5"]) < sauter(MASS)
