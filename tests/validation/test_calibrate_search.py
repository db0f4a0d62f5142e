"""The search of validation/calibrate.py against an analytic answer.

calibrate.py drives `sinterbed run`; here a stand-in whose pressure drop is a known power law,
dP = A (E / E0)^s, times a fixed factor per seed (the seed scatter), plays the simulator, so the
right answer is known in closed form: the E whose seed-mean dP equals the target is
E0 (target / (A mean_k f_k))^(1/s). Checked: the answer is within its own reported uncertainty
(and within 2 % here, where the law is an exact power law), the uncertainty equals the seed
spread through the slope s, a drop measured over another bed height gives the same E once
compared per metre (and a bad height is refused), and a target outside the range is refused
as not bracketed.
"""
import json
import math
import os

import pytest

from child_runs import run_module
from standin import write_standin

A, E0, S = 300.0, 3e5, -0.3
SEED_FACTOR = {1: 0.97, 2: 1.03}
MEAN_FACTOR = sum(SEED_FACTOR.values()) / len(SEED_FACTOR)
SD_FACTOR = abs(SEED_FACTOR[2] - SEED_FACTOR[1]) / math.sqrt(2)
E_TRUE = 4.0e5
TARGET = A * (E_TRUE / E0) ** S * MEAN_FACTOR

STANDIN = f'''#!/usr/bin/python3
# stand-in for `sinterbed run RECIPE -o OUT --threads N`: dP = A (E/E0)^S x seed factor
import json, os, sys, tomllib
recipe, out = sys.argv[2], sys.argv[sys.argv.index("-o") + 1]
r = tomllib.load(open(recipe, "rb"))
E, seed = r["dem"]["young_modulus_pa"], r["granulation"]["seed"]
dp = {A} * (E / {E0}) ** ({S}) * {SEED_FACTOR!r}[seed]
os.makedirs(out, exist_ok=True)
json.dump(dict(inputs=dict(fill_height_m=0.2), flow=dict(dp_at_fill_height_Pa=dp, jpu=1.0)),
          open(os.path.join(out, "summary.json"), "w"))
# the run record `sinterbed run` writes beside it, which the calibration file keeps
json.dump(dict(laws=dict(normal="linear-hysteretic", drag="Gidaspow"), setup=dict(fill_height_m=0.2),
               inputs=dict(material=dict(name="standin")), code_version="0.1.0"),
          open(os.path.join(out, "run.json"), "w"))
'''


@pytest.fixture(scope="module")
def calibrate(tmp_path_factory):
    """calibrate(target, name, *extra): runs calibrate.py with the stand-in into a folder of its own;
    returns the run and its calibration.json (None when there is none)."""
    tmp = str(tmp_path_factory.mktemp("calibrate_search"))
    standin = write_standin(tmp, STANDIN)
    recipe = os.path.join(tmp, "recipe.toml")
    with open(recipe, "w") as f:
        f.write('[granulation]\nblend = "base_case"\nseed = 1\n[dem]\nyoung_modulus_pa = 1e5\n')

    def run(target, name, *extra):
        out = os.path.join(tmp, name)
        res = run_module("calibrate", recipe, "--sinterbed", standin, "--out", out, "--target-dp-pa", str(target),
                         "--range", "1e5", "1e6", "--seeds", "2", *extra)
        path = os.path.join(out, "calibration.json")
        return res, (json.load(open(path)) if os.path.exists(path) else None)
    return run


@pytest.fixture(scope="module")
def exact(calibrate):
    return calibrate(TARGET, "exact")


@pytest.fixture(scope="module")
def answer(exact):
    res, c = exact
    assert c is not None, f"no calibration.json: {res.stdout[-300:]}{res.stderr[-300:]}"
    return c


def test_an_answer_is_written(exact):
    res, c = exact
    assert c is not None and res.returncode == 0, res.stdout[-300:] + res.stderr[-300:]


def test_recovers_the_e_of_the_analytic_law_within_its_reported_uncertainty(answer):
    c = answer
    assert abs(c["value"] - E_TRUE) <= c["sd"], f"{c['value']:.4g} +- {c['sd']:.2g} vs {E_TRUE:.4g}"


def test_and_within_2_percent_an_exact_power_law_is_linear_in_log_log(answer):
    c = answer
    assert abs(c["value"] / E_TRUE - 1) < 0.02, f"{c['value'] / E_TRUE - 1:+.2%}"


def test_the_fitted_slope_is_the_laws_exponent(answer):
    assert abs(answer["log_slope"] - S) < 1e-6, f"{answer['log_slope']:.6f}"


def test_the_uncertainty_is_the_seed_spread_through_the_slope(answer):
    c = answer
    expected_sd = c["value"] * (SD_FACTOR / MEAN_FACTOR) / abs(S)
    assert abs(c["sd"] / expected_sd - 1) < 0.05, f"{c['sd']:.4g} vs {expected_sd:.4g}"


def test_a_drop_measured_over_another_bed_height_recovers_the_same_e_compared_per_metre(calibrate):
    # A drop measured over a 535 mm pot bed, the stand-in's column filled to 200 mm: the run's drop
    # is compared per metre, so the same E comes out of a target 535/200 times the column's.
    res, c = calibrate(TARGET * 535 / 200, "pot", "--measured-bed-height-m", "0.535")
    assert c is not None, res.stderr[-300:]
    assert abs(c.get("value", math.nan) / E_TRUE - 1) < 0.02 and c["measured_bed_height_m"] == 0.535, \
        f"{c.get('value', math.nan):.4g} vs {E_TRUE:.4g} ({c['status']}), height {c.get('measured_bed_height_m')}"


def test_a_measured_bed_height_not_above_zero_is_refused_naming_option_value_and_allowed(calibrate):
    res, _ = calibrate(TARGET, "pot-bad", "--measured-bed-height-m", "-1")
    assert res.returncode != 0 and "--measured-bed-height-m -1: allowed 0 < H <= 10 m" in res.stderr, \
        res.stderr[-200:]


def test_a_target_above_both_range_ends_is_refused_as_not_bracketed(calibrate):
    res, c = calibrate(1.5 * A * (1e5 / E0) ** S, "outside")
    assert res.returncode != 0 and c is not None and c["status"] == "not bracketed", \
        (c or {}).get("status", "no answer")
