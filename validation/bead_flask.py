#!/usr/bin/python3
"""What the unknown filling of the glass beads does: the 60 mm flask's bulk densities against the
measured ones and against the pour's intensity, and the 6 mm pot bed poured at two intensities."""
from . import bead_recipe
from .bead_recipe import RHO as GLASS_RHO
from .bead_runs import (GENTLE_SOLIDS_FRACTION, INTENSITY_FULL, INTENSITY_REDUCED, POURS, bead_bed_runs, case_air,
                       flask_bed_name, pot_bed_name, set_point_flow)
from .correlations import dixon, ergun, zou_yu_dense, zou_yu_loose
from .suite_figures import plot_pour_intensity
from .published import BEADS, FLASK_D, PUB, flask_porosity
from .report import check, say


def pot_pour_sensitivity(R, a, D, H):
    """What the unknown filling does to a pot bed's pressure drop: the 6 mm bed (seed 1) poured at the
    peer's intensity and at a quarter of it (the intensity at which the flask beds reach their measured
    density), each at both readings of the published velocity. Ergun at each bed's porosity is the
    independent expectation of the change."""
    say()
    say("### The pot bed against the pour's intensity (6 mm beads, seed 1)")
    say()
    say("| pour | deposition flux (kg/m2/s) | particles | porosity (core) | U (m/s) | dP (Pa) | Ergun | dev "
        "| measured | flow at set point over 535 mm (m3/min) | JPU |")
    say("|---|---|---|---|---|---|---|---|---|---|---|")
    x3, scale = 0.0, PUB["bed_height_m"]
    measured = next(b["measured_Pa"] for b in PUB["glass_beads"]["beds"] if b["bed"] == "6mm")
    grads, rows = {}, []
    for sf in (bead_recipe.PEER_SOLIDS_FRACTION, GENTLE_SOLIDS_FRACTION):
        peer = sf == bead_recipe.PEER_SOLIDS_FRACTION
        text = bead_recipe.recipe(x3, D, H, 1001, solids_fraction=sf)
        runs = bead_bed_runs(R, pot_bed_name("6mm", D, H, 1, sf), text, D, 1.41, 2.01)
        bed, flux = runs["bed"], bead_recipe.deposition_flux(text)
        _, set_flow_m3, set_jpu = set_point_flow(runs, D)
        for v, s in ((1.41, runs["pub"]), (2.01, runs["alt"])):
            g = s["dp_bed_Pa"] / s["bed_height_m"]
            e = ergun(v, bed["porosity"], bed["d32_m"], *case_air([s]))
            grads[(sf, v)] = (g, e)
            rows.append(dict(solids_fraction=sf, deposition_flux_kg_m2_s=flux,
                             particles=bed["particles"], porosity=bed["porosity"], porosity_core=bed["porosity_core"],
                             velocity_m_s=v, dp_Pa=g * scale, ergun_Pa=e * scale,
                             set_point_flow_m3_per_min=set_flow_m3, jpu=set_jpu))
            say(f"| {'peer' if peer else 'a quarter'} ({sf:g}) | {flux:.0f} "
                f"| {bed['particles']:,} | {bed['porosity']:.4f} ({bed['porosity_core']:.4f}) | {v:.2f} "
                f"| {g * scale:,.0f} | {e * scale:,.0f} | {100 * (g / e - 1):+.1f} % | {measured} "
                f"| {set_flow_m3:.3f} | {set_jpu:.1f} |")
    say()
    say("Pressure drops over the published 535 mm bed height. The measured value is the set point; at 1.41 m/s (the "
        "velocity as printed) the 6 mm reading is not self-consistent (above).")
    say()
    for v in (1.41, 2.01):
        (g1, e1), (g2, e2) = grads[(bead_recipe.PEER_SOLIDS_FRACTION, v)], grads[(GENTLE_SOLIDS_FRACTION, v)]
        check(f"6 mm pot bed at {v:.2f} m/s: the gentler pour's pressure rise follows Ergun's within 3 %",
              abs((g2 / g1) / (e2 / e1) - 1) < 0.03,
              f"sinterbed x{g2 / g1:.3f}, Ergun x{e2 / e1:.3f} at the two porosities")
    return rows


def flask(R, a):
    say()
    say("### Flask bulk density (60 mm flask)")
    say()
    say("| beads | particles | D/d | porosity | bulk density (kg/m3) | measured | dev | porosity the measurement implies "
        "| Zou-Yu loose (poured) | Zou-Yu dense (vibrated) | Dixon |")
    say("|---|---|---|---|---|---|---|---|---|---|---|")
    H, D = (0.150 if a.full else 0.060), FLASK_D
    sf = POURS[a.pour]  # the pour of this report's pot beds
    below_loose, below_dixon, devs, rows, peer_beds = [], [], [], [], {}
    for bed, x3 in (("3mm", 1.0), ("6mm", 0.0)):
        _, b = R.pack(flask_bed_name(bed, H, bead_recipe.PEER_SOLIDS_FRACTION), bead_recipe.recipe(x3, D, H, 77))
        peer_beds[bed] = b
        bulk, meas = (1 - b["porosity"]) * GLASS_RHO, BEADS[bed]["bulk_density_kg_m3"]
        x, implied = BEADS[bed]["diameter_m"] / D, flask_porosity(bed, GLASS_RHO)
        loose, dixon_ = zou_yu_loose(x), dixon(x)
        below_loose.append(loose - implied)
        below_dixon.append(dixon_ - implied)
        devs.append((bed, bulk / meas - 1))
        rows.append(dict(beads=bed, particles=b["particles"], porosity=b["porosity"], bulk_density_kg_m3=bulk,
                         measured_kg_m3=meas))
        say(f"| {bed} | {b['particles']:,} | {1 / x:.1f} | {b['porosity']:.4f} | {bulk:.0f} | {meas} "
            f"| {100 * devs[-1][1]:+.1f} % | {implied:.3f} | {loose:.3f} | {zou_yu_dense(x):.3f} | {dixon_:.3f} |")
    say()
    say("Bulk density = (1 - overall porosity) x 2500 kg/m3 (glass density assumed, the published one is garbled)."
        + ("" if a.full else " Reduced: 60 mm tall beds (their loose top and bottom layers weigh more)."))
    say()
    def span(v):
        lo, hi = f"{min(v):.3f}", f"{max(v):.3f}"
        return lo if lo == hi else f"{lo}-{hi}"
    say("At 2500 kg/m3 the measured densities imply porosities between Zou & Yu's loose (poured) and dense "
        f"(vibrated) packings at the flask's D/d, {span(below_loose)} below the loose one and {span(below_dixon)} "
        "below Dixon's: the flask was filled denser than a loose pour (its filling is not published). The peer protocol's "
        "pour follows the loose-packing correlations (dem/README.md, packing study), so its flask beds come out that much "
        "lighter (2 % of the density is 0.012 in porosity); a gentler pour fills them denser (next table).")
    if a.full and sf == bead_recipe.PEER_SOLIDS_FRACTION:
        say()
        for bed, dev in devs:
            check(f"flask {bed}: within 2 % of the measured bulk density", abs(dev) < 0.02, f"{100 * dev:+.1f} %")
    elif a.full:
        # The bulk-density check belongs to the pour the suite's beds are poured with: with --pour
        # gentle it is judged on the flask beds poured at a quarter of the peer's intensity (next table).
        say()
        say("The pot beds of this report are poured gently, so the flask's bulk-density check is judged on the flask "
            "beds poured the same way (next table); the peer-intensity beds above are the study's reference point.")
    return dict(peer_pour=rows, intensity=pour_intensity(R, a, H, D, peer_beds))


def pour_intensity(R, a, H, D, peer_beds):
    """Flask bulk density against the pour's deposition intensity. The filling of the measured
    flasks is not published, and a poured bed's density depends on how fast it is filled: beads that
    land one at a time find a low place before the next layer buries them, a dense cloud of them
    does not (the deposition-intensity effect known from the pluviation of sands). peer_beds: the
    flask beds above (bed summaries by bead), which are this study's peer-intensity points."""
    fractions = INTENSITY_FULL if a.full else INTENSITY_REDUCED
    beds = (("3mm", 1.0), ("6mm", 0.0)) if a.full else (("6mm", 0.0),)
    say()
    say("### Flask bulk density against the pour's intensity")
    say()
    say("| beads | batch solids fraction | deposition flux (kg/m2/s) | particles | porosity | core | bulk density "
        "(kg/m3) | measured | dev |")
    say("|---|---|---|---|---|---|---|---|---|")
    rows = []
    for bed, x3 in beds:
        meas = BEADS[bed]["bulk_density_kg_m3"]
        for sf in fractions:
            text = bead_recipe.recipe(x3, D, H, 77, solids_fraction=sf)
            peer = sf == bead_recipe.PEER_SOLIDS_FRACTION
            b = peer_beds[bed] if peer else R.pack(flask_bed_name(bed, H, sf), text)[1]
            flux, bulk = bead_recipe.deposition_flux(text), (1 - b["porosity"]) * GLASS_RHO
            rows.append(dict(beads=bed, solids_fraction=sf, deposition_flux_kg_m2_s=flux, particles=b["particles"],
                             porosity=b["porosity"], porosity_core=b["porosity_core"], bulk_density_kg_m3=bulk,
                             measured_kg_m3=meas))
            say(f"| {bed} | {sf:g}{' (peer)' if peer else ''} | {flux:.0f} "
                f"| {b['particles']:,} | {b['porosity']:.4f} | {b['porosity_core']:.4f} | {bulk:.0f} | {meas} "
                f"| {100 * (bulk / meas - 1):+.1f} % |")
    say()
    say("Every bed is poured as the flask beds above, with only the batches' solids fraction changed: the release "
        "height, speed and the zone are the same, so the flux through the zone is the one thing that varies. The "
        "suite's pot beds are poured at " + ("the peer's intensity." if POURS[a.pour] == bead_recipe.PEER_SOLIDS_FRACTION
                                             else "a quarter of the peer's intensity."))
    say()
    for bed, _ in beds:
        at = {r["solids_fraction"]: r for r in rows if r["beads"] == bed}
        peer, quarter = at[bead_recipe.PEER_SOLIDS_FRACTION], at[GENTLE_SOLIDS_FRACTION]
        check(f"flask {bed}: a quarter of the peer's pour intensity packs denser",
              quarter["porosity"] < peer["porosity"],
              f"porosity {peer['porosity']:.4f} at {peer['deposition_flux_kg_m2_s']:.0f} kg/m2/s, "
              f"{quarter['porosity']:.4f} at {quarter['deposition_flux_kg_m2_s']:.0f}")
        if a.full:
            dev = quarter["bulk_density_kg_m3"] / quarter["measured_kg_m3"] - 1
            check(f"flask {bed} poured at a quarter of the peer's intensity: within 2 % of the measured bulk density",
                  abs(dev) < 0.02, f"{100 * dev:+.1f} %")
    plot_pour_intensity(rows)
    return rows
