"""Every recorded bead bed (validation/recorded/full/beds) is still the bed the suite would pour.

A record is reused when the digest of the recipe that computed it equals the digest of the recipe
the suite writes now (validation/runner.py). This check rebuilds, from each record's name alone,
the recipe that the glass-bead part (validation/glass_beads.py, bead_flask.py) asks for (bead mix, pot, height, seed, pour intensity)
and compares its digest with the one stored in the record when the bed was computed. A change to
validation/bead_recipe.py that alters any recorded bed's inputs fails here, naming the bed: the
full suite would then silently recompute (hours), or, had the digest been left out, reuse a bed
poured from other inputs.
"""
import json
import os
import re

import pytest

from validation import bead_recipe
from validation.published import FLASK_D, PUB
from validation.runner import inputs_key

HERE = os.path.dirname(os.path.abspath(__file__))
BEDS = os.path.join(HERE, "..", "..", "validation", "recorded", "full", "beds")
SHARE_3MM = {b["bed"].replace("/", "_"): b["mass_fraction_3mm"] for b in PUB["glass_beads"]["beds"]}
POT = re.compile(r"^glass_(?P<bed>[0-9a-z_]+?)_D(?P<D>[0-9.]+)_H(?P<H>[0-9.]+)_s(?P<seed>[0-9]+)(_sf(?P<sf>[0-9.]+))?$")
FLASK = re.compile(r"^flask_(?P<bed>3mm|6mm)_H(?P<H>[0-9.]+)(_sf(?P<sf>[0-9.]+))?$")
RECORDS = sorted(os.listdir(BEDS)) if os.path.isdir(BEDS) else []


def suite_recipe(name):
    """The recipe the glass-bead part writes for a bed of this name, or None if the name is not a bead bed's."""
    m = POT.match(name)
    if m:
        sf = float(m["sf"]) if m["sf"] else bead_recipe.PEER_SOLIDS_FRACTION
        return bead_recipe.recipe(SHARE_3MM[m["bed"]], float(m["D"]) / 1e3, float(m["H"]) / 1e3, 1000 + int(m["seed"]),
                                  solids_fraction=sf)
    m = FLASK.match(name)
    if m:
        sf = float(m["sf"]) if m["sf"] else bead_recipe.PEER_SOLIDS_FRACTION
        return bead_recipe.recipe(1.0 if m["bed"] == "3mm" else 0.0, FLASK_D, float(m["H"]) / 1e3, 77, solids_fraction=sf)
    return None


def test_there_are_recorded_bead_beds():
    assert RECORDS, f"no recorded bead beds in {BEDS}"


@pytest.mark.parametrize("fn", RECORDS)
def test_a_recorded_bead_bed_was_poured_from_the_recipe_the_suite_writes_now(fn):
    name = fn[:-len(".json")]
    text = suite_recipe(name)
    assert text is not None, \
        f"{name}: not a bead-bed name this check knows (glass_BED_D.._H.._sN[_sfX] or flask_BED_H..[_sfX])"
    stored = json.load(open(os.path.join(BEDS, fn)))["inputs"]
    now = inputs_key(text)
    assert now == stored, f"{name}: recorded from inputs {stored}, the suite's recipe now gives {now}"
