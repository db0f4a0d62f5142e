"""The DEM bed as the coupling maps it onto the pot mesh, against expectations from bed.h5 alone.

- The solid in the bed [0, H] after mapping is the DEM's there, by spherical-cap integration of
  every particle between the grid and the bed top, for every smoothing width: the smoothing may
  even out the bed within its layers, but moves no solid over the bed top or through the grid.
- So the bed's pressure drop barely depends on the smoothing width.
- A shaped bed's cell sphericity is the one the drag's psi dp needs: with dp = 6 V/A of the
  equal-volume spheres, psi dp is the cell's volume over true surface when
  psi = sum(A)/sum(A/psi), the surface-weighted harmonic mean (1/(1/2 + 1/(2 x 0.6)) = 0.75 for
  equal volumes at 1 and 0.6; a volume-weighted mean would give 0.80).

Environment: SINTERBED (the program), WORKDIR (a scratch folder), SINTERBED_SOURCE (the tree)."""
import json
import math
import os
import re
import shutil
import subprocess

import h5py
import numpy as np
import pytest

BIN = os.environ["SINTERBED"]
WORK = os.environ["WORKDIR"]
SRC = os.environ["SINTERBED_SOURCE"]


def latest_time(case):
    times = [n for n in os.listdir(case) if os.path.isdir(os.path.join(case, n)) and n != "0"
             and re.fullmatch(r"[0-9.eE+-]+", n)]
    return max(times, key=float)


def internal_field(case, name):
    """The cell values of a written scalar field (serial case, ASCII or binary)."""
    data = open(os.path.join(case, latest_time(case), name), "rb").read()
    binary = re.search(rb"format\s+binary\s*;", data) is not None
    m = re.search(rb"internalField\s+uniform\s+([-+.0-9eE]+)\s*;", data)
    if m:
        return np.array([float(m.group(1))])
    m = re.search(rb"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(", data)
    assert m, f"no internalField in {name}"
    n, start = int(m.group(1)), m.end()
    if binary:
        return np.frombuffer(data[start:start + 8 * n], dtype="<f8").copy()
    values = np.array(data[start:data.index(b")", start)].split(), dtype=float)
    assert len(values) == n
    return values


def flow(name, bed, *args):
    out = os.path.join(WORK, name)
    r = subprocess.run([BIN, "flow", "-o", out, "--bed-file", bed, *map(str, args)],
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    with open(os.path.join(out, "postProcessing/potGrate/summary.json")) as f:
        return out, json.load(f)


def cap_below(u, r):
    """Volume of a sphere of radius r below a plane u above its centre."""
    u = np.clip(u, -r, r)
    return np.pi * (r * r * (u + r) - (u ** 3 + r ** 3) / 3)


def dem_solid_between(bed, z0, z1):
    with h5py.File(bed, "r") as f:
        z = f["particles/position"][:, 2]
        r = f["particles/radius"][:]
    return float((cap_below(z1 - z, r) - cap_below(z0 - z, r)).sum())


@pytest.fixture(scope="module")
def tiny_bed():
    """The tiny base-case column (a few hundred granules, 2-10 mm, in a 30 mm pot): its bed.h5,
    height and pot diameter."""
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    out = os.path.join(WORK, "tiny")
    recipe = os.path.join(SRC, "tests", "app", "tiny_blend_recipe.toml")
    r = subprocess.run([BIN, "run", recipe, "--threads", "1", "-o", out], capture_output=True, text=True,
                       timeout=900)
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    bed = os.path.join(out, "bed", "bed.h5")
    with h5py.File(bed, "r") as f:
        H = float(f["report"].attrs["bed_height"])
        n = len(f["particles/radius"])
    assert 200 < n < 1000, f"{n} particles: the check is sized for a few hundred"
    return bed, H


@pytest.fixture(scope="module")
def widths(tiny_bed):
    bed, _ = tiny_bed
    return {w: flow(f"tiny_w{w:g}", bed, "--velocity", 0.68, "--smoothing-width", w)[1]
            for w in (0, 0.5, 1, 2)}


@pytest.mark.parametrize("w", [0, 1, 2])
def test_the_bed_holds_the_dems_solid_for_every_smoothing_width(tiny_bed, widths, w):
    # 0.5 %: the equal-volume samples of a particle cut by the grid or the bed top put its
    # volume on either side in steps of 1/64; without smoothing a few cells holding more than
    # 1 - alphaMin of solid are also floored (0.2 % short on this bed).
    bed, H = tiny_bed
    s = widths[w]
    assert s["bed_bottom_m"] == pytest.approx(0, abs=1e-12) and s["bed_top_m"] == pytest.approx(H, rel=1e-9)
    dem = dem_solid_between(bed, 0.0, H)
    mapped = (1 - s["mean_bed_porosity"]) * s["bed_area_m2"] * s["bed_height_m"]
    assert mapped / dem - 1 == pytest.approx(0, abs=0.005), \
        f"width {w}: mapped {mapped:.6g} m3 in the bed, DEM {dem:.6g} m3 ({100 * (mapped / dem - 1):+.2f} %)"


def test_the_beds_drop_barely_depends_on_the_smoothing_width(widths):
    # With each layer's solid and surface kept, the width only spreads the solid within a layer.
    # From one to two Sauter diameters it evens out the wall layer with the core: within 2 %.
    # Half a diameter, on cells about one diameter wide, leaves the noise of cells holding a
    # particle or two (the densest cell's fluid fraction 0.26 against 0.35 at one diameter),
    # and Ergun's (1 - eps)^2/eps^3 weights dense cells up: within 5 %. The drop fell by 15 %
    # from half a diameter to one, and by 24 % from one to two, while the smoothing pushed
    # solid out of the bed.
    ref = widths[1]["dp_bed_Pa"]
    for w, tol in ((0.5, 0.05), (2, 0.02)):
        dp = widths[w]["dp_bed_Pa"]
        assert dp / ref - 1 == pytest.approx(0, abs=tol), \
            f"width {w}: {dp:.3f} Pa vs {ref:.3f} Pa at width 1 ({100 * (dp / ref - 1):+.2f} %)"


def write_two_shape_bed(path, psi):
    """Beads of 3 mm on a 5 mm lattice in a 30 mm pot, each spot holding two coincident granules of
    one body (a sphere), material 0 labelled with sphericity 1 and material 1 with psi: every cell
    then holds the two in equal volume and equal equal-volume-sphere surface, whatever the
    sampling and the smoothing, so its sphericity is known in closed form."""
    r, a, R = 0.0015, 0.005, 0.015
    spots = [(a * i, a * j, r + a * k) for i in range(-2, 3) for j in range(-2, 3) for k in range(4)
             if math.hypot(a * i, a * j) + r < R - 1e-4]
    pos = np.array([p for p in spots for _ in range(2)])
    material = np.array([m for _ in spots for m in (0, 1)], dtype=np.uint16)
    n = len(pos)
    with h5py.File(path, "w") as f:
        f.attrs["schema"] = np.bytes_("sinterbed-bed/1")
        f.attrs["code_version"] = np.bytes_("hand-built")
        f.attrs["recipe"] = np.bytes_("[pot]\ndiameter = 0.03\nheight = 0.1\n")
        g = f.create_group("particles")
        g["id"] = np.arange(n, dtype=np.uint32)
        g["material"] = material
        g["radius"] = np.full(n, r)
        g["position"] = pos
        g["velocity"] = np.zeros((n, 3))
        g["orientation"] = np.tile([1.0, 0.0, 0.0, 0.0], (n, 1))
        g["bounding_radius"] = np.full(n, r)
        g["sphericity"] = np.where(material == 0, 1.0, psi)
        for k, p in enumerate((1.0, psi)):
            s = f.create_group(f"shapes/{k}")
            s.attrs["material"] = np.bytes_(f"m{k}")
            s.attrs["kind"] = np.bytes_("sphere")
            s.attrs["rounding"] = 0.5
            s.attrs["sphericity"] = p
            s.attrs["bounding_radius"] = 0.5
            s["core_vertices"] = np.zeros((1, 3))
        rep = f.create_group("report")
        H = 4 * a
        rep.attrs["bed_height"] = H
        solid = n * 4 / 3 * math.pi * r ** 3
        rep.attrs["porosity_overall"] = 1 - solid / (math.pi * R * R * H)


@pytest.mark.parametrize("w", [0, 1])
def test_a_two_shape_cells_sphericity_is_the_surface_weighted_harmonic_mean(w):
    os.makedirs(WORK, exist_ok=True)
    psi = 0.6
    bed = os.path.join(WORK, "two_shapes.h5")
    write_two_shape_bed(bed, psi)
    case, _ = flow(f"two_shapes_w{w}", bed, "--velocity", 0.5, "--cell-size-mm", 5, "--smoothing-width", w,
                   "--max-iterations", 5)
    expected = 1 / (0.5 / 1.0 + 0.5 / psi)
    alpha, phi = internal_field(case, "alpha.air"), internal_field(case, "sphericity")
    solid = 1 - alpha > 1e-6
    assert solid.sum() > 20
    assert np.abs(phi[solid] - expected).max() < 1e-6, \
        f"cell sphericity {phi[solid].min():.6f} .. {phi[solid].max():.6f}, expected {expected:.6f}"
    log = open(os.path.join(case, "log.packedBedFoam")).read()
    m = re.search(r"shaped granules: sphericity \S+ \.\. \S+, surface-weighted harmonic mean ([-+.0-9eE]+)", log)
    assert m and float(m.group(1)) == pytest.approx(expected, rel=1e-9), m.group(0) if m else log[-2000:]
