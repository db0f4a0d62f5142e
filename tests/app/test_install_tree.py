"""`cmake --install` gives a tree that runs on its own: the program, the solver, its library and
the data and Python parts land under the prefix, and the installed program uses them (not the
source tree it was built from) for a whole run and its report.

Environment: CMAKE (the cmake program), SINTERBED_BUILD (the build folder), SINTERBED_SOURCE (the
tree), WORKDIR (a scratch folder)."""
import json
import os
import shutil
import subprocess
import tempfile

import pytest

CMAKE = os.environ["CMAKE"]
BUILD = os.environ["SINTERBED_BUILD"]
SRC = os.environ["SINTERBED_SOURCE"]
WORK = os.environ["WORKDIR"]
INSTALLED = ("bin/sinterbed", "bin/packedBedFoam", "lib/libsinterbedFoam.so",
             "share/sinterbed/validation/__init__.py", "share/sinterbed/validation/plots/run_report.py",
             "share/sinterbed/validation/parts.json",
             "share/sinterbed/openfoam_case/recipes/base_case.toml",
             "share/sinterbed/granulation/materials/base_case_sinter.toml",
             "share/sinterbed/granulation/blends/base_case.toml")


@pytest.fixture(scope="module")
def installed(request):
    """`cmake --install` into a prefix outside the build and source trees (so that a path into
    either cannot hide in the prefix's own); removed afterwards if every test passed."""
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    top = tempfile.mkdtemp(prefix="sinterbed-install-")
    prefix = os.path.join(top, "prefix")
    r = subprocess.run([CMAKE, "--install", BUILD, "--prefix", prefix], capture_output=True, text=True)
    failed_before = request.session.testsfailed
    yield {"top": top, "prefix": prefix, "install": r}
    if request.session.testsfailed == failed_before:
        shutil.rmtree(top, ignore_errors=True)


@pytest.fixture(scope="module")
def env():
    """The installed program's own environment: nothing pointing into the build or source tree."""
    e = {k: v for k, v in os.environ.items() if not k.startswith("SINTERBED_")}
    e["PATH"] = "/usr/bin:/bin"
    e.pop("LD_LIBRARY_PATH", None)
    return e


@pytest.fixture(scope="module")
def whole_run(installed, env):
    """A whole (small) run from the installed tree, started from another folder."""
    top = installed["top"]
    recipe = os.path.join(top, "tiny.toml")
    with open(recipe, "w") as f:
        f.write('[granulation]\nblend = "base_case"\nmaterial = "base_case_sinter"\ncut_mm = 3.0\nseed = 1\n'
                "[pot]\ndiameter_mm = 40.0\nbed_height_mm = 40.0\n[flow]\nvelocity_m_s = 0.68\ncell_size_mm = 5\n")
    out = os.path.join(top, "run")
    r = subprocess.run([os.path.join(installed["prefix"], "bin", "sinterbed"), "run", recipe, "-o", out,
                        "--threads", "1"], cwd=top, capture_output=True, text=True, env=env, timeout=600)
    return r, out


def test_cmake_install_succeeds(installed):
    r = installed["install"]
    assert r.returncode == 0, f"cmake --install (rc {r.returncode}) {r.stderr[-300:]}"


@pytest.mark.parametrize("rel", INSTALLED)
def test_the_part_is_installed(installed, rel):
    assert os.path.exists(os.path.join(installed["prefix"], rel)), f"installed: {rel}"


def test_the_installed_runs_default_recipe_is_the_installed_one(installed, env):
    r = subprocess.run([os.path.join(installed["prefix"], "bin", "sinterbed"), "run", "--help"], capture_output=True,
                       text=True, env=env)
    default = os.path.join(installed["prefix"], "share", "sinterbed", "openfoam_case", "recipes", "base_case.toml")
    assert r.returncode == 0 and default in r.stdout, \
        f"the installed run's default recipe is the installed one ({default}; rc {r.returncode})"


def test_the_installed_solvers_run_path_does_not_point_into_the_build_folder(installed):
    r = subprocess.run(["readelf", "-d", os.path.join(installed["prefix"], "bin", "packedBedFoam")],
                       capture_output=True, text=True)
    assert BUILD not in r.stdout, \
        f"the installed solver's run path does not point into the build folder: " \
        f"{[ln for ln in r.stdout.splitlines() if 'PATH' in ln]}"


def test_the_installed_program_runs_a_whole_run(whole_run):
    r = whole_run[0]
    assert r.returncode == 0, f"the installed program runs a whole run (rc {r.returncode}): {r.stderr[-400:]}"


def test_nothing_the_installed_run_prints_names_the_source_tree(whole_run):
    r = whole_run[0]
    text = r.stdout + r.stderr
    lines = [ln for ln in text.splitlines() if SRC in ln]
    assert SRC not in text, f"nothing the installed run prints names the source tree: {lines[:3]}"


def test_its_summary_has_the_beds_pressure_drop(whole_run):
    summary = os.path.join(whole_run[1], "summary.json")
    assert os.path.exists(summary), "the installed run wrote summary.json"
    dp = json.load(open(summary)).get("flow", {}).get("dp_bed_Pa", 0)
    assert dp > 0, f"its summary has the bed's pressure drop ({dp} Pa)"


def test_the_cases_allrun_names_neither_the_build_nor_the_source_tree(whole_run):
    path = os.path.join(whole_run[1], "case", "Allrun")
    allrun = open(path).read() if os.path.exists(path) else ""
    assert BUILD not in allrun and SRC not in allrun, \
        f"the case's Allrun names neither the build nor the source tree ({'found' if allrun else 'no Allrun'})"


def test_the_installed_report_runs(installed, env, whole_run):
    r = subprocess.run([os.path.join(installed["prefix"], "bin", "sinterbed"), "report", whole_run[1]],
                       cwd=installed["top"], capture_output=True, text=True, env=env)
    assert r.returncode == 0, f"the installed report (rc {r.returncode}): {r.stderr[-300:]}"
