#!/usr/bin/python3
"""validation/parts.json is the one list of the suite's parts: every part the suite's code asks for
(a literal wanted("X") / named("X") in validation/*.py, the bead beds of the published table, the
Young's-modulus laws' parts) is in it under its suite; validate.py refuses a name that is not in
it, and a part of the other suite, naming what is allowed; and `sinterbed validate` (given with
--sinterbed) allows exactly the same parts.

    parts_list_checks.py [--sinterbed PATH]
"""
import argparse
import glob
import json
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
VAL = os.path.join(HERE, "..", "..", "validation")
ROOT = os.path.join(VAL, "..")
sys.path.insert(0, ROOT)
os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (ROOT, os.environ.get("PYTHONPATH")) if p)  # the package's parent, for python -m
ap = argparse.ArgumentParser()
ap.add_argument("--sinterbed")
a = ap.parse_args()
failures = []


def check(label, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + label + (f": {detail}" if detail else ""))
    if not ok:
        failures.append(label)


listed = json.load(open(os.path.join(VAL, "parts.json")))
check("parts.json has the two suites", sorted(listed) == ["calibration", "glass-beads"], str(sorted(listed)))
every = [p for parts in listed.values() for p in parts]

# What the code asks for, read from the code itself (not from the list).
asked = set()
for path in glob.glob(os.path.join(VAL, "*.py")):
    asked |= set(re.findall(r"\b(?:wanted|named)\(\"([^\"]+)\"\)", open(path).read()))
missing = sorted(asked - set(every))
check("every literal wanted()/named() part is listed", not missing, f"missing {missing}" if missing else f"{sorted(asked)}")
from validation.base_case_studies import YOUNG_LAWS  # noqa: E402
from validation.published import PUB  # noqa: E402
beds = [b["bed"] for b in PUB["glass_beads"]["beds"]]
check("the published bead beds are glass-beads parts", all(b in listed.get("glass-beads", []) for b in beds), str(beds))
laws = [spec["part"] for spec in YOUNG_LAWS]
check("the Young's-modulus laws' parts are calibration parts", all(p in listed.get("calibration", []) for p in laws),
      str(laws))


def validate_py(suite, only):
    with tempfile.TemporaryDirectory() as out:
        return subprocess.run([sys.executable, "-m", "validation.validate", suite, "--only", only,
                               "--sinterbed", "/bin/false", "--out", out], capture_output=True, text=True, timeout=120)


r = validate_py("glass-beads", "no-such-part")
check("validate.py refuses an unknown part, naming the allowed ones",
      r.returncode != 0 and "no-such-part" in r.stderr and all(p in r.stderr for p in listed["glass-beads"]),
      r.stderr.strip()[-300:])
r = validate_py("glass-beads", "young-elastic")
check("validate.py refuses a calibration part for glass-beads, saying whose it is",
      r.returncode != 0 and "young-elastic" in r.stderr and "calibration" in r.stderr, r.stderr.strip()[-300:])
r = validate_py("calibration", "young-hysteretic")
check("validate.py takes young-hysteretic for calibration (it runs, and fails only at the simulator /bin/false)",
      "unknown part" not in r.stderr and "sinterbed" in r.stderr, r.stderr.strip()[-300:])

if a.sinterbed:
    r = subprocess.run([a.sinterbed, "validate", "calibration", "--only", "no-such-part", "-o",
                        os.path.join(tempfile.gettempdir(), "parts_list_checks_unused")],
                       capture_output=True, text=True, timeout=60)
    text = r.stdout + r.stderr
    m = re.search(r"allowed: ([^\n]*)", text)
    allowed = [p.strip() for p in m.group(1).split(",")] if m else []
    # The same names; the order it lists them in is its own (a JSON object's keys may come back sorted).
    check("sinterbed validate allows exactly the parts in parts.json",
          r.returncode != 0 and sorted(allowed) == sorted(every) and len(allowed) == len(every),
          f"sinterbed says {allowed}; parts.json {every}")
sys.exit(1 if failures else 0)
