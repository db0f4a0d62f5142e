#!/usr/bin/python3
"""Cost of shaped granules per particle-step against spheres of the same equal-volume sizes,
from one run on one machine.

  shape_cost.py [--sinterbed BIN] [--threads 1] [--N 800] [--shapes sphere,cube,...] [--out DIR]

Each case is one `sinterbed pack` of N granules (3-4 mm by equal-volume diameter, density
1200 kg/m3, E 1e9 Pa, friction 0.4, restitution 0.5) poured into a 40 mm pot and settled for at
least 0.2 s. The shapes: `sphere`, the Platonic solids by name (`tetrahedron`, `cube`,
`octahedron`, `dodecahedron`, `icosahedron`) with rounding 0.15, `poly4` and `poly25` (random
rounded polyhedra of 4 and 25 corners, rounding 0.15), and `polygon4` and `polygon25` (polygon
prisms, thickness 0.3). For each: particles, core porosity, sphericity, particle-steps per
second and the cost per particle-step over the spheres'. The figures also go to OUT/shape_cost.json.
"""
import argparse
import json
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PLATONIC = ("tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron")


def shape_table(name):
    if name == "sphere":
        return ""
    if name in PLATONIC:
        return f'[materials.shape]\nkind = "platonic"\nsolid = "{name}"\nrounding = 0.15\n'
    m = re.fullmatch(r"(poly|polygon)(\d+)", name)
    if not m:
        sys.exit(f"shape_cost.py: --shapes: unknown shape {name!r}")
    if m.group(1) == "poly":
        return f'[materials.shape]\nkind = "polyhedron"\ncorners = {m.group(2)}\nrounding = 0.15\nseed = 7\n'
    return f'[materials.shape]\nkind = "polygon"\ncorners = {m.group(2)}\nthickness = 0.3\nrounding = 0.15\n'


def recipe(name, n):
    return f"""seed = 3
[[materials]]
name = "plastic"
density = 1200
youngs_modulus = 1e9
poisson_ratio = 0.3
{shape_table(name)}
[[interactions]]
materials = ["plastic", "plastic"]
restitution = 0.5
friction = 0.4
[pot]
diameter = 0.04
height = 0.09
[particles]
material = "plastic"
sieve = [ {{ lower = 0.003, upper = 0.004, mass_fraction = 1.0 }} ]
[pour]
zone_bottom = 0.05
mass_rate = 0.2
batch_interval = 0.01
target_count = {n}
[settle]
min_time = 0.2
max_time = 0.6
[output]
vtp = false
"""


def field(text, label):
    m = re.search(rf"^{re.escape(label)}\s+(\S+)", text, re.M)
    return m.group(1) if m else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sinterbed", default=os.path.join(ROOT, "build", "bin", "sinterbed"))
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--N", type=int, default=800)
    ap.add_argument("--shapes", default="sphere,cube,tetrahedron,octahedron,icosahedron,poly4,poly25")
    ap.add_argument("--out", default="shape_cost")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for name in a.shapes.split(","):
        path = os.path.join(a.out, f"{name}.toml")
        with open(path, "w") as f:
            f.write(recipe(name, a.N))
        run = subprocess.run([a.sinterbed, "pack", path, "-o", os.path.join(a.out, name), "--threads", str(a.threads)],
                             capture_output=True, text=True)
        text = run.stdout.replace("\r", "\n")
        if run.returncode != 0:
            rows.append({"shape": name, "error": (run.stderr or text).strip().splitlines()[-1]})
            print(f"{name}: failed: {rows[-1]['error']}", flush=True)
            continue
        sph = re.search(r"sphericity ([0-9.]+)", text)
        rows.append({"shape": name, "particles": int(field(text, "particles")),
                     "porosity_core": float(field(text, "porosity (core)")),
                     "sphericity": float(sph.group(1)) if sph else 1.0,
                     "particle_steps_per_s": float(field(text, "particle-steps/s"))})
        print(f"{name}: {rows[-1]}", flush=True)
    ref = next((r for r in rows if r["shape"] == "sphere" and "error" not in r), None)
    print(f"\n{'shape':<14}{'particles':>10}{'core porosity':>15}{'sphericity':>12}{'p-steps/s':>12}{'cost / spheres':>16}")
    for r in rows:
        if "error" in r:
            print(f"{r['shape']:<14}  failed: {r['error']}")
            continue
        ratio = ref["particle_steps_per_s"] / r["particle_steps_per_s"] if ref else float("nan")
        r["cost_over_spheres"] = ratio
        print(f"{r['shape']:<14}{r['particles']:>10}{r['porosity_core']:>15.4f}{r['sphericity']:>12.4f}"
              f"{r['particle_steps_per_s']:>12.3g}{ratio:>16.2f}")
    with open(os.path.join(a.out, "shape_cost.json"), "w") as f:
        json.dump({"threads": a.threads, "N": a.N, "rows": rows}, f, indent=1)


if __name__ == "__main__":
    main()
