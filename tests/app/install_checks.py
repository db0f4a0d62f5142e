#!/usr/bin/env python3
"""`cmake --install` gives a tree that runs on its own: the program, the solver, its library and
the data and Python parts land under the prefix, and the installed program uses them (not the
source tree it was built from) for a whole run and its report."""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

ap = argparse.ArgumentParser()
ap.add_argument("--cmake", required=True)
ap.add_argument("--build", required=True)
ap.add_argument("--source", required=True)
ap.add_argument("--workdir", required=True)
a = ap.parse_args()
shutil.rmtree(a.workdir, ignore_errors=True)
os.makedirs(a.workdir)
# Outside the build and source trees, so that a path into either cannot hide in the prefix's own.
a.workdir = tempfile.mkdtemp(prefix="sinterbed-install-")
prefix = os.path.join(a.workdir, "prefix")
failures = []


def check(ok, what):
    print(("PASS " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


r = subprocess.run([a.cmake, "--install", a.build, "--prefix", prefix], capture_output=True, text=True)
check(r.returncode == 0, f"cmake --install (rc {r.returncode}) {r.stderr[-300:]}")
for rel in ("bin/sinterbed", "bin/packedBedFoam", "lib/libsinterbedFoam.so",
            "share/sinterbed/validation/__init__.py", "share/sinterbed/validation/plots/run_report.py",
            "share/sinterbed/validation/parts.json",
            "share/sinterbed/openfoam_case/recipes/base_case.toml",
            "share/sinterbed/granulation/materials/base_case_sinter.toml",
            "share/sinterbed/granulation/blends/base_case.toml"):
    check(os.path.exists(os.path.join(prefix, rel)), f"installed: {rel}")

# The installed program's own environment: nothing pointing into the build or source tree.
env = {k: v for k, v in os.environ.items() if not k.startswith("SINTERBED_")}
env["PATH"] = "/usr/bin:/bin"
env.pop("LD_LIBRARY_PATH", None)
sinterbed = os.path.join(prefix, "bin", "sinterbed")
r = subprocess.run([sinterbed, "run", "--help"], capture_output=True, text=True, env=env)
default = os.path.join(prefix, "share", "sinterbed", "openfoam_case", "recipes", "base_case.toml")
check(r.returncode == 0 and default in r.stdout,
      f"the installed run's default recipe is the installed one ({default})")

r = subprocess.run(["readelf", "-d", os.path.join(prefix, "bin", "packedBedFoam")], capture_output=True, text=True)
check(a.build not in r.stdout, "the installed solver's run path does not point into the build folder")

# A whole (small) run and its report from the installed tree, started from another folder.
recipe = os.path.join(a.workdir, "tiny.toml")
with open(recipe, "w") as f:
    f.write('[granulation]\nblend = "base_case"\nmaterial = "base_case_sinter"\ncut_mm = 3.0\nseed = 1\n'
            "[pot]\ndiameter_mm = 40.0\nbed_height_mm = 40.0\n[flow]\nvelocity_m_s = 0.68\ncell_size_mm = 5\n")
out = os.path.join(a.workdir, "run")
r = subprocess.run([sinterbed, "run", recipe, "-o", out, "--threads", "1"], cwd=a.workdir, capture_output=True,
                   text=True, env=env, timeout=600)
check(r.returncode == 0, f"the installed program runs a whole run (rc {r.returncode}): {r.stderr[-400:]}")
check(a.source not in r.stdout + r.stderr,
      "nothing the installed run prints names the source tree")
summary = os.path.join(out, "summary.json")
if os.path.exists(summary):
    s = json.load(open(summary))
    dp = s.get("flow", {}).get("dp_bed_Pa", 0)
    check(dp > 0, f"its summary has the bed's pressure drop ({dp} Pa)")
else:
    check(False, "the installed run wrote summary.json")
allrun = open(os.path.join(out, "case", "Allrun")).read() if os.path.exists(os.path.join(out, "case", "Allrun")) else ""
check(a.build not in allrun and a.source not in allrun, "the case's Allrun names neither the build nor the source tree")
r = subprocess.run([sinterbed, "report", out], cwd=a.workdir, capture_output=True, text=True, env=env)
check(r.returncode == 0, f"the installed report (rc {r.returncode}): {r.stderr[-300:]}")

if not failures:
    shutil.rmtree(a.workdir, ignore_errors=True)
print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
