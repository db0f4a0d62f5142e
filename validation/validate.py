#!/usr/bin/python3
"""The validation suite (what `sinterbed validate` runs).

  python3 -m validation.validate glass-beads|calibration|all --sinterbed BIN --out DIR [--full] [--seeds N] [--threads N]
                                 [--only PART,...] [--pour peer|gentle]

glass-beads  3 mm, 6 mm and the 75/25, 50/50, 25/75 mixtures (by mass), each poured with
             several seeds, run at the published air velocity (answer: pressure drop), at the
             other reading of the published 3/6 mm velocities, and at the 1000 mm H2O set
             point (answer: flow, JPU); beside them: measured, the published DEM-CFD result,
             Ergun and Eisfeld-Schnitzlein at the simulated porosity. Plus the flask check:
             3 mm and 6 mm beads poured into the 60 mm flask against 1.54 / 1.51 g/cm3, and
             the flask density against the pour's intensity (the flask's filling is not
             published); the 6 mm pot bed poured gently as well as at the peer's intensity
             (part `pour`: what the unknown filling does to the pressure drop). Part `wet`: mono-sized
             glass spheres poured wet at several liquid contents with capillary bridges, against Feng
             and Yu's trend (the porosity rises, then a plateau); in the reduced suite only when named.
calibration  the base-case sinter mixture: Young's-modulus sweep, adhesion force-fraction
             sweep, full versus 0.5 mm-truncated size distribution, each point with its
             granule count, porosity and pressure drop beside the published prediction.

Default (the CI suite): reduced columns and one seed, asserting physics (ordering of the bead
beds, Ergun within 5 %, fall of the pressure drop and granule count with E on the hysteretic
law). --full: the published geometry (140 mm pot, 535 mm beds; 70 x 200 mm column), and the
studies too slow for CI: the elastic law's E points, full versus truncated size distribution
(the latter also in the reduced column when named: --only psd).
--only runs a part of a suite (to spread the full suite over several calls; runs already
in DIR are reused, and with --full so are the results recorded in validation/recorded/full
by record_full_runs.py, unless --no-recorded): bed names 3mm, 6mm, 75/25, 50/50, 25/75, flask, pour and wet for glass-beads;
young (both laws; young-elastic or young-hysteretic for one), force-fraction, psd, recovery, green (the
green bed calibrated in the 535 mm pot, --full only), mechanisms for
calibration. Checks across beds need all five beds.
--pour gentle pours the pot's bead beds at a quarter of the peer protocol's intensity (the one
at which the flask beds reach their measured densities) instead of at the peer's.
Writes DIR/results.json, DIR/report.md, DIR/report.html and PNG plots; exits non-zero when
an assertion fails. A run that fails stops the suite, which still writes the report of what it
computed until then, with a last section naming the failed run.
"""
import argparse
import json
import sys
import time

from . import report
from .cli_errors import EXPECTED, describe, run_main
from .base_case_studies import calibration
from .calibration_recovery import recovery
from .green_bed import green_bed
from .mechanism_study import mechanism_study
from .glass_beads import POURS, glass_beads
from .report import named, say, wanted
from .runner import Runner
from .suite_parts import load_parts


def parse_arguments():
    """The command line, checked: an out-of-range number or a part of another suite is refused."""
    suite_parts = load_parts()  # validation/parts.json, the list `sinterbed validate` reads too
    every_part = tuple(p for parts in suite_parts.values() for p in parts)
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("suite", choices=["glass-beads", "calibration", "all"])
    ap.add_argument("--sinterbed", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--full", action="store_true", help="the published geometry (hours on 2 cores)")
    ap.add_argument("--seeds", type=int, default=0,
                    help="random packings per bed or point (default: glass beads 1 reduced, 3 full; calibration 1 reduced, 2 full)")
    ap.add_argument("--threads", default="1")
    ap.add_argument("--only", default="", help="comma-separated parts: " + ",".join(every_part))
    ap.add_argument("--pour", choices=sorted(POURS), default="peer",
                    help="the bead beds' pour: the peer protocol's intensity, or a quarter of it (gentle)")
    ap.add_argument("--no-recorded", action="store_true",
                    help="--full: compute every run, not reusing the results recorded in validation/recorded/full")
    a = ap.parse_args()
    if a.seeds != 0 and not 1 <= a.seeds <= 100:  # 0: each part's default
        sys.exit(f"--seeds: {a.seeds} not in 1-100")
    if not a.threads.isdigit() or not 1 <= int(a.threads) <= 1024:
        sys.exit(f"--threads: {a.threads} not in 1-1024")
    allowed = every_part if a.suite == "all" else suite_parts[a.suite]
    for part in a.only.split(",") if a.only else ():
        if part not in allowed:
            other = next((s for s, parts in suite_parts.items() if part in parts), None)
            sys.exit(f"--only: unknown part '{part}'" + (f" (a part of {other}, not of {a.suite})" if other else "")
                     + f"; allowed: {', '.join(allowed)}")
    return a


def run_parts(R, a, results):
    """Every part the suite and --only ask for, each part's result into results as it finishes."""
    if a.suite in ("glass-beads", "all"):
        results["glass_beads"] = glass_beads(R, a)
    if a.suite in ("calibration", "all"):
        results["calibration"] = calibration(R, a)
        if a.full and wanted("recovery"):
            results["recovery"] = recovery(R, a)
        if a.full and wanted("green"):
            results["green"] = green_bed(R, a)
        elif named("green"):
            say("\nThe green bed's calibration (--only green) runs in the pot's 535 mm height, in the full "
                "suite only: add --full (about 2.5 h per seed on 2 cores, or seconds from the records).")
        if wanted("mechanisms"):
            D, H = (0.070, 0.200) if a.full else (0.050, 0.080)
            results["mechanisms"] = mechanism_study(R, a.full, D, H)


def run_kept(R, a, results):
    """run_parts, keeping what was computed when a run fails or a file is bad: returns (the message a
    failed run exited with, the file error), each None when there was none."""
    try:
        run_parts(R, a, results)
    except SystemExit as e:
        # A run failed or a recorded bed lacks its flow case: keep what was computed up to there
        # (report, results), say where it stopped, and still exit with the message.
        if e.code in (None, 0):
            raise
        say_stopped(str(e.code))
        return str(e.code), None
    except EXPECTED as e:
        # A file the suite reads is missing or damaged: the same report of what came before, then
        # the one-line error (cli_errors.run_main).
        say_stopped(f"error: {describe(e)}")
        return None, e
    return None, None


def say_stopped(why):
    say()
    say(f"## Stopped before the end\n\n{why}\n\nThe report above is what was computed until "
        "then; the runs that finished are kept in the output folder and reused by the next call.")


def say_records(R):
    """The recorded full-suite results this call reused, and those computed again."""
    if R.records_used:
        say()
        say("### Recorded results reused")
        say()
        say("Full-suite runs computed by earlier calls on other machines (validation/recorded/full; "
            "`--no-recorded` computes them again):")
        say()
        say("| kind | run | computed | binary | source commit |")
        say("|---|---|---|---|---|")
        for kind, name, prov in R.records_used:
            say(f"| {kind} | {name} | {prov.get('computed', '')} | {prov.get('binary', '')} | {prov.get('commit', '')} |")
    if R.records_stale:
        say()
        say("Recorded but computed again, because their inputs (recipe or flow arguments) changed since they were "
            "recorded: " + ", ".join(f"{kind}/{name}" for kind, name in R.records_stale) + ".")


def main():
    a = parse_arguments()
    t0 = time.time()
    R = Runner(a)
    report.configure(a.out, a.only)
    say(f"# sinterbed validation: {a.suite} ({'full' if a.full else 'reduced CI'} suite)")
    say()
    results = {}
    stopped, error = run_kept(R, a, results)
    say_records(R)
    say()
    say(f"Run time {time.time() - t0:.0f} s; {len(report.failures)} failed check(s).")
    report.write_markdown()
    report.write_html()
    with open(report.out_path("results.json"), "w") as f:
        json.dump(results, f, indent=1, default=str)
    print(f"report: {report.out_path('report.md')} and report.html")
    if error is not None:
        raise error
    if stopped is not None:
        sys.exit(stopped)
    if report.failures:
        sys.exit(f"{len(report.failures)} check(s) failed: {', '.join(report.failures)}")


if __name__ == "__main__":
    run_main(main, "sinterbed validate")
