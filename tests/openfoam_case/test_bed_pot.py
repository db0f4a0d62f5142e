"""`sinterbed case --bed-file`: the case's pot is the pot the DEM bed was packed in. Without
--diameter-mm it takes the bed's; another diameter is refused, naming both, since a wider pot lets
the air pass around the bed and a narrower one cuts it. Options that would prescribe what the bed
gives cell by cell (porosity, particle size, the wall's loosening) are refused instead of being
silently ignored. A bed whose recipe names no pot is refused where a particle is as wide as the
case's pot, naming the particle, its diameter and the pot's.

Environment: SINTERBED (the program), WORKDIR (a scratch folder)."""
import math
import os
import shutil
import subprocess

import h5py
import numpy as np
import pytest

BIN = os.environ["SINTERBED"]
WORK = os.environ["WORKDIR"]


def write_bed(path, big, pot_recipe):
    """2 mm beads with centres within 4 mm of the axis, 3 layers; with `big`, one 12 mm bead on
    the axis above them. `pot_recipe`: the [pot] table of the stored recipe, or "" for none.
    Returns the big bead's index."""
    r, pts, radii = 0.001, [], []
    for k in range(3):
        for i in range(-2, 3):
            for j in range(-2, 3):
                x, y = 2 * r * i, 2 * r * j
                if math.hypot(x, y) <= 0.004:
                    pts.append((x, y, r + 2 * r * k))
                    radii.append(r)
    if big:
        pts.append((0.0, 0.0, 0.012))
        radii.append(0.006)
    with h5py.File(path, "w") as f:
        f.attrs["schema"] = np.bytes_("sinterbed-bed/1")
        f.attrs["code_version"] = np.bytes_("hand-built")
        f.attrs["recipe"] = np.bytes_(pot_recipe)
        g = f.create_group("particles")
        g["id"] = np.arange(len(pts), dtype=np.uint32)
        g["material"] = np.zeros(len(pts), dtype=np.uint16)
        g["radius"] = np.array(radii)
        g["position"] = np.array(pts)
        g["velocity"] = np.zeros((len(pts), 3))
        rep = f.create_group("report")
        rep.attrs["bed_height"] = 0.020
        rep.attrs["porosity_overall"] = 0.5
    return len(pts) - 1


@pytest.fixture(scope="module")
def work():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    return WORK


@pytest.fixture(scope="module")
def bed_in_100_mm_pot(work):
    path = os.path.join(work, "pot100.h5")
    write_bed(path, big=True, pot_recipe="[pot]\ndiameter = 0.1\nheight = 0.1\n")
    return path


def case(work, name, bed, *options):
    out = os.path.join(work, name)
    p = subprocess.run([BIN, "case", "-o", out, "--bed-file", bed, "--cell-size-mm", "2.5", *map(str, options)],
                       capture_output=True, text=True, timeout=120)
    return p.returncode, (p.stdout + p.stderr).strip(), os.path.exists(out)


def test_without_a_diameter_the_case_takes_the_beds_pot(work, bed_in_100_mm_pot):
    rc, out, written = case(work, "own_pot", bed_in_100_mm_pot)
    assert rc == 0 and written, out[-300:]
    assert "pot 100 mm" in out, out[-300:]


def test_the_beds_own_diameter_is_accepted(work, bed_in_100_mm_pot):
    rc, out, written = case(work, "same_pot", bed_in_100_mm_pot, "--diameter-mm", 100)
    assert rc == 0 and written, out[-300:]


@pytest.mark.parametrize("diameter_mm", [10, 140])
def test_another_diameter_is_refused_naming_both_pots(work, bed_in_100_mm_pot, diameter_mm):
    rc, out, written = case(work, f"pot{diameter_mm}", bed_in_100_mm_pot, "--diameter-mm", diameter_mm)
    assert rc != 0 and not written, out[-300:]
    assert f"--diameter-mm {diameter_mm} mm" in out and "packed in a 100 mm pot" in out, out[-300:]


@pytest.mark.parametrize("option", [("--porosity", 0.3), ("--particle-diameter-mm", 3), ("--radial-profile", "exponential"),
                                    ("--wall-porosity", 0.6), ("--decay-length-mm", 2), ("--source", "prescribed")])
def test_options_the_bed_gives_itself_are_refused(work, bed_in_100_mm_pot, option):
    rc, out, written = case(work, "bed_option", bed_in_100_mm_pot, *option)
    assert rc != 0 and not written, out[-300:]
    assert f"{option[0]}: the DEM bed in" in out and f"leave {option[0]} out" in out, out[-300:]


def test_a_particle_as_wide_as_the_pot_is_refused_when_the_bed_names_no_pot(work):
    with_big = os.path.join(work, "no_pot_big.h5")
    big = write_bed(with_big, big=True, pot_recipe="")
    rc, out, written = case(work, "narrow", with_big, "--diameter-mm", 10)
    assert rc != 0 and not written, out[-300:]
    assert f"particle {big}" in out and "12 mm" in out and "pot diameter 10 mm" in out, out[-300:]
    small_only = os.path.join(work, "no_pot_small.h5")
    write_bed(small_only, big=False, pot_recipe="")
    rc, out, written = case(work, "narrow_small", small_only, "--diameter-mm", 10)
    assert rc == 0 and written, out[-300:]


def test_the_cases_prescribed_entries_hold_the_beds_own_sauter_diameter_and_porosity(work, bed_in_100_mm_pot):
    """Unused while the coupling maps the bed, but a case switched to source prescribed by hand
    must be the same bed on average: sum d^3 / sum d^2 (not the number mean) and the bed's porosity."""
    rc, out, written = case(work, "prescribed_means", bed_in_100_mm_pot)
    assert rc == 0, out[-300:]
    with h5py.File(bed_in_100_mm_pot, "r") as f:
        d = 2 * f["particles/radius"][:]
        porosity = float(f["report"].attrs["porosity_overall"])
    text = open(os.path.join(work, "prescribed_means", "constant", "bedProperties")).read()
    block = text[text.index("prescribed\n{"):]
    values = {line.split()[0]: float(line.split()[1].rstrip(";")) for line in block.splitlines()[2:4]}
    assert abs(values["diameter"] / ((d ** 3).sum() / (d ** 2).sum()) - 1) < 1e-12, values
    assert abs(values["porosity"] - porosity) < 1e-12, values
