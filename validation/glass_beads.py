#!/usr/bin/python3
"""The glass-bead part of the suite: the 3 mm, 6 mm and mixture beds against measurement, the
published model, Ergun and Eisfeld-Schnitzlein, the evidence about the published velocities,
and the 60 mm flask bulk densities."""
from . import bead_recipe
from .bead_flask import flask, pot_pour_sensitivity
from .bead_porosity import (common_shift_window, flask_gap_sentence, flask_porosity_in_pot, judging_porosity,
                           needed_porosity, velocity_readings, window_sentence)
from .bead_runs import POURS, bead_bed_runs, case_air, pot_bed_name, set_point_flow
from .correlations import eisfeld_schnitzlein, ergun
from .suite_figures import plot_glass, plot_profiles
from .published import BEADS, FLASK_D, PUB, SET_POINT
from .report import check, say, wanted
from .runner import mean_sd, with_sd
from .set_point import set_point_air
from .wet_packing import wet_packing


def glass_beads(R, a):
    full = a.full
    D = 0.140 if full else 0.070
    H = PUB["bed_height_m"] if full else 0.150
    seeds = a.seeds or (3 if full else 1)
    sf = POURS[a.pour]  # validate.py's --pour, checked there
    mu, rho = set_point_air()
    scale = PUB["bed_height_m"]  # every pressure drop is reported over the published bed height
    describe_beds(D, H, full, seeds, sf)
    carried_to_pot = published_velocities(D, mu, rho)
    results = run_beds(R, D, H, seeds, sf)
    summary = beds_table(results, D, mu, rho, scale)
    set_flow = set_point_table(results, summary)
    gas_note(full)
    for s in summary:
        check(f"{s['bed']} at {s['velocity']:.2f} m/s: within 5 % of Ergun at the simulated porosity",
              abs(s["grad"] / s["ergun"] - 1) < 0.05, f"{100 * (s['grad'] / s['ergun'] - 1):+.2f} %")
    bed_order(summary, mu, rho)
    porosity_asked(summary, carried_to_pot, mu, rho, scale)
    for s in summary:
        if s["consistent"] and full:
            check(f"{s['bed']} at {s['velocity']:.2f} m/s: within 10 % of the measured set point",
                  abs(s["grad"] * scale / s["measured"] - 1) < 0.10, f"{100 * (s['grad'] * scale / s['measured'] - 1):+.1f} %")
    if summary:
        plot_glass(summary, results, D, mu, rho, scale)
        plot_profiles(results)
    out = dict(pour_solids_fraction=sf, beds=summary, set_point_flow=set_flow)
    if wanted("flask"):
        out["flask"] = flask(R, a)
    if wanted("pour"):
        out["pot_pour"] = pot_pour_sensitivity(R, a, D, H)
    if wanted("wet"):
        out["wet_packing"] = wet_packing(R, a)
    return out


def describe_beds(D, H, full, seeds, sf):
    """The part's heading and the beds' geometry, material and pour."""
    say("## Glass beads")
    say()
    say(f"Pot {D * 1e3:g} mm (the published D/d = 47 and 24 give 141 and 143 mm; 140 mm taken), bed "
        f"{H * 1e3:g} mm{'' if full else ' (reduced CI geometry; the published beds are 535 mm in a 140 mm pot)'}, "
        f"{seeds} seed(s) per bed. Glass 2500 kg/m3, E = 1e7 Pa; friction and restitution as published "
        "(mixtures: mass-weighted). "
        + (f"Poured at the peer protocol's intensity (batch solids fraction {sf:g}; `--pour gentle` pours at a quarter "
           "of it, the intensity at which the flask beds reach their measured densities)." if sf == bead_recipe.PEER_SOLIDS_FRACTION
           else f"Poured gently (`--pour gentle`: batch solids fraction {sf:g}, a quarter of the peer protocol's, the "
                "intensity at which the flask beds reach their measured densities; see the flask's intensity table)."))
    say()


def published_velocities(D, mu, rho):
    """The published velocities' two readings and the porosity Ergun needs at the self-consistent one;
    returns the measured flask porosities carried to the pot, by bed."""
    say("### The published velocities")
    say()
    readings = velocity_readings()
    of_set = {k: dp / SET_POINT for k, (_, _, dp) in readings.items()}  # Ergun over the set point
    say("Every measured value in the published table is the 1000 mm H2O set point over the 535 mm bed. "
        f"Ergun at the porosities the measured flask densities imply (3 mm: {readings[('3mm', 'as printed')][1]:.3f}, "
        f"6 mm: {readings[('6mm', 'as printed')][1]:.3f}):")
    say()
    say("| bed | reading | velocity (m/s) | Ergun dP (Pa) | / 9806 Pa |")
    say("|---|---|---|---|---|")
    for (bed, reading), (v, eps, dp) in readings.items():
        say(f"| {bed} | {reading} | {v:.2f} | {dp:,.0f} | {of_set[(bed, reading)]:.2f} |")
    say()
    say(f"As printed, the 3 mm bed would need {of_set[('3mm', 'as printed')]:.2f} and the 6 mm bed "
        f"{of_set[('6mm', 'as printed')]:.2f} times the set point: the table is not self-consistent as printed; with "
        f"the two velocities swapped they land at {of_set[('3mm', 'swapped')]:.2f} and {of_set[('6mm', 'swapped')]:.2f} "
        "of it. "
        "The mixtures' velocities (1.30-1.44 m/s) lie between, as either reading allows. The suite runs every bed at "
        "both readings and compares with the measured value only where a reading is self-consistent (Ergun within "
        "25 % of the set point, at the porosity the measured flask density implies for the 3 mm and 6 mm beds; the "
        "mixtures have no measured density, so theirs is judged at their simulated porosity).")
    say()
    say("The porosity at which Ergun makes the set point at the self-consistent (swapped) reading, against the "
        "measured flask porosity and that porosity carried to the pot (Zou & Yu's loose-packing wall term, "
        f"from the {FLASK_D * 1e3:g} mm flask to the {D * 1e3:g} mm pot):")
    say()
    say("| bed | velocity (m/s) | porosity Ergun needs | flask porosity | carried to the pot | needed minus carried |")
    say("|---|---|---|---|---|---|")
    asked, carried_to_pot = {}, {}
    for bed in ("3mm", "6mm"):
        v, eps_flask, _ = readings[(bed, "swapped")]
        need = needed_porosity(v, BEADS[bed]["diameter_m"], mu, rho, SET_POINT, PUB["bed_height_m"])
        carried_to_pot[bed] = flask_porosity_in_pot(bed, D)
        asked[bed] = need - carried_to_pot[bed]
        say(f"| {bed} | {v:.2f} | {need:.4f} | {eps_flask:.4f} | {carried_to_pot[bed]:.4f} | {asked[bed]:+.4f} |")
    say()
    say(f"Filled alike, the two beads' flask densities predict pot beds of the porosities in the fifth column. The "
        f"3 mm row asks for a bed {abs(asked['3mm']):.4f} {'denser' if asked['3mm'] < 0 else 'looser'} than that, the "
        f"6 mm row one {abs(asked['6mm']):.4f} {'denser' if asked['6mm'] < 0 else 'looser'}: read with the flask "
        f"densities, the two rows need fillings {abs(asked['6mm'] - asked['3mm']):.4f} apart in porosity. At these "
        "porosities 0.01 is worth about 10 % of pressure drop. A simulation pours every bed the same way, so it "
        "cannot meet both rows exactly.")
    say()
    return carried_to_pot


def run_beds(R, D, H, seeds, sf):
    """Every wanted bed packed and flowed for each seed, with each seed's (U, flow, JPU) at the set point."""
    beds = [b for b in PUB["glass_beads"]["beds"] if wanted(b["bed"])]
    results = []
    for b in beds:
        x3 = b["mass_fraction_3mm"]
        v_pub = b["velocity_m_s"]
        v_alt = {"3mm": 1.41, "6mm": 2.01}.get(b["bed"], v_pub)
        rows = []
        for seed in range(1, seeds + 1):
            name = pot_bed_name(b["bed"], D, H, seed, sf)
            text = bead_recipe.recipe(x3, D, H, 1000 + seed, solids_fraction=sf)
            rows.append(dict(seed=seed, **bead_bed_runs(R, name, text, D, v_pub, v_alt)))
        # each seed's (U, flow, JPU) at the set point over 535 mm, for both tables below
        results.append(dict(spec=b, v_alt=v_alt, rows=rows, at_set=[set_point_flow(r, D) for r in rows]))
    return results


def beds_table(results, D, mu, rho, scale):
    """The beds' table (mean +- sd over seeds) at each reading of the published velocity; returns one
    summary row per bed and reading."""
    say("### Beds (mean +- sd over seeds)")
    say()
    say("| bed | particles | porosity | U (m/s) | dP sinterbed (Pa) | Ergun at sim. eps | dev | Eisfeld-Schnitzlein | dev "
        "| measured | dev | published DEM-CFD | flow at set point over 535 mm (m3/min) | JPU |")
    say("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    summary = []
    for res in results:
        b = res["spec"]
        eps_m, eps_sd = mean_sd([r["bed"]["porosity"] for r in res["rows"]])
        n_m, _ = mean_sd([r["bed"]["particles"] for r in res["rows"]])
        d32 = res["rows"][0]["bed"]["d32_m"]
        for key, v in (("pub", b["velocity_m_s"]), ("alt", res["v_alt"])):
            if key == "alt" and res["v_alt"] == b["velocity_m_s"]:
                continue
            dps = [r[key]["dp_bed_Pa"] / r[key]["bed_height_m"] for r in res["rows"]]  # Pa/m
            g_m, g_sd = mean_sd(dps)
            mu_c, rho_c = case_air([r[key] for r in res["rows"]])
            e = ergun(v, eps_m, d32, mu_c, rho_c)
            es = eisfeld_schnitzlein(v, eps_m, d32, D, mu_c, rho_c)
            dp_m, dp_sd = g_m * scale, g_sd * scale  # over the published 535 mm bed
            consistent = abs(ergun(v, judging_porosity(b["mass_fraction_3mm"], eps_m), d32, mu, rho)
                             * scale / SET_POINT - 1) < 0.25
            meas = f"{b['measured_Pa']}" if consistent else f"({b['measured_Pa']})"
            dev_meas = f"{100 * (dp_m / b['measured_Pa'] - 1):+.1f} %" if consistent else "n/a (reading not self-consistent)"
            flow_m, _ = mean_sd([x[1] for x in res["at_set"]])
            jpu_m, jpu_sd = mean_sd([x[2] for x in res["at_set"]])
            ns = len(res["rows"])
            say(f"| {b['bed']} | {n_m:,.0f} | {with_sd(eps_m, eps_sd, ns, '.4f')} | {v:.2f}{'' if key == 'pub' else ' (swapped)'} "
                f"| {with_sd(dp_m, dp_sd, ns, ',.0f')} | {e * scale:,.0f} | {100 * (g_m / e - 1):+.1f} % | {es * scale:,.0f} "
                f"| {100 * (g_m / es - 1):+.1f} % | {meas} | {dev_meas} | {b['model_Pa'] if key == 'pub' else ''} "
                f"| {flow_m:.3f} | {with_sd(jpu_m, jpu_sd, ns, '.1f')} |")
            summary.append(dict(bed=b["bed"], reading=key, velocity=v, eps=eps_m, eps_sd=eps_sd, grad=g_m, grad_sd=g_sd,
                                ergun=e, es=es, d32=d32, x3=b["mass_fraction_3mm"], consistent=consistent,
                                measured=b["measured_Pa"], model=b["model_Pa"], jpu=jpu_m))
    say()
    return summary


def set_point_table(results, summary):
    """The velocity at which each bed makes the set point, against the self-consistent published one."""
    say("### Flow at the set point (what the pot grate measures)")
    say()
    say("The air velocity at which each bed's gradient makes 1000 mm H2O over the published 535 mm (the set-point "
        "case runs the bed at its own height, a few mm off 535 mm in the full suite; the velocity is read off a "
        "Forchheimer fit through the "
        "bed's flow cases), against the published velocity where its reading is self-consistent (above); JPU over "
        "535 mm at that flow.")
    say()
    say("| bed | seeds | U at the set point (m/s) | published U (m/s) | dev | flow (m3/min) | JPU |")
    say("|---|---|---|---|---|---|---|")
    set_flow = []
    for res in results:
        b = res["spec"]
        at_set = res["at_set"]
        u_star = [x[0] for x in at_set]
        u_m, u_sd = mean_sd(u_star)
        pub = [x for x in summary if x["bed"] == b["bed"] and x["consistent"]]
        v_meas = pub[0]["velocity"] if pub else None
        flow, jpu = mean_sd([x[1] for x in at_set])[0], mean_sd([x[2] for x in at_set])[0]
        dev = f"{100 * (u_m / v_meas - 1):+.1f} %" if v_meas else "n/a (no self-consistent reading)"
        say(f"| {b['bed']} | {len(u_star)} | {with_sd(u_m, u_sd, len(u_star), '.3f')} "
            f"| {f'{v_meas:.2f}' if v_meas else '-'} | {dev} | {flow:.3f} | {jpu:.1f} |")
        set_flow.append(dict(bed=b["bed"], velocity_at_set_point=u_m, velocity_sd=u_sd, published_velocity=v_meas,
                             flow_m3_per_min=flow, jpu=jpu))
    say()
    return set_flow


def gas_note(full):
    """How the tables' pressure drops and references are evaluated."""
    say(f"Pressure drops are the simulated gradient times the published 535 mm bed height"
        f"{'' if full else ' (the reduced beds are shorter)'}. Ergun and Eisfeld-Schnitzlein are evaluated for the gas "
        "of each flow case (the air sucked in at ambient pressure, at its mean bed pressure: 1.15 kg/m3 at the set "
        "point); the judgement of the published velocities and the curves of the plot take the set point's air. Eisfeld-Schnitzlein sits below Ergun at these particle "
        "Reynolds numbers (Re_p 200-800) because its inertial coefficient (A_w / B_w, with B_w = "
        "(1.15 (d/D)^2 + 0.87)^2, about 1/0.87^2) replaces Ergun's 1.75 by about 1.3 and its wall factor A_w lowers the resistance near the wall; the "
        "Gidaspow drag of the solver is Ergun's equation in its dense branch, so sinterbed follows Ergun.")
    say()


def bed_order(summary, mu, rho):
    """The beds' order at one common velocity: the one-size beds by size, the mixtures as measured."""
    # Ordering at one common velocity. Not "the larger the 3 mm share, the higher the drop": a binary
    # mixture packs denser than either bead, so the 75/25 bed can be as resistant as the 3 mm one or
    # more, and the measured velocities at the set point say it is under both readings of the table
    # (1.30 m/s against 2.01 or 1.41). What is asserted: the one-size beds by size (3 mm above 6 mm at
    # nearly equal porosity), and the mixtures in their measured order (set-point velocities 1.30 <
    # 1.34 < 1.44 m/s for 75/25, 50/50, 25/75: the same under either reading).
    common = [s for s in summary if s["reading"] == "pub"]
    at = 1.41
    by_x = sorted(common, key=lambda s: s["x3"])
    scaled = {s["bed"]: s["grad"] * ergun(at, s["eps"], s["d32"], mu, rho) / s["ergun"] for s in by_x}
    if len(by_x) == len(PUB["glass_beads"]["beds"]):
        listing = ", ".join(f"{s['bed']}: {scaled[s['bed']]:,.0f} Pa/m" for s in by_x)
        check("one-size bead beds ordered: the 3 mm bed's pressure gradient at 1.41 m/s above the 6 mm bed's",
              scaled["3mm"] > scaled["6mm"], listing)
        mixtures = sorted((s for s in by_x if 0 < s["x3"] < 1), key=lambda s: s["velocity"])
        check("mixture beds in their measured order: the lower the published set-point velocity, the higher the "
              "pressure gradient at 1.41 m/s (" + " > ".join(f"{s['bed']} ({s['velocity']:.2f} m/s)" for s in mixtures) + ")",
              all(scaled[a["bed"]] > scaled[b["bed"]] for a, b in zip(mixtures, mixtures[1:])), listing)
        by_bed = {s["bed"]: s for s in by_x}
        e75, e3 = by_bed["75/25"], by_bed["3mm"]
        say(f"At 1.41 m/s (each bed's gradient scaled by Ergun's velocity dependence): {listing}. A binary mixture packs "
            f"denser than either bead (75/25: porosity {e75['eps']:.4f}, d32 {e75['d32'] * 1e3:.2f} mm; 3 mm: "
            f"{e3['eps']:.4f}, {e3['d32'] * 1e3:.2f} mm), which offsets its larger Sauter diameter: the 75/25 bed's "
            f"gradient is {100 * (scaled['75/25'] / scaled['3mm'] - 1):+.1f} % from the 3 mm bed's: the 3 mm share alone "
            "does not order the beds. The measured set-point velocities put the 75/25 bed above the 3 mm one under both "
            "readings of the table (1.30 m/s against 2.01 or 1.41).")
        say()


def porosity_asked(summary, carried_to_pot, mu, rho, scale):
    """The porosity each self-consistent measured value asks for, and whether one filling alike for
    every bed could meet them all."""
    judged = [s for s in summary if s["consistent"]]
    if judged:
        say("#### The porosity each measured value asks for")
        say()
        say("The porosity at which Ergun (the bed's sampled d32, the set point's air) makes the measured 9806 Pa "
            "at the bed's self-consistent velocity, against the simulated porosity: the change is how far the bed's "
            "porosity would have to move for Ergun to meet the measured value (negative: denser), the window the "
            "changes that bring it within 10 %.")
        say()
        say("| bed | U (m/s) | d32 (mm) | simulated porosity | porosity Ergun needs | change | changes within 10 % |")
        say("|---|---|---|---|---|---|---|")
        low, high, windows = common_shift_window(judged, mu, rho, scale)
        off_ergun = 100 * max(abs(s["grad"] / s["ergun"] - 1) for s in judged)
        needed = {}
        for s in judged:
            need = needed[s["bed"]] = needed_porosity(s["velocity"], s["d32"], mu, rho, s["measured"], scale)
            w = windows[s["bed"]]
            say(f"| {s['bed']} | {s['velocity']:.2f} | {s['d32'] * 1e3:.2f} | {s['eps']:.4f} | {need:.4f} "
                f"| {need - s['eps']:+.4f} | {w[0]:+.4f} to {w[1]:+.4f} |")
        say()
        say(window_sentence(low, high, windows, off_ergun))
        say()
        simulated = {s["bed"]: s["eps"] for s in judged if s["bed"] in ("3mm", "6mm")}
        if len(simulated) == 2:
            # the table's own needed porosities, so the sentence's changes are the ones printed above it
            say(flask_gap_sentence(simulated, carried_to_pot, needed))
            say()
