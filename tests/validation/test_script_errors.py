"""validate.py and calibrate.py on damaged input end with one line on stderr naming the file and
what is wrong, `sinterbed validate|calibrate: error: FILE: WHAT`, exit code 2, no traceback
(SINTERBED_DEBUG=1 shows it):
  - calibrate.py given a recipe that is not TOML, and a recipe that does not exist;
  - calibrate.py finding an evaluation's summary.json that is not JSON;
  - validate.py whose simulator (a stand-in) leaves a summary.json that is not JSON: the report of
    what came before is still written, with the error as its last section."""
import os

import pytest

from child_runs import one_line_error, run_module
from standin import write_standin

WRITES_BAD_SUMMARY = """#!/usr/bin/python3
import os, sys
out = sys.argv[sys.argv.index("-o") + 1]
os.makedirs(out, exist_ok=True)
open(os.path.join(out, "summary.json"), "w").write("{not json")
"""


def calibrate(recipe, out, *extra, env=None, sinterbed="/bin/false"):
    return run_module("calibrate", str(recipe), "--sinterbed", sinterbed, "--out", str(out), "--target-jpu", "20",
                      *extra, env=env)


def test_calibrate_py_recipe_not_toml(tmp_path):
    bad_toml = tmp_path / "bad.toml"
    bad_toml.write_text("[granulation\nblend = 1\n")
    problem = one_line_error(calibrate(bad_toml, tmp_path / "cal"), "sinterbed calibrate", str(bad_toml), "not TOML")
    assert not problem, problem


def test_calibrate_py_recipe_missing(tmp_path):
    missing = tmp_path / "no_such_recipe.toml"
    problem = one_line_error(calibrate(missing, tmp_path / "cal"), "sinterbed calibrate", str(missing), "No such file")
    assert not problem, problem


@pytest.fixture(scope="module")
def damaged_evaluation(tmp_path_factory):
    """A calibration folder whose first evaluation (E = 1e5, the range's low end, seed 1) finds a
    damaged summary (a stand-in simulator writes one); returns the recipe, the folder, that
    summary's path and the stand-in."""
    work = tmp_path_factory.mktemp("script_errors_cal")
    sim = write_standin(str(work), WRITES_BAD_SUMMARY)
    good = work / "good.toml"
    good.write_text('[granulation]\nblend = "base_case"\nseed = 1\n')
    cal = work / "cal"
    run_dir = cal / "runs" / "young_modulus_pa_100000_s1"
    return good, cal, str(run_dir / "summary.json"), sim


def test_calibrate_py_an_evaluations_summary_json_not_json(damaged_evaluation):
    good, cal, summary, sim = damaged_evaluation
    problem = one_line_error(calibrate(good, cal, "--seeds", "1", sinterbed=sim), "sinterbed calibrate", summary,
                             "not JSON")
    assert not problem, problem


def test_calibrate_py_sinterbed_debug_shows_the_traceback(damaged_evaluation):
    good, cal, _, sim = damaged_evaluation
    r = calibrate(good, cal, "--seeds", "1", env={"SINTERBED_DEBUG": "1"}, sinterbed=sim)
    assert r.returncode != 0 and "Traceback" in r.stderr, f"exit {r.returncode}: {r.stderr.strip()[-400:]}"


@pytest.fixture(scope="module")
def validate_bad_summary(tmp_path_factory):
    work = str(tmp_path_factory.mktemp("script_errors_val"))
    sim = write_standin(work, WRITES_BAD_SUMMARY)
    out = os.path.join(work, "val")
    r = run_module("validate", "calibration", "--only", "young-hysteretic", "--sinterbed", sim, "--out", out)
    md = os.path.join(out, "report.md")
    return r, (open(md).read() if os.path.exists(md) else "")


def test_validate_py_a_runs_summary_json_not_json(validate_bad_summary):
    problem = one_line_error(validate_bad_summary[0], "sinterbed validate", "summary.json", "not JSON")
    assert not problem, problem


def test_validate_py_still_writes_the_report_the_error_as_its_last_section(validate_bad_summary):
    text = validate_bad_summary[1]
    assert "## Stopped before the end" in text and "not JSON" in text, text[-400:]
