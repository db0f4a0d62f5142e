#!/usr/bin/python3
"""CTest check of the LAMMPS pack engine. The same bead pour (600 x 3 mm glass beads, Hertz
and Mindlin, no rolling or adhesion: laws both engines have) packed by this engine and by
LAMMPS on 1 and 2 MPI ranks gives the same bed: every bead, and the porosity within 0.015 (a
600-bead pour's seed scatter is about 0.005). The deck that `pack` writes reruns by hand with
`lmp -in in.pack` to the same bed, bit for bit on one rank; `--resume` reads a finished LAMMPS
pack back without rerunning it, and continues one stopped by SIGTERM from its last checkpoint. A run recipe whose laws LAMMPS lacks is refused before any
packing, naming the law and what the engine allows.

    lammps_engine_checks.py --sinterbed PATH --workdir DIR
"""
import argparse
import filecmp
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("--sinterbed", required=True)
ap.add_argument("--workdir", required=True)
a = ap.parse_args()
shutil.rmtree(a.workdir, ignore_errors=True)
os.makedirs(a.workdir)
failures = []


def check(ok, what, detail=""):
    print(("PASS " if ok else "FAIL ") + what + ("" if ok or not detail else f" ({detail})"), flush=True)
    if not ok:
        failures.append(what)


RECIPE = """seed = 3
[[materials]]
name = "glass"
density = 2500.0
youngs_modulus = 5.0e6
poisson_ratio = 0.25
[[materials]]
name = "steel"
density = 7850.0
youngs_modulus = 2.0e11
poisson_ratio = 0.3
[[interactions]]
materials = ["glass", "glass"]
pairs = "particle-particle"
normal = "hertz"
tangential = "history"
restitution = 0.5
friction = 0.4
[[interactions]]
materials = ["glass", "steel"]
pairs = "particle-wall"
normal = "hertz"
tangential = "history"
restitution = 0.5
friction = 0.4
[pot]
diameter = 0.03
height = 0.08
wall_material = "steel"
grid_material = "steel"
[particles]
material = "glass"
diameter = 0.003
[pour]
mass_rate = 0.05
target_count = 600
zone_bottom = 0.05
[settle]
min_time = 0.05
max_time = 1.0
kinetic_energy_per_particle = 1e-9
max_speed = 0.01
[output]
vtp = false
"""


def pack(name, engine_table, extra=()):
    path = os.path.join(a.workdir, name + ".toml")
    with open(path, "w") as f:
        f.write(RECIPE + engine_table)
    out = os.path.join(a.workdir, name)
    res = subprocess.run([a.sinterbed, "pack", path, "-o", out, "-q", *extra], capture_output=True, text=True)
    return res, out


def porosity(text):
    m = re.search(r"porosity \(whole bed\)\s+([0-9.]+)", text)
    return float(m.group(1)) if m else float("nan")


own, own_out = pack("own", "")
check(own.returncode == 0, "this engine packs the bead pour", own.stderr.strip()[-300:])
beds = {}
p_by = {}
for name, table in [("lammps1", '[engine]\nkind = "lammps"\n'), ("lammps2", '[engine]\nkind = "lammps"\nranks = 2\n')]:
    res, out = pack(name, table)
    check(res.returncode == 0, f"{name}: LAMMPS packs the bead pour", (res.stdout + res.stderr).strip()[-600:])
    if res.returncode != 0:
        continue
    beds[name] = out
    p_own, p = porosity(own.stdout), porosity(res.stdout)
    p_by[name] = p
    check(abs(p - p_own) <= 0.015, f"{name}: porosity {p:.4f} within 0.015 of this engine's {p_own:.4f}")
    with h5py.File(os.path.join(out, "bed.h5"), "r") as h:
        r = h["particles/radius"][:]
        x = h["particles/position"][:]
        check(len(r) == 600 and np.allclose(r, 0.0015), f"{name}: bed.h5 holds the 600 beads of 3 mm ({len(r)})")
        inside = np.hypot(x[:, 0], x[:, 1]) + r <= 0.015 + 0.3 * 0.0015
        check(bool(inside.all()) and (x[:, 2] - r > -0.3 * 0.0015).all(),
              f"{name}: every bead inside the pot, none deeper in a wall than 0.3 radii")
    check(os.path.exists(os.path.join(out, "lammps", "in.pack")), f"{name}: the deck is kept beside the bed")

if "lammps2" in beds:
    shutil.copytree(beds["lammps2"], os.path.join(a.workdir, "lammps2_first"))
if "lammps1" in beds:
    # The deck reruns by hand, unchanged, to the same bed.
    src = os.path.join(beds["lammps1"], "lammps")
    again = os.path.join(a.workdir, "by_hand")
    shutil.copytree(src, again, ignore=shutil.ignore_patterns("bed.dump", "*.restart", "log.lammps", "lmp.out"))
    res = subprocess.run(["lmp", "-in", "in.pack", "-log", "none", "-screen", "none"], cwd=again)
    check(res.returncode == 0 and filecmp.cmp(os.path.join(src, "bed.dump"), os.path.join(again, "bed.dump"),
                                              shallow=False),
          "lmp -in in.pack by hand gives the same bed.dump, bit for bit")
    # --resume reads the finished pack back.
    res, _ = pack("lammps1", '[engine]\nkind = "lammps"\n', ("--resume",))
    check(res.returncode == 0 and "reading back the finished LAMMPS pack" in res.stdout,
          "--resume reads a finished LAMMPS pack back without running it again")
    res, _ = pack("lammps1", '[engine]\nkind = "lammps"\n')
    check(res.returncode != 0 and "--resume" in res.stderr and "--fresh" in res.stderr,
          "a second pack into the same folder asks for --resume or --fresh", res.stderr.strip()[-200:])

if "lammps2" in beds:
    # --deck-only, then the deck run by hand on 2 ranks, then --resume: the bed of `pack` on 2 ranks.
    res, out = pack("lammps2", '[engine]\nkind = "lammps"\nranks = 2\n', ("--fresh", "--deck-only"))
    shutil.rmtree(os.path.join(a.workdir, "deck2"), ignore_errors=True)
    shutil.move(out, os.path.join(a.workdir, "deck2"))
    lam = os.path.join(a.workdir, "deck2", "lammps")
    mpi = ["mpirun", "-np", "2", "--oversubscribe"] + (["--allow-run-as-root"] if os.geteuid() == 0 else [])
    run = subprocess.run(mpi + ["lmp", "-in", "in.pack", "-log", "log.lammps", "-screen", "none"], cwd=lam)
    same = run.returncode == 0 and filecmp.cmp(os.path.join(lam, "bed.dump"),
                                               os.path.join(a.workdir, "lammps2_first", "lammps", "bed.dump"),
                                               shallow=False)
    check(same, "--deck-only, then mpirun -np 2 lmp -in in.pack by hand: the same bed.dump as pack on 2 ranks")
    res = subprocess.run([a.sinterbed, "pack", os.path.join(a.workdir, "lammps2.toml"), "-o",
                          os.path.join(a.workdir, "deck2"), "--resume", "-q"], capture_output=True, text=True)
    check(res.returncode == 0 and abs(porosity(res.stdout) - p_by["lammps2"]) < 1e-12,
          "--resume reads the hand-run deck back to the same porosity", (res.stdout + res.stderr)[-400:])

# A LAMMPS pack stopped by SIGTERM resumes from its last checkpoint (a restart file every
# 0.05 s) and ends with every bead, at the porosity of the pack that was not stopped.
ck = (RECIPE.replace("target_count = 600", "target_count = 1200").replace("height = 0.08", "height = 0.12")
      .replace("zone_bottom = 0.05", "zone_bottom = 0.09").replace("[output]\n", "[output]\ncheckpoint_interval = 0.05\n")
      + '[engine]\nkind = "lammps"\n')
ck_path = os.path.join(a.workdir, "checkpointed.toml")
with open(ck_path, "w") as f:
    f.write(ck)
whole = subprocess.run([a.sinterbed, "pack", ck_path, "-o", os.path.join(a.workdir, "ck_whole"), "-q"],
                       capture_output=True, text=True)
check(whole.returncode == 0, "the checkpointed LAMMPS pack runs whole", (whole.stdout + whole.stderr)[-400:])
stopped_dir = os.path.join(a.workdir, "ck_stopped")
proc = subprocess.Popen([a.sinterbed, "pack", ck_path, "-o", stopped_dir, "-q"], stdout=subprocess.PIPE,
                        stderr=subprocess.PIPE, text=True)
marker = os.path.join(stopped_dir, "lammps", "checkpoint.txt")
deadline = time.time() + 120
while time.time() < deadline and not os.path.exists(marker) and proc.poll() is None:
    time.sleep(0.2)
time.sleep(0.5)
proc.send_signal(signal.SIGTERM)
out, err = proc.communicate(timeout=60)
check(proc.returncode != 0 and "--resume continues from it" in err, "SIGTERM stops the LAMMPS pack, naming --resume",
      err[-300:])
res = subprocess.run([a.sinterbed, "pack", ck_path, "-o", stopped_dir, "--resume", "-q"], capture_output=True, text=True)
m = re.search(r"particles\s+(\d+)", res.stdout)
check(res.returncode == 0 and "resuming the LAMMPS pack" in res.stdout and m and int(m.group(1)) == 1200,
      "--resume continues from the checkpoint to all 1200 beads", (res.stdout + res.stderr)[-600:])
if whole.returncode == 0 and res.returncode == 0:
    check(abs(porosity(res.stdout) - porosity(whole.stdout)) <= 0.015,
          f"the resumed bed's porosity {porosity(res.stdout):.4f} within 0.015 of the whole pack's {porosity(whole.stdout):.4f}")

# A run recipe with laws LAMMPS lacks is refused before any packing.
run_recipe = os.path.join(a.workdir, "run_lammps.toml")
with open(run_recipe, "w") as f:
    f.write('[granulation]\nblend = "base_case"\nmaterial = "base_case_sinter"\n[pot]\ndiameter_mm = 50.0\n'
            'bed_height_mm = 60.0\n[dem]\nengine = "lammps"\n')
out = os.path.join(a.workdir, "run_refused")
res = subprocess.run([a.sinterbed, "run", run_recipe, "-o", out], capture_output=True, text=True)
msg = res.stderr
check(res.returncode != 0 and 'normal = "linear-size"' in msg and 'dem.normal_law = "hertz"' in msg
      and 'rolling = "constant-torque"' in msg and 'adhesion = "force-fraction"' in msg
      and "embedding.enabled = true" in msg,
      "a run recipe with this engine's own laws is refused, naming each one and the run recipe's keys", msg.strip()[-800:])
check(not os.path.exists(os.path.join(out, "bed", "lammps")), "and nothing is packed")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
