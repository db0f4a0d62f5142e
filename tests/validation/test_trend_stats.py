#!/usr/bin/python3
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
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
from validation import trend_stats as ts  # noqa: E402

failures = []


def check(label, ok, detail=""):
    print(f"{'ok  ' if ok else 'FAIL'} {label}{': ' + detail if detail else ''}")
    if not ok:
        failures.append(label)


def t_density(x, nu):
    c = math.gamma((nu + 1) / 2) / (math.sqrt(nu * math.pi) * math.gamma(nu / 2))
    return c * (1 + x * x / nu) ** (-(nu + 1) / 2)


def central_mass(q, nu, n=20000):
    h = 2 * q / n
    s = t_density(-q, nu) + t_density(q, nu)
    for k in range(1, n):
        s += (4 if k % 2 else 2) * t_density(-q + k * h, nu)
    return s * h / 3


worst = max(abs(central_mass(ts.t975(nu), nu) - 0.95) for nu in range(1, 31))
check("tabulated t quantiles hold 95 % of Student's t between -q and q", worst < 2e-4, f"worst {worst:.1e}")
check("beyond 30 dof the 30-dof quantile is used (conservative)", ts.t975(200) == ts.t975(30) > 1.96)
try:
    ts.t975(0)
    check("zero degrees of freedom is refused", False)
except ValueError as e:
    check("zero degrees of freedom is refused", "degrees of freedom 0" in str(e), str(e))

E = [1e5, 1.05e5, 1.1e5, 2e5, 5e5, 1e6]
rng = np.random.default_rng(7)
noisy = [[40000 - 2000 * math.log(e / 1e5) + rng.normal(0, 900) for _ in range(3)] for e in E]
fit = ts.log_slope(E, noisy)
x = np.array([math.log(e) for e, ys in zip(E, noisy) for _ in ys])
y = np.array([v for ys in noisy for v in ys])
coef, cov = np.polyfit(x, y, 1, cov=True)
check("slope equals numpy.polyfit's", abs(fit["slope"] - coef[0]) < 1e-6 * abs(coef[0]),
      f"{fit['slope']:.3f} against {coef[0]:.3f}")
check("standard error equals polyfit's covariance", abs(fit["se"] - math.sqrt(cov[0, 0])) < 1e-6 * fit["se"],
      f"{fit['se']:.3f} against {math.sqrt(cov[0, 0]):.3f}")
check("a 2,000-per-e-fold fall with 900 of scatter is found to fall", ts.falls_with(E, noisy)[0],
      f"interval [{fit['lower']:.0f}, {fit['upper']:.0f}]")

exact = [[10.0 - 3.0 * math.log(e)] * 2 for e in E]
fe = ts.log_slope(E, exact)
check("points on a line: exact slope, zero-width interval", abs(fe["slope"] + 3.0) < 1e-9 and fe["se"] < 1e-9,
      f"slope {fe['slope']:.12f}, se {fe['se']:.1e}")

flat = [[40000 + rng.normal(0, 900) for _ in range(2)] for _ in E]
ok_flat, fit_flat, _ = ts.falls_with(E, flat)
check("a flat series with scatter does not pass as a fall", not ok_flat,
      f"interval [{fit_flat['lower']:.0f}, {fit_flat['upper']:.0f}]")

# Steps: two seeds at +-s around each mean, so the pooled sd is s*sqrt(2) exactly and a step's
# standard error is that times sqrt(1/2 + 1/2); its 95 % half-width is t(dof = 6) times it.
s = 500.0
means = [40000, 39000, 38000, 37000, 36000, 35000]
sd_pooled = s * math.sqrt(2)
limit = ts.t975(6) * sd_pooled
for factor, flagged in ((3.0, True), (0.5, False)):
    m = list(means)
    m[2] = m[1] + factor * sd_pooled  # step 1 -> 2 rises by factor standard errors
    m[3] = m[2] - 3000
    samples = [[v - s, v + s] for v in m]
    steps = ts.rising_steps(samples)
    check(f"a step rising {factor:g} standard errors is {'flagged' if flagged else 'not flagged'}",
          steps[1]["contradicts"] == flagged and abs(steps[1]["limit"] - limit) < 1e-6,
          f"rise {steps[1]['rise']:.0f}, allowed {steps[1]['limit']:.0f} (expected {limit:.0f})")
    check(f"... and the whole test {'fails' if flagged else 'passes'}", ts.falls_with(E, samples)[0] != flagged)

one = [[v] for v in means]
one[4] = [means[3] + 1]
check("one seed: a rise of one granule fails (strict form)", not ts.falls_with(E, one)[0])
check("one seed: a strict fall passes", ts.falls_with(E, [[v] for v in means])[0])
check("one seed at two points: no fit, strict form", ts.log_slope(E[:2], [[2.0], [1.0]]) is None
      and ts.falls_with(E[:2], [[2.0], [1.0]])[0] and not ts.falls_with(E[:2], [[1.0], [2.0]])[0])

print(f"{len(failures)} failed" if failures else "all passed")
sys.exit(1 if failures else 0)
