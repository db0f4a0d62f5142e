#!/usr/bin/python3
"""The validation suite (what `sinterbed validate` runs).

  validate.py glass-beads|calibration|all --sinterbed BIN --out DIR [--full] [--seeds N] [--threads N]
              [--only PART,...]

glass-beads  3 mm, 6 mm and the 75/25, 50/50, 25/75 mixtures (by mass), each poured with
             several seeds, run at the published air velocity (answer: pressure drop), at the
             other reading of the published 3/6 mm velocities, and at the 1000 mm H2O set
             point (answer: flow, JPU); beside them: measured, the published DEM-CFD result,
             Ergun and Eisfeld-Schnitzlein at the simulated porosity. Plus the flask check:
             3 mm and 6 mm beads poured into the 60 mm flask against 1.54 / 1.51 g/cm3.
calibration  the base-case sinter mixture: Young's-modulus sweep, adhesion force-fraction
             sweep, full versus 0.5 mm-truncated size distribution, each point with its
             granule count, porosity and pressure drop beside the published prediction.

Default (the CI suite): reduced columns and one or two seeds, asserting physics (ordering of
the bead beds, Ergun within 5 %, monotonic fall of the pressure drop with E, full PSD above
truncated). --full: the published geometry (140 mm pot, 535 mm beds; 70 x 200 mm column).
--only runs a part of a suite (to spread the full suite over several calls; runs already
in DIR are reused): bed names 3mm, 6mm, 75/25, 50/50, 25/75 and flask for glass-beads;
young, force-fraction, psd, recovery for calibration. Checks across beds need all five beds.
Writes DIR/results.json, DIR/report.md, DIR/report.html and PNG plots; exits non-zero when
an assertion fails.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import bead_recipe  # noqa: E402
import calibrate  # noqa: E402

PUB = json.load(open(os.path.join(HERE, "reference", "pot_grate_study.json")))
SET_POINT = PUB["set_point_Pa"]
GLASS_RHO = bead_recipe.RHO
failures = []
lines = []  # report.md


def say(s=""):
    print(s, flush=True)
    lines.append(s)


def check(label, ok, detail):
    say(f"- {'ok' if ok else '**FAIL**'} {label}: {detail}")
    if not ok:
        failures.append(label)


def ergun(us, eps, d, mu, rho):
    return 150 * mu * (1 - eps) ** 2 * us / (eps ** 3 * d * d) + 1.75 * rho * (1 - eps) * us * us / (eps ** 3 * d)


def eisfeld_schnitzlein(us, eps, d, D, mu, rho):
    """Eisfeld & Schnitzlein (2001), spheres: K1 = 154, k1 = 1.15, k2 = 0.87 (wall-corrected Ergun)."""
    re = rho * us * d / mu
    aw = 1 + 2 / (3 * (D / d) * (1 - eps))
    bw = (1.15 * (d / D) ** 2 + 0.87) ** 2
    psi = 154 * aw ** 2 * (1 - eps) ** 2 / (re * eps ** 3) + aw * (1 - eps) / (bw * eps ** 3)
    return psi * rho * us * us / d


def air(T=293.15, p=101325.0):
    mu = 1.716e-5 * (T / 273.15) ** 1.5 * (273.15 + 110.4) / (T + 110.4)  # Sutherland
    return mu, p / (287.05 * T)


class Runner:
    def __init__(self, a):
        self.a = a
        os.makedirs(a.out, exist_ok=True)

    def run(self, args, log, may_fail=False):
        """Run sinterbed; a failure ends the suite unless the caller reports it itself (may_fail)."""
        t0 = time.time()
        with open(log, "w") as f:
            res = subprocess.run([self.a.sinterbed, *map(str, args)], stdout=f, stderr=subprocess.STDOUT)
        if res.returncode != 0 and not may_fail:
            sys.exit(f"FAIL: sinterbed {' '.join(map(str, args))} (log {log})")
        return time.time() - t0

    def pack(self, name, recipe_text):
        out = os.path.join(self.a.out, "beds", name)
        h5 = os.path.join(out, "bed.h5")
        if not os.path.exists(h5):
            os.makedirs(out, exist_ok=True)
            with open(os.path.join(out, "recipe.toml"), "w") as f:
                f.write(recipe_text)
            # --resume: a pack killed here before continues from its checkpoint
            self.run(["pack", os.path.join(out, "recipe.toml"), "-o", out, "-q", "--resume", "--threads", self.a.threads],
                     os.path.join(out, "log.pack"))
        import h5py
        with h5py.File(h5, "r") as f:
            rep = dict(f["/report"].attrs)
            r = f["/particles/radius"][...]
        d32 = float(((2 * r) ** 3).sum() / ((2 * r) ** 2).sum()) if len(r) else 0
        return h5, {"particles": int(len(r)), "porosity": float(rep["porosity_overall"]),
                    "porosity_core": float(rep["porosity_core"]), "bed_height_m": float(rep["bed_height"]),
                    "d32_m": d32}

    def flow(self, name, bed, D, *args):
        path = os.path.join(self.a.out, "cases", name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        self.run(["flow", "-o", path, "--bed-file", bed, "--diameter-mm", D * 1e3, "--freeboard-mm", 30, *args],
                 path + ".log")
        return json.load(open(os.path.join(path, "postProcessing/potGrate/summary.json")))


def mean_sd(xs):
    m = sum(xs) / len(xs)
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else 0.0
    return m, sd


# ----------------------------------------------------------------------------- glass beads
def velocity_readings():
    """Ergun at the porosities implied by the measured flask densities, for the 3/6 mm beds at
    both readings of the published velocities: as printed (3 mm 2.01, 6 mm 1.41 m/s) and swapped."""
    mu, rho = air()
    out = {}
    for bed, d, bulk in (("3mm", 3.00e-3, 1540), ("6mm", 5.94e-3, 1510)):
        eps = 1 - bulk / GLASS_RHO
        for reading, v in (("as printed", {"3mm": 2.01, "6mm": 1.41}[bed]), ("swapped", {"3mm": 1.41, "6mm": 2.01}[bed])):
            out[(bed, reading)] = (v, eps, ergun(v, eps, d, mu, rho) * PUB["bed_height_m"])
    return out


def glass_beads(R, a):
    full = a.full
    D = 0.140 if full else 0.070
    H = PUB["bed_height_m"] if full else 0.150
    seeds = a.seeds or (3 if full else 1)
    mu, rho = air()
    say("## Glass beads")
    say()
    say(f"Pot {D * 1e3:g} mm (the published D/d = 47 and 24 give 141 and 143 mm; 140 mm taken), bed "
        f"{H * 1e3:g} mm{'' if full else ' (reduced CI geometry; the published beds are 535 mm in a 140 mm pot)'}, "
        f"{seeds} seed(s) per bed. Glass 2500 kg/m3, E = 1e7 Pa; friction and restitution as published "
        "(mixtures: mass-weighted).")
    say()
    say("### The published velocities")
    say()
    say("Every measured value in the published table is the 1000 mm H2O set point over the 535 mm bed. "
        "Ergun at the porosities the measured flask densities imply (3 mm: 0.384, 6 mm: 0.396):")
    say()
    say("| bed | reading | velocity (m/s) | Ergun dP (Pa) | / 9806 Pa |")
    say("|---|---|---|---|---|")
    readings = velocity_readings()
    for (bed, reading), (v, eps, dp) in readings.items():
        say(f"| {bed} | {reading} | {v:.2f} | {dp:,.0f} | {dp / SET_POINT:.2f} |")
    say()
    say("As printed, the 3 mm bed would need twice and the 6 mm bed 0.4 times the set point: the table is not "
        "self-consistent as printed; with the two velocities swapped they land at 0.98 and 0.81 of it. "
        "The mixtures' velocities (1.30-1.44 m/s) lie between, as either reading allows. The suite runs every bed at "
        "both readings and compares with the measured value only where a reading is self-consistent (Ergun within "
        "25 % of the set point).")
    say()
    beds = [b for b in PUB["glass_beads"]["beds"] if wanted(b["bed"])]
    results = []
    for b in beds:
        x3 = b["mass_fraction_3mm"]
        v_pub = b["velocity_m_s"]
        v_alt = {"3mm": 1.41, "6mm": 2.01}.get(b["bed"], v_pub)
        rows = []
        for seed in range(1, seeds + 1):
            name = f"glass_{b['bed'].replace('/', '_')}_D{D * 1e3:g}_H{H * 1e3:g}_s{seed}"
            h5, bed = R.pack(name, bead_recipe.recipe(x3, D, H, 1000 + seed))
            cells = max(bed["d32_m"] * 1.5, D / 12)
            s_pub = R.flow(name + "_v", h5, D, "--velocity", v_pub, "--cell-size-mm", round(cells * 1e3, 2))
            s_alt = s_pub if v_alt == v_pub else R.flow(name + "_valt", h5, D, "--velocity", v_alt,
                                                        "--cell-size-mm", round(cells * 1e3, 2))
            s_set = R.flow(name + "_set", h5, D, "--drive", "suction", "--cell-size-mm", round(cells * 1e3, 2))
            rows.append(dict(seed=seed, bed=bed, h5=h5, pub=s_pub, alt=s_alt, set=s_set))
        results.append(dict(spec=b, v_alt=v_alt, rows=rows))

    say("### Beds (mean +- sd over seeds)")
    say()
    say("| bed | particles | porosity | U (m/s) | dP sinterbed (Pa) | Ergun at sim. eps | dev | Eisfeld-Schnitzlein | dev "
        "| measured | dev | published DEM-CFD | flow at set point (m3/min) | JPU |")
    say("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    scale = PUB["bed_height_m"]
    summary = []
    for res in results:
        b = res["spec"]
        eps_m, eps_sd = mean_sd([r["bed"]["porosity"] for r in res["rows"]])
        n_m, _ = mean_sd([r["bed"]["particles"] for r in res["rows"]])
        d32 = res["rows"][0]["bed"]["d32_m"]
        for key, v in (("pub", b["velocity_m_s"]), ("alt", res["v_alt"])):
            if key == "alt" and res["v_alt"] == b["velocity_m_s"]:
                continue
            dps = [r[key]["dp_bed_Pa"] / r[key]["bed_height_m"] for r in res["rows"]]  # Pa/m
            g_m, g_sd = mean_sd(dps)
            e = ergun(v, eps_m, d32, mu, rho)
            es = eisfeld_schnitzlein(v, eps_m, d32, D, mu, rho)
            dp_m, dp_sd = g_m * scale, g_sd * scale  # over the published 535 mm bed
            consistent = abs(ergun(v, 1 - (1540 if b['mass_fraction_3mm'] >= 0.5 else 1510) / GLASS_RHO, d32, mu, rho)
                             * scale / SET_POINT - 1) < 0.25
            meas = f"{b['measured_Pa']}" if consistent else f"({b['measured_Pa']})"
            dev_meas = f"{100 * (dp_m / b['measured_Pa'] - 1):+.1f} %" if consistent else "n/a (reading not self-consistent)"
            flow_m, _ = mean_sd([r["set"]["flow_m3_per_min"] for r in res["rows"]])
            jpu_m, jpu_sd = mean_sd([r["set"]["jpu"] for r in res["rows"]])
            say(f"| {b['bed']} | {n_m:,.0f} | {eps_m:.4f} +- {eps_sd:.4f} | {v:.2f}{'' if key == 'pub' else ' (swapped)'} "
                f"| {dp_m:,.0f} +- {dp_sd:,.0f} | {e * scale:,.0f} | {100 * (g_m / e - 1):+.1f} % | {es * scale:,.0f} "
                f"| {100 * (g_m / es - 1):+.1f} % | {meas} | {dev_meas} | {b['model_Pa'] if key == 'pub' else ''} "
                f"| {flow_m:.3f} | {jpu_m:.1f} +- {jpu_sd:.1f} |")
            summary.append(dict(bed=b["bed"], reading=key, velocity=v, eps=eps_m, eps_sd=eps_sd, grad=g_m, grad_sd=g_sd,
                                ergun=e, es=es, d32=d32, x3=b["mass_fraction_3mm"], consistent=consistent,
                                measured=b["measured_Pa"], model=b["model_Pa"], jpu=jpu_m))
    say()
    say(f"Pressure drops are the simulated gradient times the published 535 mm bed height"
        f"{'' if full else ' (the reduced beds are shorter)'}. Eisfeld-Schnitzlein sits below Ergun at these particle "
        "Reynolds numbers (Re_p 200-800) because its inertial coefficient (1/B_w^2 = 1/0.87^2 with the wall term) "
        "replaces Ergun's 1.75 by about 1.3 and its wall factor A_w lowers the resistance near the wall; the "
        "Gidaspow drag of the solver is Ergun's equation in its dense branch, so sinterbed follows Ergun.")
    say()
    for s in summary:
        check(f"{s['bed']} at {s['velocity']:.2f} m/s: within 5 % of Ergun at the simulated porosity",
              abs(s["grad"] / s["ergun"] - 1) < 0.05, f"{100 * (s['grad'] / s['ergun'] - 1):+.2f} %")
    # ordering at one common velocity: the finer the bed (larger 3 mm share), the higher the drop
    common = [s for s in summary if s["reading"] == "pub"]
    at = 1.41
    by_x = sorted(common, key=lambda s: s["x3"])
    scaled = [(s["x3"], s["grad"] * ergun(at, s["eps"], s["d32"], mu, rho) / s["ergun"]) for s in by_x]
    if len(by_x) == len(PUB["glass_beads"]["beds"]):
        check("bead beds ordered: the pressure gradient at 1.41 m/s rises with the 3 mm share",
              all(b2 > b1 for (_, b1), (_, b2) in zip(scaled, scaled[1:])),
              ", ".join(f"{100 * x:g} % 3 mm: {g:,.0f} Pa/m" for x, g in scaled))
    for s in summary:
        if s["consistent"] and full:
            check(f"{s['bed']} at {s['velocity']:.2f} m/s: within 10 % of the measured set point",
                  abs(s["grad"] * scale / s["measured"] - 1) < 0.10, f"{100 * (s['grad'] * scale / s['measured'] - 1):+.1f} %")
    if summary:
        plot_glass(summary, results, D, mu, rho, scale)
        plot_profiles(results)
    if wanted("flask"):
        flask(R, a)
    return summary


def flask(R, a):
    say()
    say("### Flask bulk density (60 mm flask)")
    say()
    say("| beads | particles | porosity | bulk density (kg/m3) | measured | dev |")
    say("|---|---|---|---|---|---|")
    H = 0.150 if a.full else 0.060
    for bed, x3, meas in (("3mm", 1.0, 1540), ("6mm", 0.0, 1510)):
        _, b = R.pack(f"flask_{bed}_H{H * 1e3:g}", bead_recipe.recipe(x3, 0.060, H, 77))
        bulk = (1 - b["porosity"]) * GLASS_RHO
        say(f"| {bed} | {b['particles']:,} | {b['porosity']:.4f} | {bulk:.0f} | {meas} | {100 * (bulk / meas - 1):+.1f} % |")
        if a.full:
            check(f"flask {bed}: within 2 % of the measured bulk density", abs(bulk / meas - 1) < 0.02,
                  f"{100 * (bulk / meas - 1):+.1f} %")
    say()
    say("Bulk density = (1 - overall porosity) x 2500 kg/m3 (glass density assumed, the published one is garbled)."
        + ("" if a.full else " Reduced: 60 mm tall beds (their loose top and bottom layers weigh more)."))


def pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save_figure(fig, png):
    """Write a report figure into the output folder and close it."""
    fig.tight_layout()
    fig.savefig(os.path.join(A.out, png), dpi=110)
    pyplot().close(fig)


def plot_glass(summary, results, D, mu, rho, scale):
    plt = pyplot()
    import numpy as np
    fig, ax = plt.subplots(figsize=(7, 5))
    us = np.linspace(0.3, 2.5, 50)
    for k, s in enumerate([s for s in summary if s["reading"] == "pub"]):
        c = f"C{k}"
        ax.plot(us, [ergun(u, s["eps"], s["d32"], mu, rho) * scale for u in us], "-", color=c, lw=1,
                label=f"{s['bed']}: Ergun at eps {s['eps']:.3f}")
        ax.plot(us, [eisfeld_schnitzlein(u, s["eps"], s["d32"], D, mu, rho) * scale for u in us], ":", color=c, lw=1)
        pts = [t for t in summary if t["bed"] == s["bed"]]
        ax.errorbar([t["velocity"] for t in pts], [t["grad"] * scale for t in pts], yerr=[t["grad_sd"] * scale for t in pts],
                    fmt="o", color=c)
        ax.plot([s["velocity"]], [s["model"]], "x", color=c, ms=8)
    ax.axhline(SET_POINT, color="k", ls="--", lw=0.8, label="measured: 1000 mm H2O set point")
    ax.set_xlabel("superficial air velocity (m/s)")
    ax.set_ylabel("pressure drop over 535 mm (Pa)")
    ax.set_title("glass beads: o sinterbed, - Ergun, : Eisfeld-Schnitzlein, x published model", fontsize=9)
    ax.legend(fontsize=7)
    ax.set_yscale("log")
    ax.grid(alpha=0.3)
    save_figure(fig, "glass_dp_velocity.png")
    fig, axs = plt.subplots(1, 2, figsize=(10, 5))
    ax = axs[0]
    for s in summary:
        ax.plot(s["ergun"] * scale, s["grad"] * scale, "o" if s["reading"] == "pub" else "s", label=f"{s['bed']} {s['velocity']}")
    lim = [min(s["ergun"] for s in summary) * scale * 0.8, max(s["ergun"] for s in summary) * scale * 1.2]
    ax.plot(lim, lim, "k-", lw=0.8)
    ax.plot(lim, [l * 1.05 for l in lim], "k:", lw=0.8)
    ax.plot(lim, [l * 0.95 for l in lim], "k:", lw=0.8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("Ergun at the simulated porosity (Pa)")
    ax.set_ylabel("sinterbed (Pa)")
    ax.set_title("against Ergun (dotted: +-5 %)", fontsize=9)
    ax.legend(fontsize=7)
    ax = axs[1]
    for s in summary:
        ax.plot(s["measured"], s["grad"] * scale, "o" if s["consistent"] else "x",
                label=f"{s['bed']} {s['velocity']}" + ("" if s["consistent"] else " (reading not self-consistent)"))
    ax.plot(summary[0]["measured"], summary[0]["model"], "k^", label="published model, 3 mm")
    m = SET_POINT
    ax.axhline(m, color="k", lw=0.8)
    ax.axhspan(0.9 * m, 1.1 * m, color="grey", alpha=0.2, label="+-10 % of measured")
    ax.set_xlabel("measured (Pa): every bed is the 1000 mm H2O set point")
    ax.set_ylabel("sinterbed over 535 mm (Pa)")
    ax.set_title("against the measured set point", fontsize=9)
    ax.legend(fontsize=6)
    save_figure(fig, "glass_parity.png")
    say()
    say("![pressure drop against velocity](glass_dp_velocity.png) ![parity](glass_parity.png)")


def plot_profiles(results):
    """Radial and axial porosity profiles of every bead bed (first seed), from the packer's report."""
    import h5py
    fig, axs = pyplot().subplots(1, 2, figsize=(10, 4.5))
    for k, res in enumerate(results):
        with h5py.File(res["rows"][0]["h5"], "r") as f:
            rad = f["/report/radial_porosity"][...]
            axi = f["/report/axial_porosity"][...]
            dmean = float(f["/report"].attrs["mean_diameter"])
        label = res["spec"]["bed"]
        axs[0].plot(rad[:, 0] / dmean, rad[:, 1], "-", color=f"C{k}", lw=1, label=label)
        axs[1].plot(axi[:, 1], axi[:, 0] / dmean, "-", color=f"C{k}", lw=1, label=label)
    axs[0].set_xlabel("distance from the wall / mean diameter")
    axs[0].set_ylabel("porosity (annulus)")
    axs[0].set_title("radial profiles: first minimum about d/2 from the wall", fontsize=9)
    axs[1].set_xlabel("porosity (slab)")
    axs[1].set_ylabel("height / mean diameter")
    axs[1].set_title("axial profiles (grid at 0)", fontsize=9)
    for ax in axs:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    save_figure(fig, "glass_porosity_profiles.png")
    say()
    say("![porosity profiles](glass_porosity_profiles.png)")


def plot_sweep(png, xlabel, logx, series, published, x_ref, D, H):
    """A one-at-a-time study: pressure drop and granule count against the parameter, ours (one
    curve per (label, rows) in `series`) and the published model's, each relative to its own
    value at x_ref (our column and the published one differ in size, so the trends are compared,
    the absolute values are in the table)."""
    def at_ref(rows):
        return next((r for r in rows if abs(r[0] - x_ref) <= 1e-9 * max(1.0, x_ref)), None)

    def rel(rows, col):
        ref = at_ref(rows)
        return [(r[0], r[col] / ref[col]) for r in rows if ref and r[col] is not None]
    fig, axs = pyplot().subplots(1, 2, figsize=(10, 4.5))
    for label, ours in series:
        o_ref = at_ref(ours) or ours[0]
        ours_dp = [(r[0], r[1] / o_ref[1], r[2] / o_ref[1]) for r in ours]
        axs[0].errorbar([r[0] for r in ours_dp], [r[1] for r in ours_dp], yerr=[r[2] for r in ours_dp], fmt="o-",
                        label=f"sinterbed {label} ({D * 1e3:g} x {H * 1e3:g} mm; {o_ref[1]:,.0f} Pa at {o_ref[0]:.3g})")
        axs[1].plot([r[0] for r in ours], [r[3] / o_ref[3] for r in ours], "o-", label=f"sinterbed {label}")
    pub_dp = rel(published, 1)
    axs[0].plot([r[0] for r in pub_dp], [r[1] for r in pub_dp], "s--",
                label=f"published model (70 x 200 mm; {at_ref(published)[1]:,} Pa)")
    axs[0].set_ylabel(f"pressure drop / value at {x_ref:g}")
    pub_n = rel(published, 2)
    if pub_n:
        axs[1].plot([r[0] for r in pub_n], [r[1] for r in pub_n], "s--", label="published model")
    axs[1].set_ylabel(f"granule count / value at {x_ref:g}")
    for ax in axs:
        ax.set_xlabel(xlabel)
        if logx:
            ax.set_xscale("log")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    save_figure(fig, png)
    say()
    say(f"![{xlabel} sweep]({png})")


# ----------------------------------------------------------------------------- calibration
def base_case_recipe(R, name, E=None, ff=None, cut=0.5, seed=1, D=None, H=None, law=None):
    lines_ = ["[granulation]", 'blend = "base_case"', 'material = "base_case_sinter"', f"cut_mm = {cut}", f"seed = {seed}",
              "[pot]", f"diameter_mm = {D * 1e3:g}", f"bed_height_mm = {H * 1e3:g}", "[dem]"]
    if law is not None:
        lines_.append(f'normal_law = "{law}"')
    if E is not None:
        lines_.append(f"young_modulus_pa = {E:g}")
    if ff is not None:
        lines_.append(f"force_fraction = {ff:g}")
    lines_ += ["[flow]", 'drive = "velocity"', f"velocity_m_s = {PUB['base_case']['velocity_m_s']}"]
    path = os.path.join(R.a.out, "recipes", name + ".toml")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("\n".join(lines_) + "\n")
    return path


def run_base_case(R, name, **kw):
    name = f"D{kw['D'] * 1e3:g}_H{kw['H'] * 1e3:g}_{name}"  # cached per geometry
    out = os.path.join(R.a.out, "runs", name)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    if not os.path.exists(os.path.join(out, "summary.json")):
        R.run(["run", base_case_recipe(R, name, **kw), "-o", out, "--threads", R.a.threads], out + ".log")
    return json.load(open(os.path.join(out, "summary.json")))


def run_stats(runs):
    """Granule count, porosity and pressure drop (scaled to the fill height) over seeds: (mean, sd) each."""
    per_seed = [calibrate.dp_at_fill_height(r) for r in runs]
    return dict(n=mean_sd([r["bed"]["particles"] for r in runs]), eps=mean_sd([r["bed"]["porosity_overall"] for r in runs]),
                dp=mean_sd(per_seed), per_seed=per_seed)


# The two normal laws of the E study. The elastic one is the default of `sinterbed run`; the
# hysteretic one (Rocky's first normal model) keeps the pour's impact dents, which is what moves
# the porosity with E. Its stiff unloading branch (K/e^2, e = 0.1) needs a 12x smaller time step,
# so it runs with the size distribution cut at 1 mm (the smallest granule sets the step: 2.2x,
# and half the granules; the 0.5-1 mm class is 1.2 % of the mass), in the reduced suite on one
# seed at the ends of the published range. Measured in the 50 x 80 mm column, seed 1: cut 0.5
# and 1 mm give 461 / 412 Pa at 1e5 Pa and 260 / 205 Pa at 1e6 Pa (packs 639 s / 179 s at 1e5).
YOUNG_LAWS = (
    dict(law="linear-size", label="elastic (linear-size)", tag="", cut=0.5, reduced_seeds=None),
    dict(law="linear-hysteretic", label="hysteretic (Walton-Braun)", tag="hyst_", cut=1.0, reduced_seeds=1),
)


def young_sweeps(R, full, seeds, D, H):
    bc = PUB["base_case"]
    say()
    say("### Young's modulus (force fraction 0.1)")
    say()
    say("Two normal laws, both with the stiffness Rocky takes from E and the particle size (K = E r for two equal "
        "granules). **Elastic** (`linear-size`, spring and dashpot): the bed keeps only its static overlaps, weight / K. "
        "**Hysteretic** (`linear-hysteretic`, Walton-Braun: unloading stiffness K/e^2, plastic overlap (1 - e^2) of the "
        "deepest one): the bed keeps the dents of the pour's impacts, v sqrt(m*/K), which grow as E^-1/2.")
    say()
    say("| law | PSD cut (mm) | E (Pa) | granules | porosity | mean overlap (% of d) | dP (Pa) | dP per seed (Pa) "
        "| pack (s) | published granules | published dP (Pa) |")
    say("|---|---|---|---|---|---|---|---|---|---|---|")
    E_all = [p["E_Pa"] for p in bc["young_modulus_sweep"]]
    out, series = {}, []
    for spec in YOUNG_LAWS:
        cut = spec["cut"]
        n_seeds = seeds if full or spec["reduced_seeds"] is None else min(seeds, spec["reduced_seeds"])
        # Reduced: the ends of the published range only; between 2e5 and 1e6 Pa the elastic law's
        # change (a few %) is below the seed scatter of a 50 x 80 mm column.
        E_points = E_all if full else [1.0e5, 1.0e6]
        rows = []
        for E in E_points:
            runs = [run_base_case(R, f"{spec['tag']}c{cut:g}_E{E:g}_s{s}" if spec["tag"] else f"E{E:g}_s{s}", E=E,
                                  seed=s, D=D, H=H, cut=cut, law=spec["law"]) for s in range(1, n_seeds + 1)]
            st = run_stats(runs)
            n, eps, dp, per_seed = st["n"], st["eps"], st["dp"], st["per_seed"]
            ov = mean_sd([100 * r["bed"].get("overlap_mean_of_d", float("nan")) for r in runs])[0]
            pack = mean_sd([r["seconds"].get("pack_seconds", 0) for r in runs])[0]
            pub = next((p for p in bc["young_modulus_sweep"] if abs(p["E_Pa"] / E - 1) < 1e-6), None)
            say(f"| {spec['label']} | {cut:g} | {E:.3g} | {n[0]:,.0f} +- {n[1]:,.0f} | {eps[0]:.4f} +- {eps[1]:.4f} "
                f"| {ov:.2f} | {dp[0]:,.0f} +- {dp[1]:,.0f} | {' / '.join(f'{x:.0f}' for x in per_seed)} | {pack:.0f} "
                f"| {pub['granules'] if pub else ''} | {pub['model_Pa'] if pub else ''} |")
            rows.append(dict(E=E, n=n[0], n_sd=n[1], eps=eps[0], dp=dp[0], dp_sd=dp[1], per_seed=per_seed))
        out[spec["law"]] = rows
        series.append((spec["label"] + f", cut {cut:g} mm",
                       [(r["E"], r["dp"], r["dp_sd"], r["n"]) for r in rows]))
    say()
    plot_sweep("calibration_young.png", "Young's modulus (Pa)", True, series,
               [(p["E_Pa"], p["model_Pa"], p["granules"]) for p in bc["young_modulus_sweep"]], 1.0e5, D, H)
    pub = bc["young_modulus_sweep"]
    pub_fall = pub[-1]["model_Pa"] / pub[0]["model_Pa"] - 1
    for spec in YOUNG_LAWS:
        rows = out[spec["law"]]
        fall = rows[-1]["dp"] / rows[0]["dp"] - 1
        say(f"- {spec['label']}: dP {fall:+.0%} from {rows[0]['E']:.3g} to {rows[-1]['E']:.3g} Pa, granules "
            f"{rows[-1]['n'] / rows[0]['n'] - 1:+.1%}, porosity {rows[0]['eps']:.4f} -> {rows[-1]['eps']:.4f} "
            f"(published model: dP {pub_fall:+.0%}, granules {pub[-1]['granules'] / pub[0]['granules'] - 1:+.1%})")
    # The assertions are on the law that carries the published mechanism; the elastic law is
    # shown beside it (its fall is a few %, below one seed's scatter between neighbouring points).
    rows = out["linear-hysteretic"]
    falls = all(b["dp"] < a_["dp"] for a_, b in zip(rows, rows[1:])) and all(
        all(y < x for x, y in zip(a_["per_seed"], b["per_seed"])) for a_, b in zip(rows, rows[1:]))
    check("hysteretic law: pressure drop falls monotonically with Young's modulus, in the mean and for every seed",
          falls, ", ".join(f"{r['E']:.3g} Pa: {r['dp']:,.0f} Pa" for r in rows))
    check("hysteretic law: granule count falls with Young's modulus (published trend)",
          all(b["n"] <= a_["n"] for a_, b in zip(rows, rows[1:])),
          ", ".join(f"{r['n']:,.0f} +- {r['n_sd']:,.0f}" for r in rows))
    return out


def calibration(R, a):
    full = a.full
    D, H = (0.070, 0.200) if full else (0.050, 0.080)
    seeds = a.seeds or 2
    bc = PUB["base_case"]
    say("## Base-case sinter mixture")
    say()
    say(f"Column {D * 1e3:g} x {H * 1e3:g} mm{'' if full else ' (reduced CI column; published 70 x 200 mm)'}, "
        f"air at {bc['velocity_m_s']} m/s, {seeds} seed(s). Contact (the elastic law unless a table says otherwise): "
        "linear spring, stiffness from E and the particle "
        "size as Rocky computes it (each granule a spring E d, the two in series: kn = E r for two equal granules of "
        "radius r, 210 N/m for two 4 mm granules at 1.05e5 Pa), restitution 0.1, friction 1.0, constant-torque rolling "
        "resistance 0.15, adhesion F = f m_min g within 0.1 mm.")
    say()
    sweeps = {}
    say("Pressure drops are scaled to the fill height (gradient x fill height), as the pot is filled to its rim: "
        "a poured bed of 10 mm granules ends a few mm off it, seed by seed.")
    if wanted("young"):
        sweeps["E"] = young_sweeps(R, full, seeds, D, H)
    if full and wanted("force-fraction"):
        say()
        say("### Adhesion force fraction (E 1.05e5 Pa)")
        say()
        say("| force fraction | granules | porosity | dP (Pa) | published dP (Pa) |")
        say("|---|---|---|---|---|")
        ff_rows = []
        for p in bc["force_fraction_sweep"]:
            runs = [run_base_case(R, f"ff{p['force_fraction']:g}_s{s}", ff=p["force_fraction"], seed=s, D=D, H=H)
                    for s in range(1, seeds + 1)]
            st = run_stats(runs)
            n, eps, dp = st["n"], st["eps"], st["dp"]
            say(f"| {p['force_fraction']:g} | {n[0]:,.0f} | {eps[0]:.4f} +- {eps[1]:.4f} | {dp[0]:,.0f} +- {dp[1]:,.0f} "
                f"| {p['model_Pa']:,} |")
            ff_rows.append((p["force_fraction"], dp[0], dp[1], n[0]))
        sweeps["force_fraction"] = ff_rows
        plot_sweep("calibration_force_fraction.png", "adhesion force fraction", False, [("elastic (linear-size)", ff_rows)],
                   [(p["force_fraction"], p["model_Pa"], None) for p in bc["force_fraction_sweep"]], 0.1, D, H)
    if not wanted("psd"):
        return sweeps
    say()
    say("### Full versus truncated size distribution (E 1.05e5 Pa)")

    say()
    say("The full distribution's 0.125-0.25 mm fines (1/80 of the top size) cannot be carried by a spring of "
        "stiffness E d at E ~ 1e5 Pa: a fine caught between two 10 mm granules meeting at 1.6 m/s is squashed "
        "through (their overlap, v sqrt(m*/k) ~ 1 mm, is 16 fine radii); without a model for it the 50 x 80 mm "
        "column blew up 0.45 s into the pour. A fine whose centre reaches a granule 4x its size or more joins it "
        "(mass, volume, momentum conserved; dem/README.md \"Embedded fines\"), in both runs alike.")
    say()
    psd = {}
    for label, cut in (("truncated 0.5-10 mm", 0.5), ("full", 0.0)):
        runs = [run_base_case(R, f"psd{cut:g}_s{s}", cut=cut, seed=s, D=D, H=H) for s in range(1, seeds + 1)]
        st = run_stats(runs)
        psd[label] = dict(n=st["n"][0], eps=st["eps"][0], dp=st["dp"][0], dp_sd=st["dp"][1], per_seed=st["per_seed"],
                          embedded=mean_sd([r["bed"].get("embedded_fines", 0) for r in runs])[0],
                          embedded_g=mean_sd([1e3 * r["bed"].get("embedded_fines_mass_kg", 0) for r in runs])[0],
                          d32=mean_sd([1e3 * r["bed"]["sauter_mean_sampled_m"] for r in runs])[0],
                          pack=mean_sd([r["seconds"].get("pack_seconds", 0) for r in runs])[0])
    say("| PSD | granules | fines embedded (g) | sampled d32 (mm) | porosity | dP (Pa) | dP per seed (Pa) | pack time (s) "
        "| published granules | published dP (Pa) |")
    say("|---|---|---|---|---|---|---|---|---|---|")
    for label, v in psd.items():
        pub = next(p for p in bc["psd"] if (p["cut_m"] > 0) == ("truncated" in label))
        say(f"| {label} | {v['n']:,.0f} | {v['embedded']:,.0f} ({v['embedded_g']:.3g}) | {v['d32']:.3f} | {v['eps']:.4f} "
            f"| {v['dp']:,.0f} +- {v['dp_sd']:,.0f} | {', '.join(f'{x:.0f}' for x in v['per_seed'])} | {v['pack']:.0f} "
            f"| {pub['granules']:,} | {pub['model_Pa']:,} |")
    t, f_ = psd["truncated 0.5-10 mm"], psd["full"]
    mu, rho = air()
    u = PUB["base_case"]["velocity_m_s"]
    e_ratio = ergun(u, f_["eps"], 1e-3 * f_["d32"], mu, rho) / ergun(u, t["eps"], 1e-3 * t["d32"], mu, rho)
    say()
    say(f"The full distribution's fines fill voids (porosity {f_['eps']:.4f} vs {t['eps']:.4f}) and lower the "
        f"sampled Sauter mean ({f_['d32']:.3f} vs {t['d32']:.3f} mm); Ergun at those porosities and diameters "
        f"predicts {100 * (e_ratio - 1):+.1f} %. {f_['embedded']:,.0f} fines per bed ({f_['embedded_g']:.3g} g; the "
        f"sizes below 0.5 mm are 0.26 % of the mass) joined a larger granule. Published: +10.1 % (11,481 vs 10,430 Pa).")
    check("the full size distribution raises the pressure drop over the truncated one (published +10 %)",
          f_["dp"] > t["dp"], f"{100 * (f_['dp'] / t['dp'] - 1):+.1f} %")
    sweeps["psd"] = psd
    return sweeps


PARTS = ("3mm", "6mm", "75/25", "50/50", "25/75", "flask", "young", "force-fraction", "psd", "recovery")


def wanted(part):
    return not A.only or part in A.only.split(",")


def recovery(R, a):
    """The calibration command run backwards: a pressure drop computed at a known E, then
    `sinterbed calibrate` asked for the E that gives it, with the same seeds."""
    # The hysteretic law: with the elastic one dP moves by a few % over the decade, below the
    # seed scatter, and no pressure drop identifies E (measured: E = 7.9e5 +- 1.5e6 Pa for a
    # truth of 3e5). Cut at 1 mm as the reduced E study, for its time step.
    D, H, E_true, seeds, law, cut = 0.050, 0.080, 3.0e5, a.seeds or 2, "linear-hysteretic", 1.0
    say()
    say("### Calibration recovers a known Young's modulus")
    say()
    say(f"Hysteretic law (`{law}`), size distribution cut at {cut:g} mm.")
    say()
    truth = [run_base_case(R, f"hyst_c{cut:g}_E{E_true:g}_s{s}", E=E_true, seed=s, D=D, H=H, law=law, cut=cut)
             for s in range(1, seeds + 1)]
    target, target_sd = run_stats(truth)["dp"]
    base = base_case_recipe(R, "recovery_base", seed=1, D=D, H=H, law=law, cut=cut)
    out = os.path.join(R.a.out, "recovery")
    result = os.path.join(out, "calibration.json")
    if os.path.exists(result):
        os.remove(result)  # never report a previous call's answer
    R.run(["calibrate", base, "--target-dp-pa", f"{target:.6g}", "--range", "1e5", "1e6", "--seeds", seeds,
           "-o", out, "--threads", R.a.threads], out + ".log", may_fail=True)
    if not os.path.exists(result):
        sys.exit(f"FAIL: sinterbed calibrate gave no answer (log {out}.log)")
    c = json.load(open(result))  # written also when the target is not bracketed
    if c["status"] == "not bracketed":
        say(f"Column {D * 1e3:g} x {H * 1e3:g} mm, seeds 1-{seeds}. Truth: E = {E_true:.3g} Pa gives dP = {target:.1f} +- "
            f"{target_sd:.1f} Pa. `sinterbed calibrate` refused: {c['message']}.")
        check("calibration recovers the known Young's modulus within the seed spread, with an uncertainty below "
              "half of it", False, "the truth's pressure drop is not bracketed by the range ends: dP(E) is not "
              "monotonic at this seed scatter")
        return dict(truth=E_true, target=target, target_sd=target_sd, calibration=c)
    say(f"Column {D * 1e3:g} x {H * 1e3:g} mm, seeds 1-{seeds}. Truth: E = {E_true:.3g} Pa gives dP = {target:.1f} +- "
        f"{target_sd:.1f} Pa. `sinterbed calibrate --target-dp-pa {target:.1f} --range 1e5 1e6 --seeds {seeds}` "
        f"({len(c['evaluations'])} evaluations, {c['status']}):")
    say()
    say("| E (Pa) | dP mean (Pa) | sd over seeds |")
    say("|---|---|---|")
    for e in c["evaluations"]:
        say(f"| {e['value']:.4g} | {e['mean']:.1f} | {e['sd']:.1f} |")
    say()
    say(f"Recovered E = {c['value']:.3g} +- {c['sd']:.2g} Pa (d ln dP / d ln E = {c['log_slope']:.3f}); truth {E_true:.3g} Pa. "
        "The uncertainty is the seed spread of the pressure drop through that slope: the flatter dP(E), the less one "
        "pressure drop identifies E.")
    # A recovery only counts when the answer is informative: an uncertainty as wide as the
    # search range would "recover" any E.
    informative = c["sd"] < 0.5 * E_true
    check("calibration recovers the known Young's modulus within the seed spread, with an uncertainty below "
          "half of it", informative and abs(c["value"] - E_true) <= c["sd"],
          f"{c['value']:.3g} +- {c['sd']:.2g} Pa vs {E_true:.3g} Pa"
          + ("" if informative else " (the seed spread through a flat dP(E) makes E unidentifiable here)"))
    return dict(truth=E_true, target=target, target_sd=target_sd, calibration=c)


def write_html():
    import html
    body, table = [], []

    def flush():
        if table:
            rows = [r.strip("|").split("|") for r in table if not set(r.replace("|", "").strip()) <= set("-")]
            body.append("<table border=1 cellspacing=0 cellpadding=3>" + "".join(
                "<tr>" + "".join(f"<{'th' if i == 0 else 'td'}>{html.escape(c.strip())}</{'th' if i == 0 else 'td'}>"
                                 for c in r) + "</tr>" for i, r in enumerate(rows)) + "</table>")
            table.clear()
    for l in lines:
        if l.startswith("|"):
            table.append(l)
            continue
        flush()
        if l.startswith("#"):
            k = len(l) - len(l.lstrip("#"))
            body.append(f"<h{k}>{html.escape(l.lstrip('#').strip())}</h{k}>")
        elif l.startswith("!["):
            for part in l.split(") "):
                src = part[part.index("(") + 1:].rstrip(")")
                body.append(f'<img src="{src}" style="max-width:48%">')
        elif l:
            body.append(f"<p>{html.escape(l)}</p>")
    flush()
    with open(os.path.join(A.out, "report.html"), "w") as f:
        f.write("<html><head><meta charset='utf-8'><title>sinterbed validation</title></head><body>"
                + "\n".join(body) + "</body></html>\n")


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("suite", choices=["glass-beads", "calibration", "all"])
    ap.add_argument("--sinterbed", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--full", action="store_true", help="the published geometry (hours on 2 cores)")
    ap.add_argument("--seeds", type=int, default=0)
    ap.add_argument("--threads", default="1")
    ap.add_argument("--only", default="", help="comma-separated parts: " + ",".join(PARTS))
    A = ap.parse_args()
    for part in A.only.split(",") if A.only else ():
        if part not in PARTS:
            sys.exit(f"--only: unknown part '{part}'; allowed: {', '.join(PARTS)}")
    t0 = time.time()
    R = Runner(A)
    say(f"# sinterbed validation: {A.suite} ({'full' if A.full else 'reduced CI'} suite)")
    say()
    results = {}
    if A.suite in ("glass-beads", "all"):
        results["glass_beads"] = glass_beads(R, A)
    if A.suite in ("calibration", "all"):
        results["calibration"] = calibration(R, A)
        if A.full and wanted("recovery"):
            results["recovery"] = recovery(R, A)
    say()
    say(f"Run time {time.time() - t0:.0f} s; {len(failures)} failed check(s).")
    with open(os.path.join(A.out, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    write_html()
    with open(os.path.join(A.out, "results.json"), "w") as f:
        json.dump(results, f, indent=1, default=str)
    print(f"report: {os.path.join(A.out, 'report.md')} and report.html")
    if failures:
        sys.exit(f"{len(failures)} check(s) failed: {', '.join(failures)}")
