#!/usr/bin/python3
"""Cost of the DEM per particle-step on the sinter pour against the monodisperse
bead pour, and its growth with the size ratio, from one run on one machine.

  sinter_pour_cost.py [--sinterbed BIN] [--baseline BIN] [--threads 1] [--N 8000]
                      [--cases beads,mono,10,20,40,80] [--out DIR]

Cases, each `sinterbed pack` on one thread (unless --threads):
  beads   the LIGGGHTS peer's pour (24,500 glass beads of 3 mm, hertz + history;
          make_pour_recipe.py): the reference the targets are stated against;
  mono, 10, 20, 40, 80
          the base-case granules (linear-size + history + constant-torque rolling +
          force-fraction adhesion, embedding of fines, as `sinterbed run` packs them) at a
          fixed particle count N in a 70 mm column (poured from 200 mm): one size (the base case's Sauter mean,
          3.8 mm), and the base-case sieve table cut at 1, 0.5 (the truncated base case),
          0.25 mm and not at all (0.125-10 mm): size ratios 10, 20, 40 and 80 to 1, with
          the run recipes' skin of 1.5 mm (at most 10 smallest diameters).
Each pours, then settles for a fixed 0.5 s. For each: particles, steps, ns per particle-step (time-stepping wall time over the exact
sum over steps of the particle count), its phases (neighbour lists, forces, integration,
checks) per particle-step, rebuilds, steps per rebuild, the force loop, and the ratio to the
bead pour. --baseline BIN runs the same cases with a second binary (an older build) and
prints the speed-up. Figures also in OUT/cost.json.
"""
import argparse
import json
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

# The base-case sieve table (granulation/blends/base_case.toml): classes in m, mass fractions.
BASE_CLASSES = [(0.00475, 0.010, 51.00), (0.002, 0.00475, 39.64), (0.001, 0.002, 7.85),
                (0.0005, 0.001, 1.23), (0.00025, 0.0005, 0.18), (0.000125, 0.00025, 0.08)]
RATIO_CUT = {"10": 0.001, "20": 0.0005, "40": 0.00025, "80": 0.0}


# The base case's laws between granules and against the steel walls (as `sinterbed run` writes them).
LAWS = "".join(f"""[[interactions]]
materials = ["granule", "{other}"]
pairs = "{pairs}"
normal = "linear-size"
tangential = "history"
rolling = "constant-torque"
adhesion = "force-fraction"
restitution = 0.1
friction = 1
rolling_friction = 0.15
adhesion_params = {{ force_fraction = 0.1, distance = 0.0001 }}
""" for other, pairs in (("granule", "particle-particle"), ("steel", "particle-wall")))


def granule_recipe(sizes_toml, n, skin, d_min):
    """A pack recipe of the base-case granules at fixed count in a 70 mm column."""
    return f"""seed = 1
[[materials]]
name = "granule"
density = 2000
youngs_modulus = 105000
poisson_ratio = 0.25
[[materials]]
name = "steel"
density = 7850.0
youngs_modulus = 2.0e11
poisson_ratio = 0.3
{LAWS}[pot]
diameter = 0.07
height = 0.30
wall_material = "steel"
grid_material = "steel"
top_plane = true
top_material = "steel"
[particles]
material = "granule"
{sizes_toml}
[pour]
zone_radius = 0.029
zone_bottom = 0.20
zone_top = 0.274
mass_rate = 1.5
batch_interval = 0.015
initial_velocity = -1.0
target_count = {n}
[settle]
min_time = 0.5
max_time = 0.5
[time_step]
safety_rayleigh = 0.15
safety_contact = 0.15
[checks]
max_overlap_ratio = 5
{"max_speed = 60.0" if d_min < 0.0004 else ""}
[embedding]
enabled = true
min_size_ratio = 4.0
overlap_of_radius = 1.0
[neighbor]
skin = {skin:.4g}
[output]
vtp = false
checkpoint_interval = 0
"""


def sieve_toml(cut):
    kept = [(lo, hi, m) for lo, hi, m in BASE_CLASSES if lo >= cut - 1e-12]
    total = sum(m for _, _, m in kept)
    rows = ",\n".join(f"  {{ lower = {lo}, upper = {hi}, mass_fraction = {m / total:.9f} }}" for lo, hi, m in kept)
    return 'within_class = "number-log-uniform"\nsieve = [\n' + rows + "\n]", min(lo for lo, _, _ in kept)


def recipe_of(case, n, out):
    path = os.path.join(out, f"recipe_{case}.toml")
    if case == "beads":
        text = subprocess.run([sys.executable, os.path.join(HERE, "make_pour_recipe.py"), "--d", "0.003"],
                              check=True, capture_output=True, text=True).stdout
    # every granule case with the run recipes' skin: 1.5 mm, i.e. 1.5 mm / d_min smallest
    # diameters (at most 10)
    elif case == "mono":
        text = granule_recipe("diameter = 0.0038", n, 1.5e-3 / 0.0038, 0.0038)
    else:
        sizes, d_min = sieve_toml(RATIO_CUT[case])
        text = granule_recipe(sizes, n, min(10.0, 1.5e-3 / d_min), d_min)
    with open(path, "w") as f:
        f.write(text)
    return path


def parse_pack(text):
    def num(pattern):
        m = re.search(pattern, text)
        return float(m.group(1)) if m else float("nan")
    m = re.search(r"wall time by phase\s+neighbour lists ([\d.]+) s \((\d+) rebuilds\), forces ([\d.]+) s, "
                  r"integration ([\d.]+) s, checks ([\d.]+) s", text)
    loop = re.search(r"force loop\s+(.+)", text)
    return {
        "particles": int(num(r"particles\s+(\d+)")),
        "steps": int(num(r"in (\d+) steps of")),
        "wall_s": num(r"wall time\s+([\d.]+) s"),
        "particle_steps_per_s": num(r"particle-steps/s\s+([\d.eE+-]+)"),
        "porosity": num(r"porosity \(whole bed\)\s+([\d.]+)"),
        "lists_s": float(m.group(1)), "rebuilds": int(m.group(2)), "forces_s": float(m.group(3)),
        "integration_s": float(m.group(4)), "checks_s": float(m.group(5)),
        "force_loop": loop.group(1).strip() if loop else "(not reported)",
    }


def run_case(binary, case, recipe, out, threads, tag):
    folder = os.path.join(out, f"{tag}_{case}")
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    cmd = [binary, "pack", recipe, "-o", folder, "--threads", str(threads), "--quiet", "--fresh"]
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit(f"{tag} {case}: sinterbed pack failed ({r.returncode}):\n{r.stderr[-2000:]}")
    res = parse_pack(r.stdout)
    ps = res["particle_steps_per_s"] * res["wall_s"]
    res["ns_per_particle_step"] = 1e9 / res["particle_steps_per_s"]
    for k in ("lists_s", "forces_s", "integration_s", "checks_s"):
        res[k.replace("_s", "_ns")] = 1e9 * res[k] / ps
    res["steps_per_rebuild"] = res["steps"] / max(1, res["rebuilds"])
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sinterbed", default=os.environ.get("SINTERBED", os.path.join(ROOT, "build/bin/sinterbed")))
    ap.add_argument("--baseline", default="", help="a second binary (an older build) run on the same cases")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--N", type=int, default=8000, help="particle count of the size-ratio cases")
    ap.add_argument("--cases", default="beads,mono,10,20,40,80")
    ap.add_argument("--out", default="sinter-pour-cost")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    cases = a.cases.split(",")
    for c in cases:
        if c not in ("beads", "mono") and c not in RATIO_CUT:
            sys.exit(f"--cases: unknown case {c!r} (allowed: beads, mono, 10, 20, 40, 80)")
    with open("/proc/cpuinfo") as f:
        model = next((l.split(":", 1)[1].strip() for l in f if l.startswith("model name")), "?")
    print(f"machine: {os.cpu_count()} cores, {model}; load {os.getloadavg()[0]:.2f}; {a.threads} thread(s)")
    binaries = [("now", a.sinterbed)] + ([("baseline", a.baseline)] if a.baseline else [])
    results = {}
    # case by case, the binaries one after the other: a ratio between them is only
    # meaningful within one window of the machine's state
    for c in cases:
        recipe = recipe_of(c, a.N, a.out)
        for tag, binary in binaries:
            print(f"  {tag} {c} ... (load {os.getloadavg()[0]:.2f})", flush=True)
            results[f"{tag}/{c}"] = run_case(binary, c, recipe, a.out, a.threads, tag)
    print()
    label = {"beads": "bead pour (3 mm)", "mono": "granules, one size", "10": "granules 10:1",
             "20": "granules 20:1 (0.5 mm cut)", "40": "granules 40:1", "80": "granules 80:1 (full)"}
    hdr = ("| binary | case | particles | steps | ns/particle-step | x beads | lists | forces | integration "
           "| checks | steps/rebuild | porosity | force loop |")
    print(hdr)
    print("|" + "|".join(["---"] * (hdr.count("|") - 1)) + "|")
    for tag, _ in binaries:
        ref = results.get(f"{tag}/beads")
        for c in cases:
            r = results[f"{tag}/{c}"]
            x = r["ns_per_particle_step"] / ref["ns_per_particle_step"] if ref else float("nan")
            print(f"| {tag} | {label[c]} | {r['particles']} | {r['steps']} | {r['ns_per_particle_step']:.1f} | "
                  f"{x:.2f} | {r['lists_ns']:.1f} | {r['forces_ns']:.1f} | {r['integration_ns']:.1f} | "
                  f"{r['checks_ns']:.1f} | {r['steps_per_rebuild']:.1f} | {r['porosity']:.4f} | {r['force_loop']} |")
    if a.baseline:
        print("\nspeed-up of the current build over the baseline (ns per particle-step):")
        for c in cases:
            b, n = results[f"baseline/{c}"], results[f"now/{c}"]
            print(f"  {label[c]}: {b['ns_per_particle_step']:.1f} -> {n['ns_per_particle_step']:.1f} ns, "
                  f"{b['ns_per_particle_step'] / n['ns_per_particle_step']:.2f}x")
    with open(os.path.join(a.out, "cost.json"), "w") as f:
        json.dump({"threads": a.threads, "N": a.N, "results": results}, f, indent=1)


if __name__ == "__main__":
    main()
