#!/usr/bin/python3
"""CTest checks of `sinterbed run` on bad input: a malformed sieve
table, an unknown material, impossible geometry (a particle larger than the pot, a bed
taller than the pot) and recipe typos stop before any work with an error that names the
field, the value and what is allowed. Each case must fail fast (no DEM started).

    run_recipe_checks.py --sinterbed PATH --workdir DIR
"""
import argparse
import os
import subprocess
import sys
import time

ap = argparse.ArgumentParser()
ap.add_argument("--sinterbed", required=True)
ap.add_argument("--workdir", required=True)
a = ap.parse_args()
os.makedirs(a.workdir, exist_ok=True)
failures = []

BLEND_BAD_SUM = """[blend]
name = "bad_sum"
top_size_mm = 10.0
apertures_mm = [4.75, 2.00, 1.00]
retained_mass_percent = [51.0, 30.0, 7.0]
pan_mass_percent = 2.0
pan_lower_size_mm = 0.5
"""
BLEND_UNORDERED = BLEND_BAD_SUM.replace("[4.75, 2.00, 1.00]", "[2.00, 4.75, 1.00]").replace("30.0", "39.0")


def write(name, text):
    path = os.path.join(a.workdir, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def recipe(granulation="", pot="", dem="", flow="", extra=""):
    return (f"[granulation]\nblend = \"base_case\"\nmaterial = \"base_case_sinter\"\n{granulation}\n"
            f"[pot]\n{pot}\n[dem]\n{dem}\n[flow]\n{flow}\n{extra}")


def expect_error(label, recipe_text, *needles, files=()):
    for name, text in files:
        write(name, text)
    path = write(label.replace(" ", "_") + ".toml", recipe_text)
    t0 = time.time()
    res = subprocess.run([a.sinterbed, "run", path, "-o", os.path.join(a.workdir, "out_" + label.replace(" ", "_"))],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=120)
    seconds = time.time() - t0
    msg = res.stdout.strip().splitlines()[-1] if res.stdout.strip() else ""
    ok = res.returncode != 0 and all(n in res.stdout for n in needles) and "packing" not in msg and seconds < 30
    print(f"{'ok  ' if ok else 'FAIL'} {label}: exit {res.returncode} in {seconds:.1f} s: {msg[:300]}")
    if not ok:
        failures.append(label)
        print(res.stdout[-2000:])


bad_sum = os.path.join(a.workdir, "bad_sum.toml")
unordered = os.path.join(a.workdir, "unordered.toml")
expect_error("sieve masses do not sum to 100",
             recipe(granulation="").replace('blend = "base_case"', f'blend = "{bad_sum}"'),
             "bad_sum.toml", "90", "100", files=[("bad_sum.toml", BLEND_BAD_SUM)])
expect_error("sieve apertures out of order",
             recipe().replace('blend = "base_case"', f'blend = "{unordered}"'),
             "unordered.toml", "apertures_mm", files=[("unordered.toml", BLEND_UNORDERED)])
expect_error("unknown blend", recipe().replace('blend = "base_case"', 'blend = "no_such_blend"'),
             "no_such_blend", "base_case")
expect_error("unknown material", recipe().replace('material = "base_case_sinter"', 'material = "unobtainium"'),
             "unobtainium", "glass_beads_3mm")
expect_error("particle larger than the pot", recipe(pot="diameter_mm = 8.0"),
             "does not fit the pot", "diameter_mm = 8")
expect_error("bed lower than a particle", recipe(pot="bed_height_mm = 5.0"),
             "bed_height_mm = 5", "largest particle")
expect_error("pour zone outside the pot", recipe(pot="freeboard_mm = 20.0", dem="drop_height_mm = 40.0"),
             "freeboard_mm = 20", "drop_height_mm = 40")
expect_error("cut above the top size", recipe(granulation="cut_mm = 12.0"), "cut_mm = 12", "allowed")
expect_error("negative Young's modulus", recipe(dem="young_modulus_pa = -5.0"), "young_modulus_pa = -5", "allowed")
expect_error("fast-fines allowance above 1 %", recipe(dem="settle_fast_mass_fraction = 0.5"),
             "settle_fast_mass_fraction = 0.5", "allowed")
expect_error("misspelt key", recipe(dem="young_modulus = 1e5"), "unknown key dem.young_modulus")
expect_error("adhesion above the particle's weight", recipe(dem="force_fraction = 2.0"), "force_fraction = 2",
             "allowed [0, 1]")
expect_error("adhesion across no gap", recipe(dem="adhesion_range_mm = 0.0"), "adhesion_range_mm = 0",
             "allowed (0, 100] mm")
expect_error("a table given as a value", "pot = 5\n[granulation]\nblend = \"base_case\"\n", "pot must be a table")
expect_error("unknown normal law", recipe(dem='normal_law = "hysteretic"'), "normal_law = \"hysteretic\"",
             "linear-hysteretic")
expect_error("embed_fines not a boolean", recipe(dem='embed_fines = "yes"'), "dem.embed_fines", "true or false")
expect_error("unknown table", recipe(extra="[granules]\nx = 1\n"), "[granules]")
expect_error("not TOML", "[granulation\nblend = 3\n", "TOML syntax error", "line 1")
expect_error("suction with a velocity", recipe(flow='drive = "suction"\nvelocity_m_s = 1.0'),
             "velocity_m_s", "only with drive")
# A relative blend path is read beside the recipe, not from the working folder (this test's
# is not the recipe's): the blend's own error shows that it was found.
os.makedirs(os.path.join(a.workdir, "beside"), exist_ok=True)
expect_error("relative blend path beside the recipe",
             recipe().replace('blend = "base_case"', 'blend = "beside/bad_sum.toml"'),
             "bad_sum.toml", "sum to 90", files=[("beside/bad_sum.toml", BLEND_BAD_SUM)])
# A misspelt [granulation] (or an empty file) is a run recipe without it, not a DEM recipe
# without [[materials]].
expect_error("misspelt granulation table", recipe().replace("[granulation]", "[granulaton]"),
             "[granulaton]", "[granulation]")
expect_error("empty recipe", "", "needs a [granulation] table")

# The flow's drag law is checked by the case's own rules before any packing.
expect_error("unknown drag law", recipe(flow='drag = "Stokes"'), "flow.drag", "Stokes", "Gidaspow", "Ergun")
expect_error("unknown Ergun preset", recipe(flow='drag = "Ergun"\nergun_preset = "bumpy"'),
             "ergun_preset", "bumpy", "macdonaldRough")
expect_error("Ergun preset without Ergun", recipe(flow='ergun_preset = "macdonaldRough"'),
             "ergun_preset", 'only with drag = "Ergun"')
expect_error("negative snapshot interval", recipe(dem="snapshot_interval_s = -1"), "snapshot_interval_s", "-1")

# A bed taller than the pot the flow stage is told about: `sinterbed flow --bed-file` with a
# bed height below the DEM bed's top.
if failures:
    sys.exit(f"{len(failures)} check(s) failed: {', '.join(failures)}")
