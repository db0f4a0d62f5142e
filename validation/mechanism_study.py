#!/usr/bin/python3
"""The base case's mechanism study: each candidate cause of the green bed's resistance alone and
combined, in one table. Per row: the porosity, the drop at 0.68 m/s over the pot's 535 mm, the
velocity at the 1000 mm H2O set point over 535 mm, the exponent n of dP ~ U^n, and a sentence on
the physics. The curve (and so n and the set point) is the flow rerun on the row's bed at three
velocities, Forchheimer's a U + b U^2 fitted through them; a bed shorter than 535 mm is taken for
the pot's whole height (its gradient times 535 mm). A two-way row's curve is taken on the bed as
the set point's suction left it."""
import os

from .base_case_runs import base_case_recipe
from .json_files import read_json
from .published import PUB
from .report import check, say
from .runner import inputs_key
from .set_point import forchheimer_fit_gas, power_exponent, set_point_of_law

POT_HEIGHT = PUB["bed_height_m"]
SET_POINT = PUB["set_point_Pa"]
U_BASE = PUB["base_case"]["velocity_m_s"]
CURVE = (0.3, U_BASE, 1.2)  # m/s: the span over which n is asked for

# The elastic-against-plastic contact is the Young's-modulus study's (both laws side by side): the
# plastic law's stiff unloading branch needs a 12x smaller time step, hours for one such row here.
# Each row: the recipe's differences from the base (elastic, rigid, fill height, truncated, force
# fraction, Gidaspow), what the row shows, and whether the reduced (CI) suite runs it: there the
# rows that need a pack of their own (taller, moist) stay out, for time; those on the base's bed
# (the suction, the closures) run.
ROWS = (
    dict(key="base", label="base: elastic, rigid, force fraction, Gidaspow", kw={}, reduced=True,
         physics="Soft spheres poured and left as they land: the reference."),
    dict(key="suction", label="compacted under the set point's gradient (two-way)", kw=dict(two_way=True),
         reduced=True,
         physics="The set point's drag (18.3 kPa/m, in the pot 9.8 kPa on the grid) adds to the weight and squeezes "
                 "the soft contacts: the bed shrinks and closes its pores."),
    dict(key="rough", label="closure: Ergun with Macdonald's rough constants (180, 4.0)",
         kw=dict(drag="Ergun", ergun_preset="macdonaldRough"), reduced=True,
         physics="Rough granules dissipate more in the pore throats: the inertial constant 4.0 against 1.75."),
    dict(key="bvk", label="closure: Beetstra-van der Hoef-Kuipers", kw=dict(drag="BeetstraVanDerHoefKuipers"),
         reduced=True, physics="Lattice-Boltzmann drag of random sphere arrays, polydisperse."),
    dict(key="es", label="closure: Eisfeld-Schnitzlein (wall term)", kw=dict(drag="EisfeldSchnitzlein"),
         reduced=True, physics="Ergun refitted to 2,300 packed beds, with the wall's extra voidage."),
    dict(key="moist", label="moist: capillary bridges of the moisture's free water", kw=dict(adhesion="capillary"),
         reduced=False,
         physics="Bridges pull harder on small granules relative to their weight (Bond number ~ 1/d^2): fines stick "
                 "where they land instead of filling the voids."),
    dict(key="taller", label="the pot's height (535 mm; reduced: twice the fill)", kw=dict(taller=True), reduced=False,
         physics="More weight on the lower layers: deeper static overlaps, a denser bottom."),
    dict(key="taller_suction", label="the pot's height, compacted under the set point (two-way)",
         kw=dict(taller=True, two_way=True), reduced=False,
         physics="The pot's own bed at its own set point: the weight and the whole 9.8 kPa drag on the lower layers."),
    dict(key="suction_moist", label="moist and compacted under the suction",
         kw=dict(adhesion="capillary", two_way=True), reduced=False,
         physics="Loose moist packing, then squeezed by the suction."),
)


# The row keys that change the flow only, not the packing.
FLOW_KEYS = {"two_way", "drag", "ergun_preset"}


def row_recipe(R, name, base_kw, kw):
    """The run recipe of one row: base_case_recipe's with the row's [dem] and [flow] keys added."""
    # The full study's taller bed is the pot's own 535 mm; the reduced column's is twice its fill.
    H = (POT_HEIGHT if base_kw["full"] else 2 * base_kw["H"]) if kw.get("taller") else base_kw["H"]
    recipe_kw = {k: v for k, v in base_kw.items() if k != "full"}
    path = base_case_recipe(R, name, **{**recipe_kw, "H": H, "law": kw.get("law")})
    text = open(path).read()
    dem = [f'adhesion = "{kw["adhesion"]}"'] if "adhesion" in kw else []
    flow = [f'{k} = "{kw[k]}"' for k in ("drag", "ergun_preset") if k in kw]
    text = text.replace("[dem]\n", "[dem]\n" + "".join(x + "\n" for x in dem))
    if kw.get("two_way"):
        # The pot's gradient at its set point (1000 mm H2O over 535 mm) over this bed's height: the
        # drag per unit of bed that the pot's granules feel. A short column under the pot's whole
        # suction would be blown through at several times the pot's gradient.
        text = text.replace('drive = "velocity"', 'drive = "suction"')
        text = "\n".join(l for l in text.splitlines() if not l.startswith("velocity_m_s")) + "\n"
        flow += ['coupling = "two-way"', f"suction_mm_h2o = {1000 * H / POT_HEIGHT:.6g}"]
    text = text.replace("[flow]\n", "[flow]\n" + "".join(x + "\n" for x in flow))
    with open(path, "w") as f:
        f.write(text)
    return path


def run(R, recipe, out, extra=()):
    if not os.path.exists(os.path.join(out, "summary.json")):
        os.makedirs(os.path.dirname(out), exist_ok=True)
        R.run(["run", recipe, "-o", out, "--threads", R.a.threads, *extra], out + ".log", append=True)
    return read_json(os.path.join(out, "summary.json"), required=("bed", "flow"))


def pack_key(kw):
    """What of a row's differences changes the packing (rows that agree on it share one bed)."""
    return tuple(sorted((k, v) for k, v in kw.items() if k not in FLOW_KEYS))


def measure_row(R, row, base_kw, packed):
    """Runs one row (pack and flow, or the flow alone on the bed of an earlier row that packed the
    same) and its curve. packed: pack_key -> the folder whose bed/ holds that packing."""
    name = f"mech_D{base_kw['D'] * 1e3:g}_H{base_kw['H'] * 1e3:g}_{row['key']}_s{base_kw['seed']}"
    recipe = row_recipe(R, name, base_kw, row["kw"])
    out = os.path.join(R.a.out, "runs", name)
    rec = R.recorded("mechanisms", name, inputs_key(open(recipe).read()))
    if rec is not None:
        return rec
    # A row that differs from an earlier one in the flow alone (the closure, the two-way coupling)
    # runs on that row's bed.
    key = pack_key(row["kw"])
    extra = ("--bed-file", os.path.join(packed[key], "bed", "bed.h5")) if key in packed else ()
    s = run(R, recipe, out, extra)
    packed.setdefault(key, out)
    # The curve on the bed the row ends with: as packed, or as the suction left it.
    bed = (os.path.join(out, "case", "bedCoupled.h5") if row["kw"].get("two_way")
           else os.path.join(out, "bed", "bed.h5"))
    curve_recipe = row_recipe(R, name + "_curve", base_kw, {k: v for k, v in row["kw"].items() if k != "two_way"})
    cases = [run(R, curve_recipe, os.path.join(out, "curve", f"U{u:g}"), ("--bed-file", bed, "--velocity", f"{u}"))["flow"]
             for u in CURVE]
    fa, fc = forchheimer_fit_gas(cases)  # each case at its own gas, read at the set point's
    n = power_exponent(cases)
    at_base = next(c for c in cases if abs(c["superficial_velocity_m_per_s"] - U_BASE) < 1e-6)
    comp = s.get("compaction")
    result = dict(key=row["key"], label=row["label"], physics=row["physics"],
                  porosity=comp["porosity_after"] if comp else s["bed"]["porosity_overall"],
                  porosity_cfd=at_base["mean_bed_porosity"],
                  dp_535_Pa=at_base["dp_bed_Pa"] / at_base["bed_height_m"] * POT_HEIGHT,
                  bed_height_m=at_base["bed_height_m"], velocity_set_point_m_s=set_point_of_law(fa, fc, POT_HEIGHT)[0],
                  exponent_n=n, shrinkage_m=comp["shrinkage_m"] if comp else 0.0,
                  at_rest=comp["at_rest"] if comp else None)
    R.keep_record("mechanisms", name, inputs_key(open(recipe).read()), result, os.path.join(out, "summary.json"))
    return result


def mechanism_study(R, full, D, H):
    say()
    say("### Mechanisms: what makes the green bed resist (one table)")
    say()
    base_kw = dict(D=D, H=H, cut=0.5, seed=1, full=full)
    rows = [r for r in ROWS if full or r["reduced"]]
    packed = {}
    results = [measure_row(R, r, base_kw, packed) for r in rows]
    meas = PUB["base_case"]
    say(f"Column {D * 1e3:g} mm x {H * 1e3:g} mm fill, PSD cut at 0.5 mm, E 1.05e5 Pa, seed 1. The drop at "
        f"{U_BASE} m/s is the bed's gradient over the pot's 535 mm; the set point is Forchheimer's law through the "
        f"flow at {', '.join(f'{u:g}' for u in CURVE)} m/s solved for 1000 mm H2O over 535 mm. Measured pot: "
        f"{meas['measured_Pa']:,} Pa at {U_BASE} m/s; JPU's definition assumes n = 1.67.")
    say()
    say("| mechanism | porosity (DEM) | shrinkage (mm) | dP at 0.68 m/s over 535 mm (Pa) | vs measured | "
        "set-point velocity (m/s) | n | physics |")
    say("|---|---|---|---|---|---|---|---|")
    for r in results:
        rest = "" if r["at_rest"] in (None, True) else " (not at rest)"
        say(f"| {r['label']} | {r['porosity']:.4f} | {1e3 * r['shrinkage_m']:.2f}{rest} | {r['dp_535_Pa']:,.0f} | "
            f"{r['dp_535_Pa'] / meas['measured_Pa']:.2f}x | {r['velocity_set_point_m_s']:.3f} | {r['exponent_n']:.2f} | "
            f"{r['physics']} |")
    by = {r["key"]: r for r in results}
    b = by["base"]
    # Each mechanism that compacts or roughens must raise the drop over the base bed, on the base's seed.
    for key in ("suction", "taller", "rough"):
        if key in by:
            check(f"mechanisms: {by[key]['label']} raises the drop over the base bed",
                  by[key]["dp_535_Pa"] > b["dp_535_Pa"], f"{by[key]['dp_535_Pa']:,.0f} vs {b['dp_535_Pa']:,.0f} Pa")
    if "suction" in by:
        check("mechanisms: the suction compacts the soft bed (shrinks, lower porosity)",
              by["suction"]["shrinkage_m"] > 0 and by["suction"]["porosity"] < b["porosity"],
              f"{1e3 * by['suction']['shrinkage_m']:.2f} mm, porosity {b['porosity']:.4f} -> {by['suction']['porosity']:.4f}")
    for r in results:
        check(f"mechanisms: {r['label']}: 1 < n < 2 (between Darcy and fully inertial)", 1 < r["exponent_n"] < 2,
              f"n = {r['exponent_n']:.3f}")
    return results
