#!/usr/bin/python3
"""Analysis of packing_study.sh: mean (overall) porosity against published
correlations for poured monodisperse spheres versus D/d, radial porosity
profiles, and the 60 mm flask bulk densities.

  packing_analysis.py OUT      (OUT/<case>/xyzr.txt and OUT/<case>/D.txt)

Porosities use the definitions (and the code) of the LIGGGHTS peer's
porosity.py (shared/peers/liggghts): the overall porosity is over the whole
cross-section r < R and 0 < z < z_top (wall and bottom regions included),
z_top where the section solid fraction drops below half the core one; the
radial profile is in annuli of d/10 from the wall, over d < z < z_top - d.

Correlations (x = d/D). All are for the mean voidage of the whole bed, i.e.
1 - (solid volume)/(container volume up to the bed height), wall region
included -- the same quantity as the overall porosity here:
  * Zou & Yu (1995), Chem. Eng. Sci. 50, 1504-1507, "The packing of spheres
    in a cylindrical container: the thickness effect":
      loose (poured) random packing  eps = 0.400 + 0.010 (exp(10.686 x) - 1)
      dense (vibrated) packing       eps = 0.372 + 0.002 (exp(15.306 x) - 1)
  * Dixon (1988), Can. J. Chem. Eng. 66, 705-708, spheres, x <= 0.5:
      eps = 0.4 + 0.05 x + 0.412 x^2
  * Benyahia & O'Neill (2005), Part. Sci. Technol. 23, 169-177, 1.5 <= D/d <= 50:
      eps = 0.390 + 1.740 / (D/d + 1.140)^2
Poured beads are "loose" packings, so Zou & Yu's loose law is the reference
for the 0.015 criterion; Dixon and Benyahia-O'Neill (fitted to mixed, mostly
poured data) are printed beside it. The coefficients are quoted from the
papers as recalled by the author of this script; they were not re-checked
against the originals here.

Bulk density in the flask: rho_bulk = (1 - eps_overall) rho_glass with
rho_glass = 2500 kg/m3 (soda-lime glass; the published density is garbled).
"""
import json
import os
import sys

import numpy as np

PEER = os.environ.get("PEER", "/work/shared/peers/liggghts")
sys.path.insert(0, PEER)
import porosity as P  # noqa: E402  (the peer's definitions and exact volumes)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
from validation.correlations import benyahia, dixon, zou_yu_dense, zou_yu_loose  # noqa: E402  (the suite's)

RHO_GLASS = 2500.0
MEASURED_BULK = {"flask_d3": (1540.0, "3 mm beads, 60 mm flask"), "flask_d594": (1510.0, "5.94 mm beads, 60 mm flask"),
                 "Dd20_mu039": (1540.0, "3 mm beads, 60 mm, bed only 25 d high")}


def analyse(xyzr, D):
    a = np.loadtxt(xyzr)
    x, y, z, r = a[:, 0], a[:, 1], a[:, 2], a[:, 3]
    R = 0.5 * D
    d = 2.0 * r.mean()
    rho = np.hypot(x, y)
    dz = d / 10.0
    zmax = (z + r).max()
    zc, phi_full = P.axial_profile(z, r, 0.0, zmax + dz, dz, R)
    sel = (zc > 2 * d) & (zc < 0.5 * zmax)
    zmid = 0.5 * zmax
    ztop = P.find_top(zc, phi_full, 0.5 * np.median(phi_full[sel]), zmid)
    Rcore = R - d
    for _ in range(20):
        z1, z2 = d, ztop - d
        phi_core = P.vol_in_cyl_slab(rho, z, r, Rcore, z1, z2).sum() / (np.pi * Rcore ** 2 * (z2 - z1))
        new = P.find_top(zc, phi_full, 0.5 * phi_core, zmid)
        if abs(new - ztop) < 1e-9:
            break
        ztop = new
    z1, z2 = d, ztop - d
    phi_all = P.vol_in_cyl_slab(rho, z, r, R, 0.0, ztop).sum() / (np.pi * R * R * ztop)
    # the same without the top diameter (as a flask levelled at its rim): wall and bottom layers kept
    phi_lev = P.vol_in_cyl_slab(rho, z, r, R, 0.0, ztop - d).sum() / (np.pi * R * R * (ztop - d))
    dr = d / 10.0
    nb = int(round(min(5 * d, R) / dr))
    radii = np.maximum(R - dr * np.arange(nb + 1), 0.0)
    Vin = np.array([P.vol_in_cyl_slab(rho, z, r, Rc, z1, z2).sum() if Rc > 0 else 0.0 for Rc in radii])
    eps_rad = 1.0 - (Vin[:-1] - Vin[1:]) / (np.pi * (radii[:-1] ** 2 - radii[1:] ** 2) * (z2 - z1))
    xmid = dr * (np.arange(nb) + 0.5)
    imin, imax = P.first_min_max(xmid, eps_rad)
    return dict(N=len(r), d=d, D=D, ztop=ztop, eps_overall=1 - phi_all, eps_core=1 - phi_core,
                eps_below_top=1 - phi_lev,
                xmid_d=(xmid / d).tolist(), eps_rad=eps_rad.tolist(),
                first_min_x_d=None if imin is None else float(xmid[imin] / d),
                first_min_eps=None if imin is None else float(eps_rad[imin]))


def main():
    out = sys.argv[1]
    cases = sorted(c for c in os.listdir(out) if os.path.isfile(os.path.join(out, c, "xyzr.txt")))
    res = {}
    for c in cases:
        D = float(open(os.path.join(out, c, "D.txt")).read())
        res[c] = analyse(os.path.join(out, c, "xyzr.txt"), D)
    json.dump(res, open(os.path.join(out, "packing.json"), "w"), indent=1)

    correlation_table(res)
    flask_table(res)
    plot_porosity_vs_Dd(res, out)
    plot_radial_profiles(res, out)
    print(f"\nplots: {out}/porosity_vs_Dd.png, {out}/radial_profiles.png")


def correlation_table(res):
    """Overall porosity against D/d beside the poured-sphere correlations, with the worst gap to each."""
    print("\n## Mean (overall) porosity vs D/d: measured vs correlations for poured spheres (diff = DEM - correlation)")
    print("| case | N | D/d | bed height/d | eps overall | eps core | Zou-Yu loose (diff) | Dixon (diff) | "
          "Benyahia-O'Neill (diff) | Zou-Yu dense | 1st min x/d (eps) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    corr = {"Zou-Yu loose": zou_yu_loose, "Dixon": dixon, "Benyahia-O'Neill": benyahia}
    worst = {k: 0.0 for k in corr}
    for c, s in res.items():
        if not c.startswith("Dd"):
            continue
        xr = s["d"] / s["D"]
        cells = []
        for k, fn in corr.items():
            diff = s["eps_overall"] - fn(xr)
            worst[k] = max(worst[k], abs(diff))
            cells.append(f"{fn(xr):.4f} ({diff:+.4f})")
        fm = "-" if s["first_min_x_d"] is None else f"{s['first_min_x_d']:.2f} ({s['first_min_eps']:.3f})"
        print(f"| {c} | {s['N']} | {s['D']/s['d']:.1f} | {s['ztop']/s['d']:.1f} | {s['eps_overall']:.4f} | "
              f"{s['eps_core']:.4f} | {' | '.join(cells)} | {zou_yu_dense(xr):.4f} | {fm} |")
    for k, v in worst.items():
        print(f"largest |eps_overall - {k}| = {v:.4f}   (criterion: <= 0.015) -> {'met' if v <= 0.015 else 'NOT met'}")
    fms = [s["first_min_x_d"] for c, s in res.items() if s["first_min_x_d"] is not None]
    print(f"first radial minimum: {min(fms):.2f} .. {max(fms):.2f} d from the wall (bin centres, bins of d/10)")


def flask_table(res):
    """The 60 mm flask beds' bulk densities against the measured ones."""
    print("\n## 60 mm flask: bulk density = (1 - eps_overall) x 2500 kg/m3")
    print("| case | N | D/d | bed height/d | eps overall | bulk density (kg/m3) | measured | deviation | "
          "porosity implied by measurement | eps without top d (density, deviation) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for c, (rho_m, what) in MEASURED_BULK.items():
        if c not in res:
            continue
        s = res[c]
        rb = (1 - s["eps_overall"]) * RHO_GLASS
        rl = (1 - s["eps_below_top"]) * RHO_GLASS
        print(f"| {c} ({what}) | {s['N']} | {s['D']/s['d']:.1f} | {s['ztop']/s['d']:.1f} | {s['eps_overall']:.4f} | "
              f"{rb:.0f} | {rho_m:.0f} | {100 * (rb - rho_m) / rho_m:+.1f} % | {1 - rho_m / RHO_GLASS:.3f} | "
              f"{s['eps_below_top']:.4f} ({rl:.0f}, {100 * (rl - rho_m) / rho_m:+.1f} %) |")


def pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def plot_porosity_vs_Dd(res, out):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    Dd = np.linspace(4, 50, 300)
    ax.plot(Dd, zou_yu_loose(1 / Dd), "k-", label="Zou & Yu 1995, loose (poured)")
    ax.fill_between(Dd, zou_yu_loose(1 / Dd) - 0.015, zou_yu_loose(1 / Dd) + 0.015, color="0.85", label="±0.015")
    ax.plot(Dd, zou_yu_dense(1 / Dd), "k:", label="Zou & Yu 1995, dense")
    ax.plot(Dd, dixon(1 / Dd), "b--", label="Dixon 1988")
    ax.plot(Dd, benyahia(1 / Dd), "g-.", label="Benyahia & O'Neill 2005")
    for tag, mk, lab in (("mu039", "o", "DEM, mu 0.39, e 0.77"), ("mu029", "s", "DEM, mu 0.29, e 0.73")):
        pts = [(s["D"] / s["d"], s["eps_overall"]) for c, s in res.items() if c.startswith("Dd") and c.endswith(tag)]
        if pts:
            a = np.array(sorted(pts))
            ax.plot(a[:, 0], a[:, 1], mk, color="r" if tag == "mu039" else "m", label=lab)
    ax.set_xlabel("D/d")
    ax.set_ylabel("mean (overall) porosity")
    ax.set_xscale("log")
    ax.set_xticks([5, 10, 20, 47])
    ax.set_xticklabels(["5", "10", "20", "47"])
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "porosity_vs_Dd.png"), dpi=110)


def plot_radial_profiles(res, out):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for c, s in res.items():
        ax.plot(s["xmid_d"], s["eps_rad"], "-", lw=1, label=f"{c} (D/d {s['D']/s['d']:.0f})")
    ax.axvline(0.5, color="k", lw=0.5, ls=":")
    ax.set_xlabel("distance from the wall / d")
    ax.set_ylabel("porosity (annuli of d/10)")
    ax.set_xlim(0, 5)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "radial_profiles.png"), dpi=110)


if __name__ == "__main__":
    main()
