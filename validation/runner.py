#!/usr/bin/python3
"""Runs sinterbed for the suite (pack, flow, run), reusing what an earlier call left in the
output folder, and the statistics over seeds."""
import json
import math
import os
import subprocess
import sys
import time


class Runner:
    def __init__(self, a):
        self.a = a
        os.makedirs(a.out, exist_ok=True)

    def run(self, args, log, may_fail=False):
        """Run sinterbed; a failure ends the suite unless the caller reports it itself (may_fail)."""
        t0 = time.time()
        with open(log, "w") as f:
            res = subprocess.run([self.a.sinterbed, *map(str, args)], stdout=f, stderr=subprocess.STDOUT)
        if res.returncode != 0 and not may_fail:
            sys.exit(f"FAIL: sinterbed {' '.join(map(str, args))} (log {log})")
        return time.time() - t0

    def pack(self, name, recipe_text):
        out = os.path.join(self.a.out, "beds", name)
        h5 = os.path.join(out, "bed.h5")
        if not os.path.exists(h5):
            os.makedirs(out, exist_ok=True)
            with open(os.path.join(out, "recipe.toml"), "w") as f:
                f.write(recipe_text)
            # --resume: a pack killed here before continues from its checkpoint
            self.run(["pack", os.path.join(out, "recipe.toml"), "-o", out, "-q", "--resume", "--threads", self.a.threads],
                     os.path.join(out, "log.pack"))
        import h5py
        with h5py.File(h5, "r") as f:
            rep = dict(f["/report"].attrs)
            r = f["/particles/radius"][...]
        d32 = float(((2 * r) ** 3).sum() / ((2 * r) ** 2).sum()) if len(r) else 0
        return h5, {"particles": int(len(r)), "porosity": float(rep["porosity_overall"]),
                    "porosity_core": float(rep["porosity_core"]), "bed_height_m": float(rep["bed_height"]),
                    "d32_m": d32}

    def flow(self, name, bed, D, *args):
        path = os.path.join(self.a.out, "cases", name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        self.run(["flow", "-o", path, "--bed-file", bed, "--diameter-mm", D * 1e3, "--freeboard-mm", 30, *args],
                 path + ".log")
        return json.load(open(os.path.join(path, "postProcessing/potGrate/summary.json")))


def mean_sd(xs):
    m = sum(xs) / len(xs)
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else 0.0
    return m, sd
