#!/usr/bin/python3
"""CTest checks of `sinterbed analyse BED.h5`, on a bed file built here by hand, so that the
expected values follow from geometry and not from a pour:
* a body-centred cubic lattice of touching spheres (solid fraction pi sqrt(3)/8, porosity
  0.3198) in an 80 mm pot: the core porosity comes within 0.01 of it;
* the whole bed's porosity equals the one computed here from the lattice with exact sphere
  and spherical-cap volumes, below the bed top that the analysis reports (every sphere lies
  wholly inside the pot);
* the stored report is an old one (no d32, wrong porosities): `--update` replaces the
  analysis, keeps the pack's own fields (coordination number, wall time) and the particles,
  and marks the file; without --update the file is left as it was;
* --update through a symbolic link updates its target; a bed whose stored report is gone
  gets a new one;
* a shaped bed (flat plates and spheres, the plates all stood on end): its sphericity by number
  and by volume, the long axes' order 1 along the vertical and the short axes' 1 across it (P2
  -1/2), the spheres left out of both; an orientation that is not a unit quaternion is refused;
* bad input is refused with a message naming what is wrong: a file that is not a bed
  file, a truncated one, one without particles, a pot too narrow for the particles, a
  negative, NaN or 1e300 mm diameter, a recipe without the pot's diameter or whose stored pot
  is infinite or 1e300 m; a pot far wider than the bed is warned of.

    analyse_checks.py --sinterbed PATH --workdir DIR
"""
import argparse
import hashlib
import math
import os
import re
import subprocess
import sys

import h5py
import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("--sinterbed", required=True)
ap.add_argument("--workdir", required=True)
a = ap.parse_args()
os.makedirs(a.workdir, exist_ok=True)
failures = []


def check(ok, what):
    print(("PASS " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


R_POT = 0.040  # m
A = 0.002  # sphere radius, m
L = 4 * A / math.sqrt(3)  # cube side of the lattice whose spheres touch along the diagonal
H_FILL = 0.060


def bcc_lattice():
    pts = []
    n = int(R_POT / L) + 2
    for k in range(int(H_FILL / L) + 2):
        for i in range(-n, n + 1):
            for j in range(-n, n + 1):
                for off in (0.0, 0.5):
                    x, y, z = (i + off) * L, (j + off) * L, A + (k + off) * L
                    if math.hypot(x, y) + A <= R_POT and z + A <= H_FILL:
                        pts.append((x, y, z))
    return np.array(pts)


def write_bed(path, pts, recipe="[pot]\ndiameter = 0.08\n", schema="sinterbed-bed/1"):
    """A bed as `sinterbed pack` wrote it before the recipe moved to /metadata/recipe (an
    attribute on /), which every reader still accepts."""
    with h5py.File(path, "w") as f:
        f.attrs["schema"] = np.bytes_(schema)
        f.attrs["code_version"] = np.bytes_("hand-built")
        f.attrs["recipe"] = np.bytes_(recipe)
        g = f.create_group("particles")
        g["id"] = np.arange(len(pts), dtype=np.uint32)
        g["material"] = np.zeros(len(pts), dtype=np.uint16)
        g["radius"] = np.full(len(pts), A)
        g["position"] = pts
        g["velocity"] = np.zeros((len(pts), 3))
        r = f.create_group("report")
        # an old report: no sauter_diameter, and values that the analysis must replace
        for k, v in {"bed_height": 0.5, "mean_diameter": 2 * A, "porosity_overall": 0.9, "porosity_core": 0.8,
                     "radial_first_minimum_from_wall": 0.1, "coordination_number": 5.0, "wall_time": 12.0}.items():
            r.attrs[k] = v
        r["radial_porosity"] = np.array([[0.0, 0.9]])
        r["axial_porosity"] = np.array([[0.0, 0.9]])


def run(*args):
    p = subprocess.run([a.sinterbed, "analyse", *args], capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout + p.stderr


def digest(path):
    return hashlib.sha256(open(path, "rb").read()).hexdigest()


def solid_below(pts, top):
    """Solid volume of the spheres below the plane z = top (exact: whole spheres and caps)."""
    v = 0.0
    for z in pts[:, 2]:
        h = min(max(top - (z - A), 0.0), 2 * A)  # height of the part below the plane
        v += math.pi * h * h * (3 * A - h) / 3
    return v


pts = bcc_lattice()
bed = os.path.join(a.workdir, "bed.h5")
write_bed(bed, pts)
before = digest(bed)

rc, out = run(bed)
print(out)
check(rc == 0, f"analyse of a hand-built BCC bed exits 0 (rc {rc})")
m = re.search(r"porosity \(core\)\s+(\S+)\s+(\S+)", out)
core_now = float(m.group(2)) if m else float("nan")
bcc = 1 - math.pi * math.sqrt(3) / 8
check(abs(core_now - bcc) < 0.01, f"core porosity {core_now} within 0.01 of the BCC lattice's {bcc:.4f}")
check(m is not None and m.group(1) == "0.8000", "the stored (old) core porosity is shown beside it")
check("predates d32" in out, "a report without d32 is said to predate it")
check(digest(bed) == before, "without --update the bed file is unchanged")

rc, out = run(bed, "--update")
check(rc == 0, f"--update exits 0 (rc {rc})")
with h5py.File(bed, "r") as f:
    r = f["report"].attrs
    top = float(r["bed_height"])
    eps_overall = float(r["porosity_overall"])
    expect = 1 - solid_below(pts, top) / (math.pi * R_POT ** 2 * top)
    check(abs(eps_overall - expect) < 2e-4,
          f"whole-bed porosity {eps_overall:.5f} equals the lattice's below the reported top {1e3 * top:.2f} mm "
          f"({expect:.5f}, exact cap volumes)")
    check(H_FILL - L <= top <= H_FILL, f"bed top {1e3 * top:.2f} mm inside the lattice's last layer")
    check(abs(float(r["porosity_core"]) - core_now) < 5e-5, "the updated core porosity is the printed one")
    check(abs(float(r["sauter_diameter"]) - 2 * A) < 1e-12, "the updated report has d32 = the spheres' diameter")
    check(float(r["coordination_number"]) == 5.0 and float(r["wall_time"]) == 12.0,
          "the pack's own fields (coordination number, wall time) are kept")
    check("reanalysed_by" in r, "the updated report is marked reanalysed_by")
    rad = f["report/radial_porosity"][...]
    check(rad.shape[0] > 10 and rad.shape[1] == 2 and np.all((rad[:, 1] >= 0) & (rad[:, 1] <= 1)),
          f"a radial profile of {rad.shape[0]} annuli, porosities in [0, 1], replaces the stored one")
    check(np.array_equal(f["particles/position"][...], pts), "the particles are unchanged")
    # the axial profile's slabs of equal thickness average, below the top, to the whole bed's porosity
    ax = f["report/axial_porosity"][...]
    below = ax[ax[:, 0] < top]
    dz = np.diff(ax[:, 0]).mean() if len(ax) > 1 else float("nan")
    check(len(below) > 10 and abs(below[:, 1].mean() - expect) < 0.5 * dz / top + 2e-3,
          f"the axial profile below the top averages {below[:, 1].mean():.4f}, the whole bed's {expect:.4f}")
rc, out = run(bed, "--update")
check(rc == 0 and "predates d32" not in out, "a second --update reads the updated file (d32 stored)")

# --update through a symbolic link updates the bed it points to and keeps the link
target = os.path.join(a.workdir, "target.h5")
link = os.path.join(a.workdir, "link.h5")
write_bed(target, pts)
if os.path.lexists(link):
    os.remove(link)
os.symlink(target, link)
rc, out = run(link, "--update")
with h5py.File(target, "r") as f:
    updated = "reanalysed_by" in f["report"].attrs
check(rc == 0 and os.path.islink(link) and updated, "--update through a link updates its target, the link stays")

# a file whose stored report is gone is analysed, and --update writes a new report
norep = os.path.join(a.workdir, "no_report.h5")
write_bed(norep, pts)
with h5py.File(norep, "a") as f:
    del f["report"]
rc, out = run(norep, "--update")
with h5py.File(norep, "r") as f:
    core = float(f["report"].attrs.get("porosity_core", float("nan")))
check(rc == 0 and "missing or unreadable" in out and abs(core - core_now) < 5e-5,
      f"a bed without a stored report gets a new one from --update (rc {rc}, core {core})")

# --- bad input
empty = os.path.join(a.workdir, "empty.h5")
write_bed(empty, np.zeros((0, 3)))
rc, out = run(empty)
check(rc != 0 and "0 rows" in out and "at least one particle" in out,
      f"a bed without particles is refused (rc {rc}): {out.strip()[-160:]}")
rc, out = run(bed, "--pot-diameter-mm", "nan")
check(rc != 0 and "positive, finite" in out, f"a diameter of nan is refused (rc {rc}): {out.strip()[-160:]}")
rc, out = run(bed, "--pot-diameter-mm", "500")
check(rc == 0 and "warning: no particle comes within one d32" in out,
      "a pot far wider than the bed is warned of")

other = os.path.join(a.workdir, "checkpoint_like.h5")
write_bed(other, pts, schema="sinterbed-checkpoint/2")
b0 = digest(other)
rc, out = run(other, "--update")
check(rc != 0 and "sinterbed-bed/1" in out and "sinterbed-checkpoint/2" in out,
      f"a file of another schema is refused, naming both schemas (rc {rc}): {out.strip()[-160:]}")
check(digest(other) == b0, "the refused file is left as it was")

trunc = os.path.join(a.workdir, "truncated.h5")
data = open(bed, "rb").read()
open(trunc, "wb").write(data[: len(data) // 2])
rc, out = run(trunc)
check(rc == 1 and "truncated" in out, f"a truncated bed file is refused with a message (rc {rc}): {out.strip()[-160:]}")

rc, out = run(bed, "--pot-diameter-mm", "50")
check(rc != 0 and "outside a pot of diameter 50 mm" in out,
      f"a pot narrower than the bed is refused (rc {rc}): {out.strip()[-160:]}")
rc, out = run(bed, "--pot-diameter-mm", "-5")
check(rc != 0 and "--pot-diameter-mm" in out, f"a negative diameter is refused naming the option (rc {rc})")

nopot = os.path.join(a.workdir, "no_pot.h5")
write_bed(nopot, pts, recipe="[pour]\nmass_rate = 1.0\n")
rc, out = run(nopot)
check(rc != 0 and "pot.diameter" in out and "--pot-diameter-mm" in out,
      f"a recipe without the pot's diameter is refused, saying what to give (rc {rc}): {out.strip()[-160:]}")
rc, out = run(nopot, "--pot-diameter-mm", "80")
m2 = re.search(r"porosity \(core\)\s+\S+\s+(\S+)", out)
check(rc == 0 and m2 is not None and m2.group(1) == f"{core_now:.4f}",
      "with --pot-diameter-mm the same bed gives the same core porosity")

# A stored pot outside a pack recipe's range ([0.001, 10] m wide, [0.001, 100] m tall) is refused,
# naming the file, the field and the value: a pot of inf or 1e300 m holds any bed, so every
# particle "fitted" it and the analysis ran over a pot of nothing (exit 0).
for recipe, field, value in (("[pot]\ndiameter = inf\n", "pot.diameter", "inf"),
                             ("[pot]\ndiameter = 1e300\n", "pot.diameter", "1e+300"),
                             ("[pot]\ndiameter = 0.08\nheight = inf\n", "pot.height", "inf")):
    badpot = os.path.join(a.workdir, "bad_pot.h5")
    write_bed(badpot, pts, recipe=recipe)
    rc, out = run(badpot)
    check(rc != 0 and badpot in out and f"{field} = {value}:" in out and "[0.001, " in out,
          f"a stored {field} of {value} is refused, naming the file, the field and the value (rc {rc}): "
          f"{out.strip()[-200:]}")
rc, out = run(bed, "--pot-diameter-mm", "1e300")
check(rc != 0 and "--pot-diameter-mm" in out and "[1, 10000] mm" in out,
      f"--pot-diameter-mm 1e300 is refused, giving the range (rc {rc}): {out.strip()[-160:]}")

# A shaped bed by hand: the lattice's granules as flat rounded square plates (two materials:
# plates of sphericity 0.8, and spheres), every plate turned so that its short axis (the body z,
# of the largest moment) lies along the world x and its long one (body x) stands vertical.
shaped = os.path.join(a.workdir, "shaped.h5")
write_bed(shaped, pts)
n = len(pts)
material = (np.arange(n) % 4 == 3).astype(np.uint16)  # every fourth a sphere
with h5py.File(shaped, "r+") as f:
    f["particles/material"][...] = material
    c, s_ = math.cos(math.pi / 4), math.sin(math.pi / 4)
    f["particles/orientation"] = np.tile([c, 0.0, -s_, 0.0], (n, 1))  # -90 deg about y: body x -> z, body z -> x
    f["particles/sphericity"] = np.where(material == 0, 0.8, 1.0)
    for k, (verts, rounding, psi, moments) in enumerate(
            (([[sx * 0.5, sy * 0.3, sz * 0.05] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], 0.05, 0.8,
              [0.04, 0.09, 0.12]),
             ([[0.0, 0.0, 0.0]], 0.5, 1.0, [0.1, 0.1, 0.1]))):
        g = f.create_group(f"shapes/{k}")
        g["core_vertices"] = np.array(verts)
        g["principal_inertia_per_mass"] = np.array(moments)
        g.attrs["rounding"], g.attrs["sphericity"], g.attrs["bounding_radius"] = rounding, psi, 0.65
rc, out = run(shaped)
plates = int(np.sum(material == 0))
m = re.search(r"sphericity (\S+) by number, (\S+) by volume", out)
by_number = (0.8 * plates + (n - plates)) / n
check(rc == 0 and m is not None and abs(float(m.group(1)) - by_number) < 1e-4 and float(m.group(2)) == float(m.group(1)),
      f"a shaped bed's sphericity by number {by_number:.4f} and by volume (one size: the same): "
      f"{m.groups() if m else out.strip()[-300:]}")
long_axis = re.search(r"long axes\s+S (\S+), director (\S+) deg from the vertical, P2 (\S+) \((\d+) granules\)", out)
short_axis = re.search(r"short axes\s+S (\S+), director (\S+) deg from the vertical, P2 (\S+) \((\d+) granules\)", out)
check(long_axis is not None and long_axis.groups() == ("1.000", "0.0", "+1.000", str(plates)),
      f"plates standing on end: long axes S 1, vertical, P2 +1, the spheres left out: "
      f"{long_axis.groups() if long_axis else out.strip()[-300:]}")
check(short_axis is not None and short_axis.groups() == ("1.000", "90.0", "-0.500", str(plates)),
      f"and their short axes S 1, horizontal, P2 -0.5: {short_axis.groups() if short_axis else out.strip()[-300:]}")
with h5py.File(shaped, "r+") as f:
    f["particles/orientation"][5] = [2.0, 0.0, 0.0, 0.0]
rc, out = run(shaped)
check(rc != 0 and "particle 5 has orientation (2, 0, 0, 0)" in out and "unit quaternion" in out,
      f"an orientation that is not a unit quaternion is refused, naming the particle (rc {rc}): {out.strip()[-200:]}")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
