#!/usr/bin/python3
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
import subprocess
import sys
import tempfile

from standin import write_standin

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (ROOT, os.environ.get("PYTHONPATH")) if p)  # the package's parent, for python -m
A, E0, S = 300.0, 3e5, -0.3
SEED_FACTOR = {1: 0.97, 2: 1.03}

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

failures = []


def check(label, ok, detail):
    print(("ok   " if ok else "FAIL ") + label + ": " + detail)
    if not ok:
        failures.append(label)


def calibrate(tmp, target, name, *extra):
    out = os.path.join(tmp, name)
    res = subprocess.run([sys.executable, "-m", "validation.calibrate", recipe, "--sinterbed", standin, "--out", out,
                          "--target-dp-pa", str(target), "--range", "1e5", "1e6", "--seeds", "2", *extra],
                         capture_output=True, text=True)
    path = os.path.join(out, "calibration.json")
    return res, (json.load(open(path)) if os.path.exists(path) else None)


with tempfile.TemporaryDirectory() as tmp:
    standin = write_standin(tmp, STANDIN)
    recipe = os.path.join(tmp, "recipe.toml")
    with open(recipe, "w") as f:
        f.write('[granulation]\nblend = "base_case"\nseed = 1\n[dem]\nyoung_modulus_pa = 1e5\n')
    mean_factor = sum(SEED_FACTOR.values()) / len(SEED_FACTOR)
    sd_factor = abs(SEED_FACTOR[2] - SEED_FACTOR[1]) / math.sqrt(2)

    E_true = 4.0e5
    target = A * (E_true / E0) ** S * mean_factor
    res, c = calibrate(tmp, target, "exact")
    check("an answer is written", c is not None and res.returncode == 0, res.stdout[-300:] + res.stderr[-300:])
    if c:
        check("recovers the E of the analytic law within its reported uncertainty",
              abs(c["value"] - E_true) <= c["sd"], f"{c['value']:.4g} +- {c['sd']:.2g} vs {E_true:.4g}")
        check("and within 2 % (an exact power law is linear in log-log)", abs(c["value"] / E_true - 1) < 0.02,
              f"{c['value'] / E_true - 1:+.2%}")
        check("the fitted slope is the law's exponent", abs(c["log_slope"] - S) < 1e-6, f"{c['log_slope']:.6f}")
        expected_sd = c["value"] * (sd_factor / mean_factor) / abs(S)
        check("the uncertainty is the seed spread through the slope", abs(c["sd"] / expected_sd - 1) < 0.05,
              f"{c['sd']:.4g} vs {expected_sd:.4g}")

    # A drop measured over a 535 mm pot bed, the stand-in's column filled to 200 mm: the run's drop
    # is compared per metre, so the same E comes out of a target 535/200 times the column's.
    res, c = calibrate(tmp, target * 535 / 200, "pot", "--measured-bed-height-m", "0.535")
    check("a drop measured over another bed height recovers the same E (compared per metre)",
          c is not None and abs(c.get("value", math.nan) / E_true - 1) < 0.02 and c["measured_bed_height_m"] == 0.535,
          f"{c.get('value', math.nan):.4g} vs {E_true:.4g} ({c['status']})" if c else res.stderr[-300:])
    res, c = calibrate(tmp, target, "pot-bad", "--measured-bed-height-m", "-1")
    check("a measured bed height <= 0 is refused, naming the option, the value and what is allowed",
          res.returncode != 0 and "--measured-bed-height-m -1: allowed 0 < H <= 10 m" in res.stderr, res.stderr[-200:])

    res, c = calibrate(tmp, 1.5 * A * (1e5 / E0) ** S, "outside")
    check("a target above both range ends is refused as not bracketed",
          res.returncode != 0 and c is not None and c["status"] == "not bracketed", (c or {}).get("status", "no answer"))

if failures:
    sys.exit(f"{len(failures)} check(s) failed")
print("all checks passed")
