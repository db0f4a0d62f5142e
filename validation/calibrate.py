#!/usr/bin/python3
"""Calibrate one granule parameter of a run recipe to a measured pressure drop or JPU
(what `sinterbed calibrate` runs).

  python3 -m validation.calibrate RECIPE --sinterbed BIN --out DIR (--target-dp-pa X [--measured-bed-height-m H] | --target-jpu J)
                                [--parameter young_modulus_pa|force_fraction|sphericity] [--range LO HI] [--seeds N]
                                [--tolerance 0.02] [--max-evaluations 8] [--threads 1]

Each evaluation packs the blend with every seed and runs the coupled flow (`sinterbed run`
with the parameter overriding the recipe's); the answer is the mean over seeds. The search is
regula falsi on log(parameter) against log(answer), which is close to linear for both
parameters, started from the two ends of the range (which must bracket the target); it stops
within --tolerance of the target or within the best evaluation's seed spread (closer
evaluations would only chase the scatter), and the answer is the log-log interpolation inside
the final bracket. The uncertainty is the best evaluation's seed spread carried through the
slope of a least-squares power law over all evaluations:
sd(parameter) / parameter = (sd(answer) / answer) / |d ln answer / d ln parameter|, sd the
seed-to-seed standard deviation (n - 1): the scatter of one packing. The fitted value is a mean over
the N seeds, so the file also gives its standard error sd / sqrt(N) and the 95 % interval with
Student's t at N - 1 degrees of freedom. A JPU target (a pot's, at 1000 mm H2O over
535 mm) is compared with each run's set point over 535 mm (the run report's, from the run's
gradient at the recipe's velocity, read at the set point's gas as predict's curve is); a pressure-drop target runs at the recipe's velocity too, compared with
the simulated drop scaled to the recipe's fill height (gradient x fill height: a bed of 10 mm
granules ends a few mm off its fill height, seed by seed, and the pot is filled to its rim).
A drop measured over another bed height than the recipe's (a pot test, with the simulation in a
shorter column) is given with --measured-bed-height-m: each run's drop is then scaled to that
height (gradient x H) before it is compared, as the two beds are the same blend at the same
velocity. The granules' sphericity is a parameter of the flow alone: each seed's bed is packed once
and every evaluation reruns the coupled flow on it. A run folder an earlier call left in DIR is
reused only when it was made from the same recipe and arguments (validation/run_inputs.py); one of
another recipe is run again, and the log says so. Writes DIR/calibration.json (the calibration
file `sinterbed predict` reads: the fitted value with its seed uncertainty, the reference recipe,
the laws, the setup, the measured inputs and the code version) and prints the table of
evaluations.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tomllib

from .cli_errors import run_main
from .calibration_parameters import PARAMETERS
from .json_files import read_json
from .run_inputs import open_log, prepare_run, run_digest
from .trend_stats import t975


def dump_toml(d):
    out = []
    for table, kv in d.items():
        out.append(f"[{table}]")
        for k, v in kv.items():
            out.append(f"{k} = " + (f'"{v}"' if isinstance(v, str) else ("true" if v is True else "false" if v is False
                                                                          else repr(v))))
        out.append("")
    return "\n".join(out)


def run_recipe(a, rec, name, extra=()):
    """`sinterbed run` of recipe REC into OUT/runs/NAME, reused when its summary is there and was made
    from the same recipe and arguments (run_inputs: another recipe's run in that folder is run again)."""
    out = os.path.join(a.out, "runs", name)
    text = dump_toml(rec)
    state, note = prepare_run(out, run_digest(text, extra), "summary.json",
                              say=lambda m: print(f"  calibrate: {m}", flush=True))
    if state != "reuse":
        os.makedirs(os.path.join(a.out, "recipes"), exist_ok=True)
        path = os.path.join(a.out, "recipes", name + ".toml")
        with open(path, "w") as f:
            f.write(text)
        args = ["run", path, "-o", out, "--threads", str(a.threads), *extra]
        with open_log(out + ".log", args, state, note) as log:  # `run` resumes an interrupted pack
            res = subprocess.run([a.sinterbed, *args], stdout=log,
                                 stderr=subprocess.STDOUT)
        if res.returncode != 0:
            sys.exit(f"calibrate: the run {name} failed (log {out}.log)")
    return out


def evaluate(a, base, value, seed):
    spec = PARAMETERS[a.parameter]
    rec = {k: dict(v) for k, v in base.items()}
    rec["granulation"]["seed"] = seed
    extra = ()
    if spec["stage"] == "flow":
        # The bed does not depend on a flow parameter: one pack per seed, at the recipe's own values.
        packed = run_recipe(a, rec, f"pack_s{seed}")
        extra = ("--bed-file", os.path.join(packed, "bed", "bed.h5"))
    rec.setdefault(spec["table"], {})[spec["key"]] = value
    out = run_recipe(a, rec, f"{a.parameter}_{value:.6g}_s{seed}", extra)
    summary = os.path.join(out, "summary.json")
    s = read_json(summary, required=("flow",))
    if a.target_jpu is not None:
        # A pot's JPU is measured at 1000 mm H2O over its own 535 mm; the run's column is shorter,
        # so the report's set point (the run's gradient carried to the pot) is what compares.
        s = read_json(summary, required=("flow", "set_point"))
        return s["set_point"]["jpu"], s
    dp = dp_at_fill_height(s)
    if a.measured_bed_height_m is not None:  # the gradient over the measured bed's height
        dp *= a.measured_bed_height_m / s["inputs"]["fill_height_m"]
    return dp, s


def dp_at_fill_height(s):
    """The bed pressure drop scaled to the recipe's fill height (what the pot filled to its rim
    shows): a poured bed of coarse granules ends a few mm off its fill height, seed by seed."""
    f = s["flow"]
    if "dp_at_fill_height_Pa" in f:
        return f["dp_at_fill_height_Pa"]
    return f["dp_bed_Pa"] * s["inputs"]["fill_height_m"] / s["bed"]["bed_height_m"]


def mean_sd(xs):
    m = sum(xs) / len(xs)
    return m, (math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else 0.0)


def parse_arguments():
    """The command line, checked: returns (arguments, target, what the target is, the parameter's
    spec, the range's low and high ends)."""
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("recipe")
    ap.add_argument("--sinterbed", required=True)
    ap.add_argument("--out", required=True)
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--target-dp-pa", type=float)
    g.add_argument("--target-jpu", type=float)
    ap.add_argument("--measured-bed-height-m", type=float,
                    help="bed height over which --target-dp-pa was measured, when it is not the recipe's")
    ap.add_argument("--parameter", default="young_modulus_pa", choices=sorted(PARAMETERS))
    ap.add_argument("--range", type=float, nargs=2, metavar=("LO", "HI"))
    ap.add_argument("--seeds", type=int, default=2)
    ap.add_argument("--tolerance", type=float, default=0.02, help="relative, on the mean answer")
    ap.add_argument("--max-evaluations", type=int, default=8)
    ap.add_argument("--threads", type=int, default=1)
    a = ap.parse_args()
    target = a.target_jpu if a.target_jpu is not None else a.target_dp_pa
    what = "JPU" if a.target_jpu is not None else "dP (Pa)"
    if not (target > 0):
        sys.exit(f"calibrate: the target {what} = {target:g}: allowed > 0")
    if a.measured_bed_height_m is not None:
        if a.target_dp_pa is None:
            sys.exit("calibrate: --measured-bed-height-m goes with --target-dp-pa (a JPU is already per bed height)")
        if not (0 < a.measured_bed_height_m <= 10):
            sys.exit(f"calibrate: --measured-bed-height-m {a.measured_bed_height_m:g}: allowed 0 < H <= 10 m")
        what = f"dP over {1e3 * a.measured_bed_height_m:g} mm of bed (Pa)"
    spec = PARAMETERS[a.parameter]
    lo, hi = a.range or spec["default_range"]
    if not (spec["allowed"][0] <= lo < hi <= spec["allowed"][1]):
        sys.exit(f"calibrate: --range {lo:g} {hi:g}: allowed {spec['allowed'][0]:g} <= LO < HI <= "
                 f"{spec['allowed'][1]:g} for {a.parameter} (log scale)")
    if a.seeds < 1 or a.max_evaluations < 2:
        sys.exit("calibrate: --seeds must be >= 1 and --max-evaluations >= 2")
    return a, target, what, spec, lo, hi


def reference_recipe(path):
    """The reference run recipe, parsed, with its blend and material files made absolute: the recipe
    is kept in the calibration file and rerun from elsewhere."""
    with open(path, "rb") as f:
        recipe_text = f.read().decode("utf-8", errors="replace")
        try:
            base = tomllib.loads(recipe_text)
        except tomllib.TOMLDecodeError as e:
            raise ValueError(f"{path}: not TOML ({e})") from None
    gran = base["granulation"] if isinstance(base.get("granulation"), dict) else {}
    for key in ("blend", "material"):
        v = gran.get(key)
        if isinstance(v, str) and not os.path.isabs(v):
            beside = os.path.join(os.path.dirname(os.path.abspath(path)), v)
            if os.path.isfile(beside):
                gran[key] = beside
            elif os.path.isfile(v):
                gran[key] = os.path.abspath(v)
    if "granulation" not in base:
        sys.exit(f"calibrate: {path} is not a run recipe (no [granulation] table)")
    return base


def search(a, base, seeds, target, what, lo, hi):
    """Regula falsi on log(parameter) against log(answer) from the range's two ends: returns (the
    evaluations, the fitted value, its seed uncertainty, the fitted log slope, whether it converged)."""
    evals = []

    def point(v):
        ys = [evaluate(a, base, v, s)[0] for s in seeds]
        m, sd = mean_sd(ys)
        evals.append(dict(value=v, mean=m, sd=sd, per_seed=ys))
        print(f"  {a.parameter} = {v:.6g}: {what} {m:.6g} +- {sd:.3g} over {len(ys)} seed(s)", flush=True)
        return m, sd

    print(f"calibrating {a.parameter} of {a.recipe} to {what} = {target:g} in [{lo:g}, {hi:g}]")
    f_lo, _ = point(lo)
    f_hi, _ = point(hi)
    if (f_lo - target) * (f_hi - target) > 0:
        result = dict(format="sinterbed-calibration", format_version=1, status="not bracketed", target=target,
                      measured_bed_height_m=a.measured_bed_height_m,
                      evaluations=evals,
                      message=f"{what} is {f_lo:.6g} at {lo:g} and {f_hi:.6g} at {hi:g}: the target {target:g} lies "
                              f"outside; widen --range")
        json.dump(result, open(os.path.join(a.out, "calibration.json"), "w"), indent=1)
        sys.exit("calibrate: " + result["message"])
    x = lambda v: math.log(v)  # noqa: E731
    y = lambda f: math.log(f)  # noqa: E731
    a_, b_ = (lo, f_lo), (hi, f_hi)
    best = min(evals, key=lambda e: abs(e["mean"] / target - 1))

    # Converged: within the tolerance, or within the best point's seed spread (a further
    # evaluation could not tell its answer from the best one's: with 2-3 seeds the secant
    # would chase the scatter).
    def resolved(e):
        return abs(e["mean"] / target - 1) <= a.tolerance or abs(e["mean"] - target) <= e["sd"]
    while not resolved(best) and len(evals) < a.max_evaluations:
        (va, fa), (vb, fb) = a_, b_
        t = (y(target) - y(fa)) / (y(fb) - y(fa))
        v = math.exp(x(va) + t * (x(vb) - x(va)))
        fv, _ = point(v)
        if (fv - target) * (fa - target) > 0:
            a_ = (v, fv)
        else:
            b_ = (v, fv)
        best = min(evals, key=lambda e: abs(e["mean"] / target - 1))
    # The answer: log-log interpolation inside the final bracket (regula falsi).
    (va, fa), (vb, fb) = a_, b_
    v_star = math.exp(x(va) + (y(target) - y(fa)) / (y(fb) - y(fa)) * (x(vb) - x(va)))
    # Its uncertainty: the best point's seed spread through the slope of a least-squares power
    # law over every evaluation (two close evaluations give a slope made of scatter).
    xs, ys = [x(e["value"]) for e in evals], [y(e["mean"]) for e in evals]
    xm, ym = sum(xs) / len(xs), sum(ys) / len(ys)
    slope = sum((u - xm) * (w - ym) for u, w in zip(xs, ys)) / sum((u - xm) ** 2 for u in xs)  # d ln f / d ln v
    rel_sd = best["sd"] / target  # relative seed spread of the answer
    v_sd = v_star * rel_sd / abs(slope)
    return evals, v_star, v_sd, slope, resolved(best)


SD_MEANING = ("seed-to-seed standard deviation (n - 1) of the answer at the best evaluation, carried to the "
              "parameter through the fitted log slope: the scatter of one packing, not of the fitted value")


def uncertainty(v_star, v_sd, n):
    """What the seed spread says of the fitted value: the seed-to-seed sd (as given), the standard
    error of the mean over n seeds, sd / sqrt(n), and its two-sided 95 % interval with Student's t
    at n - 1 degrees of freedom (none with one seed: no spread to estimate from)."""
    if n < 2:
        return dict(sd_meaning=SD_MEANING, seeds_n=n, se=None, t975=None, ci95=None)
    se = v_sd / math.sqrt(n)
    t = t975(n - 1)
    return dict(sd_meaning=SD_MEANING, seeds_n=n, se=se, t975=t, ci95=[v_star - t * se, v_star + t * se])


def calibration_record(a, spec, base, seeds, target, what, lo, hi, fit):
    """The calibration file's content: the fit, its reference recipe, laws, setup and code version."""
    evals, v_star, v_sd, slope, converged = fit
    unc = uncertainty(v_star, v_sd, len(seeds))
    reference = read_json(os.path.join(a.out, "runs", f"{a.parameter}_{lo:.6g}_s{seeds[0]}", "run.json"),
                          required=("laws", "setup", "inputs", "code_version"))
    status = "converged" if converged else "max evaluations"
    result = dict(format="sinterbed-calibration", format_version=1,
                  status=status,
                  code_version=reference["code_version"],
                  parameters=[dict(name=a.parameter, recipe_table=spec["table"], recipe_key=spec["key"],
                                   value=v_star, sd=v_sd, **unc, unit=spec["unit"], range=[lo, hi],
                                   plausible=spec["plausible"], plausible_source=spec["plausible_source"],
                                   within_plausible=spec["plausible"][0] <= v_star <= spec["plausible"][1],
                                   stands_for=spec["stands_for"])],
                  target=dict(kind="jpu" if a.target_jpu is not None else "dp_pa", value=target,
                              description=what, measured_bed_height_m=a.measured_bed_height_m),
                  laws=reference["laws"], setup=reference["setup"],
                  reference=dict(recipe_file=os.path.abspath(a.recipe), recipe_toml=dump_toml(base),
                                 inputs=reference["inputs"]),
                  parameter=a.parameter, value=v_star, sd=v_sd, **unc, measured_bed_height_m=a.measured_bed_height_m,
                  log_slope=slope, seeds=seeds, evaluations=evals)
    return result


def main():
    a, target, what, spec, lo, hi = parse_arguments()
    base = reference_recipe(a.recipe)
    os.makedirs(a.out, exist_ok=True)
    seeds = [int(base["granulation"].get("seed", 1)) + k for k in range(a.seeds)]
    fit = search(a, base, seeds, target, what, lo, hi)
    evals, v_star, v_sd, slope, _ = fit
    result = calibration_record(a, spec, base, seeds, target, what, lo, hi, fit)
    json.dump(result, open(os.path.join(a.out, "calibration.json"), "w"), indent=1)
    unc = result["parameters"][0]
    slope_note = f"d ln {what.split()[0]} / d ln {a.parameter} = {slope:.3f}"
    if len(seeds) > 1:
        spread = (f"+- {v_sd:.2g} (seed-to-seed standard deviation, n - 1, through the fitted slope {slope_note}); "
                  f"standard error of the mean over {len(seeds)} seeds {unc['se']:.2g}, 95 % interval "
                  f"{unc['ci95'][0]:.4g} to {unc['ci95'][1]:.4g} (Student t {unc['t975']:.3f}, {len(seeds) - 1} dof)")
    else:
        spread = f"(one seed: no spread; use --seeds 2 or more for an uncertainty; fitted slope {slope_note})"
    if not unc["within_plausible"]:
        print(f"calibrate: warning: {a.parameter} = {v_star:.4g} lies outside its physically plausible range "
              f"{spec['plausible'][0]:g}-{spec['plausible'][1]:g} ({spec['plausible_source']}): the calibration "
              "absorbs a mechanism the model lacks", file=sys.stderr)
    print(f"{a.parameter} = {v_star:.4g} {spread}; {result['status']} after {len(evals)} evaluations; "
          f"{os.path.join(a.out, 'calibration.json')}")

if __name__ == "__main__":
    run_main(main, "sinterbed calibrate")
