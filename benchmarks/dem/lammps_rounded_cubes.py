"""The rounded-cube pour as a LAMMPS body/rounded/polyhedron run: the batches' data files, the
input deck, and the bed read back from LAMMPS's vertex dump.

LAMMPS runs in units of mm, mg and ms (its body contact has tolerances made for bodies of size
about 1). Then a force of 1 mg mm/ms^2 is 1e-3 N, a stiffness of 1 mg/ms^2 is 1 N/m, a damping
of 1 mg/ms is 1e-3 kg/s and an energy of 1 mg mm^2/ms^2 is 1e-6 J.
"""
import os
import random
import re
import subprocess
import sys
import time

import numpy as np

from rounded_cube_pour import (CUBE_E, CUBE_F, CUBE_V, batch_positions, bounding_radius, random_rotation,
                               solid_fractions)

MM = 1e3  # mm per m


def batch_file(pour, path, pts, rng, h, r, inertia):
    """A LAMMPS data file of cubes at `pts` with random orientations."""
    half = MM * pour.box / 2
    lines = ["rounded cubes", f"{len(pts)} atoms", f"{len(pts)} bodies", "1 atom types",
             f"{-half} {half} xlo xhi", f"{-half} {half} ylo yhi", f"0 {MM * 4 * pour.pot_h} zlo zhi", "", "Atoms", ""]
    for i, p in enumerate(pts):
        lines.append(f"{i + 1} 1 1 {pour.mass * 1e6:.9g} {MM * p[0]:.9g} {MM * p[1]:.9g} {MM * p[2]:.9g}")
    lines += ["", "Bodies", ""]
    inertia_mg_mm2 = inertia * 1e6 * MM * MM
    for i in range(len(pts)):
        R = random_rotation(rng)
        lines += [f"{i + 1} 3 79", "8 12 6", f"{inertia_mg_mm2:.9g} {inertia_mg_mm2:.9g} {inertia_mg_mm2:.9g} 0 0 0"]
        for v in CUBE_V:
            w = R @ (h * MM * np.array(v, dtype=float))
            lines.append(f"{w[0]:.12g} {w[1]:.12g} {w[2]:.12g}")
        lines += [f"{a} {b}" for a, b in CUBE_E] + [" ".join(map(str, f)) for f in CUBE_F]
        lines.append(f"{2 * r * MM:.9g}")  # the rounding's diameter
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def deck(pour, batches, steps_between, steps_after, c_n, c_t, dt):
    """The input deck: each batch read in, set moving down, then run for a batch interval; then
    the settling; then the vertices dumped."""
    half = MM * pour.box / 2
    cn, ct = c_n * 1e3, c_t * 1e3
    wall = f"wall/body/polyhedron {pour.k_n:.9g} {cn:.9g} {ct:.9g}"
    down = f"0 0 {-pour.v_in:.9g} units box"
    out = ["units lj", "dimension 3", "boundary f f fm", "comm_modify vel yes",
           "atom_style body rounded/polyhedron 1 8", "atom_modify map array",
           f"read_data {batches[0]}",
           f"pair_style body/rounded/polyhedron {cn:.9g} {ct:.9g} {pour.mu} 1 0.05",
           f"pair_coeff * * {pour.k_n:.9g} 0",
           f"neighbor {0.25 * pour.d_eq * MM:.6g} bin", "neigh_modify every 1 delay 0 check yes",
           f"timestep {dt * 1e3:.9g}",
           "fix integrate all nve/body",
           f"fix gravity all gravity {pour.gravity * 1e-3:.9g} vector 0 0 -1",
           f"fix floor all {wall} zplane 0.0 NULL",
           f"fix sidex all {wall} xplane {-half:.9g} {half:.9g}",
           f"fix sidey all {wall} yplane {-half:.9g} {half:.9g}",
           f"velocity all set {down}",
           "compute translational all ke", "thermo_style custom step atoms c_translational", "thermo 5000",
           f"run {steps_between}"]
    for b in batches[1:]:
        out += [f"read_data {b} add append group fresh", f"velocity fresh set {down}", "group fresh delete",
                f"run {steps_between}"]
    out += [f"run {steps_after}",
            "compute vertices all body/local id 1 2 3",
            "dump poses all local 1 vertices.txt index c_vertices[1] c_vertices[2] c_vertices[3] c_vertices[4]",
            "run 0"]
    return "\n".join(out) + "\n"


def cube_frames(rows, n):
    """Centres (m) and body axes of the cubes from the vertex dump (atom id, x, y, z per vertex,
    in the order of CUBE_V)."""
    by_id = {}
    for aid, x, y, z in rows:
        by_id.setdefault(int(aid), []).append(np.array([x, y, z]) / MM)
    if len(by_id) != n or any(len(v) != 8 for v in by_id.values()):
        sys.exit(f"lammps_rounded_cubes: the vertex dump holds {len(by_id)} bodies, {n} expected")
    centres, axes = [], []
    for aid in sorted(by_id):
        v = by_id[aid]
        ex, ey, ez = v[0] - v[3], v[0] - v[1], v[0] - v[4]   # +x, +y, +z of CUBE_V
        axes.append(np.array([ex / np.linalg.norm(ex), ey / np.linalg.norm(ey), ez / np.linalg.norm(ez)]))
        centres.append(sum(v) / 8)
    return np.array(centres), np.array(axes)


def read_vertices(path):
    rows, entries = [], False
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM: ENTRIES"):
                entries = True
            elif entries and line.strip():
                _, aid, x, y, z = line.split()[:5]
                rows.append((aid, float(x), float(y), float(z)))
    return rows


def run(pour, lmp, out_dir, h, r, inertia, c_n, c_t, steps_after, dt_divisor=1):
    """Pack the pour with LAMMPS in out_dir; the row of figures for the comparison."""
    steps_between, steps_after, dt = pour.steps_between * dt_divisor, steps_after * dt_divisor, pour.dt / dt_divisor
    os.makedirs(out_dir, exist_ok=True)
    rng = random.Random(11)
    bound = bounding_radius(h, r)
    names, left = [], pour.n
    while left > 0:
        k = min(pour.per_batch, left)
        names.append(f"batch{len(names)}.data")
        batch_file(pour, os.path.join(out_dir, names[-1]), batch_positions(pour, rng, k, bound), rng, h, r, inertia)
        left -= k
    with open(os.path.join(out_dir, "in.cubes"), "w") as f:
        f.write(deck(pour, names, steps_between, steps_after, c_n, c_t, dt))
    t0 = time.time()
    proc = subprocess.run([lmp, "-in", "in.cubes", "-log", "log.lammps", "-screen", "none"], cwd=out_dir,
                          capture_output=True, text=True)
    wall = time.time() - t0
    log_path = os.path.join(out_dir, "log.lammps")
    log = open(log_path).read() if os.path.exists(log_path) else ""
    if proc.returncode != 0 or "ERROR" in log:
        err = [ln for ln in (log + proc.stderr).splitlines() if "ERROR" in ln]
        sys.exit(f"LAMMPS failed: {err[-1] if err else proc.returncode}")
    loops = re.findall(r"^Loop time of (\S+) on \d+ procs for (\d+) steps with (\d+) atoms", log, re.M)
    loop = sum(float(t) for t, _, _ in loops)
    psteps = sum(int(s) * int(n) for _, s, n in loops)
    centres, axes = cube_frames(read_vertices(os.path.join(out_dir, "vertices.txt")), pour.n)
    interior, whole, z_top = solid_fractions(pour, centres, axes, h, r)
    steps = len(names) * steps_between + steps_after
    ke = re.findall(r"^\s+\d+\s+\d+\s+(\S+)\s*$", log, re.M)  # per atom (thermo normalises), 1e-6 J
    return {"engine": "lammps body/rounded/polyhedron", "particles": pour.n, "steps": steps, "time_step_s": dt,
            "simulated_time_s": steps * dt,
            "kinetic_energy_per_particle_J": 1e-6 * float(ke[-1]) if ke else float("nan"),
            "wall_time_s": wall, "loop_time_s": loop,
            "particle_steps_per_s": psteps / loop if loop > 0 else float("nan"),
            "solid_fraction_interior": interior, "solid_fraction_whole": whole, "bed_top_mm": 1e3 * z_top,
            "centres": centres}
