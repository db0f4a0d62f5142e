"""validation/trend_stats.py against independent answers.

- The t quantiles: Student's t density integrated (Simpson, from its closed form with the gamma
  function) from -q to q gives 0.95 at each tabulated q, to 2e-4.
- The slope fit: numpy.polyfit with its covariance (another implementation of least squares)
  gives the same slope and standard error; on points that lie exactly on a line the slope is
  exact and its interval has zero width.
- The trend test: data built with a known fall and a known scatter. A step rising by three
  of its own standard errors is flagged, one rising by half of one is not; a flat series with
  scatter fails the slope test; one seed falls back to the strict form (any rise fails).
"""
import math

import numpy as np
import pytest

from validation import trend_stats as ts


def t_density(x, nu):
    c = math.gamma((nu + 1) / 2) / (math.sqrt(nu * math.pi) * math.gamma(nu / 2))
    return c * (1 + x * x / nu) ** (-(nu + 1) / 2)


def central_mass(q, nu, n=20000):
    h = 2 * q / n
    s = t_density(-q, nu) + t_density(q, nu)
    for k in range(1, n):
        s += (4 if k % 2 else 2) * t_density(-q + k * h, nu)
    return s * h / 3


E = [1e5, 1.05e5, 1.1e5, 2e5, 5e5, 1e6]
# One generator for both series, the noisy fall drawn first, so both are the same numbers every run.
rng = np.random.default_rng(7)
NOISY = [[40000 - 2000 * math.log(e / 1e5) + rng.normal(0, 900) for _ in range(3)] for e in E]
FLAT = [[40000 + rng.normal(0, 900) for _ in range(2)] for _ in E]

# Steps: two seeds at +-s around each mean, so the pooled sd is s*sqrt(2) exactly and a step's
# standard error is that times sqrt(1/2 + 1/2); its 95 % half-width is t(dof = 6) times it.
S = 500.0
MEANS = [40000, 39000, 38000, 37000, 36000, 35000]
SD_POOLED = S * math.sqrt(2)
STEPS = [(3.0, True), (0.5, False)]


def test_tabulated_t_quantiles_hold_95_percent_of_students_t_between_minus_q_and_q():
    worst = max(abs(central_mass(ts.t975(nu), nu) - 0.95) for nu in range(1, 31))
    assert worst < 2e-4, f"worst {worst:.1e}"


def test_beyond_30_dof_the_30_dof_quantile_is_used_conservative():
    assert ts.t975(200) == ts.t975(30) > 1.96, f"t975(200) {ts.t975(200)}, t975(30) {ts.t975(30)}"


def test_zero_degrees_of_freedom_is_refused():
    with pytest.raises(ValueError) as e:
        ts.t975(0)
    assert "degrees of freedom 0" in str(e.value), str(e.value)


@pytest.fixture(scope="module")
def noisy_fit():
    fit = ts.log_slope(E, NOISY)
    x = np.array([math.log(e) for e, ys in zip(E, NOISY) for _ in ys])
    y = np.array([v for ys in NOISY for v in ys])
    coef, cov = np.polyfit(x, y, 1, cov=True)
    return fit, coef, cov


def test_slope_equals_numpy_polyfits(noisy_fit):
    fit, coef, _ = noisy_fit
    assert abs(fit["slope"] - coef[0]) < 1e-6 * abs(coef[0]), f"{fit['slope']:.3f} against {coef[0]:.3f}"


def test_standard_error_equals_polyfits_covariance(noisy_fit):
    fit, _, cov = noisy_fit
    assert abs(fit["se"] - math.sqrt(cov[0, 0])) < 1e-6 * fit["se"], \
        f"{fit['se']:.3f} against {math.sqrt(cov[0, 0]):.3f}"


def test_a_2000_per_e_fold_fall_with_900_of_scatter_is_found_to_fall(noisy_fit):
    fit = noisy_fit[0]
    assert ts.falls_with(E, NOISY)[0], f"interval [{fit['lower']:.0f}, {fit['upper']:.0f}]"


def test_points_on_a_line_exact_slope_zero_width_interval():
    exact = [[10.0 - 3.0 * math.log(e)] * 2 for e in E]
    fe = ts.log_slope(E, exact)
    assert abs(fe["slope"] + 3.0) < 1e-9 and fe["se"] < 1e-9, f"slope {fe['slope']:.12f}, se {fe['se']:.1e}"


def test_a_flat_series_with_scatter_does_not_pass_as_a_fall():
    ok_flat, fit_flat, _ = ts.falls_with(E, FLAT)
    assert not ok_flat, f"interval [{fit_flat['lower']:.0f}, {fit_flat['upper']:.0f}]"


def step_samples(factor):
    m = list(MEANS)
    m[2] = m[1] + factor * SD_POOLED  # step 1 -> 2 rises by factor standard errors
    m[3] = m[2] - 3000
    return [[v - S, v + S] for v in m]


@pytest.mark.parametrize("factor,flagged", STEPS)
def test_a_step_rising_by_factor_standard_errors_is_flagged_only_when_large(factor, flagged):
    limit = ts.t975(6) * SD_POOLED
    steps = ts.rising_steps(step_samples(factor))
    assert steps[1]["contradicts"] == flagged and abs(steps[1]["limit"] - limit) < 1e-6, \
        f"rise {steps[1]['rise']:.0f}, allowed {steps[1]['limit']:.0f} (expected {limit:.0f}), " \
        f"flagged {steps[1]['contradicts']} (expected {flagged})"


@pytest.mark.parametrize("factor,flagged", STEPS)
def test_the_whole_trend_test_fails_exactly_when_a_step_is_flagged(factor, flagged):
    assert ts.falls_with(E, step_samples(factor))[0] != flagged, \
        f"a step of {factor:g} standard errors: the test should {'fail' if flagged else 'pass'}"


def test_one_seed_a_rise_of_one_granule_fails_strict_form():
    one = [[v] for v in MEANS]
    one[4] = [MEANS[3] + 1]
    assert not ts.falls_with(E, one)[0], f"means {one}"


def test_one_seed_a_strict_fall_passes():
    assert ts.falls_with(E, [[v] for v in MEANS])[0], f"means {MEANS}"


def test_one_seed_at_two_points_no_fit_strict_form():
    assert ts.log_slope(E[:2], [[2.0], [1.0]]) is None, "a fit from two single points"
    assert ts.falls_with(E[:2], [[2.0], [1.0]])[0], "a fall of two single points fails"
    assert not ts.falls_with(E[:2], [[1.0], [2.0]])[0], "a rise of two single points passes"
