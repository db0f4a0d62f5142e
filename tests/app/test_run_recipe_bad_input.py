"""`sinterbed run` on bad input: a malformed sieve table, an unknown material, impossible geometry
(a particle larger than the pot, a bed taller than the pot) and recipe typos stop before any work
with an error that names the field, the value and what is allowed. Each case must fail fast (no
DEM started).

Environment: SINTERBED (the program), WORKDIR (a scratch folder)."""
import os
import subprocess
import time

import pytest

BIN = os.environ["SINTERBED"]
WORK = os.environ["WORKDIR"]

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
    path = os.path.join(WORK, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
    return path


def recipe(granulation="", pot="", dem="", flow="", extra=""):
    return (f"[granulation]\nblend = \"base_case\"\nmaterial = \"base_case_sinter\"\n{granulation}\n"
            f"[pot]\n{pot}\n[dem]\n{dem}\n[flow]\n{flow}\n{extra}")


def blend_at(path):
    return recipe().replace('blend = "base_case"', f'blend = "{path}"')


# (label, recipe text, words the error must hold, files written beside it first)
CASES = [
    ("sieve masses do not sum to 100", blend_at(os.path.join(WORK, "bad_sum.toml")),
     ("bad_sum.toml", "90", "100"), [("bad_sum.toml", BLEND_BAD_SUM)]),
    ("sieve apertures out of order", blend_at(os.path.join(WORK, "unordered.toml")),
     ("unordered.toml", "apertures_mm"), [("unordered.toml", BLEND_UNORDERED)]),
    ("unknown blend", recipe().replace('blend = "base_case"', 'blend = "no_such_blend"'),
     ("no_such_blend", "base_case"), []),
    ("unknown material", recipe().replace('material = "base_case_sinter"', 'material = "unobtainium"'),
     ("unobtainium", "glass_beads_3mm"), []),
    ("particle larger than the pot", recipe(pot="diameter_mm = 8.0"), ("does not fit the pot", "diameter_mm = 8"), []),
    ("bed lower than a particle", recipe(pot="bed_height_mm = 5.0"), ("bed_height_mm = 5", "largest particle"), []),
    ("pour zone outside the pot", recipe(pot="freeboard_mm = 20.0", dem="drop_height_mm = 40.0"),
     ("freeboard_mm = 20", "drop_height_mm = 40"), []),
    ("cut above the top size", recipe(granulation="cut_mm = 12.0"), ("cut_mm = 12", "allowed"), []),
    ("negative Young's modulus", recipe(dem="young_modulus_pa = -5.0"), ("young_modulus_pa = -5", "allowed"), []),
    ("fast-fines allowance above 1 %", recipe(dem="settle_fast_mass_fraction = 0.5"),
     ("settle_fast_mass_fraction = 0.5", "allowed"), []),
    ("misspelt key", recipe(dem="young_modulus = 1e5"), ("unknown key dem.young_modulus",), []),
    ("adhesion above the particle's weight", recipe(dem="force_fraction = 2.0"),
     ("force_fraction = 2", "allowed [0, 1]"), []),
    ("adhesion across no gap", recipe(dem="adhesion_range_mm = 0.0"),
     ("adhesion_range_mm = 0", "allowed (0, 100] mm"), []),
    ("a table given as a value", "pot = 5\n[granulation]\nblend = \"base_case\"\n", ("pot must be a table",), []),
    ("unknown normal law", recipe(dem='normal_law = "hysteretic"'),
     ("normal_law = \"hysteretic\"", "linear-hysteretic"), []),
    ("embed_fines not a boolean", recipe(dem='embed_fines = "yes"'), ("dem.embed_fines", "true or false"), []),
    ("unknown table", recipe(extra="[granules]\nx = 1\n"), ("[granules]",), []),
    ("not TOML", "[granulation\nblend = 3\n", ("TOML syntax error", "line 1"), []),
    ("suction with a velocity", recipe(flow='drive = "suction"\nvelocity_m_s = 1.0'),
     ("velocity_m_s", "only with drive"), []),
    # A relative blend path is read beside the recipe, not from the working folder (this test's
    # is not the recipe's): the blend's own error shows that it was found.
    ("relative blend path beside the recipe", blend_at("beside/bad_sum.toml"), ("bad_sum.toml", "sum to 90"),
     [("beside/bad_sum.toml", BLEND_BAD_SUM)]),
    # A misspelt [granulation] (or an empty file) is a run recipe without it, not a DEM recipe
    # without [[materials]].
    ("misspelt granulation table", recipe().replace("[granulation]", "[granulaton]"),
     ("[granulaton]", "[granulation]"), []),
    ("empty recipe", "", ("needs a [granulation] table",), []),
    # The flow's drag law is checked by the case's own rules before any packing.
    ("unknown drag law", recipe(flow='drag = "Stokes"'), ("flow.drag", "Stokes", "Gidaspow", "Ergun"), []),
    ("unknown Ergun preset", recipe(flow='drag = "Ergun"\nergun_preset = "bumpy"'),
     ("ergun_preset", "bumpy", "macdonaldRough"), []),
    ("Ergun preset without Ergun", recipe(flow='ergun_preset = "macdonaldRough"'),
     ("ergun_preset", 'only with drag = "Ergun"'), []),
    ("negative snapshot interval", recipe(dem="snapshot_interval_s = -1"), ("snapshot_interval_s", "-1"), []),
]


@pytest.mark.parametrize("label, text, needles, files", CASES, ids=[c[0] for c in CASES])
def test_a_bad_recipe_stops_before_packing_naming_what_is_wrong(label, text, needles, files):
    for name, content in files:
        write(name, content)
    path = write(label.replace(" ", "_") + ".toml", text)
    t0 = time.time()
    res = subprocess.run([BIN, "run", path, "-o", os.path.join(WORK, "out_" + label.replace(" ", "_"))],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=120)
    seconds = time.time() - t0
    msg = res.stdout.strip().splitlines()[-1] if res.stdout.strip() else ""
    missing = [n for n in needles if n not in res.stdout]
    assert res.returncode != 0 and not missing and "packing" not in msg and seconds < 30, \
        f"{label}: exit {res.returncode} in {seconds:.1f} s, missing {missing}: {msg[:300]}\n{res.stdout[-2000:]}"
