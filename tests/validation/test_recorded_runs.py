"""The full suite's recorded results (validation/runner.py, validation/record_full_runs.py).

A stand-in plays `sinterbed`: `run RECIPE -o OUT` writes a summary.json whose pressure drop is
a function of the recipe's Young's modulus, and every call is logged, so the checks can tell a
computed result from a reused one. Checked:
- a --full base-case run is computed once and leaves a record (OUT/records) naming the binary;
- record_full_runs.py copies it with the commit; a second --full call into an empty folder
  reuses it without calling the binary, and lists it with its provenance;
- the reduced suite never reuses a record, nor does --no-recorded;
- a recorded bed whose flow case is missing is refused with a message naming the case;
- a record is reused only for the inputs it was computed from: a base-case run whose recipe
  changed under the same name is computed again and listed as such, a recorded bed's flow case
  at other arguments is refused; the inputs digest ignores comments and the [checks] and
  [output] tables (they cannot change a result) but sees every other change;
- record_full_runs.py refuses a commit that is not a commit id, and reports an unchanged record
  as unchanged and a changed one as changed;
- a --full `sinterbed calibrate` (the calibration recovery) leaves a record, is reused from it
  without calling the binary, and is computed again for another target;
- a base-case run interrupted and started again keeps its first part's log lines, under which
  the resumed part follows a line saying it was resumed.
"""
import json
import os
import types

import pytest

from child_runs import run_module
from standin import write_standin
from validation import base_case_runs
from validation.runner import RecordedBed, Runner, inputs_key

STANDIN = '''#!/usr/bin/python3
# stand-in for sinterbed: --version, run RECIPE -o OUT (dP from the recipe's E), and
# calibrate BASE --target-dp-pa DP ... -o OUT (the E that dP = 1e8 / E gives)
import json, os, sys, tomllib
with open(os.environ["STANDIN_LOG"], "a") as f:
    f.write(" ".join(sys.argv[1:]) + "\\n")
if sys.argv[1] == "--version":
    print("sinterbed 9.9.9-standin")
    sys.exit(0)
recipe, out = sys.argv[2], sys.argv[sys.argv.index("-o") + 1]
if sys.argv[1] == "calibrate":
    os.makedirs(out, exist_ok=True)
    dp = float(sys.argv[sys.argv.index("--target-dp-pa") + 1])
    json.dump({"status": "converged", "value": 1e8 / dp, "sd": 0.0, "evaluations": []},
              open(os.path.join(out, "calibration.json"), "w"))
    sys.exit(0)
E = tomllib.load(open(recipe, "rb"))["dem"]["young_modulus_pa"]
os.makedirs(out, exist_ok=True)
print(f"pouring E = {E:g}")
if os.environ.get("STANDIN_INTERRUPT") == "1":  # as a pack stopped by Ctrl-C: checkpoint, exit 130
    print("interrupted: checkpoint written")
    sys.exit(130)
json.dump({"bed": {"particles": 1000, "porosity_overall": 0.4}, "flow": {"dp_bed_Pa": 1e8 / E}},
          open(os.path.join(out, "summary.json"), "w"))
'''

BED_RECIPE = "seed = 1\n[pot]\ndiameter = 0.14\n[checks]\nmax_overlap_ratio = 0.3\n"
# the same inputs as BED_RECIPE: a comment, another [checks] limit and an [output] table
SAME_BED = "# a comment\n" + BED_RECIPE.replace("0.3", "1.1") + "[output]\nvtp = true\n"
RUN_RECORD = os.path.join("runs", "D70_H200_E200000_s1.json")


def runs_in(lines):
    return sum(c.startswith("run ") for c in lines)


class Scene:
    """One temporary folder with the stand-in, its call log and the shared folder of records; the
    fixtures below act on it in the order the record's life takes (computed, recorded, reused...)."""

    def __init__(self, tmp):
        self.tmp = tmp
        self.log = os.path.join(tmp, "calls.log")
        self.recorded = os.path.join(tmp, "recorded")
        write_standin(tmp, STANDIN)

    def calls(self):
        return open(self.log).read().splitlines() if os.path.exists(self.log) else []

    def runner(self, out, full, no_recorded=False):
        a = types.SimpleNamespace(out=os.path.join(self.tmp, out), sinterbed=os.path.join(self.tmp, "sinterbed"),
                                  threads="1", full=full, no_recorded=no_recorded)
        R = Runner(a)
        R.recorded_dir = self.recorded
        return R

    def record(self, folder, commit):
        return run_module("record_full_runs", os.path.join(self.tmp, folder), "--into", self.recorded,
                          "--commit", commit)


def point(R, E):
    return base_case_runs.run_base_case(R, f"E{E:g}_s1", E=E, seed=1, D=0.070, H=0.200)


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    before = os.environ.get("STANDIN_LOG")
    sc = Scene(str(tmp_path_factory.mktemp("recorded_runs")))
    os.environ["STANDIN_LOG"] = sc.log
    yield sc
    if before is None:
        del os.environ["STANDIN_LOG"]
    else:
        os.environ["STANDIN_LOG"] = before


@pytest.fixture(scope="module")
def first(scene):
    """A --full base-case run computed once, and the record it leaves (OUT/records)."""
    s = point(scene.runner("first", True), 2e5)
    rec_path = os.path.join(scene.tmp, "first", "records", RUN_RECORD)
    rec = json.load(open(rec_path)) if os.path.exists(rec_path) else {}
    return s, scene.calls(), rec_path, rec


@pytest.fixture(scope="module")
def recorded_first(scene, first):
    return scene.record("first", "abc1234")


@pytest.fixture(scope="module")
def second(scene, recorded_first):
    n_before = len(scene.calls())
    R2 = scene.runner("second", True)
    return point(R2, 2e5), R2, scene.calls()[n_before:]


def test_a_full_run_is_computed_by_the_binary(first):
    s, log, _, _ = first
    assert s["flow"]["dp_bed_Pa"] == 1e8 / 2e5 and runs_in(log) == 1, log


def test_its_record_holds_the_result_and_the_binarys_version(first):
    s, _, _, rec = first
    assert rec.get("result") == s and rec.get("provenance", {}).get("binary") == "sinterbed 9.9.9-standin", rec


def test_record_full_runs_records_it(recorded_first):
    res = recorded_first
    assert res.returncode == 0 and "1 new" in res.stdout, res.stdout + res.stderr


def test_a_second_full_call_reuses_the_record_without_running_the_binary(first, second):
    s2, _, new_calls = second
    assert s2 == first[0] and not new_calls, new_calls


def test_the_reused_record_is_listed_with_its_commit(second):
    R2 = second[1]
    assert [(k, n, p.get("commit")) for k, n, p in R2.records_used] == [("runs", "D70_H200_E200000_s1", "abc1234")], \
        R2.records_used


@pytest.fixture(scope="module")
def computed_anyway(scene, recorded_first):
    """The reduced suite and --no-recorded, each at the recorded point: its new calls and its runner."""
    done = {}
    for label, R in (("the reduced suite", scene.runner("reduced", False)),
                     ("--no-recorded", scene.runner("norec", True, no_recorded=True))):
        n_before = len(scene.calls())
        point(R, 2e5)
        done[label] = (scene.calls()[n_before:], R)
    return done


@pytest.mark.parametrize("label", ["the reduced suite", "--no-recorded"], ids=["reduced", "no-recorded"])
def test_the_reduced_suite_and_no_recorded_do_not_reuse_records(computed_anyway, label):
    new_calls, R = computed_anyway[label]
    assert runs_in(new_calls) == 1 and not R.records_used, f"{label}: {new_calls}, used {R.records_used}"


@pytest.fixture(scope="module")
def bed_alone(scene):
    """A recorded bed whose flow case is not recorded: the bed as reused, and what asking for the case raised."""
    os.makedirs(os.path.join(scene.recorded, "beds"))
    with open(os.path.join(scene.recorded, "beds", "glass_x.json"), "w") as f:
        json.dump({"provenance": {"commit": "abc1234"}, "inputs": inputs_key(BED_RECIPE),
                   "result": {"particles": 10}}, f)
    R4 = scene.runner("beds", True)
    h5, bed = R4.pack("glass_x", BED_RECIPE)
    try:
        R4.flow("glass_x_v", h5, 0.14, "--velocity", 1.0)
        refused = None
    except SystemExit as e:
        refused = e
    return h5, bed, refused


def test_a_recorded_bed_is_reused_as_a_summary_without_a_bed_file(bed_alone):
    h5, bed, _ = bed_alone
    assert isinstance(h5, RecordedBed) and bed == {"particles": 10}, (h5, bed)


def test_a_recorded_bed_without_its_flow_case_is_refused_naming_the_case(bed_alone):
    refused = bed_alone[2]
    assert refused is not None, "no error"
    assert "glass_x_v" in str(refused), refused


def test_the_inputs_digest_ignores_comments_and_the_checks_and_output_tables():
    assert inputs_key(SAME_BED) == inputs_key(BED_RECIPE), SAME_BED


@pytest.mark.parametrize("changed", [BED_RECIPE.replace("seed = 1", "seed = 2"),
                                     BED_RECIPE + "[pour]\nmass_rate = 1.0\n",
                                     BED_RECIPE.replace("[pot]", "[pour]")],
                         ids=["changed-value", "table-after-checks", "changed-table-name"])
def test_the_inputs_digest_sees_every_other_change(changed):
    assert inputs_key(changed) != inputs_key(BED_RECIPE), changed


@pytest.fixture(scope="module")
def bed_with_case(scene, bed_alone):
    """The recorded bed's flow case recorded too (at 1 m/s), the bed asked for by a recipe with the same inputs."""
    os.makedirs(os.path.join(scene.recorded, "cases"), exist_ok=True)
    flow_inputs = inputs_key(f"bed {inputs_key(BED_RECIPE)}\nflow --diameter-mm 140.0 --freeboard-mm 30 --velocity 1.0")
    with open(os.path.join(scene.recorded, "cases", "glass_x_v.json"), "w") as f:
        json.dump({"provenance": {"commit": "abc1234"}, "inputs": flow_inputs, "result": {"dp_bed_Pa": 5.0}}, f)
    R4b = scene.runner("beds2", True)
    h5, _ = R4b.pack("glass_x", SAME_BED)
    return R4b, h5


def test_a_recorded_beds_flow_case_at_its_own_arguments_is_reused(bed_with_case):
    R4b, h5 = bed_with_case
    got = R4b.flow("glass_x_v", h5, 0.14, "--velocity", 1.0)
    assert got == {"dp_bed_Pa": 5.0}, got


def test_a_recorded_flow_case_at_other_arguments_is_refused_naming_the_case(bed_with_case):
    R4b, h5 = bed_with_case
    with pytest.raises(SystemExit) as e:
        R4b.flow("glass_x_v", h5, 0.14, "--velocity", 2.0)
    assert "glass_x_v" in str(e.value), e.value


@pytest.fixture(scope="module")
def changed_recipe(scene, recorded_first):
    n_before = len(scene.calls())
    R5 = scene.runner("changed", True)
    s5 = base_case_runs.run_base_case(R5, "E200000_s1", E=2e5, seed=1, D=0.070, H=0.200, cut=1.0)
    return s5, R5, scene.calls()[n_before:]


def test_a_recorded_run_whose_recipe_changed_under_the_same_name_is_computed_again_and_listed(changed_recipe):
    s5, R5, new_calls = changed_recipe
    assert (runs_in(new_calls) == 1 and not R5.records_used and R5.records_stale == [("runs", "D70_H200_E200000_s1")]
            and s5["flow"]["dp_bed_Pa"] == 1e8 / 2e5), (new_calls, R5.records_stale)


CAL_ARGS = ["--target-dp-pa", "400", "--range", "1e5", "1e6"]


@pytest.fixture(scope="module")
def calibrated(scene):
    """A --full calibration (the recovery's `sinterbed calibrate`), computed by the binary."""
    Rc = scene.runner("cal", True)
    base = base_case_runs.base_case_recipe(Rc, "recovery_base", seed=1, D=0.050, H=0.080)
    n_before = len(scene.calls())
    c = Rc.calibration("recovery", base, CAL_ARGS)
    return c, scene.calls()[n_before:]


@pytest.fixture(scope="module")
def calibration_recorded(scene, calibrated):
    return scene.record("cal", "abc1234")


@pytest.fixture(scope="module")
def calibration_again(scene, calibration_recorded):
    """A second --full call: the recorded calibration, then one for another target."""
    n_before = len(scene.calls())
    Rc2 = scene.runner("cal2", True)
    base2 = base_case_runs.base_case_recipe(Rc2, "recovery_base", seed=1, D=0.050, H=0.080)
    c2 = Rc2.calibration("recovery", base2, CAL_ARGS)
    after_reuse = scene.calls()[n_before:]
    used = list(Rc2.records_used)
    c3 = Rc2.calibration("recovery", base2, ["--target-dp-pa", "500", "--range", "1e5", "1e6"])
    return c2, after_reuse, used, c3, Rc2, scene.calls()[n_before:]


def test_a_full_calibration_is_computed_by_the_binary_and_recorded(scene, calibrated):
    c, new_calls = calibrated
    assert (c["value"] == 2.5e5 and sum(x.startswith("calibrate ") for x in new_calls) == 1
            and os.path.exists(os.path.join(scene.tmp, "cal", "records", "calibrations", "recovery.json"))), \
        (c, new_calls)


def test_record_full_runs_records_the_calibration(calibration_recorded):
    res = calibration_recorded
    assert "new: calibrations/recovery.json" in res.stdout, res.stdout + res.stderr


def test_a_recorded_calibration_is_reused_without_running_the_binary_and_listed(calibrated, calibration_again):
    c2, after_reuse, used, _, _, _ = calibration_again
    assert c2 == calibrated[0] and not after_reuse and [(k, n) for k, n, _ in used] == [("calibrations", "recovery")], \
        (after_reuse, used)


def test_a_recorded_calibration_for_another_target_is_computed_again_and_listed_as_stale(calibration_again):
    _, _, _, c3, Rc2, new_calls = calibration_again
    assert (c3["value"] == 2e5 and sum(x.startswith("calibrate ") for x in new_calls) == 1
            and Rc2.records_stale == [("calibrations", "recovery")]), (c3, Rc2.records_stale)


@pytest.fixture(scope="module")
def recorded_again(scene, first, recorded_first, second, computed_anyway, changed_recipe):
    """record_full_runs.py run again on the first folder (after everything that reads its record):
    with a bad commit, unchanged, then with the record's result changed."""
    bad = scene.record("first", "main; rm -rf /")
    unchanged = scene.record("first", "abc1234")
    rec_path, rec = first[2], json.loads(json.dumps(first[3]))
    rec["result"]["flow"]["dp_bed_Pa"] = 1.0
    with open(rec_path, "w") as f:
        json.dump(rec, f)
    changed = scene.record("first", "def5678")
    after = json.load(open(os.path.join(scene.recorded, RUN_RECORD)))
    return bad, unchanged, changed, after


def test_a_commit_that_is_not_a_commit_id_is_refused(recorded_again):
    res = recorded_again[0]
    assert res.returncode != 0 and "--commit" in res.stderr, res.stderr


def test_an_unchanged_record_is_left_alone(recorded_again):
    res = recorded_again[1]
    assert "0 new, 0 changed, 1 unchanged" in res.stdout, res.stdout


def test_a_changed_record_is_replaced_and_reported(recorded_again):
    _, _, res, after = recorded_again
    assert ("1 changed" in res.stdout and after["provenance"]["commit"] == "def5678"
            and after["result"]["flow"]["dp_bed_Pa"] == 1.0), res.stdout


@pytest.fixture(scope="module")
def resumed(scene):
    """A base-case run interrupted (the stand-in exits as a pack stopped by Ctrl-C), then started again."""
    R6 = scene.runner("resumed", True, no_recorded=True)
    os.environ["STANDIN_INTERRUPT"] = "1"
    try:
        point(R6, 3e5)
        interrupted = None
    except SystemExit as e:
        interrupted = e
    finally:
        del os.environ["STANDIN_INTERRUPT"]
    s6 = point(R6, 3e5)
    lines = open(os.path.join(scene.tmp, "resumed", "runs", "D70_H200_E300000_s1.log")).read().splitlines()
    return interrupted, s6, lines


def test_an_interrupted_run_ends_the_suite(resumed):
    assert resumed[0] is not None, "no error"


def test_a_resumed_runs_log_keeps_the_interrupted_part_then_the_resumed_one_under_a_resumed_line(resumed):
    _, s6, lines = resumed
    marks = [k for k, t in enumerate(lines) if t.startswith("=== resumed ")]
    assert (s6["flow"]["dp_bed_Pa"] == 1e8 / 3e5 and "interrupted: checkpoint written" in lines
            and len(marks) == 1 and lines.index("interrupted: checkpoint written") < marks[0]
            and lines[marks[0] + 1:] == ["pouring E = 300000"]), lines
