"""Whether a quantity measured over seeds at a series of points follows a monotonic trend, told
apart from the seed scatter.

Used by the Young's-modulus sweep's granule-count check: the published counts fall by 22 % over
the decade of E, but the neighbouring points 1e5, 1.05e5 and 1.1e5 Pa are 5 % apart, where the
published fall is 2-4 % and one seed's count scatters by about +-1,000 granules of 35,000 (the
pot is filled to its rim, and one 10 mm granule takes the volume of 300-1,000 granules of 1-1.5 mm,
so the count follows how many coarse granules a seed draws). A step's sign there is a coin toss,
so requiring every mean step to fall asserts nothing about the physics. What the
published trend does say is tested instead:
- over the range, the count falls with log E: the least-squares slope over every seed's count
  has its 95 % interval below zero;
- no step between neighbouring points rises by more than its own 95 % interval, taken from the
  seed-to-seed scatter pooled over the points.
With one seed there is no scatter to pool: then no step may rise (the strict form).
"""
import math

# Two-sided 95 % quantiles of Student's t (0.975) for 1..30 degrees of freedom (standard tables;
# tests/validation/test_trend_stats.py integrates the t density at each to 0.975). Beyond 30
# the value at 30 is used, which is conservative (the limit is 1.960).
_T975 = (12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
         2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
         2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042)


def t975(dof):
    if dof < 1:
        raise ValueError(f"t975: degrees of freedom {dof} must be at least 1")
    return _T975[min(dof, len(_T975)) - 1]


def log_slope(xs, samples):
    """Least-squares fit y = a + b ln x over every sample (samples[k] holds point k's values).
    Returns dict(slope, se, dof, upper, lower) with the 95 % interval of b, or None when there
    are fewer than three samples (no residual to estimate the scatter from)."""
    pts = [(math.log(x), y) for x, ys in zip(xs, samples) for y in ys]
    m = len(pts)
    if m < 3:
        return None
    mx = sum(p[0] for p in pts) / m
    my = sum(p[1] for p in pts) / m
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    if sxx == 0:
        raise ValueError("log_slope: every point has the same x")
    b = sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx
    a = my - b * mx
    dof = m - 2
    s2 = sum((p[1] - a - b * p[0]) ** 2 for p in pts) / dof
    se = math.sqrt(s2 / sxx)
    t = t975(dof)
    return dict(slope=b, intercept=a, se=se, dof=dof, lower=b - t * se, upper=b + t * se)


def pooled_sd(samples):
    """Seed-to-seed standard deviation pooled over the points with at least two samples, and its
    degrees of freedom; (None, 0) when no point has two."""
    ss, dof = 0.0, 0
    for ys in samples:
        if len(ys) < 2:
            continue
        m = sum(ys) / len(ys)
        ss += sum((y - m) ** 2 for y in ys)
        dof += len(ys) - 1
    return (math.sqrt(ss / dof), dof) if dof else (None, 0)


def rising_steps(samples):
    """The steps between neighbouring points whose mean rises beyond the scatter: a list of
    dict(k, rise, limit) for step k -> k + 1. limit is the 95 % half-width of the difference of
    two means (pooled sd x sqrt(1/n_k + 1/n_k+1) x t); with one seed it is 0, so any rise counts."""
    sd, dof = pooled_sd(samples)
    out = []
    for k, (a, b) in enumerate(zip(samples, samples[1:])):
        rise = sum(b) / len(b) - sum(a) / len(a)
        limit = 0.0 if sd is None else t975(dof) * sd * math.sqrt(1 / len(a) + 1 / len(b))
        out.append(dict(k=k, rise=rise, limit=limit, contradicts=rise > limit))
    return out


def falls_with(xs, samples):
    """The monotonic-fall test above: (ok, slope fit or None, steps)."""
    fit = log_slope(xs, samples)
    steps = rising_steps(samples)
    if fit is None or pooled_sd(samples)[0] is None:
        # one seed: no step may rise (and so the ends fall or stay)
        return not any(s["contradicts"] for s in steps), fit, steps
    return fit["upper"] < 0 and not any(s["contradicts"] for s in steps), fit, steps
