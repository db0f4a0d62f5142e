#!/usr/bin/python3
"""The numbers of one `sinterbed run` (a folder read by run_folder.read_run): the bed (with its
mass and bulk density), the granule material as packed, the coupled flow, the pot's set point
(velocity and JPU at 1000 mm H2O over the published 535 mm) and, for the pot-grate study's base
blend, the published numbers beside ours. Also the quantities whose spread over seeds the report
of a `run --seeds N` folder gives."""
import math

from .bed_file import sauter_diameter
from .correlations import AMBIENT_PA, ERGUN_CONSTANTS, air, eisfeld_schnitzlein_constants
from .published import PUB, SET_POINT
from .set_point import PA_PER_MM_H2O, ergun_split, jpu, set_point_air, set_point_of_law

POT_HEIGHT = PUB["bed_height_m"]  # the pot-grate test's bed, 535 mm
BASE = PUB["base_case"]


def drag_split(laws, eps, d_drag, pot_diameter_m):
    """(A, B, words) of the Ergun form the run's drag takes in the bed, which shares its gradient
    between the viscous and the inertial term: Gidaspow's dense branch is Ergun's (150, 1.75); the
    Ergun law has its preset's constants; Eisfeld and Schnitzlein's are wall-corrected at the
    bed's porosity and d/D. Beetstra-van der Hoef-Kuipers has no such form: Ergun's ratio is then
    an approximation, and the words say so."""
    drag = (laws or {}).get("drag") or "Gidaspow"
    if drag == "Ergun":
        preset = (laws or {}).get("ergun_preset") or "ergun"
        a, b = ERGUN_CONSTANTS[preset]
        return a, b, f"Ergun's form with the {preset} constants ({a:g}, {b:g})"
    if drag == "EisfeldSchnitzlein" and pot_diameter_m:
        a, b = eisfeld_schnitzlein_constants(eps, d_drag, pot_diameter_m)
        return a, b, f"Eisfeld and Schnitzlein's wall-corrected constants ({a:.4g}, {b:.4g})"
    if drag == "Gidaspow":
        return 150.0, 1.75, "Ergun's constants (150, 1.75) of Gidaspow's dense branch"
    return 150.0, 1.75, f"Ergun's constants (150, 1.75), an approximation for the {drag} drag"


def set_point(flow, sauter_m, sphericity=1.0, laws=None, pot_diameter_m=None):
    """The set-point velocity and JPU over the pot's 535 mm from the run's one velocity: its gradient
    split into Ergun's viscous and inertial terms (set_point.ergun_split) at the CFD's mean bed
    porosity, the drag's diameter (sphericity times the bed's Sauter diameter: the drag takes
    phi d) and the run's gas, the inertial term carried to the gas at the set point's mean bed
    pressure (set_point.set_point_of_law, as a curve's fit is)."""
    u0 = flow["superficial_velocity_m_per_s"]
    g0 = flow["dp_bed_Pa"] / flow["bed_height_m"]
    eps = flow["mean_bed_porosity"]
    mu, rho = flow.get("gas_viscosity_Pa_s"), flow.get("gas_density_kg_per_m3")
    gas_note = "the run's gas (flow summary)"
    if mu is None or rho is None:  # an older flow summary: the gas at the run's mean bed pressure
        mu, rho = air(p=AMBIENT_PA - flow["dp_bed_Pa"] / 2)
        gas_note = "air at the run's mean bed pressure (the flow summary names no gas)"
    rho_sp = set_point_air()[1]
    d_drag = sphericity * sauter_m
    big_a, big_b, split_words = drag_split(laws, eps, d_drag, pot_diameter_m)
    a, b_run = ergun_split(u0, g0, eps, d_drag, mu, rho, constants=(big_a, big_b))
    u, a, b = set_point_of_law(a, b_run / rho, POT_HEIGHT)
    return dict(set_point_Pa=SET_POINT, set_point_mmH2O=SET_POINT / PA_PER_MM_H2O, bed_height_m=POT_HEIGHT,
                velocity_m_s=u, flow_per_area_m_per_min=60 * u, jpu=jpu(u, POT_HEIGHT, SET_POINT),
                law=dict(form="dP/L = a U + b U^2", a_Pa_s_per_m2=a, b_Pa_s2_per_m3=b,
                         split=f"b/a = B rho phi d32 / (A mu (1 - porosity)) with {split_words}",
                         ergun_A=big_a, ergun_B=big_b,
                         porosity=eps, sauter_diameter_m=sauter_m, sphericity=sphericity,
                         drag_diameter_m=d_drag, gas_viscosity_Pa_s=mu,
                         gas_density_run_kg_m3=rho, gas_density_set_point_kg_m3=rho_sp, gas=gas_note,
                         run_velocity_m_s=u0, run_gradient_Pa_per_m=g0,
                         viscous_share_at_set_point=a * u / (a * u + b * u * u)),
                method=(f"The run's bed gradient ({g0:,.0f} Pa/m at {u0:.3f} m/s) is split into a viscous and an "
                        f"inertial term in the ratio of {split_words} at the bed's porosity ({eps:.3f}, CFD mean) and the drag's "
                        f"diameter ({1e3 * d_drag:.2f} mm: sphericity {sphericity:.3g} times the Sauter diameter "
                        f"{1e3 * sauter_m:.2f} mm), the inertial term carried to the gas at the set point's "
                        f"mean bed pressure, and dP/L = a U + b U^2 solved for {SET_POINT:,.2f} Pa "
                        f"({SET_POINT / PA_PER_MM_H2O:,.0f} mm H2O) over {1e3 * POT_HEIGHT:.0f} mm, taking the "
                        "gradient of this column for the pot's whole height."))


def drag_sphericity(run, bed, d):
    """The sphericity the drag took, for the Ergun split: a shaped bed's granules' own (bed.h5's
    /particles/sphericity), as the one phi for which phi d32 is the bed's surface-to-volume diameter
    sum d^3 / sum (d^2 / phi_i); else the run's [flow] sphericity (run.json, 1 by default)."""
    psi = bed.get("sphericity")
    if psi is not None and len(psi) == len(d) and len(d):
        return float(sum(d ** 2) / sum(d ** 2 / psi))
    return float(run.get("sphericity") or 1.0)


def compaction(c, flow):
    """The bed before (as packed, rigid) and after it advanced under drag and gravity (two-way)."""
    rigid, cp = c["rigid"], c["coupling"]
    return dict(shrinkage_m=cp["dem_bed_height_initial_m"] - cp["dem_bed_height_m"],
                bed_height_before_m=cp["dem_bed_height_initial_m"], bed_height_after_m=cp["dem_bed_height_m"],
                porosity_before=cp["dem_porosity_initial"], porosity_after=cp["dem_porosity_overall"],
                dp_bed_before_Pa=rigid["dp_bed_Pa"], dp_bed_after_Pa=flow["dp_bed_Pa"],
                velocity_before_m_s=rigid["superficial_velocity_m_per_s"],
                velocity_after_m_s=flow["superficial_velocity_m_per_s"],
                at_rest=bool(cp["bed_settled"]), exchanges=cp["exchanges"])


def granule_inputs(material):
    """(E, force fraction or 0, normal law) of the granule material as packed."""
    pp = material["particle_particle"] or {}
    ff = pp.get("adhesion_params", {}).get("force_fraction", 0.0) if pp.get("adhesion_law") == "force-fraction" else 0.0
    return material["young_modulus_pa"], ff, pp.get("normal_law", "?")


def describe(run, pack):
    """The run's one-line description, from run.json and (for what a pack recipe run lacks) the pack recipe."""
    parts = pack.get("particles", {})
    sieve = parts.get("sieve")
    if sieve:
        lo, hi = min(c["lower"] for c in sieve), max(c["upper"] for c in sieve)
        sizes = f"sizes {1e3 * lo:g}-{1e3 * hi:g} mm in {len(sieve)} sieve classes"
    else:
        sizes = f"monodisperse {1e3 * parts.get('diameter', float('nan')):g} mm"
    if run.get("blend"):
        cut = run.get("cut_m", 0)
        what = (f"Blend **{run['blend']}**, material **{run.get('material', '?')}**, "
                + (f"size distribution truncated below {cut * 1e3:g} mm" if cut else "full size distribution")
                + f" ({sizes}), coarse graining {run.get('coarse_graining', 1):g}")
    else:
        what = (f"DEM pack recipe (no blend: granulation not run), material "
                f"**{parts.get('material', pack['materials'][0]['name'])}**, {sizes}")
    drive = ("suction at the 1000 mm H2O set point" if run.get("suction")
             else f"air at {run['velocity_m_s']:g} m/s" if run.get("velocity_m_s") else "the flow case's own drive")
    return f"{what}; pot {1e3 * pack['pot']['diameter']:g} mm; {drive}."


def single_results(r):
    """The summary of one run folder (what summary.json holds)."""
    flow, run, bed, pack = r["flow"], r["run"], r["bed"], r["pack"]
    rep, radius = bed["report"], bed["radius"]
    d = 2 * radius
    sauter = sauter_diameter(radius)
    D, h_bed = pack["pot"]["diameter"], float(rep["bed_height"])
    volume = math.pi * D * D / 4 * h_bed
    s = {
        "inputs": run,
        "description": describe(run, pack),
        "bed": {
            "particles": int(len(d)),
            "bed_height_m": h_bed,
            "pot_diameter_m": D,
            "porosity_overall": float(rep["porosity_overall"]),
            "porosity_core": float(rep["porosity_core"]),
            "sauter_mean_sampled_m": sauter,
            "mass_kg": r["mass_kg"],
            # the particles' mass over the pot's volume up to the bed top
            "bulk_density_kg_m3": r["mass_kg"] / volume if volume > 0 else float("nan"),
            "coordination_number": float(rep.get("coordination_number", float("nan"))),
            # mean overlap of the touching pairs over the mean diameter (pack report's "overlap mean")
            "overlap_mean_of_d": float(rep.get("mean_overlap", float("nan")) / rep["mean_diameter"]),
            # fines that joined a granule 4x their size or more (dem/README.md "Embedded fines")
            "embedded_fines": int(rep.get("embedded_fines", 0)),
            "embedded_fines_mass_kg": float(rep.get("embedded_fines_mass", 0.0)),
            "settled": bool(rep["settled"]) if "settled" in rep else None,
        },
        "material": r["material"],
        # with the run's gas: a curve's set point fits each case at its own density
        "flow": {k: flow[k] for k in ("dp_bed_Pa", "dp_bed_mmH2O", "dp_pot_Pa", "superficial_velocity_m_per_s",
                                      "flow_m3_per_min", "jpu", "mean_bed_porosity", "bed_height_m",
                                      "gas_density_kg_per_m3", "gas_viscosity_Pa_s") if k in flow},
        "seconds": r["timings"],
    }
    s["flow"]["dp_bed_per_metre_Pa_per_m"] = flow["dp_bed_Pa"] / flow["bed_height_m"]
    # The pot is filled to its nominal height; a poured bed of 10 mm granules ends a few mm off it
    # (73-84 mm for an 80 mm fill over three seeds), which moves dP by as much. The gradient times
    # the fill height takes that out: what the pot filled to its rim would show.
    if run.get("fill_height_m") and h_bed > 0:
        s["flow"]["dp_at_fill_height_Pa"] = flow["dp_bed_Pa"] * run["fill_height_m"] / h_bed
    s["set_point"] = set_point(flow, sauter, drag_sphericity(run, bed, d), run.get("laws"), run.get("pot_diameter_m"))
    if r.get("compaction"):
        s["compaction"] = compaction(r["compaction"], flow)
    s["published"] = published_beside(s, run)
    return s


def published_beside(s, run):
    """The pot-grate study's numbers beside this run's, for its base blend: the measured pot at its set
    point (JPU; per metre at 0.68 m/s) and, for a run of the published model's inputs, the model."""
    if run.get("blend") != BASE["blend"]:
        return None
    u_meas, h = BASE["velocity_m_s"], POT_HEIGHT
    jpu_meas = jpu(u_meas, h, BASE["measured_Pa"])
    sp = s["set_point"]
    out = {"measured_pot": {"bed_height_m": h, "set_point_Pa": BASE["measured_Pa"], "velocity_m_s": u_meas,
                            "jpu": jpu_meas, "gradient_Pa_per_m": BASE["measured_Pa"] / h},
           "ours_vs_measured_jpu_percent": 100 * (sp["jpu"] / jpu_meas - 1),
           "ours_vs_measured_velocity_percent": 100 * (sp["velocity_m_s"] / u_meas - 1)}
    mi = BASE["model_inputs"]
    out["model"] = {"dp_Pa": BASE["model_Pa"], "column_diameter_m": BASE["column"]["diameter_m"],
                    "column_height_m": BASE["column"]["height_m"], "velocity_m_s": BASE["velocity_m_s"],
                    "gradient_Pa_per_m": BASE["model_Pa"] / BASE["column"]["height_m"], "note": BASE["model_note"],
                    "E_Pa": mi["E_Pa"], "force_fraction": mi["force_fraction"], "cut_m": mi["cut_m"]}
    # The study's base case is the base blend at 0.68 m/s (its measured set point): the gradients
    # are compared at that velocity only.
    at_base_velocity = abs(run.get("velocity_m_s", 0) - u_meas) < 1e-9 and not run.get("suction", False)
    out["at_base_velocity"] = at_base_velocity
    if at_base_velocity:
        grad = s["flow"]["dp_bed_per_metre_Pa_per_m"]
        out["ours_gradient_Pa_per_m"] = grad
        out["ours_vs_measured_gradient_percent"] = 100 * (grad / out["measured_pot"]["gradient_Pa_per_m"] - 1)
        E, ff, _ = granule_inputs(s["material"])
        # The model's point belongs to one set of inputs only: compared with a run of those inputs and no other.
        same = (E is not None and abs(E / mi["E_Pa"] - 1) < 1e-9 and abs(ff - mi["force_fraction"]) < 1e-12
                and abs(run.get("cut_m", 0) - mi["cut_m"]) < 1e-12
                and abs(s["bed"]["pot_diameter_m"] - BASE["column"]["diameter_m"]) < 1e-9
                and abs(run.get("fill_height_m", 0) - BASE["column"]["height_m"]) < 1e-9)
        out["same_inputs_as_model"] = same
        if same:
            dp = s["flow"].get("dp_at_fill_height_Pa", s["flow"]["dp_bed_Pa"])
            out["ours_vs_model_percent"] = 100 * (dp / BASE["model_Pa"] - 1)
    return out


# The quantities whose spread over seeds a `run --seeds N` report gives: (label, unit, getter, format).
SEED_QUANTITIES = (
    ("JPU at the set point over 535 mm", "", lambda s: s["set_point"]["jpu"], "{:.2f}"),
    ("set-point velocity over 535 mm", "m/s", lambda s: s["set_point"]["velocity_m_s"], "{:.4f}"),
    ("bed pressure drop", "Pa", lambda s: s["flow"]["dp_bed_Pa"], "{:,.1f}"),
    ("bed pressure drop per metre", "Pa/m", lambda s: s["flow"]["dp_bed_per_metre_Pa_per_m"], "{:,.0f}"),
    ("porosity (whole bed)", "", lambda s: s["bed"]["porosity_overall"], "{:.4f}"),
    ("porosity (core)", "", lambda s: s["bed"]["porosity_core"], "{:.4f}"),
    ("bed mass", "kg", lambda s: s["bed"]["mass_kg"], "{:.4g}"),
    ("bulk density", "kg/m3", lambda s: s["bed"]["bulk_density_kg_m3"], "{:,.0f}"),
    ("bed height", "mm", lambda s: 1e3 * s["bed"]["bed_height_m"], "{:.1f}"),
    ("particles", "", lambda s: s["bed"]["particles"], "{:,.0f}"),
)
