#!/usr/bin/python3
"""Runs sinterbed for the suite (pack, flow, run), reusing what an earlier call left in the
output folder, and the statistics over seeds.

Full-suite results are also kept as small records (OUT/records/<kind>/<name>.json: the
numbers the report reads, with when and by which binary they were computed), which
`record_full_runs.py` copies into validation/recorded/full/ so that a later full-suite call on
another machine reuses them instead of packing again (a full run takes hours, longer
than a machine may be kept). Only --full uses records, and --no-recorded turns them off.

A record carries a digest of the inputs that decided it (`inputs_key`: the recipe, a flow
case's arguments and its bed's digest, or a calibration's arguments and its base recipe's digest) and is reused only for the same inputs: a recipe that
changed since the record was made is computed again, and the report says why."""
import collections
import datetime
import hashlib
import json
import math
import os
import re
import subprocess
import sys
import time

from .bed_file import bed_summary
from .json_files import FolderError, read_json
from .run_log import open_run_log

HERE = os.path.dirname(os.path.abspath(__file__))
RECORDED = os.path.join(HERE, "recorded", "full")
# Recipe tables that cannot change a result: a limit that only stops a diverging run, and which
# files are written (and how often a checkpoint is).
RESULT_NEUTRAL_TABLES = {"checks", "output"}
TABLE_HEADER = re.compile(r"^\[\[?\s*([A-Za-z0-9_-]+)[^\]]*\]\]?$")

# A bed that a recorded result stands for (it has no bed.h5 here); its flow cases are recorded too.
RecordedBed = collections.namedtuple("RecordedBed", "name inputs")


def inputs_key(text):
    """Digest of the inputs in a recipe (or argument list) that decide its result: the text without
    blank and comment lines and without the RESULT_NEUTRAL_TABLES."""
    kept, skipping = [], False
    for line in text.splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        header = TABLE_HEADER.match(line)
        if header:
            skipping = header.group(1) in RESULT_NEUTRAL_TABLES
        if not skipping:
            kept.append(line)
    return hashlib.sha256("\n".join(kept).encode()).hexdigest()[:16]


class Runner:
    def __init__(self, a):
        self.a = a
        os.makedirs(a.out, exist_ok=True)
        self.use_records = a.full and not getattr(a, "no_recorded", False)
        self.recorded_dir = RECORDED
        self.records_used = []  # (kind, name, provenance) of the recorded results this call reused
        self.records_stale = []  # (kind, name) of records not reused: computed from other inputs
        self._version = None
        self._bed_inputs = {}  # bed.h5 -> inputs_key of its recipe

    def recorded(self, kind, name, inputs):
        """The result of an earlier full-suite run recorded in validation/recorded/full from the same
        inputs (inputs_key), or None."""
        path = os.path.join(self.recorded_dir, kind, name + ".json")
        if not self.use_records or not os.path.exists(path):
            return None
        rec = read_json(path)
        if rec.get("inputs") != inputs:
            self.records_stale.append((kind, name))
            print(f"recorded {kind}/{name} was computed from other inputs ({rec.get('inputs')}, now {inputs}): "
                  "not reused", file=sys.stderr)
            return None
        self.records_used.append((kind, name, rec["provenance"]))
        return rec["result"]

    def keep_record(self, kind, name, inputs, result, source):
        """Write OUT/records/<kind>/<name>.json for a full-geometry result read from the file source
        (its date is that file's, which may be an earlier call's)."""
        if not self.a.full:
            return
        if self._version is None:
            res = subprocess.run([self.a.sinterbed, "--version"], capture_output=True, text=True)
            self._version = res.stdout.strip()
        path = os.path.join(self.a.out, "records", kind, name + ".json")
        os.makedirs(os.path.dirname(path), exist_ok=True)
        computed = datetime.date.fromtimestamp(os.path.getmtime(source)).isoformat()
        provenance = {"computed": computed, "binary": self._version}
        with open(path, "w") as f:
            json.dump({"provenance": provenance, "inputs": inputs, "result": result}, f, indent=1)

    def run(self, args, log, may_fail=False, append=False):
        """Run sinterbed; a failure ends the suite unless the caller reports it itself (may_fail).
        append: add to the log instead of replacing it (a resumed run keeps its earlier parts' lines,
        the resumed part under a line saying when it started)."""
        t0 = time.time()
        with open_run_log(log, args, append) as f:
            res = subprocess.run([self.a.sinterbed, *map(str, args)], stdout=f, stderr=subprocess.STDOUT)
        if res.returncode != 0 and not may_fail:
            sys.exit(f"FAIL: sinterbed {' '.join(map(str, args))} (log {log})")
        return time.time() - t0

    def pack(self, name, recipe_text):
        """(bed, bed summary): bed is the path of bed.h5, or a RecordedBed when the bed is a recorded
        one (then its flows are too)."""
        out = os.path.join(self.a.out, "beds", name)
        h5 = os.path.join(out, "bed.h5")
        inputs = inputs_key(recipe_text)
        if not os.path.exists(h5):
            rec = self.recorded("beds", name, inputs)
            if rec is not None:
                return RecordedBed(name, inputs), rec
            os.makedirs(out, exist_ok=True)
            with open(os.path.join(out, "recipe.toml"), "w") as f:
                f.write(recipe_text)
            # --resume: a pack killed here before continues from its checkpoint
            self.run(["pack", os.path.join(out, "recipe.toml"), "-o", out, "-q", "--resume", "--threads", self.a.threads],
                     os.path.join(out, "log.pack"), append=True)
        bed = bed_summary(h5)
        self._bed_inputs[h5] = inputs
        self.keep_record("beds", name, inputs, bed, h5)
        return h5, bed

    def flow(self, name, bed, D, *args):
        """The flow through a packed bed (bed.h5 from pack), or its recorded result when the bed is recorded."""
        flow_args = ["--diameter-mm", D * 1e3, "--freeboard-mm", 30, *args]
        bed_inputs = bed.inputs if isinstance(bed, RecordedBed) else self._bed_inputs[bed]  # a bed from pack()
        inputs = inputs_key(f"bed {bed_inputs}\nflow " + " ".join(map(str, flow_args)))
        if isinstance(bed, RecordedBed):
            rec = self.recorded("cases", name, inputs)
            if rec is None:
                sys.exit(f"FAIL: validation/recorded/full has the bed of flow case {name} but not the case itself "
                         "(or only from other inputs); record both (record_full_runs.py) or run with --no-recorded")
            return rec
        path = os.path.join(self.a.out, "cases", name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        self.run(["flow", "-o", path, "--bed-file", bed, *flow_args], path + ".log")
        summary_path = os.path.join(path, "postProcessing/potGrate/summary.json")
        summary = read_json(summary_path)
        self.keep_record("cases", name, inputs, summary, summary_path)
        return summary

    def calibration(self, name, base_recipe, args):
        """`sinterbed calibrate BASE_RECIPE ARGS -o OUT/<name>`: the calibration.json it wrote (also
        when the target is not bracketed), or the recorded one from the same inputs (the base recipe and
        the arguments, not the thread count); the suite ends, naming the log OUT/<name>.log, when
        calibrate gave no answer. Its evaluations' runs stay in OUT/<name>/runs, so a call killed half-way
        picks up at its next evaluation."""
        out = os.path.join(self.a.out, name)
        inputs = inputs_key(f"base {inputs_key(open(base_recipe).read())}\ncalibrate " + " ".join(map(str, args)))
        rec = self.recorded("calibrations", name, inputs)
        if rec is not None:
            return rec
        result = os.path.join(out, "calibration.json")
        if os.path.exists(result):
            os.remove(result)  # never report a previous call's answer
        self.run(["calibrate", base_recipe, *args, "-o", out, "--threads", self.a.threads], out + ".log", may_fail=True)
        if not os.path.exists(result):
            sys.exit(f"FAIL: sinterbed calibrate gave no answer (log {out}.log)")
        c = read_json(result)
        self.keep_record("calibrations", name, inputs, c, result)
        return c


def mean_sd(xs):
    m = sum(xs) / len(xs)
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else 0.0
    return m, sd


def with_sd(m, sd, n, spec):
    """'mean +- sd' over n seeds in format spec, or 'mean (1 seed)': one seed has no spread to show."""
    return f"{m:{spec}} +- {sd:{spec}}" if n > 1 else f"{m:{spec}} (1 seed)"
