#!/usr/bin/python3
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
import subprocess
import sys
import tempfile
import types

HERE = os.path.dirname(os.path.abspath(__file__))
VALIDATION = os.path.join(HERE, "..", "..", "validation")
ROOT = os.path.join(VALIDATION, "..")
sys.path.insert(0, ROOT)
os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (ROOT, os.environ.get("PYTHONPATH")) if p)  # the package's parent, for python -m
from validation import base_case_runs  # noqa: E402
from validation.runner import RecordedBed, Runner, inputs_key  # noqa: E402
from standin import write_standin  # noqa: E402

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

failures = []


def check(label, ok, detail=""):
    print(f"{'ok' if ok else 'FAIL'} {label}{': ' + str(detail) if detail else ''}")
    if not ok:
        failures.append(label)


def calls(log):
    return open(log).read().splitlines() if os.path.exists(log) else []


def runner(tmp, out, full, recorded, no_recorded=False):
    a = types.SimpleNamespace(out=os.path.join(tmp, out), sinterbed=os.path.join(tmp, "sinterbed"), threads="1",
                              full=full, no_recorded=no_recorded)
    R = Runner(a)
    R.recorded_dir = recorded
    return R


def point(R, E):
    return base_case_runs.run_base_case(R, f"E{E:g}_s1", E=E, seed=1, D=0.070, H=0.200)


def main():
    with tempfile.TemporaryDirectory() as tmp:
        write_standin(tmp, STANDIN)
        log = os.path.join(tmp, "calls.log")
        os.environ["STANDIN_LOG"] = log
        recorded = os.path.join(tmp, "recorded")

        # 1. computed once, with a record naming the binary
        R = runner(tmp, "first", True, recorded)
        s = point(R, 2e5)
        check("a full run is computed by the binary", s["flow"]["dp_bed_Pa"] == 1e8 / 2e5 and
              sum(c.startswith("run ") for c in calls(log)) == 1, calls(log))
        rec_path = os.path.join(tmp, "first", "records", "runs", "D70_H200_E200000_s1.json")
        rec = json.load(open(rec_path)) if os.path.exists(rec_path) else {}
        check("its record holds the result and the binary's version",
              rec.get("result") == s and rec.get("provenance", {}).get("binary") == "sinterbed 9.9.9-standin", rec)

        # 2. recorded with the commit, then reused on a fresh folder without calling the binary
        record = [sys.executable, "-m", "validation.record_full_runs", os.path.join(tmp, "first"),
                  "--into", recorded]
        res = subprocess.run(record + ["--commit", "abc1234"], capture_output=True, text=True)
        check("record_full_runs.py records it", res.returncode == 0 and "1 new" in res.stdout, res.stdout + res.stderr)
        n_before = len(calls(log))
        R2 = runner(tmp, "second", True, recorded)
        s2 = point(R2, 2e5)
        check("a second full call reuses the record without running the binary",
              s2 == s and len(calls(log)) == n_before, calls(log)[n_before:])
        check("the reused record is listed with its commit",
              [(k, n, p.get("commit")) for k, n, p in R2.records_used] == [("runs", "D70_H200_E200000_s1", "abc1234")],
              R2.records_used)

        # 3. the reduced suite and --no-recorded compute
        for label, Rx in (("the reduced suite", runner(tmp, "reduced", False, recorded)),
                          ("--no-recorded", runner(tmp, "norec", True, recorded, no_recorded=True))):
            n_before = len(calls(log))
            point(Rx, 2e5)
            check(f"{label} does not reuse records", sum(c.startswith("run ") for c in calls(log)[n_before:]) == 1
                  and not Rx.records_used, calls(log)[n_before:])

        # 4. a recorded bed without its flow case is refused, naming the case
        bed_recipe = "seed = 1\n[pot]\ndiameter = 0.14\n[checks]\nmax_overlap_ratio = 0.3\n"
        os.makedirs(os.path.join(recorded, "beds"))
        with open(os.path.join(recorded, "beds", "glass_x.json"), "w") as f:
            json.dump({"provenance": {"commit": "abc1234"}, "inputs": inputs_key(bed_recipe),
                       "result": {"particles": 10}}, f)
        R4 = runner(tmp, "beds", True, recorded)
        h5, bed = R4.pack("glass_x", bed_recipe)
        check("a recorded bed is reused as a summary without a bed file",
              isinstance(h5, RecordedBed) and bed == {"particles": 10}, (h5, bed))
        try:
            R4.flow("glass_x_v", h5, 0.14, "--velocity", 1.0)
            check("a recorded bed without its flow case is refused", False, "no error")
        except SystemExit as e:
            check("a recorded bed without its flow case is refused, naming the case", "glass_x_v" in str(e), e)

        # 4b. records are reused only for their own inputs
        same = "# a comment\n" + bed_recipe.replace("0.3", "1.1") + "[output]\nvtp = true\n"
        check("the inputs digest ignores comments and the [checks] and [output] tables",
              inputs_key(same) == inputs_key(bed_recipe))
        for label, changed in (("a changed value", bed_recipe.replace("seed = 1", "seed = 2")),
                               ("a table after [checks]", bed_recipe + "[pour]\nmass_rate = 1.0\n"),
                               ("a changed table name", bed_recipe.replace("[pot]", "[pour]"))):
            check(f"the inputs digest sees {label}", inputs_key(changed) != inputs_key(bed_recipe), changed)
        os.makedirs(os.path.join(recorded, "cases"), exist_ok=True)
        flow_inputs = inputs_key(f"bed {inputs_key(bed_recipe)}\nflow --diameter-mm 140.0 --freeboard-mm 30 --velocity 1.0")
        with open(os.path.join(recorded, "cases", "glass_x_v.json"), "w") as f:
            json.dump({"provenance": {"commit": "abc1234"}, "inputs": flow_inputs, "result": {"dp_bed_Pa": 5.0}}, f)
        R4b = runner(tmp, "beds2", True, recorded)
        h5, _ = R4b.pack("glass_x", same)
        check("a recorded bed's flow case at its own arguments is reused",
              R4b.flow("glass_x_v", h5, 0.14, "--velocity", 1.0) == {"dp_bed_Pa": 5.0})
        try:
            R4b.flow("glass_x_v", h5, 0.14, "--velocity", 2.0)
            check("a recorded flow case at other arguments is refused", False, "no error")
        except SystemExit as e:
            check("a recorded flow case at other arguments is refused, naming the case", "glass_x_v" in str(e), e)
        n_before = len(calls(log))
        R5 = runner(tmp, "changed", True, recorded)
        s5 = base_case_runs.run_base_case(R5, "E200000_s1", E=2e5, seed=1, D=0.070, H=0.200, cut=1.0)
        check("a recorded run whose recipe changed under the same name is computed again and listed",
              sum(c.startswith("run ") for c in calls(log)[n_before:]) == 1 and not R5.records_used
              and R5.records_stale == [("runs", "D70_H200_E200000_s1")] and s5["flow"]["dp_bed_Pa"] == 1e8 / 2e5,
              (calls(log)[n_before:], R5.records_stale))

        # 4c. a calibration (the recovery's `sinterbed calibrate`) is recorded and reused
        Rc = runner(tmp, "cal", True, recorded)
        base = base_case_runs.base_case_recipe(Rc, "recovery_base", seed=1, D=0.050, H=0.080)
        n_before = len(calls(log))
        c = Rc.calibration("recovery", base, ["--target-dp-pa", "400", "--range", "1e5", "1e6"])
        check("a full calibration is computed by the binary and recorded",
              c["value"] == 2.5e5 and sum(x.startswith("calibrate ") for x in calls(log)[n_before:]) == 1
              and os.path.exists(os.path.join(tmp, "cal", "records", "calibrations", "recovery.json")), c)
        res = subprocess.run([sys.executable, "-m", "validation.record_full_runs", os.path.join(tmp, "cal"),
                              "--into", recorded, "--commit", "abc1234"], capture_output=True, text=True)
        check("record_full_runs.py records the calibration", "new: calibrations/recovery.json" in res.stdout,
              res.stdout + res.stderr)
        n_before = len(calls(log))
        Rc2 = runner(tmp, "cal2", True, recorded)
        base2 = base_case_runs.base_case_recipe(Rc2, "recovery_base", seed=1, D=0.050, H=0.080)
        c2 = Rc2.calibration("recovery", base2, ["--target-dp-pa", "400", "--range", "1e5", "1e6"])
        check("a recorded calibration is reused without running the binary and listed",
              c2 == c and len(calls(log)) == n_before and [(k, n) for k, n, _ in Rc2.records_used] ==
              [("calibrations", "recovery")], (calls(log)[n_before:], Rc2.records_used))
        c3 = Rc2.calibration("recovery", base2, ["--target-dp-pa", "500", "--range", "1e5", "1e6"])
        check("a recorded calibration for another target is computed again and listed as stale",
              c3["value"] == 2e5 and sum(x.startswith("calibrate ") for x in calls(log)[n_before:]) == 1
              and Rc2.records_stale == [("calibrations", "recovery")], (c3, Rc2.records_stale))

        # 5. record_full_runs.py: bad commit, unchanged and changed records
        res = subprocess.run(record + ["--commit", "main; rm -rf /"], capture_output=True, text=True)
        check("a commit that is not a commit id is refused", res.returncode != 0 and "--commit" in res.stderr,
              res.stderr)
        res = subprocess.run(record + ["--commit", "abc1234"], capture_output=True, text=True)
        check("an unchanged record is left alone", "0 new, 0 changed, 1 unchanged" in res.stdout, res.stdout)
        rec["result"]["flow"]["dp_bed_Pa"] = 1.0
        with open(rec_path, "w") as f:
            json.dump(rec, f)
        res = subprocess.run(record + ["--commit", "def5678"], capture_output=True, text=True)
        after = json.load(open(os.path.join(recorded, "runs", "D70_H200_E200000_s1.json")))
        check("a changed record is replaced and reported", "1 changed" in res.stdout and
              after["provenance"]["commit"] == "def5678" and after["result"]["flow"]["dp_bed_Pa"] == 1.0, res.stdout)

        # 6. an interrupted run's log survives its resumption
        R6 = runner(tmp, "resumed", True, recorded, no_recorded=True)
        os.environ["STANDIN_INTERRUPT"] = "1"
        try:
            point(R6, 3e5)
            check("an interrupted run ends the suite", False, "no error")
        except SystemExit:
            pass
        del os.environ["STANDIN_INTERRUPT"]
        s6 = point(R6, 3e5)
        lines = open(os.path.join(tmp, "resumed", "runs", "D70_H200_E300000_s1.log")).read().splitlines()
        resumed = [k for k, t in enumerate(lines) if t.startswith("=== resumed ")]
        check("a resumed run's log keeps the interrupted part, then the resumed one under a resumed line",
              s6["flow"]["dp_bed_Pa"] == 1e8 / 3e5 and "interrupted: checkpoint written" in lines
              and len(resumed) == 1 and lines.index("interrupted: checkpoint written") < resumed[0]
              and lines[resumed[0] + 1:] == ["pouring E = 300000"], lines)
    if failures:
        sys.exit(f"{len(failures)} check(s) failed")


if __name__ == "__main__":
    main()
