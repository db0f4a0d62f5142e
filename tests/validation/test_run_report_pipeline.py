#!/usr/bin/python3
"""`sinterbed run` of a tiny base-blend recipe (40 x 40 mm, cut at 2 mm: seconds) through its report:
  - the same bed driven at 0.68 m/s and by suction at 1000 mm H2O over its own 40 mm (a velocity
    ten times higher) gives the same set-point velocity over 535 mm within 3 % (the Ergun split
    extrapolates from either side to the same root; a split that ignored the inertial term would
    not: the two runs' gradients per velocity differ by a factor of ~13);
  - the suction run's report names the blend, the material and the pot (not "?" or "0 mm");
  - a run of the DEM pack recipe itself (no blend) says so, with the pot from the pack recipe;
  - `--seeds 2` gives OUT/summary.json with both seeds and their spread.

    run_report_pipeline_checks.py --sinterbed PATH --workdir DIR
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--sinterbed", required=True)
ap.add_argument("--workdir", required=True)
a = ap.parse_args()
shutil.rmtree(a.workdir, ignore_errors=True)
os.makedirs(a.workdir)
failures = []


def check(label, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + label + (f": {detail}" if detail else ""))
    if not ok:
        failures.append(label)


RECIPE = """[granulation]
blend = "base_case"
material = "base_case_sinter"
cut_mm = 2.0
seed = 1

[pot]
diameter_mm = 40.0
bed_height_mm = 40.0
freeboard_mm = 40.0

[dem]
drop_height_mm = 30.0
settle_time_s = 0.1

[flow]
velocity_m_s = 0.68
"""
recipe = os.path.join(a.workdir, "tiny.toml")
with open(recipe, "w") as f:
    f.write(RECIPE)


def run(*args):
    r = subprocess.run([a.sinterbed, "run", *args, "--threads", "1"], capture_output=True, text=True, timeout=900)
    if r.returncode != 0:
        print(r.stdout[-2000:], r.stderr[-2000:])
    return r


def summary(folder):
    path = os.path.join(folder, "summary.json")
    return json.load(open(path)) if os.path.exists(path) else None


velocity = os.path.join(a.workdir, "velocity")
r = run(recipe, "-o", velocity)
check("run at 0.68 m/s", r.returncode == 0, f"exit {r.returncode}")
bed = os.path.join(velocity, "bed", "bed.h5")
suction = os.path.join(a.workdir, "suction")
r = run(recipe, "-o", suction, "--suction", "--bed-file", bed)
check("run of the same bed by suction", r.returncode == 0, f"exit {r.returncode}")
sv, ss = summary(velocity), summary(suction)
if sv and ss:
    uv, us = sv["set_point"]["velocity_m_s"], ss["set_point"]["velocity_m_s"]
    u0v, u0s = sv["flow"]["superficial_velocity_m_per_s"], ss["flow"]["superficial_velocity_m_per_s"]
    check("the two drives ran at different velocities", u0s > 3 * u0v, f"{u0v:.3f} and {u0s:.3f} m/s")
    check("both give the same set-point velocity over 535 mm (3 %)", abs(us / uv - 1) < 0.03,
          f"{uv:.4f} m/s (velocity drive), {us:.4f} m/s (suction)")
    md = open(os.path.join(suction, "report.md")).read()
    check("the suction report names blend, material and pot",
          "Blend **base_case**" in md and "material **base_case_sinter**" in md and "pot 40 mm" in md
          and "?" not in md.split("\n")[2], md.split("\n")[2])
    check("the suction report compares the JPU with the measured pot's", "measured pot" in md and "JPU" in md)

pack = os.path.join(a.workdir, "pack_recipe")
r = run(os.path.join(velocity, "pack_recipe.toml"), "-o", pack, "--bed-file", bed, "--velocity", "0.68")
sp = summary(pack)
check("run of the DEM pack recipe", r.returncode == 0 and sp is not None, f"exit {r.returncode}")
if sp:
    check("its report says there is no blend and gives the pack recipe's pot",
          sp["description"].startswith("DEM pack recipe") and "pot 40 mm" in sp["description"], sp["description"])

seeds = os.path.join(a.workdir, "seeds")
r = run(recipe, "-o", seeds, "--seeds", "2")
s2 = summary(seeds)
check("run --seeds 2", r.returncode == 0 and s2 is not None, f"exit {r.returncode}")
if s2:
    per = [x["set_point"]["jpu"] for x in s2["per_seed"]]
    st = s2["spread"]["JPU at the set point over 535 mm"]
    check("its summary has both seeds and their JPU spread",
          s2["folders"] == ["seed-1", "seed-2"] and st["n"] == 2 and abs(st["mean"] - sum(per) / 2) < 1e-9
          and st["min"] == min(per) and st["max"] == max(per), f"{st}")
shutil.rmtree(a.workdir, ignore_errors=True)
sys.exit(1 if failures else 0)
