#!/usr/bin/python3
"""Sensitivity of the prediction to a blend's measured inputs, on synthetic blends made from the
calibration's reference blend: its sieve table shifted one class finer and one coarser, narrowed
and widened, with 5 and 10 % extra 0.5-2 mm granules; its material at friction 0.6 and 0.8,
density 2150 kg/m3, moisture 5 and 7 %. One `sinterbed predict` call runs them all beside the
reference; the table sets each predicted set-point velocity beside Ergun's at the blend's Sauter
mean and one fixed porosity (the porosity at which Ergun gives the reference blend's predicted
velocity), so that the share of the change the packing makes is read off.

  python3 -m validation.sensitivity --sinterbed BIN --calibration CAL --out DIR [--seeds 3] [--threads 0]
                                  [--velocities 0.3 0.68 1.2] [--only NAME,...]
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import tomllib

from .cli_errors import run_main
from .correlations import air
from .json_files import read_json
from .published import PUB
from .set_point import set_point_root

POT_HEIGHT = PUB["bed_height_m"]
SET_POINT = PUB["set_point_Pa"]


def sieve_variants(mass):
    """The synthetic sieve tables (retained mass %, coarsest first, the pan last) of a base table."""
    n = len(mass)
    finer = [0.0] + mass[:n - 2] + [mass[n - 2] + mass[n - 1]]
    coarser = [mass[0] + mass[1]] + mass[2:] + [0.0]
    # Narrower / wider: a quarter of each class's mass moved toward (away from) the modal class.
    mode = max(range(n), key=lambda k: mass[k])

    def moved(toward):
        out = list(mass)
        for k in range(n):
            if k == mode:
                continue
            step = (1 if k < mode else -1) * (1 if toward else -1)
            j = k + step
            if 0 <= j < n:
                out[j] += 0.25 * mass[k]
                out[k] -= 0.25 * mass[k]
        return out

    def extra_fines(pct):
        # pct % of the blend's mass added as 0.5-2 mm granules (half 1-2, half 0.5-1 mm), rescaled to
        # the table's own total (a published table sums to 100 within rounding).
        total = sum(mass)
        out = list(mass)
        out[2] += pct * total / 200
        out[3] += pct * total / 200
        return [total * x / sum(out) for x in out]

    return {"finer": finer, "coarser": coarser, "narrower": moved(True), "wider": moved(False),
            "fines+5": extra_fines(5.0), "fines+10": extra_fines(10.0)}


MATERIAL_VARIANTS = {"friction0.6": ("static_friction", 0.6), "friction0.8": ("static_friction", 0.8),
                     "density2150": ("density_kg_m3", 2150.0), "moisture5": ("moisture_percent", 5.0),
                     "moisture7": ("moisture_percent", 7.0)}


def write_blend(text, name, mass, path):
    body = re.sub(r'name = "[^"]*"', f'name = "{name}"', text, count=1)
    body = re.sub(r"retained_mass_percent = \[[^]]*\]",
                  "retained_mass_percent = [" + ", ".join(f"{x:.6g}" for x in mass[:-1]) + "]", body)
    body = re.sub(r"pan_mass_percent = [0-9.eE+-]+", f"pan_mass_percent = {mass[-1]:.6g}", body)
    with open(path, "w") as f:
        f.write(body)


def write_material(text, key, value, path):
    pattern = rf"^{key} = [0-9.eE+-]+"
    if not re.search(pattern, text, re.M):
        raise ValueError(f"sensitivity: the reference material has no {key} to vary")
    with open(path, "w") as f:
        f.write(re.sub(pattern, f"{key} = {value:g}", text, count=1, flags=re.M))


def ergun_set_point(d, eps, mu, rho):
    """The velocity at which Ergun's gradient at (d, eps) makes the set point over the pot's height."""
    a = 150 * mu * (1 - eps) ** 2 / (eps ** 3 * d * d)
    b = 1.75 * rho * (1 - eps) / (eps ** 3 * d)
    return set_point_root(a, b, POT_HEIGHT, SET_POINT)


def fixed_porosity(d, u, mu, rho):
    """The porosity at which Ergun at diameter d gives the set-point velocity u (bisection)."""
    lo, hi = 0.05, 0.95
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ergun_set_point(d, mid, mu, rho) < u else (lo, mid)
    return 0.5 * (lo + hi)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sinterbed", required=True)
    ap.add_argument("--calibration", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--velocities", type=float, nargs="+", default=[0.3, 0.68, 1.2])
    ap.add_argument("--only", default="", help="comma-separated variant names (default: all)")
    a = ap.parse_args()
    cal = read_json(a.calibration, required=("reference",))
    ref = tomllib.loads(cal["reference"]["recipe_toml"])["granulation"]
    data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "granulation")
    blend_file = ref["blend"] if os.path.isfile(ref["blend"]) else os.path.join(data, "blends", ref["blend"] + ".toml")
    mat_file = (ref["material"] if os.path.isfile(ref["material"])
                else os.path.join(data, "materials", ref["material"] + ".toml"))
    blend_text, mat_text = open(blend_file).read(), open(mat_file).read()
    table = tomllib.loads(blend_text)["blend"]
    mass = list(table["retained_mass_percent"]) + [table["pan_mass_percent"]]
    only = set(filter(None, a.only.split(",")))
    work = os.path.join(a.out, "inputs")
    os.makedirs(work, exist_ok=True)
    pairs = [("reference", blend_file, mat_file)]
    for name, m in sieve_variants(mass).items():
        if not only or name in only:
            path = os.path.join(work, f"{name}.toml")
            write_blend(blend_text, name, m, path)
            pairs.append((name, path, mat_file))
    for name, (key, value) in MATERIAL_VARIANTS.items():
        if not only or name in only:
            # The blend file is copied under the variant's name: predict names each row by it.
            bpath, mpath = os.path.join(work, f"{name}.toml"), os.path.join(work, f"{name}_material.toml")
            write_blend(blend_text, name, mass, bpath)
            write_material(mat_text, key, value, mpath)
            pairs.append((name, bpath, mpath))
    args = [a.sinterbed, "predict", "-c", a.calibration, "-o", os.path.join(a.out, "prediction"),
            "--seeds", str(a.seeds), "--threads", str(a.threads), "--velocities", *map(str, a.velocities)]
    for _, b, m in pairs:
        args += ["--blend", b, "--material", m]
    if subprocess.run(args).returncode != 0:
        sys.exit("sensitivity: sinterbed predict failed")
    pred = read_json(os.path.join(a.out, "prediction", "prediction.json"), required=("blends",))
    blends = {b["name"]: b for b in pred["blends"]}
    mu, rho = air(p=101325.0 - SET_POINT / 2)
    base = blends[os.path.splitext(os.path.basename(blend_file))[0]]
    d0, u0 = base["sauter_mean_packed_m"], base["stats"]["velocity_m_s"]["mean"]
    eps_fixed = fixed_porosity(d0, u0, mu, rho)
    rows = ["| blend | Sauter mean packed (mm) | porosity | predicted set-point velocity (m/s) | change | "
            "Ergun at fixed porosity (m/s) | change | the packing's share of the change |", "|---|---|---|---|---|---|---|---|"]
    out = []
    for b in pred["blends"]:
        s = b["stats"]
        d = b["sauter_mean_packed_m"]
        u, ue = s["velocity_m_s"]["mean"], ergun_set_point(d, eps_fixed, mu, rho)
        du, due = u / u0 - 1, ue / u0 - 1
        share = (du - due) / du if abs(du) > 1e-9 else float("nan")
        out.append(dict(name=b["name"], sauter_m=d, porosity=s["porosity_overall"]["mean"], velocity_m_s=u,
                        velocity_sd=s["velocity_m_s"]["sd"], ergun_fixed_porosity_m_s=ue, change=du,
                        ergun_change=due))
        rows.append(f"| {b['name']} | {1e3 * d:.3f} | {s['porosity_overall']['mean']:.4f} | {u:.3f} ± "
                    f"{s['velocity_m_s']['sd']:.3f} | {100 * du:+.1f} % | {ue:.3f} | {100 * due:+.1f} % | "
                    + ("" if math.isnan(share) else f"{100 * share:.0f} %") + " |")
    text = (f"# Sensitivity of the set-point velocity to a blend's inputs\n\nCalibration {a.calibration}; "
            f"{a.seeds} seeds per blend. Ergun at one fixed porosity ({eps_fixed:.4f}: where it gives the "
            "reference's predicted velocity at the reference's Sauter mean), each blend at its own Sauter mean; "
            "the packing's share is the part of the predicted change that Ergun at the fixed porosity does not "
            "give.\n\n" + "\n".join(rows) + "\n")
    with open(os.path.join(a.out, "sensitivity.md"), "w") as f:
        f.write(text)
    with open(os.path.join(a.out, "sensitivity.json"), "w") as f:
        json.dump(dict(fixed_porosity=eps_fixed, rows=out), f, indent=1)
    print(text)


if __name__ == "__main__":
    run_main(main, "sensitivity")
