#!/usr/bin/python3
"""The base-case sinter mixture's one-at-a-time studies: Young's modulus (two normal laws),
adhesion force fraction, full versus truncated size distribution; each point beside the
published prediction."""
import math

from .base_case_runs import run_base_case, run_stats
from .correlations import air, ergun
from .suite_figures import plot_sweep
from .published import PUB
from .report import check, named, say, wanted
from .runner import mean_sd, with_sd
from .trend_stats import falls_with

# The size-distribution study's settle: what is still faster than 0.5 m/s may carry up to this
# share of the bed's mass. A fine falling through the pores after the skeleton has stopped would
# otherwise hold every full-distribution settle to its max_time (1.2 s: about an hour of the
# 70 x 200 mm column on two cores); 1e-5 of that bed is 13 mg, one 2.3 mm granule. Both
# distributions settle by the same rule.
PSD_FAST_MASS = 1e-5

# The two normal laws of the E study. The elastic one is the default of `sinterbed run`; the
# hysteretic one (Rocky's first normal model) keeps the pour's impact dents, which is what moves
# the porosity with E. Its stiff unloading branch (K/e^2, e = 0.1) needs a 12x smaller time step,
# so it runs with the size distribution cut at 1 mm (the smallest granule sets the step: 2.2x,
# and half the granules; the 0.5-1 mm class is 1.2 % of the mass), in the reduced suite on one
# seed at the ends of the published range. Measured in the 50 x 80 mm column, seed 1: cut 0.5
# and 1 mm give 461 / 412 Pa at 1e5 Pa and 260 / 205 Pa at 1e6 Pa (packs 639 s / 179 s at 1e5).
# reduced: whether the reduced (CI) suite runs the law. It asserts on the hysteretic law only, so
# the elastic law, shown beside it for contrast, runs in the full suite only (in the reduced
# column its four runs, two seeds at each end, took 1,387 s of the 2 GHz Zen 1 host).
YOUNG_LAWS = (
    dict(law="linear-size", label="elastic (linear-size)", tag="", cut=0.5, reduced=False, part="young-elastic"),
    dict(law="linear-hysteretic", label="hysteretic (Walton-Braun)", tag="hyst_", cut=1.0, reduced=True,
         part="young-hysteretic"),
)
# `--only young` runs both laws; `--only young-elastic` or `young-hysteretic` one of them (so that more
# seeds of one law do not force those of the other: two seeds of the elastic law's six points are
# about 8 h of the 2-core host).


def young_sweeps(R, full, seeds, D, H):
    bc = PUB["base_case"]
    say()
    say("### Young's modulus (force fraction 0.1)")
    say()
    say("Two normal laws, both with the stiffness Rocky takes from E and the particle size (K = E r for two equal "
        "granules). **Elastic** (`linear-size`, spring and dashpot): the bed keeps only its static overlaps, weight / K. "
        "**Hysteretic** (`linear-hysteretic`, Walton-Braun: unloading stiffness K/e^2, plastic overlap (1 - e^2) of the "
        "deepest one): the bed keeps the dents of the pour's impacts, v sqrt(m*/K), which grow as E^-1/2.")
    say()
    say("| law | PSD cut (mm) | E (Pa) | granules | porosity | mean overlap (% of d) | dP (Pa) | dP per seed (Pa) "
        "| pack (s) | published granules | published dP (Pa) |")
    say("|---|---|---|---|---|---|---|---|---|---|---|")
    E_all = [p["E_Pa"] for p in bc["young_modulus_sweep"]]
    out, series = {}, []
    laws = [spec for spec in YOUNG_LAWS if (full or spec["reduced"]) and (wanted("young") or named(spec["part"]))]
    for spec in laws:
        cut = spec["cut"]
        # Reduced: the ends of the published range only; the hysteretic law's fall between them
        # (-46 % in the 50 x 80 mm column, seed 1) is far above the seed-to-seed sd of the
        # elastic law's dP there (217 +- 15 Pa, 7 %, seeds 1-2 at 1e5 Pa).
        E_points = E_all if full else [1.0e5, 1.0e6]
        rows = []
        for E in E_points:
            runs = [run_base_case(R, f"{spec['tag']}c{cut:g}_E{E:g}_s{s}" if spec["tag"] else f"E{E:g}_s{s}", E=E,
                                  seed=s, D=D, H=H, cut=cut, law=spec["law"]) for s in range(1, seeds + 1)]
            st = run_stats(runs)
            n, eps, dp, per_seed = st["n"], st["eps"], st["dp"], st["per_seed"]
            ov = mean_sd([100 * r["bed"].get("overlap_mean_of_d", float("nan")) for r in runs])[0]
            pack = mean_sd([r["seconds"].get("pack_seconds", 0) for r in runs])[0]
            pub = next((p for p in bc["young_modulus_sweep"] if abs(p["E_Pa"] / E - 1) < 1e-6), None)
            k = len(runs)
            say(f"| {spec['label']} | {cut:g} | {E:.3g} | {with_sd(*n, k, ',.0f')} | {with_sd(*eps, k, '.4f')} "
                f"| {ov:.2f} | {with_sd(*dp, k, ',.0f')} | {' / '.join(f'{x:.0f}' for x in per_seed)} | {pack:.0f} "
                f"| {pub['granules'] if pub else ''} | {pub['model_Pa'] if pub else ''} |")
            rows.append(dict(E=E, n=n[0], n_sd=n[1], eps=eps[0], dp=dp[0], dp_sd=dp[1], per_seed=per_seed,
                             n_per_seed=[r["bed"]["particles"] for r in runs]))
        out[spec["law"]] = rows
        fit = falls_with([r["E"] for r in rows], [r["n_per_seed"] for r in rows])[1] if seeds > 1 else None
        series.append((spec["label"] + f", cut {cut:g} mm",
                       [(r["E"], r["dp"], r["dp_sd"], r["n"], r["n_sd"]) for r in rows], fit))
    say()
    plot_sweep("calibration_young.png", "Young's modulus (Pa)", True, series,
               [(p["E_Pa"], p["model_Pa"], p["granules"]) for p in bc["young_modulus_sweep"]], 1.0e5, D, H)
    pub = bc["young_modulus_sweep"]
    pub_fall = pub[-1]["model_Pa"] / pub[0]["model_Pa"] - 1
    if not full:
        say("- Reduced suite: the hysteretic law only (its checks below); the elastic law runs with `--full`.")
    for spec in laws:
        rows = out[spec["law"]]
        fall = rows[-1]["dp"] / rows[0]["dp"] - 1
        say(f"- {spec['label']}: dP {fall:+.0%} from {rows[0]['E']:.3g} to {rows[-1]['E']:.3g} Pa, granules "
            f"{rows[-1]['n'] / rows[0]['n'] - 1:+.1%}, porosity {rows[0]['eps']:.4f} -> {rows[-1]['eps']:.4f} "
            f"(published model: dP {pub_fall:+.0%}, granules {pub[-1]['granules'] / pub[0]['granules'] - 1:+.1%})")
    # The assertions are on the law that carries the published mechanism; the elastic law is
    # shown beside it (its fall is a few %, below one seed's scatter between neighbouring points).
    if "linear-hysteretic" not in out:
        return out
    rows = out["linear-hysteretic"]
    falls = all(b["dp"] < a_["dp"] for a_, b in zip(rows, rows[1:])) and all(
        all(y < x for x, y in zip(a_["per_seed"], b["per_seed"])) for a_, b in zip(rows, rows[1:]))
    check("hysteretic law: pressure drop falls monotonically with Young's modulus, in the mean and for every seed",
          falls, ", ".join(f"{r['E']:.3g} Pa: {r['dp']:,.0f} Pa" for r in rows))
    count_trend_check(rows, pub)
    return out


def count_trend_check(rows, pub):
    """The granule count against the published trend (a fall with E), told apart from the seed
    scatter: validation/trend_stats.py says why the steps' signs alone cannot carry it."""
    E = [r["E"] for r in rows]
    counts = [r["n_per_seed"] for r in rows]
    ok, fit, steps = falls_with(E, counts)
    detail = ", ".join(with_sd(r["n"], r["n_sd"], len(r["n_per_seed"]), ",.0f") for r in rows)
    if fit is not None and len(counts[0]) > 1:
        level = fit["intercept"] + fit["slope"] * math.log(E[0])  # the fit at the first point, as published
        decade = fit["slope"] * math.log(10)
        pub_decade = pub[-1]["granules"] / pub[0]["granules"] - 1
        detail += (f"; slope {fit['slope']:,.0f} granules per e-fold of E, 95 % interval "
                   f"[{fit['lower']:,.0f}, {fit['upper']:,.0f}] ({fit['dof']} dof), {decade / level:+.1%} per decade of the fit at {E[0]:.3g} Pa "
                   f"(published {pub_decade:+.1%} from {pub[0]['E_Pa']:.3g} to {pub[-1]['E_Pa']:.3g} Pa); steps "
                   + ", ".join(f"{s['rise']:+,.0f} (rise allowed {s['limit']:,.0f})" for s in steps))
    else:
        detail += "; one seed: no step may rise"
    check("hysteretic law: granule count falls with Young's modulus (published trend): slope below zero and "
          "no step rising beyond the seed scatter", ok, detail)


def calibration(R, a):
    full = a.full
    D, H = (0.070, 0.200) if full else (0.050, 0.080)
    seeds = a.seeds or (2 if full else 1)
    bc = PUB["base_case"]
    say("## Base-case sinter mixture")
    say()
    say(f"Column {D * 1e3:g} x {H * 1e3:g} mm{'' if full else ' (reduced CI column; published 70 x 200 mm)'}, "
        f"air at {bc['velocity_m_s']} m/s, {seeds} seed(s). Contact (the elastic law unless a table says otherwise): "
        "linear spring, stiffness from E and the particle "
        "size as Rocky computes it (each granule a spring E d, the two in series: kn = E r for two equal granules of "
        "radius r, 210 N/m for two 4 mm granules at 1.05e5 Pa), restitution 0.1, friction 1.0, constant-torque rolling "
        "resistance 0.15, adhesion F = f m_min g within 0.1 mm.")
    say()
    sweeps = {}
    say("Pressure drops are scaled to the fill height (gradient x fill height), as the pot is filled to its rim: "
        "a poured bed of 10 mm granules ends a few mm off it, seed by seed.")
    if wanted("young") or named("young-elastic") or named("young-hysteretic"):
        sweeps["E"] = young_sweeps(R, full, seeds, D, H)
    if full and wanted("force-fraction"):
        sweeps["force_fraction"] = force_fraction_sweep(R, seeds, D, H)
    if not wanted("psd"):
        return sweeps
    if not full and not named("psd"):
        # The full distribution's fines (0.125 mm, a quarter of the truncated bed's smallest size)
        # set a 4x smaller time step (7.0e-6 s against 2.8e-5 s) over 3.3x the particles: one such
        # pack of the 50 x 80 mm column takes 11 min on the Zen 5 host and 37 min on the Zen 1
        # one (seed 1: 2,230 s), against 3 min for a truncated one; two
        # seeds of it are more than the whole CI budget leaves. So the reduced suite runs it only
        # when asked for by name (`--only psd`), and the full suite always.
        say()
        say("The full versus truncated size distribution runs with `--full`, or in this column with `--only psd`: "
            "a full-distribution pack of even the reduced column takes over half an hour on one core of a slow host.")
        return sweeps
    sweeps["psd"] = psd_study(R, seeds, D, H)
    return sweeps


def force_fraction_sweep(R, seeds, D, H):
    """The adhesion force-fraction sweep at E 1.05e5 Pa beside the published drops: rows (fraction, dP, sd, granules)."""
    bc = PUB["base_case"]
    say()
    say("### Adhesion force fraction (E 1.05e5 Pa)")
    say()
    say("| force fraction | granules | porosity | dP (Pa) | published dP (Pa) |")
    say("|---|---|---|---|---|")
    ff_rows = []
    for p in bc["force_fraction_sweep"]:
        runs = [run_base_case(R, f"ff{p['force_fraction']:g}_s{s}", ff=p["force_fraction"], seed=s, D=D, H=H)
                for s in range(1, seeds + 1)]
        st = run_stats(runs)
        n, eps, dp = st["n"], st["eps"], st["dp"]
        say(f"| {p['force_fraction']:g} | {n[0]:,.0f} | {with_sd(*eps, len(runs), '.4f')} | {with_sd(*dp, len(runs), ',.0f')} "
            f"| {p['model_Pa']:,} |")
        ff_rows.append((p["force_fraction"], dp[0], dp[1], n[0]))
    plot_sweep("calibration_force_fraction.png", "adhesion force fraction", False, [("elastic (linear-size)", ff_rows)],
               [(p["force_fraction"], p["model_Pa"], None) for p in bc["force_fraction_sweep"]], 0.1, D, H)
    return ff_rows


def psd_study(R, seeds, D, H):
    """The full against the truncated size distribution at E 1.05e5 Pa, with Ergun's expectation of the change."""
    bc = PUB["base_case"]
    say()
    say("### Full versus truncated size distribution (E 1.05e5 Pa)")

    say()
    say("The full distribution's 0.125-0.25 mm fines (1/80 of the top size) cannot be carried by a spring of "
        "stiffness E d at E ~ 1e5 Pa: a fine caught between two 10 mm granules meeting at 1.6 m/s is squashed "
        "through (their overlap, v sqrt(m*/k) ~ 1 mm, is 16 fine radii); without a model for it the 50 x 80 mm "
        "column blew up 0.45 s into the pour. A fine whose centre reaches a granule 4x its size or more joins it "
        "(mass, volume, momentum conserved; dem/README.md \"Embedded fines\"), in both runs alike.")
    say()
    say("Both settles end when the kinetic energy is down and what is still faster than 0.5 m/s carries at most "
        f"{PSD_FAST_MASS:g} of the bed's mass: the full distribution's free fines go on falling through the pores "
        "for as long as a settle lasts, after the bed itself has stopped (dem/README.md, \"Fines still falling when "
        "the bed has come to rest\").")
    say()
    psd = {}
    for label, cut in (("truncated 0.5-10 mm", 0.5), ("full", 0.0)):
        runs = [run_base_case(R, f"psd{cut:g}_s{s}", cut=cut, seed=s, D=D, H=H, fast_mass=PSD_FAST_MASS)
                for s in range(1, seeds + 1)]
        st = run_stats(runs)
        psd[label] = dict(n=st["n"][0], eps=st["eps"][0], dp=st["dp"][0], dp_sd=st["dp"][1], per_seed=st["per_seed"],
                          embedded=mean_sd([r["bed"].get("embedded_fines", 0) for r in runs])[0],
                          embedded_g=mean_sd([1e3 * r["bed"].get("embedded_fines_mass_kg", 0) for r in runs])[0],
                          d32=mean_sd([1e3 * r["bed"]["sauter_mean_sampled_m"] for r in runs])[0],
                          pack=mean_sd([r["seconds"].get("pack_seconds", 0) for r in runs])[0], seeds=len(runs))
    say("| PSD | granules | fines embedded (g) | sampled d32 (mm) | porosity | dP (Pa) | dP per seed (Pa) | pack time (s) "
        "| published granules | published dP (Pa) |")
    say("|---|---|---|---|---|---|---|---|---|---|")
    for label, v in psd.items():
        pub = next(p for p in bc["psd"] if (p["cut_m"] > 0) == ("truncated" in label))
        say(f"| {label} | {v['n']:,.0f} | {v['embedded']:,.0f} ({v['embedded_g']:.3g}) | {v['d32']:.3f} | {v['eps']:.4f} "
            f"| {with_sd(v['dp'], v['dp_sd'], v['seeds'], ',.0f')} | {', '.join(f'{x:.0f}' for x in v['per_seed'])} | {v['pack']:.0f} "
            f"| {pub['granules']:,} | {pub['model_Pa']:,} |")
    t, f_ = psd["truncated 0.5-10 mm"], psd["full"]
    mu, rho = air()
    u = PUB["base_case"]["velocity_m_s"]
    e_ratio = ergun(u, f_["eps"], 1e-3 * f_["d32"], mu, rho) / ergun(u, t["eps"], 1e-3 * t["d32"], mu, rho)
    say()
    # The direction of each change is read from the runs, not assumed: with one seed the sampled
    # Sauter mean of the full distribution has come out above the truncated one's.
    def lower_or_higher(full, truncated):
        return "lower" if full < truncated else "higher" if full > truncated else "the same"
    say(f"With the full distribution the porosity is {lower_or_higher(f_['eps'], t['eps'])} "
        f"({f_['eps']:.4f} vs {t['eps']:.4f}) and the sampled Sauter mean {lower_or_higher(f_['d32'], t['d32'])} "
        f"({f_['d32']:.3f} vs {t['d32']:.3f} mm) than with the truncated one; Ergun at those porosities and diameters "
        f"predicts {100 * (e_ratio - 1):+.1f} %. {f_['embedded']:,.0f} fines per bed ({f_['embedded_g']:.3g} g; the "
        f"sizes below 0.5 mm are 0.26 % of the mass) joined a larger granule. Published: +10.1 % (11,481 vs 10,430 Pa).")
    check("the full size distribution raises the pressure drop over the truncated one (published +10 %)",
          f_["dp"] > t["dp"], f"{100 * (f_['dp'] / t['dp'] - 1):+.1f} %")
    return psd
