#!/usr/bin/python3
"""DEM pack recipes for the glass-bead validation beds: 3 mm, 6 mm (5.94 mm) and their
mixtures by mass, poured into a pot as the LIGGGHTS peer protocol pours (Hertz-Mindlin with
tangential history, 0.15 Rayleigh time step, 15 % solids batches every 0.035 s from a zone
at the top, 1 m/s release), filled to a bed height.

Bead properties are the pot-grate study's (validation/reference/pot_grate_study.json):
diameters 3.00 +- 0.03 and 5.94 +- 0.09 mm (a narrow class of +-1 sd), friction 0.39 /
0.29, restitution 0.77 / 0.73; E = 1e7 Pa (the study's garbled "10^7"), glass density
2500 kg/m3 (the study's is garbled; the measured flask densities only fit ~2500).
A mixture is one material whose friction and restitution are the beads' mass-weighted means
(the recipe has one particle material; the two beads' values differ by 0.1 and 0.04).
"""
import math
import re

from .published import BEADS

# The model's own inputs, where the study's are garbled (published-data.md): glass density,
# Young's modulus, Poisson ratio.
RHO, E, NU = 2500.0, 1e7, 0.25
G = 9.81
RELEASE_SPEED = 1.0  # m/s, downwards, as the peer protocol releases its beads
# Solids fraction of the zone that each batch (every 0.035 s) fills: the peer protocol's 15 %
# rains ~390 kg/m2/s through the zone, a dump rather than a pour. A gentler pour packs denser
# (the pour-intensity study of bead_flask.py); the suite's beds keep the peer's.
PEER_SOLIDS_FRACTION = 0.15
BATCH_INTERVAL = 0.035  # s


def impact_overlap_ratio(dmin, dmax, speed):
    """Deepest elastic Hertz overlap, over the smaller radius, of the largest bead striking
    the smallest one held fixed at `speed`: (15 m v^2 / (16 E* sqrt(R*)))^(2/5), the pour's
    worst two-body impact. With E = 1e7 Pa glass at the pot's 4.4 m/s this is 0.31 for one
    bead size (size-independent) and 0.67 for a 6 mm bead on a 3 mm one."""
    e_star = E / (2 * (1 - NU * NU))
    r_star = dmin * dmax / (2 * (dmin + dmax))
    mass = RHO * math.pi / 6 * dmax ** 3
    depth = (15 * mass * speed * speed / (16 * e_star * math.sqrt(r_star))) ** 0.4
    return depth / (dmin / 2)


def deposition_flux(recipe_text):
    """The pour's deposition intensity (kg/m2/s): the recipe's mass rate over its zone's cross-section."""
    def value(key):
        return float(re.search(rf"^{key} = (\S+)", recipe_text, re.M).group(1))
    return value("mass_rate") / (math.pi * value("zone_radius") ** 2)


def overlap_limit(dmin, dmax, H, release_speed=RELEASE_SPEED):
    """checks.max_overlap_ratio for a bead bed: 1.5x the worst impact's overlap, at the speed the
    packer takes for its time step (sqrt(2 g H) + release speed), and at least the packer's default
    0.3. The check is there to stop a diverging run, whose overlaps grow past any impact's; with the
    default a 3 mm bead struck by a 6 mm one (34 % of its radius seen in the full 25/75 pour) read
    as a blow-up. The 1.5 is margin for a bead struck while it carries the column above it."""
    speed = math.sqrt(2 * G * H) + release_speed
    return max(0.3, math.ceil(15 * impact_overlap_ratio(dmin, dmax, speed)) / 10)


def bead_mix(x3):
    """The sieve classes (lower, upper, mass fraction) of a mix with mass fraction x3 of 3 mm beads,
    each bead's size +- its measured sd, and the mix's mass-weighted friction and restitution."""
    b3, b6 = BEADS["3mm"], BEADS["6mm"]
    classes = []
    if x3 > 0:
        classes.append((b3["diameter_m"] - b3["sd_m"], b3["diameter_m"] + b3["sd_m"], x3))
    if x3 < 1:
        classes.append((b6["diameter_m"] - b6["sd_m"], b6["diameter_m"] + b6["sd_m"], 1 - x3))
    mu = x3 * b3["friction"] + (1 - x3) * b6["friction"]
    e = x3 * b3["restitution"] + (1 - x3) * b6["restitution"]
    return classes, mu, e


def pour_zone(D, H_bed, H, dmax, solids_fraction):
    """(radius, bottom, top, mass rate) of the pour's insertion zone in a pot of diameter D and
    height H filled to H_bed: the zone's bottom 2 cm above the fill height (the bed top is read 1-2 cm
    below the zone), each batch solids_fraction of the zone (15 % as the peer protocol)."""
    rins, zhi, zlo = D / 2 - 0.6 * dmax, H - 0.6 * dmax, H_bed + 0.02
    zone_volume = math.pi * rins * rins * (zhi - zlo)
    return rins, zlo, zhi, solids_fraction * zone_volume * RHO / BATCH_INTERVAL


def recipe(x3, D, H_bed, seed, freeboard=0.06, solids_fraction=PEER_SOLIDS_FRACTION):
    """x3: mass fraction of 3 mm beads; D pot diameter (m); H_bed fill height (m); solids_fraction:
    the share of the zone each batch fills (the pour's intensity)."""
    if not 0 < solids_fraction <= 0.3:
        raise ValueError(f"solids_fraction = {solids_fraction}: must be in (0, 0.3] (above 0.3 the random "
                         "placement in the zone fails)")
    classes, mu, e = bead_mix(x3)
    dmin = min(c[0] for c in classes)
    dmax = max(c[1] for c in classes)
    H = H_bed + freeboard
    rins, zlo, zhi, mass_rate = pour_zone(D, H_bed, H, dmax, solids_fraction)
    sieve = ",\n  ".join(f"{{ lower = {a:.6g}, upper = {b:.6g}, mass_fraction = {m:.6g} }}" for a, b, m in classes)
    return f"""# glass-bead validation bed: {100 * x3:g} % 3 mm by mass, pot {D * 1e3:g} mm, fill {H_bed * 1e3:g} mm
seed = {seed}

[[materials]]
name = "glass"
density = {RHO}
youngs_modulus = {E}
poisson_ratio = {NU}

[[interactions]]
materials = ["glass", "glass"]
pairs = "both"
normal = "hertz"
tangential = "history"
restitution = {e:.4g}
friction = {mu:.4g}

[pot]
diameter = {D}
height = {H}
wall_material = "glass"
grid_material = "glass"

[particles]
material = "glass"
sieve = [
  {sieve} ]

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
max_overlap_ratio = {overlap_limit(dmin, dmax, H):g}

[neighbor]
skin = {0.25 * dmax / dmin:.4g}

[output]
vtp = false
# a checkpoint every 0.05 s of simulated time: a killed pack resumes (validate.py passes --resume)
checkpoint_interval = 0.05
"""
