#!/usr/bin/python3
"""The published numbers the suite compares with (the product's own copy,
validation/reference/pot_grate_study.json)."""
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
PUB = json.load(open(os.path.join(HERE, "reference", "pot_grate_study.json")))
SET_POINT = PUB["set_point_Pa"]
BEADS = PUB["glass_beads"]["beads"]  # "3mm", "6mm": diameter, measured flask bulk density, ...
FLASK_D = PUB["glass_beads"]["flask_diameter_m"]


def flask_porosity(bed, glass_density):
    """The porosity a bead's measured flask bulk density implies at an assumed glass density."""
    return 1 - BEADS[bed]["bulk_density_kg_m3"] / glass_density
