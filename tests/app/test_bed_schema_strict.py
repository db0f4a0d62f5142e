"""Every reader of a bed file refuses a bed that cannot be, with a message naming the file, the
particle and the value, before any other work: `sinterbed analyse` (the DEM's readBedFile) and
`sinterbed flow --bed-file` (the coupling's readParticleBed, which reads through it) refuse each
of these copies of a bed the packer wrote, while both accept the bed itself (`sinterbed case`
writes its case):
* another schema version (both named);
* a NaN position, an infinite velocity (the particle's index and value named);
* a particle wider than the pot, one wholly outside the pot's radius, one wholly below the
  floor, one wholly above the pot's top (the pot of the recipe stored in the bed: 30 x 60 mm);
* all particles at one point;
* /particles datasets of different lengths (velocity, and angular_velocity, which neither
  reader uses), a missing velocity.
`flow` refuses within seconds and writes no case folder.

Environment: SINTERBED (the program), WORKDIR (a scratch folder), SINTERBED_SOURCE (the tree)."""
import os
import shutil
import subprocess
import sys
import time

import h5py
import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tiny_pack import pack_command, tiny_recipe_text  # noqa: E402

BIN = os.environ["SINTERBED"]
WORK = os.environ["WORKDIR"]
SRC = os.environ["SINTERBED_SOURCE"]
R_POT, H_POT = 0.015, 0.060


def run(*args):
    t0 = time.time()
    p = subprocess.run([BIN, *args], capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout + p.stderr, time.time() - t0


@pytest.fixture(scope="module")
def packed():
    """The tiny pack (a 30 mm pot, 60 mm tall): its exit status and output."""
    os.makedirs(WORK, exist_ok=True)
    recipe = os.path.join(WORK, "tiny.toml")
    with open(recipe, "w") as f:
        f.write(tiny_recipe_text(os.path.join(SRC, "benchmarks", "dem", "make_pour_recipe.py")))
    out = os.path.join(WORK, "packed")
    shutil.rmtree(out, ignore_errors=True)
    rc, log, _ = run(*pack_command(BIN, recipe, out)[1:])
    return rc, log, os.path.join(out, "bed.h5")


@pytest.fixture(scope="module")
def good(packed):
    """The packed bed, its number of particles and its first particle's radius."""
    rc, log, bed = packed
    assert rc == 0, f"the tiny pack runs (rc {rc}): {log.strip()[-300:]}"
    with h5py.File(bed, "r") as f:
        return bed, len(f["particles/radius"]), float(f["particles/radius"][0])


def set_row(dataset, i, value):
    def edit(f):
        d = f["particles/" + dataset][()]
        d[i] = value
        f["particles/" + dataset][...] = d
    return edit


def replace(dataset, make):
    def edit(f):
        d = make(f["particles/" + dataset][()])
        del f["particles/" + dataset]
        if d is not None:
            f["particles/" + dataset] = d
    return edit


def set_schema(f):
    f.attrs["schema"] = "sinterbed-bed/2"


def cases(n, r0):
    """{name: (edit of the file, words the refusal must hold)}."""
    return {
        "foreign_schema": (set_schema, ["sinterbed-bed/2", "sinterbed-bed/1"]),
        "nan_position": (set_row("position", 7, [np.nan, 0.0, 0.01]), ["particle 7", "position", "nan"]),
        "inf_velocity": (set_row("velocity", 3, [0.0, np.inf, 0.0]), ["particle 3", "velocity", "inf"]),
        "wider_than_pot": (set_row("radius", 5, 0.016), ["particle 5", "diameter 32 mm", "pot's 30 mm"]),
        "outside_pot": (set_row("position", 2, [R_POT + r0 + 0.001, 0.0, 0.01]), ["particle 2", "outside the pot"]),
        "below_floor": (set_row("position", 4, [0.0, 0.0, -r0 - 0.001]), ["particle 4", "below the pot's floor"]),
        "above_top": (set_row("position", 6, [0.0, 0.0, H_POT + r0 + 0.001]), ["particle 6", "above the pot's top"]),
        "one_point": (replace("position", lambda d: np.tile([0.0, 0.0, 0.01], (len(d), 1))), ["degenerate"]),
        "short_velocity": (replace("velocity", lambda d: d[:-1]), [f"velocity has {n - 1} rows", f"radius {n}"]),
        "long_angular_velocity": (replace("angular_velocity", lambda d: np.concatenate([d, d[:1]])),
                                  [f"angular_velocity has {n + 1} rows"]),
        "no_velocity": (replace("velocity", lambda d: None), ["velocity is missing"]),
    }


NAMES = list(cases(0, 0.0))


@pytest.fixture(scope="module")
def variants(good):
    """{name: (path of a copy of the packed bed changed by the case's edit, words)}."""
    bed, n, r0 = good
    made = {}
    for name, (edit, words) in cases(n, r0).items():
        path = os.path.join(WORK, name + ".h5")
        shutil.copyfile(bed, path)
        with h5py.File(path, "a") as f:
            edit(f)
        made[name] = (path, words)
    return made


def test_the_tiny_pack_runs(packed):
    assert packed[0] == 0, f"the tiny pack runs (rc {packed[0]}): {packed[1].strip()[-300:]}"


def test_analyse_accepts_the_packed_bed(good):
    rc, out, _ = run("analyse", good[0])
    assert rc == 0, f"analyse accepts the packed bed (rc {rc}: {out.strip()[-200:]})"


def test_case_bed_file_accepts_the_packed_bed_and_writes_its_case(good):
    case_dir = os.path.join(WORK, "good_case")
    shutil.rmtree(case_dir, ignore_errors=True)
    rc, out, _ = run("case", "-o", case_dir, "--bed-file", good[0], "--diameter-mm", "30")
    assert rc == 0 and os.path.isdir(os.path.join(case_dir, "system")), \
        f"case --bed-file accepts the packed bed and writes its case (rc {rc}: {out.strip()[-200:]})"


@pytest.mark.parametrize("name", NAMES)
def test_analyse_refuses_an_impossible_bed_naming_what_is_wrong(variants, name):
    path, words = variants[name]
    rc, out, _ = run("analyse", path)
    assert rc == 1 and path in out and all(w in out for w in words), \
        f"{name}: analyse refuses it, naming {words} (rc {rc}: {out.strip()[-220:]})"


@pytest.mark.parametrize("name", NAMES)
def test_flow_bed_file_refuses_an_impossible_bed_in_seconds_without_writing_a_case(variants, name):
    path, words = variants[name]
    case_dir = os.path.join(WORK, "flow_" + name)
    shutil.rmtree(case_dir, ignore_errors=True)
    rc, out, dt = run("flow", "-o", case_dir, "--bed-file", path, "--diameter-mm", "30", "--velocity", "1")
    assert (rc != 0 and path in out and all(w in out for w in words) and dt < 20
            and not os.path.exists(os.path.join(case_dir, "system"))), \
        f"{name}: flow --bed-file refuses it in {dt:.1f} s without writing a case (rc {rc}: {out.strip()[-220:]})"
