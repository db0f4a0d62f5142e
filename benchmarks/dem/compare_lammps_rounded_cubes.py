#!/usr/bin/python3
"""One rounded-cube pour packed by this engine and by LAMMPS's body/rounded/polyhedron, one after
the other on this machine: solid fraction and particle-steps per second for both.

  compare_lammps_rounded_cubes.py [--sinterbed BIN] [--lmp lmp] [--N 300] [--out DIR]

The pour, identical in both (rounded_cube_pour.py): N cubes of equal-volume diameter 4 mm and
rounding 0.15 of the equal-volume radius (density 1200 kg/m3) rain in batches from a cylinder of
radius 8 mm between 45 and 95 mm into a square box 22 mm wide (four side walls and a floor). A
batch holds as many cubes as the pour's mass rate brings in one batch interval, placed without
overlap at random orientations and moving down at 1 m/s; the interval is long enough for a batch
to leave the zone before the next one comes. Both engines run the same number of steps of the
same size, each inserting a batch every batch interval.

The contact law, as close as the two engines allow:
  normal: a linear spring k_n with a dashpot c_n, the same numbers in both. This engine's `linear`
    law is Fn = k_n d + 2|beta| sqrt(m* k_n) vn, so its restitution is set to the one that gives
    LAMMPS's c_n: for granule pairs (m* = m/2) and, separately, for the walls (m* = m).
  tangential: LAMMPS has a dashpot c_t and its friction mu; this engine has a spring (2/7 k_n),
    the same dashpot sqrt(m* k_t) and Coulomb's limit mu. The packings can differ by that.

Each bed's solid fraction is measured the same way from its final poses (the cubes' true shapes on
a voxel grid, rounded_cube_pour.solid_fractions), beside each engine's kinetic energy per particle
at the end: a bed still in motion has no packing fraction to compare yet. The figures go to
OUT/rounded_cubes_peer.json and the beds' side views to OUT/rounded_cubes_peer.png.
"""

import argparse
import json
import math
import os
import re
import subprocess
import sys
import time

import h5py
import numpy as np

import lammps_rounded_cubes
from rounded_cube_pour import (Pour, box_stl, cube_geometry, cube_inertia, damping, plot_side_views, quat_matrix,
                               restitution, solid_fractions)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def sinterbed_recipe(pour, e_wall):
    return f"""seed = 3
[[materials]]
name = "granule"
density = {pour.density}
youngs_modulus = 1e9
[materials.shape]
kind = "platonic"
solid = "cube"
rounding = {pour.rounding}
[[materials]]
name = "wall"
density = {pour.density}
youngs_modulus = 1e9
[[interactions]]
materials = ["granule", "granule"]
normal = "linear"
normal_params = {{ stiffness = {pour.k_n} }}
restitution = {pour.e_pair}
friction = {pour.mu}
[[interactions]]
materials = ["granule", "wall"]
normal = "linear"
normal_params = {{ stiffness = {pour.k_n} }}
restitution = {e_wall:.6f}
friction = {pour.mu}
[pot]
diameter = {pour.pot_d}
height = {pour.pot_h}
wall_material = "wall"
grid_material = "wall"
[[walls]]
file = "box.stl"
material = "wall"
[particles]
material = "granule"
sieve = [ {{ lower = {pour.d_eq * 0.9999}, upper = {pour.d_eq * 1.0001}, mass_fraction = 1.0 }} ]
[pour]
zone_radius = {pour.zone_r}
zone_bottom = {pour.zone_lo}
zone_top = {pour.zone_hi}
initial_velocity = {-pour.v_in}
mass_rate = {pour.mass_rate}
batch_interval = {pour.batch_dt}
target_count = {pour.n}
[settle]
min_time = {pour.settle}
max_time = {pour.settle}
[time_step]
fixed = {pour.dt}
[output]
vtp = false
"""


def field(text, label):
    m = re.search(rf"^{re.escape(label)}\s+(\S+)", text, re.M)
    return m.group(1) if m else None


def run_sinterbed(pour, binary, out_dir, e_wall, h, r):
    os.makedirs(out_dir, exist_ok=True)
    box_stl(pour, os.path.join(out_dir, "box.stl"))
    recipe = os.path.join(out_dir, "cubes.toml")
    with open(recipe, "w") as f:
        f.write(sinterbed_recipe(pour, e_wall))
    t0 = time.time()
    proc = subprocess.run([binary, "pack", recipe, "-o", os.path.join(out_dir, "out"), "--threads", "1"],
                          capture_output=True, text=True)
    wall = time.time() - t0
    text = proc.stdout.replace("\r", "\n")
    with open(os.path.join(out_dir, "log.txt"), "w") as f:
        f.write(text + proc.stderr)
    if proc.returncode != 0:
        sys.exit(f"sinterbed pack failed: {(proc.stderr or text).strip().splitlines()[-1]}")
    with h5py.File(os.path.join(out_dir, "out", "bed.h5"), "r") as f:
        x = f["/particles/position"][:]
        q = f["/particles/orientation"][:]
        core = f["/shapes/0/core_vertices"][:]
        stored_r = float(f["/shapes/0"].attrs["rounding"])
    # The stored body (at unit equal-volume diameter) must be the cube computed here.
    h_unit, r_unit = cube_geometry(1.0, pour.rounding)
    if abs(np.abs(core).max() - h_unit) > 1e-9 or abs(stored_r - r_unit) > 1e-9:
        sys.exit(f"compare_lammps_rounded_cubes: the bed's cube (half-edge {np.abs(core).max()}, rounding {stored_r}) "
                 f"is not the one computed here ({h_unit}, {r_unit})")
    axes = np.array([quat_matrix(qi).T for qi in q])      # rows: body axes in the world
    interior, whole, z_top = solid_fractions(pour, x, axes, h, r)
    n_out = int(field(text, "particles"))
    return {"engine": "sinterbed", "particles": n_out, "steps": int(re.search(r"in (\d+) steps", text).group(1)),
            "time_step_s": pour.dt, "simulated_time_s": float(field(text, "simulated time")),
            "kinetic_energy_per_particle_J": float(field(text, "kinetic energy")) / n_out,
            "wall_time_s": wall, "particle_steps_per_s": float(field(text, "particle-steps/s")),
            "solid_fraction_interior": interior, "solid_fraction_whole": whole, "bed_top_mm": 1e3 * z_top,
            "centres": x}


def print_table(rows):
    print(f"\n{'engine':<34}{'particles':>10}{'steps':>8}{'interior':>10}{'whole':>8}{'top mm':>8}"
          f"{'KE/particle J':>15}{'p-steps/s':>12}{'wall s':>9}")
    for row in rows:
        print(f"{row['engine']:<34}{row['particles']:>10}{row['steps']:>8}{row['solid_fraction_interior']:>10.4f}"
              f"{row['solid_fraction_whole']:>8.4f}{row['bed_top_mm']:>8.2f}"
              f"{row['kinetic_energy_per_particle_J']:>15.3g}{row['particle_steps_per_s']:>12.4g}"
              f"{row['wall_time_s']:>9.1f}")
    if len(rows) == 2:
        print(f"speed ratio (this engine / LAMMPS, particle-steps per second, 1 core each): "
              f"{rows[0]['particle_steps_per_s'] / rows[1]['particle_steps_per_s']:.2f}")


def main():
    default = Pour()
    ap = argparse.ArgumentParser(description=" ".join(__doc__.split("\n\n")[0].split()))
    ap.add_argument("--sinterbed", default=os.path.join(ROOT, "build", "bin", "sinterbed"))
    ap.add_argument("--lmp", default="lmp")
    ap.add_argument("--N", type=int, default=default.n)
    ap.add_argument("--per-batch", type=int, default=default.per_batch)
    ap.add_argument("--out", default="rounded_cubes_peer")
    ap.add_argument("--only", choices=["sinterbed", "lammps"])
    ap.add_argument("--rounding", type=float, default=default.rounding,
                    help="rounding over the equal-volume radius (LAMMPS's body contact gains energy at 0.3)")
    ap.add_argument("--restitution", type=float, default=default.e_pair, help="granule-granule restitution, in (0, 1)")
    ap.add_argument("--lammps-dt-divisor", type=int, default=1,
                    help="LAMMPS's time step is the common one over this (its body contact may need a finer one)")
    a = ap.parse_args()
    pour = Pour(n=a.N, per_batch=a.per_batch, rounding=a.rounding, e_pair=a.restitution)
    os.makedirs(a.out, exist_ok=True)
    h, r = cube_geometry(pour.d_eq, pour.rounding)
    inertia = cube_inertia(h, r, pour.mass)
    m_pair, m_wall = pour.mass / 2, pour.mass
    c_n = damping(pour.e_pair, m_pair, pour.k_n)
    e_wall = restitution(c_n, m_wall, pour.k_n)
    c_t = math.sqrt(m_pair * 2 / 7 * pour.k_n)
    t_total = (pour.batches * pour.steps_between + pour.steps_after) * pour.dt
    print(f"rounded cubes: equal-volume d {1e3 * pour.d_eq:g} mm, core edge {2e3 * h:.4f} mm, rounding "
          f"{1e3 * r:.4f} mm, mass {pour.mass:.4g} kg, I/(m d^2) {inertia / pour.mass / pour.d_eq ** 2:.5f}")
    print(f"contact: k_n {pour.k_n:g} N/m, c_n {c_n:.4g} kg/s (e {pour.e_pair} pairs, {e_wall:.3f} walls), "
          f"c_t {c_t:.4g} kg/s, mu {pour.mu}; dt {pour.dt:g} s; {pour.batches} batches of {pour.per_batch} every "
          f"{pour.batch_dt} s, then {pour.settle} s; {t_total:.4f} s in all")
    rows = []
    steps_after = pour.steps_after
    if a.only != "lammps":
        rows.append(run_sinterbed(pour, a.sinterbed, os.path.join(a.out, "sinterbed"), e_wall, h, r))
        # LAMMPS settles until it has run as many steps as this engine did
        steps_after = max(steps_after, rows[0]["steps"] - pour.batches * pour.steps_between)
    if a.only != "sinterbed":
        rows.append(lammps_rounded_cubes.run(pour, a.lmp, os.path.join(a.out, "lammps"), h, r, inertia, c_n, c_t,
                                             steps_after, a.lammps_dt_divisor))
    print_table(rows)
    plot_side_views(pour, rows, os.path.join(a.out, "rounded_cubes_peer.png"))
    for row in rows:
        del row["centres"]
    with open(os.path.join(a.out, "rounded_cubes_peer.json"), "w") as f:
        json.dump({"N": pour.n, "rows": rows, "machine_cores": os.cpu_count()}, f, indent=1)


if __name__ == "__main__":
    main()
