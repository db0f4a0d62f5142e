#!/usr/bin/python3
"""Copy the full-suite results of an output folder into validation/recorded/full, so that a
later `validate --full` on another machine reuses them (runner.py) instead of computing them
again: a full-suite run takes hours, longer than a machine may be kept.

  python3 -m validation.record_full_runs OUT --commit SHA [--dry-run] [--into DIR]

OUT is a `validate --full` output folder; the suite wrote OUT/records/<kind>/<name>.json for
every run it finished in the full geometry (beds, flow cases, base-case runs, the
calibration recovery's `sinterbed calibrate`). SHA is the
source commit the binary was built from: it goes into each record beside the date and the
binary's version, and the report lists it for every recorded result it reuses. A record that
already exists is replaced only when its result or its inputs digest differs (then the change
is printed).
"""
import argparse
import json
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DEST = os.path.join(HERE, "recorded", "full")
KINDS = ("beds", "cases", "runs", "calibrations", "mechanisms")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--commit", required=True, help="source commit of the binary that computed the runs")
    ap.add_argument("--dry-run", action="store_true")
    ap.add_argument("--into", default=DEST, help="the records folder (default validation/recorded/full)")
    a = ap.parse_args()
    if not re.fullmatch(r"[0-9a-f]{7,40}", a.commit):
        sys.exit(f"--commit: '{a.commit}' is not a git commit id (7 to 40 hex digits)")
    src = os.path.join(a.out, "records")
    if not os.path.isdir(src):
        sys.exit(f"{src}: no records (is {a.out} the output folder of a `validate --full` call?)")
    n_new = n_changed = n_same = 0
    for kind in KINDS:
        folder = os.path.join(src, kind)
        for fn in sorted(os.listdir(folder)) if os.path.isdir(folder) else ():
            rec = json.load(open(os.path.join(folder, fn)))
            rec["provenance"]["commit"] = a.commit
            dest = os.path.join(a.into, kind, fn)
            if os.path.exists(dest):
                old = json.load(open(dest))
                if old["result"] == rec["result"] and old.get("inputs") == rec.get("inputs"):
                    n_same += 1
                    continue
                n_changed += 1
                print(f"changed: {kind}/{fn} (was computed {old['provenance'].get('computed')} "
                      f"at {old['provenance'].get('commit')})")
            else:
                n_new += 1
                print(f"new: {kind}/{fn}")
            if not a.dry_run:
                os.makedirs(os.path.dirname(dest), exist_ok=True)
                with open(dest, "w") as f:
                    json.dump(rec, f, indent=1)
                    f.write("\n")
    print(f"{n_new} new, {n_changed} changed, {n_same} unchanged record(s){' (dry run)' if a.dry_run else ''} "
          f"in {a.into}")


if __name__ == "__main__":
    main()
