#!/usr/bin/python3
"""The runs and the table behind `sinterbed predict` (the C++ front end has already checked the
calibration against each blend and written each blend's run recipe).

  python3 -m validation.predict --sinterbed BIN --out DIR --calibration CAL --seeds N --threads T
                               --velocities U1 U2 ... --blend NAME RECIPE [--blend NAME RECIPE ...]

Per blend: `sinterbed run RECIPE --seeds N` packs N beds (OUT/blends/NAME/runs/seed-K) and runs
the coupled flow at the recipe's velocity; then the flow is rerun on each bed at every velocity of
the curve (OUT/blends/NAME/curve/seed-K/U). Per bed, Forchheimer's dP/L = a U + c rho U^2 is fitted
through the curve (rho each case's gas density), read at the set point's gas (b = c rho) and
solved for the 1000 mm H2O set point over the pot's 535 mm: the set-point
velocity, the flow through the pot's cross-section and the JPU; the exponent n of dP ~ U^n is the
least-squares slope of ln dP on ln U over the curve. The answer per blend is the mean over seeds
with the sample standard deviation. A run or curve folder an earlier call left is reused only when
it was made from the same recipe text (which holds the calibrated values) and arguments
(validation/run_inputs.py). Writes prediction.json, prediction.md and prediction.png."""
import argparse
import json
import math
import os
import subprocess
import sys

from .cli_errors import run_main
from .json_files import read_json
from .published import PUB
from .run_inputs import open_log, prepare_run, run_digest
from .seed_stats import spread
from .set_point import PA_PER_MM_H2O, forchheimer_fit_gas, jpu, power_exponent, set_point_of_law

POT_HEIGHT = PUB["bed_height_m"]  # the pot-grate test's bed, 535 mm
SET_POINT = PUB["set_point_Pa"]  # 1000 mm H2O


def sinterbed(a, args, log_path, state="new", note=None):
    os.makedirs(os.path.dirname(log_path), exist_ok=True)
    with open_log(log_path, args, state, note) as log:
        res = subprocess.run([a.sinterbed, *args], stdout=log, stderr=subprocess.STDOUT)
    if res.returncode != 0:
        sys.exit(f"predict: sinterbed {' '.join(args)} failed (log {log_path})")


def reusable(folder, recipe, args, done):
    """prepare_run for a run of the recipe file with these arguments: (state, note); an earlier
    prediction's folder is reused only for the same recipe text (the calibrated values are in it)
    and arguments."""
    with open(recipe) as f:
        text = f.read()
    return prepare_run(folder, run_digest(text, args), done, say=lambda m: print(f"   predict: {m}", flush=True))


def curve_case(a, recipe, bed, u, out):
    """The flow at velocity u on a packed bed: the flow summary of `sinterbed run --bed-file`."""
    summary = os.path.join(out, "summary.json")
    extra = ["--bed-file", bed, "--velocity", f"{u}"]
    state, note = reusable(out, recipe, extra, "summary.json")
    if state != "reuse":
        sinterbed(a, ["run", recipe, *extra, "-o", out], out + ".log", state, note)
    return read_json(summary, required=("flow",))["flow"]


def predict_bed(a, recipe, seed_dir, curve_dir):
    summary = read_json(os.path.join(seed_dir, "summary.json"), required=("bed", "flow"))
    bed = os.path.join(seed_dir, "bed", "bed.h5")
    cases = [curve_case(a, recipe, bed, u, os.path.join(curve_dir, f"U{u:g}")) for u in a.velocities]
    # each case at its own gas, read at the set point's (as the single run's set point is)
    fa, fc = forchheimer_fit_gas(cases)
    u, fa, fb = set_point_of_law(fa, fc, POT_HEIGHT, SET_POINT)
    # the flow through the pot the prediction stands for, not through the simulated column
    area = math.pi * a.pot_diameter_m ** 2 / 4
    return dict(velocity_m_s=u, flow_m3_per_min=60 * u * area, jpu=jpu(u, POT_HEIGHT, SET_POINT),
                exponent_n=power_exponent(cases), forchheimer=dict(a_Pa_s_per_m2=fa, b_Pa_s2_per_m3=fb),
                porosity_overall=summary["bed"]["porosity_overall"], porosity_core=summary["bed"]["porosity_core"],
                particles=summary["bed"]["particles"], bed_height_m=summary["bed"]["bed_height_m"],
                curve=[dict(velocity_m_s=c["superficial_velocity_m_per_s"],
                            gradient_Pa_per_m=c["dp_bed_Pa"] / c["bed_height_m"]) for c in cases])


# Where a calibrated parameter sits in a run's inputs (run.json "inputs"): the calibration's
# reference run was made at one value of it (the range's low end), the prediction's at the fitted
# one. The sphericity is a flow parameter and is not among the inputs.
CALIBRATED_INPUT = {"young_modulus_pa": ("material", "young_modulus_pa"),
                    "force_fraction": ("material", "adhesion", "force_fraction")}


def without_calibrated(inputs, cal):
    """The inputs with the calibration's own parameters taken out."""
    out = json.loads(json.dumps(inputs))
    for p in cal.get("parameters", []):
        *table, key = CALIBRATED_INPUT.get(p.get("name"), (None,))
        node = out
        for t in table:
            node = node.get(t) if isinstance(node, dict) else None
        if isinstance(node, dict):
            node.pop(key, None)
    return out


def is_reference(run_json, cal):
    """Whether a run packed the calibration's own reference blend and material (the calibrated
    parameters aside: they differ by construction)."""
    ref = without_calibrated(cal["reference"]["inputs"], cal)
    mine = without_calibrated(run_json.get("inputs", {}), cal)
    return json.dumps(mine, sort_keys=True) == json.dumps(ref, sort_keys=True)


def predict_blend(a, cal, name, recipe):
    base = os.path.join(a.out, "blends", name)
    runs = os.path.join(base, "runs")
    state, note = reusable(runs, recipe, ["--seeds", str(a.seeds)], "seeds.json")
    if state != "reuse":
        sinterbed(a, ["run", recipe, "--seeds", str(a.seeds), "-o", runs, "--threads", str(a.threads)],
                  os.path.join(base, "run.log"), state, note)
    beds = [predict_bed(a, recipe, os.path.join(runs, f"seed-{k}"), os.path.join(base, "curve", f"seed-{k}"))
            for k in range(1, a.seeds + 1)]
    run_json = read_json(os.path.join(runs, "seed-1", "run.json"), required=("inputs",))
    stats = {q: spread([b[q] for b in beds]) for q in
             ("velocity_m_s", "flow_m3_per_min", "jpu", "exponent_n", "porosity_overall", "porosity_core")}
    return dict(name=name, recipe=recipe, reference_blend=is_reference(run_json, cal),
                blend=run_json.get("blend"), material=run_json["inputs"].get("material", {}).get("name", run_json.get("material")),
                sauter_mean_packed_m=run_json["inputs"].get("sauter_mean_packed_m"), stats=stats, seeds=beds)


def measured_reference(cal):
    """The reference blend's measured JPU and set-point velocity, where the calibration's target says."""
    t = cal["target"]
    if t["kind"] == "jpu":
        j = t["value"]
        return dict(jpu=j, velocity_m_s=j / 60 / (POT_HEIGHT * 1e3 / (SET_POINT / PA_PER_MM_H2O)) ** 0.6)
    return None


def plus_minus(stat, f):
    """'mean ± sd' in format f; one seed has no spread, so its sd is left out."""
    sd = stat.get("sd")
    return f.format(stat["mean"]) + ("" if sd is None else f" ± {f.format(sd)}")


def table(blends, cal, pot_diameter_m):
    meas = measured_reference(cal)
    rows = ["| blend | material | Sauter mean (mm) | porosity | set-point velocity (m/s) | "
            f"flow through the {1e3 * pot_diameter_m:g} mm pot (m3/min) | JPU | n | measured JPU |",
            "|---|---|---|---|---|---|---|---|---|"]
    for b in blends:
        s = b["stats"]
        pm = lambda q, f: plus_minus(s[q], f)  # noqa: E731
        m = f"{meas['jpu']:.1f}" if (meas and b["reference_blend"]) else ""
        rows.append(f"| {b['name']} | {b['material']} | {1e3 * (b['sauter_mean_packed_m'] or float('nan')):.3f} | "
                    f"{pm('porosity_overall', '{:.4f}')} | {pm('velocity_m_s', '{:.3f}')} | "
                    f"{pm('flow_m3_per_min', '{:.4f}')} | {pm('jpu', '{:.1f}')} | {pm('exponent_n', '{:.2f}')} | {m} |")
    return "\n".join(rows)


def figure(blends, cal, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
    names = [b["name"] for b in blends]
    ax1.bar(names, [b["stats"]["jpu"]["mean"] for b in blends], yerr=[b["stats"]["jpu"]["sd"] or 0.0 for b in blends],
            capsize=4, color="tab:blue", label="predicted (mean ± sd over seeds)")
    meas = measured_reference(cal)
    for k, b in enumerate(blends):
        if meas and b["reference_blend"]:
            ax1.plot([k], [meas["jpu"]], "r*", ms=14, label="measured (reference blend)")
    ax1.set_ylabel("JPU at 1000 mm H2O over 535 mm")
    ax1.set_title("Permeability per blend")
    ax1.legend(loc="lower right", fontsize=8)
    for b in blends:
        for k, bed in enumerate(b["seeds"]):
            us = [c["velocity_m_s"] for c in bed["curve"]]
            ax2.loglog(us, [c["gradient_Pa_per_m"] * POT_HEIGHT for c in bed["curve"]], "o-", ms=3,
                       color=f"C{names.index(b['name']) % 10}", label=b["name"] if k == 0 else None, alpha=0.7)
    ax2.axhline(SET_POINT, color="k", ls="--", lw=1, label="1000 mm H2O")
    ax2.set_xlabel("superficial velocity (m/s)")
    ax2.set_ylabel("dP over 535 mm (Pa)")
    ax2.set_title("dP(U), every seed")
    ax2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sinterbed", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--calibration", required=True)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--velocities", type=float, nargs="+", required=True)
    ap.add_argument("--pot-diameter-m", type=float, default=PUB["pot_diameter_m"],
                    help="the pot the flow is given for (the pot-grate study's, 140 mm, by default)")
    ap.add_argument("--blend", nargs=2, action="append", metavar=("NAME", "RECIPE"), required=True)
    a = ap.parse_args()
    if len(a.velocities) < 3:
        sys.exit("predict: --velocities: 3 or more velocities fix the dP(U) curve")
    cal = read_json(a.calibration, required=("parameters", "target", "reference", "laws"))
    blends = []
    for name, recipe in a.blend:
        print(f"== blend {name}: {a.seeds} seeds, dP(U) at {', '.join(f'{u:g}' for u in a.velocities)} m/s", flush=True)
        blends.append(predict_blend(a, cal, name, recipe))
        s = blends[-1]["stats"]
        print(f"   set point over 535 mm: {plus_minus(s['velocity_m_s'], '{:.3f}')} m/s, "
              f"JPU {plus_minus(s['jpu'], '{:.1f}')}, n = {s['exponent_n']['mean']:.2f}", flush=True)
    params = ", ".join(f"{p['name']} = {p['value']:.4g}"
                       + ("" if p.get("sd") is None else f" ± {p['sd']:.2g} (seed-to-seed sd)")
                       + (f", 95 % interval of the fit {p['ci95'][0]:.4g} to {p['ci95'][1]:.4g}" if p.get("ci95") else "")
                       + ("" if p.get("within_plausible", True) else
                          f", OUTSIDE its plausible {p['plausible'][0]:g}-{p['plausible'][1]:g}")
                       for p in cal["parameters"])
    result = dict(calibration=os.path.abspath(a.calibration), parameters=cal["parameters"], laws=cal["laws"],
                  setup=cal["setup"], set_point_Pa=SET_POINT, pot_height_m=POT_HEIGHT, pot_diameter_m=a.pot_diameter_m, seeds=a.seeds,
                  velocities_m_s=a.velocities, blends=blends)
    with open(os.path.join(a.out, "prediction.json"), "w") as f:
        json.dump(result, f, indent=1)
    figure(blends, cal, os.path.join(a.out, "prediction.png"))
    md = (f"# Prediction at the pot's set point (1000 mm H2O over {1e3 * POT_HEIGHT:.0f} mm)\n\n"
          f"Calibration: {os.path.abspath(a.calibration)} ({params}; laws {cal['laws']}).\n"
          f"Mean ± sample sd over {a.seeds} seeds per blend; the set point is Forchheimer's law fitted through "
          f"the flow at {', '.join(f'{u:g}' for u in a.velocities)} m/s on each bed, solved for 1000 mm H2O over "
          f"{1e3 * POT_HEIGHT:.0f} mm; n is the slope of ln dP on ln U over the same velocities (the JPU's "
          "definition assumes 1/0.6 = 1.67).\n\n" + table(blends, cal, a.pot_diameter_m) + "\n\n![prediction](prediction.png)\n")
    with open(os.path.join(a.out, "prediction.md"), "w") as f:
        f.write(md)
    print(table(blends, cal, a.pot_diameter_m))
    print(f"prediction in {os.path.join(a.out, 'prediction.md')}")


if __name__ == "__main__":
    run_main(main, "sinterbed predict")
