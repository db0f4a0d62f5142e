#!/usr/bin/python3
"""What a `sinterbed run` output folder holds, read with errors that name the file and what is
wrong with it (FolderError), never a bare KeyError or h5py message:
  run.json                                    the run's inputs (absent: a folder of `sinterbed flow`)
  timings.json                                stage wall times
  bed/bed.h5                                  the packed bed: radii, materials, the pack recipe, /report
  case/postProcessing/potGrate/summary.json   the coupled flow's answer
  case/postProcessing/potGrate/axialProfile.csv
and what follows from the bed alone: its mass and bulk density, and the granule material's
effective parameters as the DEM used them (the pack recipe's values, defaults included)."""
import csv
import math
import os
import tomllib

import numpy as np

from .bed_file import read_bed
from .json_files import FolderError, read_json

FLOW_SUMMARY = "case/postProcessing/potGrate/summary.json"
AXIAL_PROFILE = "case/postProcessing/potGrate/axialProfile.csv"
# A two-way run: the flow through the bed as packed, and the coupling's account of the moved bed.
RIGID_FLOW_SUMMARY = "case-rigid/postProcessing/potGrate/summary.json"
COUPLING_SUMMARY = "case/postProcessing/coupling/coupling.json"
TWO_WAY_KEYS = ("dem_bed_height_initial_m", "dem_bed_height_m", "dem_porosity_initial", "dem_porosity_overall",
                "bed_settled", "exchanges")
BED = "bed/bed.h5"
# What the report needs from the flow case's summary (the solver's potGrateReport writes them).
FLOW_KEYS = ("dp_bed_Pa", "dp_bed_mmH2O", "bed_height_m", "bed_bottom_m", "bed_top_m",
             "superficial_velocity_m_per_s", "flow_m3_per_min", "jpu", "mean_bed_porosity")


def read_axial_profile(path):
    """(z, p, alpha) arrays of the flow case's cell-layer profile."""
    if not os.path.exists(path):
        raise FolderError(path, "missing")
    try:
        with open(path) as f:
            rows = list(csv.reader(line for line in f if not line.startswith("#")))[1:]
        table = np.array([[float(x) for x in r[:3]] for r in rows if r])
    except (ValueError, IndexError) as e:
        raise FolderError(path, f"not a table of z_m, p_Pa, alpha ({e})") from None
    if table.ndim != 2 or len(table) == 0:
        raise FolderError(path, "holds no rows")
    return table[:, 0], table[:, 1], table[:, 2]


def parse_pack_recipe(text, where):
    try:
        pack = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise FolderError(where, f"its pack recipe is not TOML ({e})") from None
    if not pack.get("materials") or "pot" not in pack or "diameter" not in pack["pot"]:
        raise FolderError(where, "its pack recipe lacks [[materials]] or [pot] diameter")
    return pack


def _interaction(pack, a, b, kind):
    """The first [[interactions]] entry for materials (a, b) (either order) that applies to `kind`."""
    for i in pack.get("interactions", []):
        if sorted(i.get("materials", [])) == sorted([a, b]) and i.get("pairs", "both") in (kind, "both"):
            return i
    return None


def effective_material(pack):
    """The granule material's parameters as the DEM took them from the pack recipe (its defaults
    filled in: poisson_ratio 0.25, normal law hertz, no adhesion, no rolling resistance)."""
    mats = pack["materials"]
    name = pack.get("particles", {}).get("material", mats[0]["name"])
    mat = next((m for m in mats if m.get("name") == name), None)
    if mat is None:
        raise ValueError(f"pack recipe: particles.material = \"{name}\" is not one of the [[materials]]")
    wall = pack["pot"].get("wall_material", mats[0]["name"])

    def contact(i):
        if i is None:
            return None
        return dict(normal_law=i.get("normal", "hertz"), tangential_law=i.get("tangential", "history"),
                    friction=i.get("friction"), restitution=i.get("restitution"),
                    rolling_law=i.get("rolling", "none"), rolling_friction=i.get("rolling_friction", 0.0),
                    adhesion_law=i.get("adhesion", "none"), adhesion_params=dict(i.get("adhesion_params", {})))
    return dict(material=name, density_kg_m3=mat.get("density"), young_modulus_pa=mat.get("youngs_modulus"),
                poisson_ratio=mat.get("poisson_ratio", 0.25),
                particle_particle=contact(_interaction(pack, name, name, "particle-particle")),
                wall_material=wall, particle_wall=contact(_interaction(pack, name, wall, "particle-wall")))


def bed_mass(bed, pack):
    """Mass of the packed particles (kg): sum of (4/3) pi r^3 rho over them, rho of each one's material."""
    by_name = {m["name"]: m.get("density") for m in pack["materials"]}
    names = bed["material_names"] or [m["name"] for m in pack["materials"]]
    rho = np.array([by_name.get(n, np.nan) for n in names], dtype=float)
    idx = bed["material"].astype(int)
    if len(idx) and (idx.max() >= len(rho) or np.isnan(rho[np.unique(idx)]).any()):
        raise ValueError("a particle's material has no density in the pack recipe")
    return float(np.sum(4.0 / 3.0 * math.pi * bed["radius"] ** 3 * rho[idx]))


def read_run(folder):
    """Everything the report takes from one single-seed run folder."""
    p = lambda name: os.path.join(folder, name)  # noqa: E731
    flow = read_json(p(FLOW_SUMMARY), FLOW_KEYS, numbers=FLOW_KEYS + ("gas_density_kg_per_m3", "gas_viscosity_Pa_s"))
    run = read_json(p("run.json"), optional=True,
                    numbers=("cut_m", "coarse_graining", "velocity_m_s", "fill_height_m", "pot_diameter_m"))
    timings = read_json(p("timings.json"), optional=True)
    timings = read_json(p("timings.json"), optional=True, numbers=tuple(timings))  # every stage time a number
    bed = read_bed(p(BED))
    pack = parse_pack_recipe(bed["recipe_text"], p(BED))
    try:
        material = effective_material(pack)
        mass = bed_mass(bed, pack)
    except (ValueError, KeyError, TypeError) as e:
        raise FolderError(p(BED), f"its pack recipe: {e}") from None
    z, pr, alpha = read_axial_profile(p(AXIAL_PROFILE))
    compaction = None
    if run.get("coupling") == "two-way":  # the rigid bed's flow first, then the bed moved by the drag
        compaction = dict(rigid=read_json(p(RIGID_FLOW_SUMMARY), FLOW_KEYS, numbers=FLOW_KEYS),
                          coupling=read_json(p(COUPLING_SUMMARY), TWO_WAY_KEYS, numbers=TWO_WAY_KEYS[:4]))
    return dict(folder=folder, flow=flow, run=run, timings=timings, bed=bed, pack=pack, material=material,
                mass_kg=mass, profile=(z, pr, alpha), compaction=compaction)
