#!/usr/bin/python3
"""validation/plots/run_report.py on run folders written here with h5py (numbers chosen here, the
expected values computed here from their definitions, not from the report's code):
  - the set point: JPU = (F/A)(h/dP)^0.6 at 1000 mm H2O over 535 mm, with U the root of
    a U + b U^2 = 9806.65 Pa / 0.535 m, a and b through the run's one (U, dP/L) in Ergun's ratio
    b/a = 1.75 rho d32 / (150 mu (1 - eps)), b carried to the gas density at the set point's mean
    bed pressure (ideal gas at 101325 - 9806.65/2 Pa, 293.15 K);
  - bed mass = sum of (4/3) pi r^3 rho over particles of two materials of different densities,
    bulk density = mass / (pi D^2/4 H); the material parameters as the stored pack recipe gives
    them, read from the /metadata string datasets and from the older root attributes alike;
  - a --seeds folder (seed-1..3): mean, sample sd, min, max against numpy of the seeds' own values;
    with OUT/seeds.json listing two of them, those two only;
  - damaged folders (truncated bed.h5, a summary.json that is not JSON, a missing key, a key that
    is not a number there or in run.json or timings.json, a bed without /report, a pack recipe that is not TOML, one damaged seed of
    three): exit 2 and one line on stderr naming the file, no traceback; SINTERBED_DEBUG=1 shows it.
"""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (ROOT, os.environ.get("PYTHONPATH")) if p)  # the package's parent, for python -m
sys.path.insert(0, os.path.join(HERE, "..", ".."))
from validation.seed_stats import spread  # noqa: E402

failures = []


def check(label, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + label + (f": {detail}" if detail else ""))
    if not ok:
        failures.append(label)


RHO = {"granule": 2000.0, "heavy": 5000.0}
D_POT, BED_H = 0.05, 0.1
PACK = f"""seed = 7
[[materials]]
name = "granule"
density = {RHO['granule']}
youngs_modulus = 2.0e5
poisson_ratio = 0.3
[[materials]]
name = "heavy"
density = {RHO['heavy']}
youngs_modulus = 1.0e7
[[materials]]
name = "steel"
density = 7850.0
youngs_modulus = 2.0e11
[[interactions]]
materials = ["granule", "granule"]
pairs = "particle-particle"
normal = "linear-size"
friction = 0.7
restitution = 0.2
adhesion = "force-fraction"
adhesion_params = {{ force_fraction = 0.05, distance = 0.0001 }}
[[interactions]]
materials = ["steel", "granule"]
pairs = "particle-wall"
normal = "hertz"
friction = 0.4
restitution = 0.3
[pot]
diameter = {D_POT}
height = 0.2
wall_material = "steel"
[particles]
material = "granule"
sieve = [{{ lower = 0.002, upper = 0.004, mass_fraction = 0.5 }}, {{ lower = 0.004, upper = 0.008, mass_fraction = 0.5 }}]
"""


def write_run(folder, radii, materials, u, dp, eps, mu=1.8e-5, rho=1.19, recipe_as="dataset", blend="base_case",
              velocity=0.5):
    os.makedirs(os.path.join(folder, "bed"), exist_ok=True)
    os.makedirs(os.path.join(folder, "case/postProcessing/potGrate"), exist_ok=True)
    with h5py.File(os.path.join(folder, "bed/bed.h5"), "w") as f:
        f["/particles/radius"] = np.asarray(radii, float)
        heavy = np.asarray(materials, bool)
        if recipe_as == "dataset":  # the layout of today's beds: string datasets under /metadata
            # names in another order than the recipe's: the particles' indices are into this list
            f["/particles/material"] = np.where(heavy, 0, 1).astype(np.uint16)
            f.create_dataset("metadata/recipe", data=PACK, dtype=h5py.string_dtype())
            f.create_dataset("metadata/material_names", data=["heavy", "granule", "steel"], dtype=h5py.string_dtype())
        else:                       # earlier beds: root attributes, the names one per line
            f["/particles/material"] = np.where(heavy, 1, 0).astype(np.uint16)
            f.attrs["recipe"] = PACK
            f.attrs["material_names"] = "granule\nheavy\nsteel"
        r = f.create_group("report")
        for k, v in dict(bed_height=BED_H, porosity_overall=0.45, porosity_core=0.40, mean_diameter=0.005,
                         coordination_number=5.0, mean_overlap=1e-5, settled=1).items():
            r.attrs[k] = v
        r["radial_porosity"] = np.array([[0.0, 1.0], [0.01, 0.4]])
        r["axial_porosity"] = np.array([[0.0, 0.5], [0.1, 0.4]])
    flow = dict(dp_bed_Pa=dp, dp_bed_mmH2O=dp / 9.80665, dp_pot_Pa=dp, bed_height_m=BED_H, bed_bottom_m=0.0,
                bed_top_m=BED_H, superficial_velocity_m_per_s=u, flow_m3_per_min=60 * u * math.pi * D_POT ** 2 / 4,
                jpu=1.0, mean_bed_porosity=eps, gas_viscosity_Pa_s=mu, gas_density_kg_per_m3=rho)
    with open(os.path.join(folder, "case/postProcessing/potGrate/summary.json"), "w") as f:
        json.dump(flow, f)
    with open(os.path.join(folder, "case/postProcessing/potGrate/axialProfile.csv"), "w") as f:
        f.write("# cell layers\nz_m,p_Pa,alpha\n0.0,%g,0.4\n0.05,%g,0.4\n0.1,0,0.4\n" % (dp, dp / 2))
    with open(os.path.join(folder, "run.json"), "w") as f:
        json.dump(dict(recipe="synthetic.toml", blend=blend, material="granule", cut_m=0.002, seed=7,
                       pot_diameter_m=D_POT, fill_height_m=BED_H, young_modulus_pa=None, force_fraction=None,
                       velocity_m_s=velocity, suction=False), f)


def expected_set_point(radii, u, dp, eps, mu, rho):
    d = 2 * np.asarray(radii)
    d32 = (d ** 3).sum() / (d ** 2).sum()
    ratio = 1.75 * rho * d32 / (150 * mu * (1 - eps))     # b / a
    g0 = dp / BED_H
    a = g0 / (u + ratio * u * u)                          # g0 = a u + (ratio a) u^2
    rho_sp = (101325.0 - 9806.65 / 2) / (287.05 * 293.15)
    b = ratio * a * rho_sp / rho
    g = 9806.65 / 0.535
    U = (-a + math.sqrt(a * a + 4 * b * g)) / (2 * b)
    return U, 60 * U * (535.0 / 1000.0) ** 0.6           # F/A in m/min, h 535 mm, dP 1000 mm H2O


def report(folder, env=None):
    return subprocess.run([sys.executable, "-m", "validation.plots.run_report", folder], capture_output=True, text=True, timeout=300,
                          env=dict(os.environ, **(env or {})))


rng = np.random.default_rng(3)
work = tempfile.mkdtemp(prefix="run_report_checks_")
try:
    radii = rng.uniform(0.001, 0.004, 300)
    mats = (rng.random(300) < 0.2).astype(int)  # a fifth "heavy"
    u, dp, eps, mu, rho = 0.5, 2000.0, 0.42, 1.8e-5, 1.19
    for recipe_as in ("dataset", "attribute"):
        one = os.path.join(work, f"one_{recipe_as}")
        write_run(one, radii, mats, u, dp, eps, mu, rho, recipe_as=recipe_as)
        r = report(one)
        check(f"report of a run folder (recipe as {recipe_as}) succeeds", r.returncode == 0, r.stderr.strip()[-500:])
        if r.returncode != 0:
            continue
        s = json.load(open(os.path.join(one, "summary.json")))
        U, J = expected_set_point(radii, u, dp, eps, mu, rho)
        check(f"set-point velocity over 535 mm ({recipe_as})", abs(s["set_point"]["velocity_m_s"] / U - 1) < 1e-9,
              f"{s['set_point']['velocity_m_s']:.6f} m/s, expected {U:.6f}")
        check(f"JPU at the set point ({recipe_as})", abs(s["set_point"]["jpu"] / J - 1) < 1e-9,
              f"{s['set_point']['jpu']:.4f}, expected {J:.4f}")
        mass = sum(4 / 3 * math.pi * r_ ** 3 * (RHO["heavy"] if m else RHO["granule"]) for r_, m in zip(radii, mats))
        check(f"bed mass, two materials ({recipe_as})", abs(s["bed"]["mass_kg"] / mass - 1) < 1e-12,
              f"{s['bed']['mass_kg']:.6g} kg, expected {mass:.6g}")
        bulk = mass / (math.pi * D_POT ** 2 / 4 * BED_H)
        check(f"bulk density ({recipe_as})", abs(s["bed"]["bulk_density_kg_m3"] / bulk - 1) < 1e-12,
              f"{s['bed']['bulk_density_kg_m3']:.2f} kg/m3, expected {bulk:.2f}")
        m = s["material"]
        pp, pw = m["particle_particle"], m["particle_wall"]
        got = (m["young_modulus_pa"], m["poisson_ratio"], m["density_kg_m3"], pp["friction"], pp["restitution"],
               pp["adhesion_law"], pp["adhesion_params"].get("force_fraction"), pw["friction"], pw["normal_law"])
        want = (2.0e5, 0.3, 2000.0, 0.7, 0.2, "force-fraction", 0.05, 0.4, "hertz")
        check(f"material parameters from the stored pack recipe ({recipe_as})", got == want, f"{got}")
        md = open(os.path.join(one, "report.md")).read()
        check(f"report.md leads with the set-point JPU and the measured pot's ({recipe_as})",
              md.index("JPU = (F/A)") < md.index("## The run") and "measured pot" in md
              and f"{J:.2f}" in md and os.path.exists(os.path.join(one, "published.png")))
        check(f"report.md states the set-point method ({recipe_as})", "Ergun's ratio" in md and "535 mm" in md)

    # The same bed at another porosity: the split moves and so does the answer (the check can fail).
    other = os.path.join(work, "other_eps")
    write_run(other, radii, mats, u, dp, 0.30, mu, rho)
    r = report(other)
    s = json.load(open(os.path.join(other, "summary.json"))) if r.returncode == 0 else {}
    U42, _ = expected_set_point(radii, u, dp, eps, mu, rho)
    check("a porosity of 0.30 gives another set-point velocity",
          bool(s) and abs(s["set_point"]["velocity_m_s"] / U42 - 1) > 1e-3)

    # Seeds: three folders, the spread against numpy of each seed's own expected values.
    seeds = os.path.join(work, "seeds")
    cases = [(2000.0, 0.42), (2300.0, 0.40), (1800.0, 0.44)]
    for k, (dp_k, eps_k) in enumerate(cases, 1):
        write_run(os.path.join(seeds, f"seed-{k}"), radii[: 200 + 30 * k], mats[: 200 + 30 * k], u, dp_k, eps_k, mu, rho)
    r = report(seeds)
    check("report of a --seeds folder succeeds", r.returncode == 0, r.stderr.strip()[-500:])
    if r.returncode == 0:
        s = json.load(open(os.path.join(seeds, "summary.json")))
        jpus = [expected_set_point(radii[: 200 + 30 * k], u, dp_k, eps_k, mu, rho)[1]
                for k, (dp_k, eps_k) in enumerate(cases, 1)]
        for label, values in (("bed pressure drop", [c[0] for c in cases]), ("JPU at the set point over 535 mm", jpus)):
            st = s["spread"][label]
            want = (np.mean(values), np.std(values, ddof=1), np.min(values), np.max(values))
            got = (st["mean"], st["sd"], st["min"], st["max"])
            check(f"seed spread of {label} against numpy", np.allclose(got, want, rtol=1e-12, atol=0), f"{got} vs {want}")
        md = open(os.path.join(seeds, "report.md")).read()
        check("the seeds' report has each seed's row", all(f"[seed-{k}](seed-{k}/report.md)" in md for k in (1, 2, 3)))
        check("each seed folder has its own summary.json",
              all(os.path.exists(os.path.join(seeds, f"seed-{k}", "summary.json")) for k in (1, 2, 3)))
        # seeds.json names the seeds of this call: a seed-3 left by an earlier call is not counted.
        with open(os.path.join(seeds, "seeds.json"), "w") as f:
            json.dump({"folders": ["seed-1", "seed-2"]}, f)
        r = report(seeds)
        st = json.load(open(os.path.join(seeds, "summary.json")))["spread"]["bed pressure drop"] if r.returncode == 0 else {}
        check("seeds.json's list is the seeds counted", st.get("n") == 2 and st.get("max") == 2300.0, f"{st}")
    one_value = spread([4.0])
    check("one seed: no sd", one_value["sd"] is None and one_value["mean"] == 4.0)

    # Damaged folders: one line naming the file, exit 2, no traceback.
    good = os.path.join(work, "one_dataset")

    def damaged(label, damage, names, seed_folder=False):
        folder = os.path.join(work, "damaged_" + "".join(c if c.isalnum() else "_" for c in label))
        if seed_folder:
            for k in (1, 2, 3):
                shutil.copytree(good, os.path.join(folder, f"seed-{k}"))
            target = os.path.join(folder, "seed-2")
        else:
            shutil.copytree(good, folder)
            target = folder
        damage(target)
        r = report(folder)
        err = r.stderr.strip().splitlines()
        ok = (r.returncode == 2 and len(err) == 1 and "Traceback" not in r.stderr + r.stdout
              and err[0].startswith("sinterbed report: error: ") and all(n in err[0] for n in names))
        check(f"damaged: {label}", ok, f"exit {r.returncode}: {r.stderr.strip()[-400:]}")
        return folder

    flow_json = "case/postProcessing/potGrate/summary.json"

    def edit_flow(fn):
        def damage(folder):
            p = os.path.join(folder, flow_json)
            d = json.load(open(p))
            fn(d)
            json.dump(d, open(p, "w"))
        return damage

    def truncate(folder):
        p = os.path.join(folder, "bed/bed.h5")
        os.truncate(p, os.path.getsize(p) // 3)
    trunc = damaged("truncated bed.h5", truncate, ["bed/bed.h5"])
    damaged("flow summary not JSON", lambda f: open(os.path.join(f, flow_json), "w").write('{"dp_bed_Pa": 4'),
            [flow_json, "not JSON"])
    damaged("flow summary lacks dp_bed_Pa", edit_flow(lambda d: d.pop("dp_bed_Pa")), [flow_json, "dp_bed_Pa"])
    damaged("velocity not a number", edit_flow(lambda d: d.update(superficial_velocity_m_per_s="fast")),
            [flow_json, "superficial_velocity_m_per_s"])
    damaged("run.json not JSON", lambda f: open(os.path.join(f, "run.json"), "w").write("nope"), ["run.json"])
    damaged("run.json velocity not a number",
            lambda f: open(os.path.join(f, "run.json"), "w").write('{"blend": "base_case", "velocity_m_s": "0.68"}'),
            ["run.json", "velocity_m_s"])
    damaged("timings.json time not a number",
            lambda f: open(os.path.join(f, "timings.json"), "w").write('{"pack_seconds": null}'),
            ["timings.json", "pack_seconds"])

    def no_report(folder):
        with h5py.File(os.path.join(folder, "bed/bed.h5"), "a") as f:
            del f["report"]
    damaged("bed without /report", no_report, ["bed/bed.h5", "/report"])

    def bad_recipe(folder):
        with h5py.File(os.path.join(folder, "bed/bed.h5"), "a") as f:
            del f["metadata/recipe"]
            f.create_dataset("metadata/recipe", data="[[materials]\nname = ", dtype=h5py.string_dtype())
    damaged("pack recipe not TOML", bad_recipe, ["bed/bed.h5", "TOML"])
    damaged("axial profile missing", lambda f: os.remove(os.path.join(f, "case/postProcessing/potGrate/axialProfile.csv")),
            ["axialProfile.csv", "missing"])
    damaged("one seed's bed truncated", truncate, [os.path.join("seed-2", "bed", "bed.h5")], seed_folder=True)
    r = report(trunc, env={"SINTERBED_DEBUG": "1"})
    check("SINTERBED_DEBUG=1 shows the traceback", r.returncode != 0 and "Traceback" in r.stderr)
finally:
    shutil.rmtree(work, ignore_errors=True)
sys.exit(1 if failures else 0)
