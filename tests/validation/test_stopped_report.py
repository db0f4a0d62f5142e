#!/usr/bin/python3
"""A suite that stops at a failed run still writes its report: validate.py with a simulator that
always fails (/bin/false) must exit non-zero with the failed command, and leave report.md and
report.html holding what was computed before the failure (the published-velocity table, which
needs no run) and a section saying where and why it stopped."""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (ROOT, os.environ.get("PYTHONPATH")) if p)  # the package's parent, for python -m
failures = []


def check(label, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + label + (f": {detail}" if detail else ""))
    if not ok:
        failures.append(label)


with tempfile.TemporaryDirectory() as out:
    res = subprocess.run([sys.executable, "-m", "validation.validate", "glass-beads", "--only", "6mm", "--seeds", "1",
                          "--sinterbed", "/bin/false", "--out", out], capture_output=True, text=True)
    check("exits non-zero", res.returncode != 0, f"rc {res.returncode}")
    check("names the failed command on stderr", "FAIL: sinterbed pack" in res.stderr, res.stderr.strip()[-200:])
    md = os.path.join(out, "report.md")
    check("report.md written", os.path.exists(md))
    text = open(md).read() if os.path.exists(md) else ""
    check("report keeps what came before the failure", "### The published velocities" in text)
    check("report says where it stopped", "## Stopped before the end" in text and "FAIL: sinterbed pack" in text)
    check("report.html written", os.path.exists(os.path.join(out, "report.html")))
sys.exit(1 if failures else 0)
