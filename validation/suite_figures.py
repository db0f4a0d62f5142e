#!/usr/bin/python3
"""The report's figures (PNG, matplotlib's Agg backend): pressure drop against velocity and
parity for the bead beds, porosity profiles, and the calibration sweeps."""
import math

from .correlations import eisfeld_schnitzlein, ergun
from .published import SET_POINT
from .report import out_path, say


def pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save_figure(fig, png):
    """Write a report figure into the output folder and close it."""
    fig.tight_layout()
    fig.savefig(out_path(png), dpi=110, bbox_inches="tight")  # keeps legends placed below the axes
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
    pub = [s for s in summary if s["reading"] == "pub"]  # the published model's value, one per bed
    ax.plot([s["measured"] for s in pub], [s["model"] for s in pub], "k^", label="published DEM-CFD model")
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
    import numpy as np
    fig, axs = pyplot().subplots(1, 2, figsize=(10, 4.5))
    for k, res in enumerate(results):
        bed = res["rows"][0]["bed"]
        rad, axi = np.array(bed["radial_porosity"]), np.array(bed["axial_porosity"])
        d32 = bed["d32_m"]  # the analysis's length unit (the bead size for one size)
        label = res["spec"]["bed"]
        axs[0].plot(rad[:, 0] / d32, rad[:, 1], "-", color=f"C{k}", lw=1, label=label)
        inside = axi[:, 0] <= bed["bed_height_m"]  # the slabs above the bed's surface are empty
        axs[1].plot(axi[inside, 1], axi[inside, 0] * 1e3, "-", color=f"C{k}", lw=1, label=label)
    axs[0].set_xlabel("distance from the wall / Sauter mean diameter")
    axs[0].set_ylabel("porosity (annulus)")
    axs[0].set_title("radial profiles: first minimum about d/2 from the wall", fontsize=9)
    axs[1].set_xlabel("porosity (slab)")
    axs[1].set_ylabel("height above the grid (mm)")
    axs[1].set_xlim(0.2, 0.7)
    axs[1].set_title("axial profiles, up to each bed's surface", fontsize=9)
    for ax in axs:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    save_figure(fig, "glass_porosity_profiles.png")
    say()
    say("![porosity profiles](glass_porosity_profiles.png)")


def plot_pour_intensity(rows):
    """Flask bulk density against the deposition flux, one line per bead, the measured densities
    as horizontal lines with their 2 % band. rows: the pour-intensity study's (bead_flask.py)."""
    fig, ax = pyplot().subplots(figsize=(6.5, 4.5))
    for k, bed in enumerate(dict.fromkeys(r["beads"] for r in rows)):
        c, pts = f"C{k}", sorted((r for r in rows if r["beads"] == bed), key=lambda r: r["deposition_flux_kg_m2_s"])
        measured = pts[0]["measured_kg_m3"]
        ax.plot([r["deposition_flux_kg_m2_s"] for r in pts], [r["bulk_density_kg_m3"] for r in pts], "o-", color=c,
                label=f"{bed}: sinterbed")
        ax.axhline(measured, color=c, ls="--", lw=0.8, label=f"{bed}: measured")
        ax.axhspan(0.98 * measured, 1.02 * measured, color=c, alpha=0.08)
    ax.set_xscale("log")
    fluxes = [r["deposition_flux_kg_m2_s"] for r in rows]
    ticks = [t for t in (20, 50, 100, 200, 400) if min(fluxes) / 1.5 <= t <= max(fluxes) * 1.5]
    ax.set_xticks(ticks)
    ax.set_xticklabels([f"{t:g}" for t in ticks])
    ax.minorticks_off()
    ax.set_xlabel("deposition flux through the pour zone (kg/m2/s)")
    ax.set_ylabel("bulk density (kg/m3, glass 2500 kg/m3)")
    ax.set_title("60 mm flask: a gentler pour packs denser (band: measured +- 2 %)", fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    save_figure(fig, "glass_flask_intensity.png")
    say()
    say("![flask density against pour intensity](glass_flask_intensity.png)")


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
    for entry in series:
        # (label, rows) or (label, rows, count fit): rows (x, dP, dP sd, count[, count sd]); the fit,
        # dict(intercept, slope) of count on ln x (trend_stats.log_slope), is drawn dotted
        label, ours = entry[0], entry[1]
        fit = entry[2] if len(entry) > 2 else None
        o_ref = at_ref(ours) or ours[0]
        ours_dp = [(r[0], r[1] / o_ref[1], r[2] / o_ref[1]) for r in ours]
        axs[0].errorbar([r[0] for r in ours_dp], [r[1] for r in ours_dp], yerr=[r[2] for r in ours_dp], fmt="o-",
                        label=f"sinterbed {label} ({D * 1e3:g} x {H * 1e3:g} mm; {o_ref[1]:,.0f} Pa at {o_ref[0]:.3g})")
        n_sd = [(r[4] if len(r) > 4 else 0.0) / o_ref[3] for r in ours]
        line = axs[1].errorbar([r[0] for r in ours], [r[3] / o_ref[3] for r in ours], yerr=n_sd, fmt="o-",
                               label=f"sinterbed {label} (bars: seed sd)")
        if fit:
            xs = sorted(r[0] for r in ours)
            axs[1].plot(xs, [(fit["intercept"] + fit["slope"] * math.log(x)) / o_ref[3] for x in xs], ":",
                        color=line[0].get_color(), label=f"least squares on ln E over every seed "
                        f"({fit['slope'] * math.log(10) / (fit['intercept'] + fit['slope'] * math.log(o_ref[0])):+.1%} "
                        f"per decade of the fit at {o_ref[0]:.3g})")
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
        # below the axes: inside, the legend hid the sweep's far end (the published 1e6 Pa point)
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14))
    save_figure(fig, png)
    say()
    say(f"![{xlabel} sweep]({png})")
