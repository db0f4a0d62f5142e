#!/usr/bin/python3
"""Decks for the three-engine sinter pour (compare_peers_sinter.sh) and its report.

  sinter_peer_decks.py decks OUT [--D 0.070] [--H 0.200] [options]
      writes OUT/recipe.toml (sinterbed pack), OUT/lammps.in, OUT/liggghts.in and
      OUT/protocol.json (every derived number: sizes, number fractions, dt, batches).
  sinter_peer_decks.py report OUT [--threads 1 2]
      reads the three engines' logs and porosity files, prints the figures and
      ratios, writes OUT/figures.json and OUT/side_views.png.
  sinter_peer_decks.py xyzr BED.h5 OUT.txt
      sinterbed's bed as the x y z radius table porosity.py reads.

The bed is the truncated base-case sieve table (4.75-10, 2-4.75, 1-2, 0.5-1 mm:
0.51143201, 0.397513037, 0.0787204172, 0.0123345367 by mass) as a discrete size
set: K sizes per class at the midpoints of K equal steps in log d, equal numbers
within a class (the number-log-uniform law sampled exactly), the class's number
chosen so that it keeps its mass fraction. sinterbed takes each size as a class
[d, d (1 + 1e-7)]; the peers take the sizes and number fractions directly.
Contact-law mapping: see compare_peers_sinter.sh.
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sinter_peer_protocol import derive, lammps_batches, lammps_in, liggghts_in, recipe_toml  # noqa: E402
from sinter_peer_report import cmd_report  # noqa: E402


def cmd_decks(argv):
    ap = argparse.ArgumentParser(prog="sinter_peer_decks.py decks")
    ap.add_argument("out")
    ap.add_argument("--D", type=float, default=0.070, help="column diameter [m]")
    ap.add_argument("--H", type=float, default=0.200, help="bed target height [m] (sets N)")
    ap.add_argument("--freeboard", type=float, default=0.100, help="pot height above H [m]")
    ap.add_argument("--K", type=int, default=3, help="discrete sizes per sieve class")
    ap.add_argument("--rho", type=float, default=2000.0)
    ap.add_argument("--E", type=float, default=1.05e5)
    ap.add_argument("--nu", type=float, default=0.25)
    ap.add_argument("--Ewall", type=float, default=2.0e11)
    ap.add_argument("--nuwall", type=float, default=0.3)
    ap.add_argument("--e", type=float, default=0.1)
    ap.add_argument("--mu", type=float, default=1.0)
    ap.add_argument("--mur", type=float, default=0.15)
    ap.add_argument("--phi", type=float, default=0.6, help="solid fraction assumed to set N")
    ap.add_argument("--N", type=int, default=0, help="particle count (0: from --phi and --H)")
    ap.add_argument("--dtfrac", type=float, default=0.15)
    ap.add_argument("--hins", type=float, default=0.040)
    ap.add_argument("--phiins", type=float, default=0.08,
                    help="solid fraction of one batch in the slab (at 0.15 sinterbed's in-order placement "
                         "stops short of the batch and it needs more batches than the peers)")
    ap.add_argument("--lammps-neighbor", choices=("bin", "multi"), default="bin", dest="lammps_neighbor",
                    help="LAMMPS neighbour style (multi: one collection per sieve class)")
    ap.add_argument("--vins", type=float, default=1.0)
    ap.add_argument("--tsettle", type=float, default=0.3)
    ap.add_argument("--skinfac", type=float, default=0.25, help="skin in smallest diameters")
    ap.add_argument("--ref-overlap", type=float, default=0.01, dest="ref_overlap",
                    help="overlap / d32 of the reference contact for LAMMPS' constant rolling spring")
    ap.add_argument("--max-overlap-ratio", type=float, default=5.0, dest="max_overlap_ratio")
    ap.add_argument("--seed", type=int, default=32452843)
    a = ap.parse_args(argv)
    for name in ("D", "H", "freeboard", "E", "Ewall", "rho", "e", "dtfrac", "hins", "phiins", "tsettle"):
        if not getattr(a, name) > 0:
            sys.exit(f"--{name} = {getattr(a, name)}: must be > 0")
    if not 0 < a.e < 1:
        sys.exit(f"--e = {a.e}: must be in (0, 1)")
    p = derive(a)
    if p["zone_bottom"] < a.H + 0.01:
        sys.exit(f"--freeboard = {a.freeboard}: the insertion slab must stay above the bed (raise it)")
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "protocol.json"), "w") as f:
        json.dump(p, f, indent=1)
    with open(os.path.join(a.out, "recipe.toml"), "w") as f:
        f.write(recipe_toml(p))
    counts = lammps_batches(p, a.out)
    p["lammps_batches"] = counts
    with open(os.path.join(a.out, "protocol.json"), "w") as f:
        json.dump(p, f, indent=1)
    with open(os.path.join(a.out, "lammps.in"), "w") as f:
        f.write(lammps_in(p, len(counts)))
    with open(os.path.join(a.out, "liggghts.in"), "w") as f:
        f.write(liggghts_in(p))
    print(f"N = {p['N']}, {len(p['sizes'])} sizes {p['d_min'] * 1e3:.3f}-{p['d_max'] * 1e3:.3f} mm, d32 = {p['d32'] * 1e3:.3f} mm, "
          f"dt = {p['dt']:.5g} s, {p['per_batch']} per batch every {p['steps_per_batch']} steps x {p['batches']}, "
          f"{p['steps_total']} steps")


def cmd_xyzr(argv):
    """bed.h5 (sinterbed) -> the plain x y z radius table porosity.py reads."""
    import h5py
    import numpy as np
    if len(argv) != 2:
        sys.exit("usage: sinter_peer_decks.py xyzr BED.h5 OUT.txt")
    with h5py.File(argv[0], "r") as f:
        x = f["particles/position"][...]
        r = f["particles/radius"][...]
    np.savetxt(argv[1], np.column_stack([x, r]), fmt="%.9e")


if __name__ == "__main__":
    cmds = {"decks": cmd_decks, "report": cmd_report, "xyzr": cmd_xyzr}
    if len(sys.argv) < 2 or sys.argv[1] not in cmds:
        sys.exit(__doc__)
    cmds[sys.argv[1]](sys.argv[2:])
