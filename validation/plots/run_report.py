#!/usr/bin/python3
"""The report of a `sinterbed run` output folder (what `sinterbed report OUTDIR` runs):
  summary.json      every headline number of the run in one file (inputs, bed, flow, times)
  report.md         the same for a person, with the published numbers beside ours when the
                    run is the pot-grate study's base case
  pressure.png      area-mean pressure along the pot height, bed ends marked
  porosity.png      radial (from the wall) and axial porosity profiles of the DEM bed
  sizes.png         requested (pack recipe's sieve table) versus sampled size distribution
    run_report.py OUTDIR
"""
import csv
import json
import math
import os
import sys
import tomllib

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
out = sys.argv[1]
flow = json.load(open(os.path.join(out, "case/postProcessing/potGrate/summary.json")))
run = json.load(open(os.path.join(out, "run.json"))) if os.path.exists(os.path.join(out, "run.json")) else {}
timings = json.load(open(os.path.join(out, "timings.json"))) if os.path.exists(os.path.join(out, "timings.json")) else {}
published = json.load(open(os.path.join(HERE, "..", "reference", "pot_grate_study.json")))

# ---- pressure along the pot
rows = list(csv.reader(line for line in open(os.path.join(out, "case/postProcessing/potGrate/axialProfile.csv"))
                       if not line.startswith("#")))[1:]
z = np.array([float(r[0]) for r in rows])
p = np.array([float(r[1]) for r in rows])
alpha = np.array([float(r[2]) for r in rows])
fig, ax = plt.subplots(1, 2, figsize=(9, 5), sharey=True)
ax[0].plot(p, z * 1e3, "o-", ms=3)
ax[0].set_xlabel("pressure (gauge) [Pa]")
ax[0].set_ylabel("height above the grid [mm]")
for zz, lab in ((flow["bed_bottom_m"], "grid"), (flow["bed_top_m"], "bed top")):
    for a in ax:
        a.axhline(zz * 1e3, color="grey", ls="--", lw=0.8)
    ax[0].text(ax[0].get_xlim()[0], zz * 1e3, " " + lab, va="bottom", fontsize=8)
ax[0].set_title(f"bed dP = {flow['dp_bed_Pa']:.0f} Pa at Us = {flow['superficial_velocity_m_per_s']:.3f} m/s")
ax[1].plot(alpha, z * 1e3, "s-", ms=3, color="C1")
ax[1].set_xlabel("cell-layer fluid fraction (CFD)")
ax[1].set_title(f"{flow['jpu']:.1f} JPU")
fig.tight_layout()
fig.savefig(os.path.join(out, "pressure.png"), dpi=110)
plt.close(fig)

# ---- porosity profiles of the DEM bed
with h5py.File(os.path.join(out, "bed/bed.h5"), "r") as f:
    radial = f["/report/radial_porosity"][...]
    axial = f["/report/axial_porosity"][...]
    radius = f["/particles/radius"][...]
    rep = dict(f["/report"].attrs)
    pack_recipe_text = f.attrs["recipe"]
    if isinstance(pack_recipe_text, bytes):
        pack_recipe_text = pack_recipe_text.decode()
overall, core = float(rep["porosity_overall"]), float(rep["porosity_core"])
fig, ax = plt.subplots(1, 2, figsize=(10, 4.5))
ax[0].plot(radial[:, 0] * 1e3, radial[:, 1], "-")
ax[0].set_xlabel("distance from the wall [mm]")
ax[0].set_ylabel("porosity")
ax[0].set_title(f"radial profile (core {core:.3f}, overall {overall:.3f})")
ax[1].plot(axial[:, 1], axial[:, 0] * 1e3, "-")
ax[1].set_xlabel("porosity")
ax[1].set_ylabel("height [mm]")
ax[1].set_title("axial profile")
for a in ax:
    a.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(os.path.join(out, "porosity.png"), dpi=110)
plt.close(fig)

# ---- requested versus sampled sizes, cumulative mass % passing
d = 2e3 * radius  # mm
order = np.argsort(d)
passing = 100 * np.cumsum(d[order] ** 3) / np.sum(d ** 3)
sauter_sample = np.sum(d ** 3) / np.sum(d ** 2)
pack = tomllib.loads(pack_recipe_text)
fig, ax = plt.subplots(figsize=(6.5, 4.5))
ax.plot(d[order], passing, "-", label=f"sampled ({len(d)} particles)")
sieve = pack.get("particles", {}).get("sieve")
if sieve:
    law = pack["particles"].get("within_class", "number-log-uniform")
    classes = sorted(sieve, key=lambda c: c["lower"])
    xs, ys, acc = [], [], 0.0
    for c in classes:
        a, b, m = 1e3 * c["lower"], 1e3 * c["upper"], 100 * c["mass_fraction"]
        grid = np.geomspace(a, b, 30)
        if law == "mass-log-uniform":     # mass spread evenly in log d
            share = np.log(grid / a) / math.log(b / a)
        else:                             # number spread evenly in log d: mass ~ d^3
            share = (grid ** 3 - a ** 3) / (b ** 3 - a ** 3)
        xs += list(grid)
        ys += list(acc + m * share)
        acc += m
    ax.plot(xs, ys, "--", label=f"requested (sieve table, {law} within classes)")
    for c in classes:
        ax.axvline(1e3 * c["upper"], color="grey", lw=0.5)
else:
    ax.axvline(1e3 * pack["particles"]["diameter"], color="C1", ls="--", label="requested (monodisperse)")
ax.set_xscale("log")
ax.set_xlabel("particle diameter [mm]")
ax.set_ylabel("cumulative mass % passing")
ax.set_title(f"size distribution: sampled Sauter mean {sauter_sample:.3f} mm")
ax.legend(fontsize=8)
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(os.path.join(out, "sizes.png"), dpi=110)
plt.close(fig)

# ---- summary.json and report.md
summary = {
    "inputs": run,
    "bed": {
        "particles": int(len(d)),
        "bed_height_m": float(rep["bed_height"]),
        "porosity_overall": overall,
        "porosity_core": core,
        "sauter_mean_sampled_m": sauter_sample * 1e-3,
        "coordination_number": float(rep.get("coordination_number", float("nan"))),
        # mean overlap of the touching pairs over the mean diameter (pack report's "overlap mean")
        "overlap_mean_of_d": float(rep.get("mean_overlap", float("nan")) / rep["mean_diameter"]),
        # fines that joined a granule 4x their size or more (dem/README.md "Embedded fines")
        "embedded_fines": int(rep.get("embedded_fines", 0)),
        "embedded_fines_mass_kg": float(rep.get("embedded_fines_mass", 0.0)),
    },
    "flow": {k: flow[k] for k in ("dp_bed_Pa", "dp_bed_mmH2O", "dp_pot_Pa", "superficial_velocity_m_per_s",
                                  "flow_m3_per_min", "jpu", "mean_bed_porosity") if k in flow},
    "seconds": timings,
}
# The pot is filled to its nominal height; a poured bed of 10 mm granules ends a few mm off it
# (73-84 mm for an 80 mm fill over three seeds), which moves dP by as much. The gradient times
# the fill height takes that out: what the pot filled to its rim would show.
if run.get("fill_height_m") and rep["bed_height"] > 0 and "dp_bed_Pa" in flow:
    summary["flow"]["dp_at_fill_height_Pa"] = flow["dp_bed_Pa"] * run["fill_height_m"] / float(rep["bed_height"])
bc = published["base_case"]
# The study's base case is the base blend at 0.68 m/s (its measured set point); its DEM-CFD point
# belongs to one set of inputs only, so it is set beside a run with those inputs and no other.
is_base_case = run.get("blend") == bc["blend"] and abs(run.get("velocity_m_s", 0) - bc["velocity_m_s"]) < 1e-9 \
    and not run.get("suction", False)


def pack_inputs(pack):
    """(E of the granule material, force fraction of the granule pair or 0, normal law) of a pack recipe."""
    mat = pack.get("particles", {}).get("material")
    E = next((m.get("youngs_modulus") for m in pack.get("materials", []) if m.get("name") == mat), None)
    pp = next((i for i in pack.get("interactions", [])
               if i.get("pairs", "particle-particle") == "particle-particle" and i.get("materials") == [mat, mat]), {})
    ff = pp.get("adhesion_params", {}).get("force_fraction", 0.0) if pp.get("adhesion") == "force-fraction" else 0.0
    return E, ff, pp.get("normal", "?")


E_run, ff_run, law_run = pack_inputs(pack)
model_inputs = dict(E=bc["model_inputs"]["E_Pa"], ff=bc["model_inputs"]["force_fraction"], cut=bc["model_inputs"]["cut_m"],
                    D=bc["column"]["diameter_m"], H=bc["column"]["height_m"])
same_as_model = is_base_case and E_run is not None and abs(E_run / model_inputs["E"] - 1) < 1e-9 \
    and abs(ff_run - model_inputs["ff"]) < 1e-12 and abs(run.get("cut_m", 0) - model_inputs["cut"]) < 1e-12 \
    and abs(run.get("pot_diameter_m", 0) - model_inputs["D"]) < 1e-9 \
    and abs(run.get("fill_height_m", 0) - model_inputs["H"]) < 1e-9
if is_base_case:
    # The measured 9806 Pa is the 535 mm pot's: set against this bed per metre of bed, not as is.
    H_pot = published["bed_height_m"]
    h_run = run.get("fill_height_m") if "dp_at_fill_height_Pa" in summary["flow"] else float(rep["bed_height"])
    dp_run = summary["flow"].get("dp_at_fill_height_Pa", flow["dp_bed_Pa"])
    grad, grad_meas = dp_run / h_run, bc["measured_Pa"] / H_pot
    summary["published"] = {
        "measured_set_point_Pa": bc["measured_Pa"], "measured_bed_height_m": H_pot,
        "measured_gradient_Pa_per_m": grad_meas, "ours_gradient_Pa_per_m": grad,
        "ours_vs_measured_gradient_percent": 100 * (grad / grad_meas - 1),
    }
    if same_as_model:
        summary["published"].update({"model_Pa": bc["model_Pa"], "model_note": bc["model_note"],
                                     "ours_vs_model_percent": 100 * (dp_run / bc["model_Pa"] - 1)})
json.dump(summary, open(os.path.join(out, "summary.json"), "w"), indent=2)

lines = [f"# sinterbed run: {run.get('recipe', out)}", ""]
if run:
    cut = run.get("cut_m", 0)
    lines += [f"Blend **{run.get('blend', '?')}**, material **{run.get('material', '?')}**, "
              + (f"size distribution truncated below {cut*1e3:g} mm" if cut else "full size distribution")
              + f", coarse graining {run.get('coarse_graining', 1):g}; pot {run.get('pot_diameter_m', 0)*1e3:g} mm.", ""]
lines += ["| quantity | value |", "|---|---|",
          f"| particles | {len(d):,} |",
          f"| fines embedded in larger granules | {summary['bed']['embedded_fines']:,} "
          f"({1e3 * summary['bed']['embedded_fines_mass_kg']:.3g} g) |",
          f"| bed height | {rep['bed_height']*1e3:.1f} mm |",
          f"| porosity (whole bed / core) | {overall:.4f} / {core:.4f} |",
          f"| Sauter mean (sampled) | {sauter_sample:.3f} mm |",
          f"| bed pressure drop | {flow['dp_bed_Pa']:.0f} Pa ({flow['dp_bed_mmH2O']:.1f} mm H2O) |",
          f"| superficial velocity | {flow['superficial_velocity_m_per_s']:.4f} m/s |",
          f"| air flow | {flow['flow_m3_per_min']:.5f} m3/min |",
          f"| JPU formula at this flow (the pot-grate index is read at the 1000 mm H2O set point) | {flow['jpu']:.2f} |"]
if "dp_at_fill_height_Pa" in summary["flow"]:
    lines.insert(lines.index(next(l for l in lines if l.startswith("| bed pressure drop |"))) + 1,
                 f"| bed pressure drop scaled to the fill height ({run['fill_height_m']*1e3:g} mm) "
                 f"| {summary['flow']['dp_at_fill_height_Pa']:.0f} Pa |")
for k, v in timings.items():
    lines.append(f"| time: {k.replace('_seconds', '')} | {v:.1f} s |")
if is_base_case:
    pub = summary["published"]
    lines += ["", "## Against the pot-grate study (base blend at 0.68 m/s)", "",
              "| | bed | dP (Pa) | dP per metre of bed (Pa/m) | ours vs it |", "|---|---|---|---|---|",
              f"| measured set point | {1e3 * pub['measured_bed_height_m']:.0f} mm pot | {bc['measured_Pa']:,} "
              f"| {pub['measured_gradient_Pa_per_m']:,.0f} | {pub['ours_vs_measured_gradient_percent']:+.1f} % per metre |"]
    if same_as_model:
        lines.append(f"| published DEM-CFD model ({bc['model_note']}) | {1e3 * model_inputs['D']:g} x "
                     f"{1e3 * model_inputs['H']:g} mm column | {bc['model_Pa']:,} | "
                     f"{bc['model_Pa'] / model_inputs['H']:,.0f} | {pub['ours_vs_model_percent']:+.1f} % |")
    lines.append(f"| sinterbed ({law_run} contact, E {E_run:g} Pa, force fraction {ff_run:g}) "
                 f"| {run.get('pot_diameter_m', 0) * 1e3:g} x {h_run * 1e3:.0f} mm | {dp_run:.0f} | "
                 f"{pub['ours_gradient_Pa_per_m']:,.0f} | |")
    if not same_as_model:
        lines += ["", f"The published DEM-CFD point ({bc['model_Pa']:,} Pa: {bc['model_note']}, in the "
                  f"{1e3 * model_inputs['D']:g} x {1e3 * model_inputs['H']:g} mm column) is for other inputs than this "
                  "run's, so it is not compared."]
lines += ["", "![pressure](pressure.png)", "![porosity](porosity.png)", "![sizes](sizes.png)", ""]
open(os.path.join(out, "report.md"), "w").write("\n".join(lines))
print("\n".join(l for l in lines if not l.startswith("![")))
print("report:", os.path.join(out, "report.md"), "| plots:",
      ", ".join(os.path.join(out, n) for n in ("pressure.png", "porosity.png", "sizes.png")))
