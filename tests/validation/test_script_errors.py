#!/usr/bin/python3
"""validate.py and calibrate.py on damaged input end with one line on stderr naming the file and
what is wrong, `sinterbed validate|calibrate: error: FILE: WHAT`, exit code 2, no traceback
(SINTERBED_DEBUG=1 shows it):
  - calibrate.py given a recipe that is not TOML, and a recipe that does not exist;
  - calibrate.py finding an evaluation's summary.json that is not JSON;
  - validate.py whose simulator (a stand-in) leaves a summary.json that is not JSON: the report of
    what came before is still written, with the error as its last section."""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (ROOT, os.environ.get("PYTHONPATH")) if p)  # the package's parent, for python -m
sys.path.insert(0, HERE)
from standin import write_standin  # noqa: E402

failures = []


def check(label, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + label + (f": {detail}" if detail else ""))
    if not ok:
        failures.append(label)


def one_line_error(label, r, prog, *names):
    err = r.stderr.strip().splitlines()
    ok = (r.returncode == 2 and len(err) == 1 and err[0].startswith(f"{prog}: error: ")
          and all(n in err[0] for n in names) and "Traceback" not in r.stdout + r.stderr)
    check(label, ok, f"exit {r.returncode}: {r.stderr.strip()[-400:]}")


def script(name, *args, env=None):
    """Runs the validation module of script NAME (calibrate.py: validation.calibrate)."""
    return subprocess.run([sys.executable, "-m", "validation." + name.removesuffix(".py"), *args], capture_output=True, text=True,
                          timeout=300, env=dict(os.environ, **(env or {})))


WRITES_BAD_SUMMARY = """#!/usr/bin/python3
import os, sys
out = sys.argv[sys.argv.index("-o") + 1]
os.makedirs(out, exist_ok=True)
open(os.path.join(out, "summary.json"), "w").write("{not json")
"""

with tempfile.TemporaryDirectory() as work:
    bad_toml = os.path.join(work, "bad.toml")
    with open(bad_toml, "w") as f:
        f.write("[granulation\nblend = 1\n")
    cal = os.path.join(work, "cal")
    r = script("calibrate.py", bad_toml, "--sinterbed", "/bin/false", "--out", cal, "--target-jpu", "20")
    one_line_error("calibrate.py: recipe not TOML", r, "sinterbed calibrate", bad_toml, "not TOML")
    missing = os.path.join(work, "no_such_recipe.toml")
    r = script("calibrate.py", missing, "--sinterbed", "/bin/false", "--out", cal, "--target-jpu", "20")
    one_line_error("calibrate.py: recipe missing", r, "sinterbed calibrate", missing, "No such file")

    good = os.path.join(work, "good.toml")
    with open(good, "w") as f:
        f.write('[granulation]\nblend = "base_case"\nseed = 1\n')
    # The first evaluation (E = 1e5, the range's low end, seed 1) finds a damaged summary of an earlier call.
    run_dir = os.path.join(cal, "runs", "young_modulus_pa_100000_s1")
    os.makedirs(run_dir)
    with open(os.path.join(run_dir, "summary.json"), "w") as f:
        f.write('{"flow": {"jpu": ')
    r = script("calibrate.py", good, "--sinterbed", "/bin/false", "--out", cal, "--target-jpu", "20", "--seeds", "1")
    one_line_error("calibrate.py: an evaluation's summary.json not JSON", r, "sinterbed calibrate",
                   os.path.join(run_dir, "summary.json"), "not JSON")
    r = script("calibrate.py", good, "--sinterbed", "/bin/false", "--out", cal, "--target-jpu", "20", "--seeds", "1",
               env={"SINTERBED_DEBUG": "1"})
    check("calibrate.py: SINTERBED_DEBUG=1 shows the traceback", r.returncode != 0 and "Traceback" in r.stderr)

    sim = write_standin(work, WRITES_BAD_SUMMARY)
    out = os.path.join(work, "val")
    r = script("validate.py", "calibration", "--only", "young-hysteretic", "--sinterbed", sim, "--out", out)
    one_line_error("validate.py: a run's summary.json not JSON", r, "sinterbed validate", "summary.json", "not JSON")
    md = os.path.join(out, "report.md")
    text = open(md).read() if os.path.exists(md) else ""
    check("validate.py still writes the report, the error as its last section",
          "## Stopped before the end" in text and "not JSON" in text)
sys.exit(1 if failures else 0)
