#!/usr/bin/python3
"""One recipe packed by both engines, one after the other on this machine: this engine
(engine.kind = "sinterbed") on 1 and 2 threads and LAMMPS (engine.kind = "lammps") on 1 and 2
MPI ranks, each bed then flowed at 0.68 m/s. Prints particles, porosities, the pressure drop,
particle-steps per second and wall time, and the ratios between the engines.

  compare_lammps_engine.py --sinterbed build/bin/sinterbed --out DIR --pack-recipe beads.toml
  compare_lammps_engine.py --sinterbed build/bin/sinterbed --out DIR --run-recipe base.toml
  (--configs sinterbed:1 sinterbed:2 lammps:1 lammps:2 by default)

A pack recipe's bed is flowed by `sinterbed flow --bed-file` in its own pot; a run recipe
(its [dem] laws must be ones both engines have) runs whole through `sinterbed run`.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import time

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--sinterbed", required=True)
ap.add_argument("--out", required=True)
g = ap.add_mutually_exclusive_group(required=True)
g.add_argument("--pack-recipe")
g.add_argument("--run-recipe")
ap.add_argument("--configs", nargs="+", default=["sinterbed:1", "sinterbed:2", "lammps:1", "lammps:2"])
ap.add_argument("--velocity", type=float, default=0.68)
a = ap.parse_args()
os.makedirs(a.out, exist_ok=True)
text = open(a.pack_recipe or a.run_recipe).read()


def variant(engine, n):
    if a.pack_recipe:
        if re.search(r"^\[engine\]", text, re.M):
            sys.exit("compare_lammps_engine: the pack recipe has its own [engine] table; remove it")
        return text + (f'\n[engine]\nkind = "lammps"\nranks = {n}\n' if engine == "lammps" else "")
    if not re.search(r"^\[dem\]", text, re.M):
        return text + f'\n[dem]\nengine = "{engine}"\n' + (f"ranks = {n}\n" if engine == "lammps" else "")
    return re.sub(r"^\[dem\]\n", f'[dem]\nengine = "{engine}"\n' + (f"ranks = {n}\n" if engine == "lammps" else ""),
                  text, count=1, flags=re.M)


def grab(pattern, s, cast=float):
    m = re.search(pattern, s, re.M)
    return cast(m.group(1)) if m else None


rows = []
for cfg in a.configs:
    engine, n = cfg.split(":")
    n = int(n)
    name = f"{engine}_{n}"
    recipe = os.path.join(a.out, name + ".toml")
    with open(recipe, "w") as f:
        f.write(variant(engine, n))
    out = os.path.join(a.out, name)
    threads = ["--threads", str(n if engine == "sinterbed" else 1)]
    cmd = [a.sinterbed, "pack" if a.pack_recipe else "run", recipe, "-o", out, "--fresh", *threads]
    if a.pack_recipe:
        cmd.append("-q")
    t0 = time.time()
    res = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.time() - t0
    log = res.stdout + res.stderr
    with open(out + ".log", "w") as f:
        f.write(" ".join(cmd) + "\n" + log)
    if res.returncode != 0:
        sys.exit(f"compare_lammps_engine: {name} failed (log {out}.log):\n{log[-2000:]}")
    row = dict(config=name, engine=engine, n=n, particles=grab(r"particles\s+(\d+)", log, int),
               porosity=grab(r"porosity \(whole bed\)\s+([0-9.]+)", log),
               core=grab(r"porosity \(core\)\s+([0-9.]+)", log),
               ps=grab(r"particle-steps/s\s+([0-9.e+]+)", log), pack_wall=grab(r"wall time\s+([0-9.]+) s", log),
               stage_wall=wall)
    if a.pack_recipe:
        bed = os.path.join(out, "bed.h5")
        pot = grab(r"^diameter\s*=\s*([0-9.e-]+)", text)
        case = os.path.join(a.out, name + "_flow")
        fres = subprocess.run([a.sinterbed, "flow", "--bed-file", bed, "--diameter-mm", f"{1e3 * pot:g}",
                               "--velocity", str(a.velocity), "-o", case], capture_output=True, text=True)
        if fres.returncode != 0:
            sys.exit(f"compare_lammps_engine: the flow of {name} failed:\n{(fres.stdout + fres.stderr)[-2000:]}")
        s = json.load(open(os.path.join(case, "postProcessing", "potGrate", "summary.json")))
    else:
        s = json.load(open(os.path.join(out, "summary.json")))
    flow = s.get("flow", s)
    row["dp"] = flow.get("dp_bed_Pa")
    rows.append(row)
    print(f"{name}: {row}", flush=True)

print()
print("| config | particles | porosity (whole / core) | dP at {:g} m/s (Pa) | particle-steps/s | pack wall (s) |".format(a.velocity))
print("|---|---|---|---|---|---|")
for r in rows:
    print(f"| {r['config']} | {r['particles']} | {r['porosity']:.4f} / {r['core']:.4f} | {r['dp']:.1f} | {r['ps']:.4g} | "
          f"{r['pack_wall']:.1f} |")
by = {r["config"]: r for r in rows}
ref = by.get("sinterbed_1") or rows[0]
print()
for r in rows:
    if r is ref:
        continue
    print(f"{r['config']} vs {ref['config']}: porosity {r['porosity'] - ref['porosity']:+.4f}, dP "
          f"{100 * (r['dp'] / ref['dp'] - 1):+.2f} %, particle-steps/s x{r['ps'] / ref['ps']:.3f}")
for e in ("sinterbed", "lammps"):
    if f"{e}_1" in by and f"{e}_2" in by:
        print(f"{e}: 2 over 1 {'threads' if e == 'sinterbed' else 'ranks'} x{by[f'{e}_2']['ps'] / by[f'{e}_1']['ps']:.3f} "
              "in particle-steps/s")
json.dump(rows, open(os.path.join(a.out, "compare.json"), "w"), indent=1)
