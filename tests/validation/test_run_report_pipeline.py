"""`sinterbed run` of a tiny base-blend recipe (40 x 40 mm, cut at 2 mm: seconds) through its report:
  - `run --suction` with no level blows the pot's gradient (1000 mm H2O over 535 mm) through the bed,
    and its velocity is the set point the velocity run extrapolates to;
  - the same bed driven at 0.68 m/s and by suction at 1000 mm H2O over its own 40 mm (a velocity
    ten times higher) gives the same set-point velocity over 535 mm within 3 % (the Ergun split
    extrapolates from either side to the same root; a split that ignored the inertial term would
    not: the two runs' gradients per velocity differ by a factor of ~13);
  - the suction run's report names the blend, the material and the pot (not "?" or "0 mm");
  - a run of the DEM pack recipe itself (no blend) says so, with the pot from the pack recipe;
  - `--seeds 2` gives OUT/summary.json with both seeds and their spread.
The binary is CTest's SINTERBED; the runs go to SINTERBED_WORKDIR (emptied first, and left for a
look afterwards) or, without it, to a temporary folder of pytest's.
"""
import json
import os
import shutil
import subprocess

import pytest

RECIPE = """[granulation]
blend = "base_case"
material = "base_case_sinter"
cut_mm = 2.0
seed = 1

[pot]
diameter_mm = 40.0
bed_height_mm = 40.0
freeboard_mm = 40.0

[dem]
drop_height_mm = 30.0
settle_time_s = 0.1

[flow]
velocity_m_s = 0.68
"""


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    path = os.environ.get("SINTERBED_WORKDIR")
    if not path:
        return str(tmp_path_factory.mktemp("run_report_pipeline"))
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


@pytest.fixture(scope="module")
def run(sinterbed):
    def run_(*args):
        r = subprocess.run([sinterbed, "run", *args, "--threads", "1"], capture_output=True, text=True, timeout=900)
        if r.returncode != 0:
            print(r.stdout[-2000:], r.stderr[-2000:])
        return r
    return run_


def summary(folder):
    path = os.path.join(folder, "summary.json")
    return json.load(open(path)) if os.path.exists(path) else None


@pytest.fixture(scope="module")
def recipe(workdir):
    path = os.path.join(workdir, "tiny.toml")
    with open(path, "w") as f:
        f.write(RECIPE)
    return path


@pytest.fixture(scope="module")
def velocity(run, workdir, recipe):
    """The tiny recipe run at 0.68 m/s: its folder and the run."""
    folder = os.path.join(workdir, "velocity")
    return folder, run(recipe, "-o", folder)


@pytest.fixture(scope="module")
def suction(run, workdir, velocity):
    """The same bed driven by the whole 1000 mm H2O (the recipe's suction_mm_h2o): its folder and the run."""
    path = os.path.join(workdir, "tiny_suction.toml")
    with open(path, "w") as f:
        f.write(RECIPE.replace("velocity_m_s = 0.68", 'drive = "suction"\nsuction_mm_h2o = 1000.0'))
    folder = os.path.join(workdir, "suction")
    return folder, run(path, "-o", folder, "--bed-file", os.path.join(velocity[0], "bed", "bed.h5"))


@pytest.fixture(scope="module")
def pot_gradient(run, workdir, recipe, velocity):
    """The same bed by `run --suction` with no suction given: its folder and the run."""
    folder = os.path.join(workdir, "pot_gradient")
    return folder, run(recipe, "-o", folder, "--suction", "--bed-file", os.path.join(velocity[0], "bed", "bed.h5"))


@pytest.fixture(scope="module")
def both(velocity, suction):
    sv, ss = summary(velocity[0]), summary(suction[0])
    assert sv and ss, f"summary.json: velocity drive {'yes' if sv else 'none'}, suction {'yes' if ss else 'none'}"
    return sv, ss


@pytest.fixture(scope="module")
def suction_md(suction, both):
    return open(os.path.join(suction[0], "report.md")).read()


def test_run_at_0_68_m_per_s(velocity):
    r = velocity[1]
    assert r.returncode == 0, f"exit {r.returncode}"


def test_run_of_the_same_bed_by_suction(suction):
    r = suction[1]
    assert r.returncode == 0, f"exit {r.returncode}"


def test_the_two_drives_ran_at_different_velocities(both):
    sv, ss = both
    u0v, u0s = sv["flow"]["superficial_velocity_m_per_s"], ss["flow"]["superficial_velocity_m_per_s"]
    assert u0s > 3 * u0v, f"{u0v:.3f} and {u0s:.3f} m/s"


def test_both_give_the_same_set_point_velocity_over_535_mm_within_3_percent(both):
    sv, ss = both
    uv, us = sv["set_point"]["velocity_m_s"], ss["set_point"]["velocity_m_s"]
    assert abs(us / uv - 1) < 0.03, f"{uv:.4f} m/s (velocity drive), {us:.4f} m/s (suction)"


def test_run_suction_without_a_level_blows_the_pots_gradient_through_the_bed(velocity, pot_gradient):
    """1000 mm H2O over the pot's 535 mm is 18.33 kPa/m; over this bed's own height that is the
    suction, and the flow then runs at the set point the velocity run extrapolates to (the gas
    density at the two beds' mean pressures differs by a few per mille, well inside 3 %)."""
    folder, r = pot_gradient
    assert r.returncode == 0, f"exit {r.returncode}"
    import h5py
    with h5py.File(os.path.join(velocity[0], "bed", "bed.h5"), "r") as f:
        height = float(f["report"].attrs["bed_height"])
    recorded = json.load(open(os.path.join(folder, "run.json")))["suction_pa"]
    assert abs(recorded - 1000 * 9.80665 * height / 0.535) < 1e-6 * recorded, f"{recorded} Pa over {height} m"
    u_run = summary(folder)["flow"]["superficial_velocity_m_per_s"]
    u_set = summary(velocity[0])["set_point"]["velocity_m_s"]
    assert abs(u_run / u_set - 1) < 0.03, f"{u_run:.4f} m/s under the pot's gradient, set point {u_set:.4f} m/s"


def test_the_suction_report_names_blend_material_and_pot(suction_md):
    md = suction_md
    assert ("Blend **base_case**" in md and "material **base_case_sinter**" in md and "pot 40 mm" in md
            and "?" not in md.split("\n")[2]), md.split("\n")[2]


def test_the_suction_report_compares_the_jpu_with_the_measured_pots(suction_md):
    assert "measured pot" in suction_md and "JPU" in suction_md, suction_md[:800]


@pytest.fixture(scope="module")
def pack(run, workdir, velocity):
    """The DEM pack recipe the velocity run wrote, run on its bed: the run and its summary."""
    folder = os.path.join(workdir, "pack_recipe")
    r = run(os.path.join(velocity[0], "pack_recipe.toml"), "-o", folder, "--bed-file",
            os.path.join(velocity[0], "bed", "bed.h5"), "--velocity", "0.68")
    return r, summary(folder)


def test_run_of_the_dem_pack_recipe(pack):
    r, sp = pack
    assert r.returncode == 0 and sp is not None, f"exit {r.returncode}"


def test_its_report_says_there_is_no_blend_and_gives_the_pack_recipes_pot(pack):
    sp = pack[1]
    assert sp is not None, "no summary.json"
    assert sp["description"].startswith("DEM pack recipe") and "pot 40 mm" in sp["description"], sp["description"]


@pytest.fixture(scope="module")
def two_seeds(run, workdir, recipe):
    folder = os.path.join(workdir, "seeds")
    r = run(recipe, "-o", folder, "--seeds", "2")
    return r, summary(folder)


def test_run_seeds_2(two_seeds):
    r, s2 = two_seeds
    assert r.returncode == 0 and s2 is not None, f"exit {r.returncode}"


def test_its_summary_has_both_seeds_and_their_jpu_spread(two_seeds):
    s2 = two_seeds[1]
    assert s2 is not None, "no summary.json"
    per = [x["set_point"]["jpu"] for x in s2["per_seed"]]
    st = s2["spread"]["JPU at the set point over 535 mm"]
    assert (s2["folders"] == ["seed-1", "seed-2"] and st["n"] == 2 and abs(st["mean"] - sum(per) / 2) < 1e-9
            and st["min"] == min(per) and st["max"] == max(per)), f"{st}; per seed {per}; folders {s2['folders']}"


@pytest.mark.parametrize("option", ["--sphericity 0.7", "--drag Ergun", "--ergun-preset=macdonaldRough", "--velocity 2"])
def test_flow_args_that_the_report_would_misstate_are_refused_before_packing(run, workdir, recipe, option):
    folder = os.path.join(workdir, "flow_args")
    r = run(recipe, "-o", folder, "--flow-args", option)
    assert r.returncode != 0 and f"--flow-args {option.split('=')[0].split()[0]}" in r.stderr, r.stderr[-400:]
    assert not os.path.exists(os.path.join(folder, "bed")), "a pack was started"
