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

import pytest

from validation.bead_porosity import (common_shift_window, flask_gap_sentence, flask_porosity_in_pot, needed_porosity,
                                      window_sentence)
from validation.correlations import air, ergun
from validation.published import FLASK_D

mu, rho = air(p=101325.0 - 9806.65 / 2)
H = 0.535

# Three beds whose Ergun at their own porosity misses the measured 9806 Pa by different amounts.
ROWS = [dict(bed=bed, velocity=v, d32=d, eps=eps, measured=9806.0)
        for bed, v, d, eps in (("a", 1.41, 0.003, 0.366), ("b", 2.01, 0.00594, 0.369), ("c", 1.44, 0.00477, 0.337))]
# a bed far looser than the others, which leaves no common change
LOOSE = dict(bed="d", velocity=1.41, d32=0.003, eps=0.40, measured=9806.0)
# The 3 mm / 6 mm gap, worked by hand: the flasks carried to the pot say the 6 mm bed is 0.0034 looser
# (0.3829 - 0.3795) and the two rows need 0.3781 and 0.3691, i.e. changes from the carried porosities of
# -0.0014 and -0.0138, 0.0124 apart.
CARRIED = {"3mm": 0.3795, "6mm": 0.3829}
NEED = {"3mm": 0.3781, "6mm": 0.3691}


@pytest.mark.parametrize("v,d,dp", [(1.41, 0.003, 9806.65), (2.01, 0.00594, 9806.65), (0.5, 0.004, 500.0)])
def test_needed_porosity_round_trip_through_forward_ergun(v, d, dp):
    eps = needed_porosity(v, d, mu, rho, dp, H)
    back = ergun(v, eps, d, mu, rho) * H
    assert abs(back / dp - 1) < 1e-9, f"{v} m/s, d {d * 1e3:g} mm: eps {eps:.5f}, Ergun back {back:.3f} Pa for {dp} Pa"


def test_a_pressure_drop_beyond_erguns_range_is_refused():
    with pytest.raises(ValueError) as e:
        needed_porosity(1.41, 0.003, mu, rho, 1e12, H)
    assert "needed_porosity" in str(e.value) and "1e+12" in str(e.value), str(e.value)


def test_the_flask_porosity_carried_to_the_flask_itself_is_the_measured_one():
    got = flask_porosity_in_pot("3mm", FLASK_D)
    assert abs(got - (1 - 1540 / 2500)) < 1e-12, f"{got:.6f}, measured 1 - 1540/2500 = {1 - 1540 / 2500:.6f}"


def test_the_3mm_flask_porosity_carried_to_the_140mm_pot_follows_zou_and_yu_by_hand():
    # Zou & Yu loose: 0.400 + 0.010 (exp(10.686 d/D) - 1); from d/D = 3/60 to 3/140, by hand
    by_hand = (1 - 1540 / 2500) - 0.010 * (math.exp(10.686 * 0.003 / 0.060) - math.exp(10.686 * 0.003 / 0.140))
    got = flask_porosity_in_pot("3mm", 0.140)
    assert abs(got - by_hand) < 5e-4 and got < 1 - 1540 / 2500, \
        f"{got:.5f} (Zou & Yu by hand {by_hand:.5f}), less wall, denser"


@pytest.fixture(scope="module")
def window():
    return common_shift_window(ROWS, mu, rho, H)


def all_within(change):
    return all(abs(ergun(r["velocity"], r["eps"] + change, r["d32"], mu, rho) * H / r["measured"] - 1) <= 0.10 + 1e-9
               for r in ROWS)


def test_a_common_window_exists_for_these_beds(window):
    low, high, _ = window
    assert low <= high, f"{low:+.5f} to {high:+.5f}"


def test_inside_the_window_every_beds_forward_ergun_is_within_10_percent(window):
    low, high, _ = window
    changes = (low, 0.5 * (low + high), high)
    assert all(all_within(c) for c in changes), f"window {low:+.5f} to {high:+.5f}: {[all_within(c) for c in changes]}"


def test_just_outside_the_window_some_beds_forward_ergun_is_more_than_10_percent_off(window):
    low, high, _ = window
    assert not all_within(low - 2e-4) and not all_within(high + 2e-4), f"window {low:+.5f} to {high:+.5f}"


def test_with_a_much_looser_bed_no_common_change_exists():
    low2, high2, _ = common_shift_window(ROWS + [LOOSE], mu, rho, H)
    assert low2 > high2, f"with a bed 0.034 looser than the first: {low2:+.4f} > {high2:+.4f} expected"


def test_window_sentence_names_the_band(window):
    said = window_sentence(*window, 1.0)
    assert said.startswith("One change") and "all 3 beds" in said, said


def test_window_sentence_names_the_two_beds_that_leave_none():
    # the loose bed d needs the most densifying, so it sets the upper end; a, the densest, the lower
    said = window_sentence(*common_shift_window(ROWS + [LOOSE], mu, rho, H), 1.0)
    assert said.startswith("No one change") and "the a bed needs at least" in said and "the d bed at most" in said, said


def test_gap_sentence_beds_as_the_flasks():
    # Beds 0.0031 apart agree with the flasks (off by 0.0003 < 0.0062): their changes are +0.0127 and
    # +0.0006, 0.0121 apart.
    said = flask_gap_sentence({"3mm": 0.3654, "6mm": 0.3685}, CARRIED, NEED)
    assert ("0.0031 looser than the simulated 3 mm" in said and "0.0034 looser than the 3 mm one" in said
            and "as the measured flasks do (within 0.0003)" in said and "+0.0127 and +0.0006" in said
            and "stay 0.0121 apart" in said and "(0.0124)" in said), said


def test_gap_sentence_beds_unlike_the_flasks():
    # a 6 mm bed 0.0080 denser than the 3 mm one is 0.0114 off the flasks' +0.0034, more than 0.0062
    said = flask_gap_sentence({"3mm": 0.3700, "6mm": 0.3620}, CARRIED, NEED)
    assert ("0.0080 denser than the simulated 3 mm" in said and "differ by 0.0114" in said
            and "do not fill one bead relative to the other" in said), said


def test_gap_sentence_the_limit_sits_at_half_the_rows_gap():
    # the limit is half the rows' gap (0.0062): 0.0060 off agrees, 0.0064 off does not
    inside = flask_gap_sentence({"3mm": 0.3654, "6mm": 0.3654 + 0.0034 + 0.0060}, CARRIED, NEED)
    outside = flask_gap_sentence({"3mm": 0.3654, "6mm": 0.3654 + 0.0034 + 0.0064}, CARRIED, NEED)
    assert "as the measured flasks do" in inside and "do not fill" in outside, f"0.0060 off: {inside}\n0.0064 off: {outside}"


def test_window_sentence_for_one_bed_says_the_one_bed():
    # "the one bed", not "all 1 beds"
    one = window_sentence(*common_shift_window(ROWS[:1], mu, rho, H), 1.0)
    assert "bring the one bed within 10 %" in one, one
