#!/usr/bin/python3
"""The glass-bead beds' runs: the pours the suite knows, each bed's run names, one bed packed and
flowed at its velocities and at the set point, and its flow at the set point."""
import math

from . import bead_recipe
from .published import PUB, SET_POINT
from .runner import mean_sd
from .set_point import jpu, set_point_velocity

# Pour intensities of the study, as the share of the zone each batch fills (the peer's 15 % first).
# The full study runs both beads; the reduced one the 6 mm beads at the peer's and a quarter of it.
GENTLE_SOLIDS_FRACTION = 0.0375  # a quarter of the peer's: the pour the pot-bed sensitivity compares
INTENSITY_FULL = (bead_recipe.PEER_SOLIDS_FRACTION, 0.075, GENTLE_SOLIDS_FRACTION, 0.0225)
INTENSITY_REDUCED = (bead_recipe.PEER_SOLIDS_FRACTION, GENTLE_SOLIDS_FRACTION)
POURS = {"peer": bead_recipe.PEER_SOLIDS_FRACTION, "gentle": GENTLE_SOLIDS_FRACTION}  # --pour


def case_air(cases):
    """(mu, rho) the solver used in these flow cases (their mean over seeds): the Ergun and
    Eisfeld-Schnitzlein references are evaluated for the same gas, so that they test the drag
    and the porosity, not the gas model."""
    return (mean_sd([c["gas_viscosity_Pa_s"] for c in cases])[0], mean_sd([c["gas_density_kg_per_m3"] for c in cases])[0])


def set_point_flow(run, D):
    """(U, flow in m3/min, JPU) of one packed bed at the 1000 mm H2O set point over the published 535 mm:
    U read off the Forchheimer fit through its flow cases (set_point_velocity), since the set-point case
    itself runs the bed at its own height, a few mm off 535 mm."""
    cases = [run["pub"], run["set"]] if run["alt"] is run["pub"] else [run["pub"], run["alt"], run["set"]]
    height = PUB["bed_height_m"]
    u = set_point_velocity(cases, height)
    return u, 60 * u * math.pi * D * D / 4, jpu(u, height, SET_POINT)


def with_pour(name, sf):
    """A bead bed's run name: a pour other than the peer's is named by its solids fraction (the names
    tests/validation/test_recorded_bead_recipes.py reads the recipe from)."""
    return name if sf == bead_recipe.PEER_SOLIDS_FRACTION else f"{name}_sf{sf:g}"


def pot_bed_name(bed, D, H, seed, sf):
    return with_pour(f"glass_{bed.replace('/', '_')}_D{D * 1e3:g}_H{H * 1e3:g}_s{seed}", sf)


def flask_bed_name(bed, H, sf):
    return with_pour(f"flask_{bed}_H{H * 1e3:g}", sf)


def bead_bed_runs(R, name, recipe_text, D, v_pub, v_alt):
    """Pack one bead bed and run it at the published velocity, at the other reading of it (when it
    differs) and at the set point: dict(bed, h5, pub, alt, set). The pot mesh's cells are 1.5 d32, at
    least D/12."""
    h5, bed = R.pack(name, recipe_text)
    cells = round(max(bed["d32_m"] * 1.5, D / 12) * 1e3, 2)
    s_pub = R.flow(name + "_v", h5, D, "--velocity", v_pub, "--cell-size-mm", cells)
    s_alt = s_pub if v_alt == v_pub else R.flow(name + "_valt", h5, D, "--velocity", v_alt, "--cell-size-mm", cells)
    s_set = R.flow(name + "_set", h5, D, "--drive", "suction", "--cell-size-mm", cells)
    return dict(bed=bed, h5=h5, pub=s_pub, alt=s_alt, set=s_set)
