#!/usr/bin/python3
"""Wet packing (part `wet` of the glass-bead suite): mono-sized glass spheres poured with water on
them, at several liquid contents, with the DEM's capillary bridges (Soulie between spheres, the
sphere-plate form against the pot's wall and floor), against what Feng and Yu report for wet
mono-sized spheres (validation/reference/wet_packing_feng_yu.json): the porosity rises with the
liquid content and then stays on a plateau, and it is a function of the ratio of the capillary
force to a sphere's weight. Their measured porosities were not available to the project, so the
suite checks the trend and says what is missing.

Reduced (the CI's `validation.wet_packing`, run by `--only wet`): 2 mm spheres, dry and at three
liquid contents, one seed, a 24 x 24 mm column (2 min on one core). --full: a 48 x 48 mm column,
2 and 3 mm spheres (two force ratios at each liquid content), six liquid contents, two seeds
(about 2.5 h on one core, estimated from the reduced runs).
"""
import json
import math
import os

from .bead_recipe import BATCH_INTERVAL, E, NU, RELEASE_SPEED, RHO
from .published import BEADS
from .report import check, named, say
from .runner import mean_sd, with_sd

HERE = os.path.dirname(os.path.abspath(__file__))
REF = json.load(open(os.path.join(HERE, "reference", "wet_packing_feng_yu.json")))

WATER_SIGMA = 0.072  # N/m, room temperature
CONTACT_ANGLE = 0.0  # rad: clean glass, water
BRIDGE_FRACTION = 0.1  # the DEM's default share of each sphere's liquid a bridge takes
G = 9.81
# Liquid volume over sphere volume (every drop is free surface liquid on a glass sphere); the
# reduced suite's subset keeps the dry bed, the first wet one and the last two (the plateau).
LIQUID_CONTENTS = (0.0, 0.0003, 0.001, 0.003, 0.01, 0.03)
REDUCED_LIQUID_CONTENTS = (0.0, 0.001, 0.01, 0.03)
# The pour: a batch filling this share of the zone every 0.035 s, the bead suite's (peer) intensity.
SOLIDS_FRACTION = 0.15
# The 3 mm beads' measured friction and restitution (the pot-grate study), for glass spheres of any size.
FRICTION, RESTITUTION = BEADS["3mm"]["friction"], BEADS["3mm"]["restitution"]


def soulie_contact_force(d, liquid_content):
    """The pull of a bridge between two equal spheres at contact (Soulie et al. 2006, written here
    from the published fit): V = 2 x BRIDGE_FRACTION x liquid_content x sphere volume, theta = 0."""
    R = d / 2
    V = 2 * BRIDGE_FRACTION * liquid_content * math.pi / 6 * d ** 3
    v = V / R ** 3
    b = -0.0082 * math.log(v) + 0.48
    c = 0.0018 * math.log(v) + 0.078
    return math.pi * WATER_SIGMA * R * (c + math.exp(b))


def force_ratio(d, liquid_content):
    """Feng and Yu's force ratio: the capillary force (here at contact) over a sphere's weight."""
    if liquid_content <= 0:
        return 0.0
    return soulie_contact_force(d, liquid_content) / (RHO * math.pi / 6 * d ** 3 * G)


def recipe(d, D, H_bed, liquid_content, seed, freeboard=None):
    """A pour of mono-sized glass spheres of diameter d into a pot D wide, filled to H_bed, every
    sphere carrying liquid_content of its volume in water. The bead suite's pour: 1 m/s release from a
    zone 2 cm above the fill height, a batch filling SOLIDS_FRACTION of the zone every 0.035 s."""
    freeboard = freeboard if freeboard is not None else max(0.03, 8 * d)
    H = H_bed + freeboard
    R = D / 2
    rins, zhi, zlo = R - 0.6 * d, H - 0.6 * d, H_bed + 0.02
    mass_rate = SOLIDS_FRACTION * math.pi * rins * rins * (zhi - zlo) * RHO / BATCH_INTERVAL
    adhesion = (f'adhesion = "capillary"\nadhesion_params = {{ surface_tension = {WATER_SIGMA}, contact_angle = '
                f'{CONTACT_ANGLE}, bridge_fraction = {BRIDGE_FRACTION} }}' if liquid_content > 0 else 'adhesion = "none"')
    return f"""# wet packing: glass spheres of {d * 1e3:g} mm, {liquid_content:g} of their volume in water, pot {D * 1e3:g} mm, fill {H_bed * 1e3:g} mm
seed = {seed}

[[materials]]
name = "glass"
density = {RHO}
youngs_modulus = {E}
poisson_ratio = {NU}
liquid_fraction = {liquid_content}

[[interactions]]
materials = ["glass", "glass"]
pairs = "both"
normal = "hertz"
tangential = "history"
restitution = {RESTITUTION}
friction = {FRICTION}
{adhesion}

[pot]
diameter = {D}
height = {H:.9g}
wall_material = "glass"
grid_material = "glass"

[particles]
material = "glass"
diameter = {d}

[pour]
zone_radius = {rins:.9g}
zone_bottom = {zlo:.9g}
zone_top = {zhi:.9g}
mass_rate = {mass_rate:.9g}
batch_interval = {BATCH_INTERVAL:g}
initial_velocity = {-RELEASE_SPEED}
target_height = {H_bed:.9g}

[settle]
min_time = 0.15
max_time = 1.0
kinetic_energy_per_particle = 1e-9
max_speed = 0.05

[time_step]
safety_rayleigh = 0.15

[checks]
max_overlap_ratio = 0.5

[output]
vtp = false
checkpoint_interval = 0.05
"""


def wet_packing(R, a):
    full = a.full
    say()
    say("## Wet packing of mono-sized spheres (Feng and Yu)")
    say()
    if not full and not named("wet"):
        say("The wet-packing study runs with `--full`, or in its reduced form with `--only wet` (CTest "
            "`validation.wet_packing`).")
        return None
    sizes = (0.002, 0.003) if full else (0.002,)
    D, H = (0.048, 0.048) if full else (0.024, 0.024)
    contents = LIQUID_CONTENTS if full else REDUCED_LIQUID_CONTENTS
    seeds = a.seeds or (2 if full else 1)
    say(f"Glass spheres ({RHO:g} kg/m3, E = {E:g} Pa, friction {FRICTION}, restitution {RESTITUTION}: the 3 mm beads' "
        f"measured values) of {', '.join(f'{d * 1e3:g}' for d in sizes)} mm poured into a {D * 1e3:g} mm pot to "
        f"{H * 1e3:g} mm{'' if full else ' (reduced CI column)'}, {seeds} seed(s), each sphere carrying the liquid content "
        f"(water volume over sphere volume) as free surface water: surface tension {WATER_SIGMA} N/m, contact angle 0; "
        f"a bridge forms at contact from {BRIDGE_FRACTION:g} of each sphere's water and breaks at (1 + theta/2) V^(1/3) "
        "(docs/theory/README.md, \"Adhesion laws\"). Porosity of the core (one diameter in from the wall and from the "
        "floor, one below the bed top): the wall layer of a column this narrow would weigh in more than in the "
        "studies' containers. The force ratio is the bridge's pull at contact over a sphere's weight.")
    say()
    say("| sphere (mm) | liquid content | force ratio | porosity (core) | porosity (whole bed) | spheres | settled |")
    say("|---|---|---|---|---|---|---|")
    rows = []
    for d in sizes:
        for lc in contents:
            beds = [R.pack(f"wet_d{d * 1e3:g}_D{D * 1e3:g}_lc{lc:g}_s{s}", recipe(d, D, H, lc, 3000 + s))[1]
                    for s in range(1, seeds + 1)]
            core = mean_sd([b["porosity_core"] for b in beds])
            whole = mean_sd([b["porosity"] for b in beds])
            n = mean_sd([b["particles"] for b in beds])[0]
            settled = all(b.get("settled") for b in beds)
            fr = force_ratio(d, lc)
            say(f"| {d * 1e3:g} | {lc:g} | {fr:.2f} | {with_sd(*core, len(beds), '.4f')} | "
                f"{with_sd(*whole, len(beds), '.4f')} | {n:,.0f} | {'yes' if settled else 'no'} |")
            rows.append(dict(d=d, liquid_content=lc, force_ratio=fr, porosity_core=core[0], porosity_core_sd=core[1],
                             porosity=whole[0], particles=n, settled=settled,
                             per_seed=[b["porosity_core"] for b in beds]))
    say()
    say("Published (" + "; ".join(f"{k}: {v}" for k, v in REF["sources"].items()) + "): "
        + " ".join(f["finding"] for f in REF["findings"]))
    say()
    say(f"Not available to the project: {REF['missing']}")
    say()
    wet_checks(rows, sizes)
    return dict(pot_diameter_m=D, fill_height_m=H, rows=rows, published=REF["findings"], missing=REF["missing"])


def wet_checks(rows, sizes):
    """Each size's rise to a plateau, and (two sizes) the smaller spheres loosening more, as Feng and Yu found."""
    for d in sizes:
        r = [x for x in rows if x["d"] == d]
        dry, wet = r[0], r[1:]
        rise = wet[-1]["porosity_core"] - dry["porosity_core"]
        if rise != 0:
            say(f"- {d * 1e3:g} mm spheres: {100 * (wet[0]['porosity_core'] - dry['porosity_core']) / rise:.0f} % of the "
                f"rise from dry to {wet[-1]['liquid_content']:g} is reached at the smallest liquid content, "
                f"{wet[0]['liquid_content']:g}. In the model a bridge's pull at contact does not grow with its volume "
                "(Soulie: through ln V only, and the force ratio here falls from "
                f"{wet[0]['force_ratio']:.2f} to {wet[-1]['force_ratio']:.2f}) and any liquid bridges (no minimum for the "
                "surface roughness to fill first), so the wetting region, a gradual rise over Feng and Yu's smallest "
                "liquid contents, is compressed below the smallest content run here; more liquid only lengthens the "
                "bridges' reach.")
        # Seed scatter of one porosity, for what a step may fall back by (one seed: 0.005, the
        # spread of the core porosity of one bead bed between seeds in the glass-bead suite).
        scatter = max([x["porosity_core_sd"] for x in r] + [0.005])
        check(f"{d * 1e3:g} mm spheres: wet beds are looser than the dry bed (Feng and Yu: the porosity rises with "
              "the liquid content)", all(x["porosity_core"] > dry["porosity_core"] + 2 * scatter for x in wet),
              f"dry {dry['porosity_core']:.4f}, wet " + ", ".join(f"{x['porosity_core']:.4f}" for x in wet))
        steps = [b["porosity_core"] - a_["porosity_core"] for a_, b in zip(r, r[1:])]
        check(f"{d * 1e3:g} mm spheres: the porosity does not fall as liquid is added, beyond the seed scatter "
              f"({2 * scatter:.3f})", all(s > -2 * scatter for s in steps), ", ".join(f"{s:+.4f}" for s in steps))
        last = wet[-1]["porosity_core"] - wet[-2]["porosity_core"]
        check(f"{d * 1e3:g} mm spheres: a plateau: the last step of liquid content ({wet[-2]['liquid_content']:g} to "
              f"{wet[-1]['liquid_content']:g}) moves the porosity by less than a third of the whole rise",
              abs(last) < max(rise / 3, 2 * scatter), f"last step {last:+.4f}, rise {rise:+.4f}")
    if len(sizes) > 1:
        # Feng and Yu (2000): porosity a function of the force ratio. At one liquid content the smaller
        # spheres (the larger ratio) loosen more: their rise over their own dry bed is the larger (the
        # dry beds differ by the wall's share, d/D).
        small, large = sizes
        dry = {d: next(x for x in rows if x["d"] == d and x["liquid_content"] == 0)["porosity_core"] for d in sizes}
        pairs = [(x, y) for x in rows if x["d"] == small for y in rows if y["d"] == large
                 and y["liquid_content"] == x["liquid_content"] and x["liquid_content"] > 0]
        rise = lambda x: x["porosity_core"] - dry[x["d"]]  # noqa: E731
        check(f"at each liquid content the {small * 1e3:g} mm spheres (force ratio about "
              f"{pairs[0][0]['force_ratio']:.1f}) loosen more over their dry bed than the {large * 1e3:g} mm ones "
              f"(about {pairs[0][1]['force_ratio']:.1f}): Feng and Yu's porosity rising with the force ratio",
              all(rise(x) > rise(y) for x, y in pairs),
              ", ".join(f"{x['liquid_content']:g}: {rise(x):+.4f} vs {rise(y):+.4f}" for x, y in pairs))
