"""`sinterbed run --seeds N`: N independent packings (seeds recipe seed .. seed + N - 1) in
OUT/seed-K, each a complete run, and a report whose spread is that of the seeds' own summaries.

Environment: SINTERBED (the program), WORKDIR (a scratch folder)."""
import json
import os
import shutil
import statistics
import subprocess

import h5py
import pytest

BIN = os.environ["SINTERBED"]
WORK = os.environ["WORKDIR"]
OUT = os.path.join(WORK, "run")


@pytest.fixture(scope="module")
def seeds_run():
    """`run --seeds 3` of a tiny recipe of seed 7."""
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    recipe = os.path.join(WORK, "tiny.toml")
    with open(recipe, "w") as f:
        f.write('[granulation]\nblend = "base_case"\nmaterial = "base_case_sinter"\ncut_mm = 3.0\nseed = 7\n'
                "[pot]\ndiameter_mm = 40.0\nbed_height_mm = 40.0\n[flow]\nvelocity_m_s = 0.68\ncell_size_mm = 5\n")
    return subprocess.run([BIN, "run", recipe, "-o", OUT, "--seeds", "3", "--threads", "1"], capture_output=True,
                          text=True, timeout=900)


@pytest.fixture(scope="module")
def per_seed(seeds_run):
    """The folders seeds.json lists, and each one's bed seed and bed pressure drop."""
    listed = json.load(open(os.path.join(OUT, "seeds.json")))["folders"] if os.path.exists(
        os.path.join(OUT, "seeds.json")) else []
    seeds, drops = [], []
    for name in listed:
        with h5py.File(os.path.join(OUT, name, "bed", "bed.h5"), "r") as f:
            seeds.append(int(f.attrs["seed"]))
        drops.append(json.load(open(os.path.join(OUT, name, "summary.json")))["flow"]["dp_bed_Pa"])
    return listed, seeds, drops


def test_run_with_seeds_3_finishes(seeds_run):
    assert seeds_run.returncode == 0, f"run --seeds 3 (rc {seeds_run.returncode}): {seeds_run.stderr[-300:]}"


def test_seeds_json_lists_the_three_seed_folders(per_seed):
    assert per_seed[0] == ["seed-1", "seed-2", "seed-3"], f"seeds.json lists the three seed folders ({per_seed[0]})"


def test_the_packings_use_seeds_7_8_9(per_seed):
    assert per_seed[1] == [7, 8, 9], f"the packings use seeds 7, 8, 9 (bed.h5 says {per_seed[1]})"


def test_three_different_beds_give_three_drops(per_seed):
    assert len(set(per_seed[2])) == 3, f"three different beds, three drops ({per_seed[2]})"


def test_the_reports_mean_and_sample_standard_deviation_of_dp_are_the_seeds(per_seed):
    drops = per_seed[2]
    assert len(drops) == 3, f"three seeds' drops to compare the report with ({drops})"
    spread = json.load(open(os.path.join(OUT, "summary.json")))["spread"]["bed pressure drop"]
    assert (abs(spread["mean"] - statistics.mean(drops)) < 1e-9 * abs(spread["mean"])
            and abs(spread["sd"] - statistics.stdev(drops)) < 1e-9 * spread["sd"]
            and spread["min"] == min(drops) and spread["max"] == max(drops)), \
        f"the report's mean and sample standard deviation of dP are the seeds' ({spread}, seeds {drops})"


def test_seeds_with_a_dem_pack_recipe_is_refused_naming_why(seeds_run):
    r = subprocess.run([BIN, "run", os.path.join(OUT, "seed-1", "pack_recipe.toml"), "-o",
                        os.path.join(WORK, "pack"), "--seeds", "2"], capture_output=True, text=True)
    assert r.returncode != 0 and "--seeds needs a run recipe" in r.stderr, \
        f"--seeds with a DEM pack recipe is refused, naming why (rc {r.returncode}): {r.stderr.strip()[-200:]}"
