#!/usr/bin/python3
"""The published numbers the suite compares with (the product's own copy,
validation/reference/pot_grate_study.json)."""
import json
import os

import bead_recipe

HERE = os.path.dirname(os.path.abspath(__file__))
PUB = json.load(open(os.path.join(HERE, "reference", "pot_grate_study.json")))
SET_POINT = PUB["set_point_Pa"]
GLASS_RHO = bead_recipe.RHO
