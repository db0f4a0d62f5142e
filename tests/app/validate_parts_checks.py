#!/usr/bin/env python3
"""One list of validation parts: `sinterbed validate --only` accepts exactly the parts of
validation/parts.json (the list validate.py reads) and hands them, as one argument each, to the
suite. A stand-in Python (SINTERBED_PYTHON) records what the suite would have been given, so no
pack runs here."""
import argparse
import json
import os
import shutil
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--sinterbed", required=True)
ap.add_argument("--parts", required=True)
ap.add_argument("--workdir", required=True)
a = ap.parse_args()
shutil.rmtree(a.workdir, ignore_errors=True)
os.makedirs(a.workdir)
failures = []


def check(ok, what):
    print(("PASS " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


record = os.path.join(a.workdir, "argv.json")
standin = os.path.join(a.workdir, "python")
with open(standin, "w") as f:
    f.write(f"#!/usr/bin/python3\nimport json, sys\njson.dump(sys.argv[1:], open({record!r}, 'w'))\n")
os.chmod(standin, 0o755)
env = dict(os.environ, SINTERBED_PYTHON=standin)

parts = [p for names in json.load(open(a.parts)).values() for p in names]
check("young-elastic" in parts and "young-hysteretic" in parts and "3mm" in parts,
      f"parts.json lists the suite's parts ({', '.join(parts)})")
for part in parts:
    if os.path.exists(record):
        os.remove(record)
    r = subprocess.run([a.sinterbed, "validate", "--only", part, "-o", os.path.join(a.workdir, "out")],
                       capture_output=True, text=True, env=env)
    argv = json.load(open(record)) if os.path.exists(record) else []
    check(r.returncode == 0 and argv[:2] == ["-m", "validation.validate"]
          and argv[argv.index("--only") + 1] == part if "--only" in argv else False,
          f"--only {part} is accepted and reaches the suite as its own argument (rc {r.returncode}, {argv[-2:]})")
r = subprocess.run([a.sinterbed, "validate", "--only", "3mm,nosuch"], capture_output=True, text=True, env=env)
check(r.returncode != 0 and "nosuch" in r.stderr and all(p in r.stderr for p in parts),
      f"an unknown part is refused, naming it and every allowed part: {r.stderr.strip()[-300:]!r}")
print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
