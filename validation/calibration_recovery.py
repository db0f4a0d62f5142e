#!/usr/bin/python3
"""The calibration command run backwards: does `sinterbed calibrate` recover a known Young's
modulus from the pressure drop computed with it?"""

from .base_case_runs import base_case_recipe, run_base_case, run_stats
from .report import check, say


def recovery(R, a):
    """The calibration command run backwards: a pressure drop computed at a known E, then
    `sinterbed calibrate` asked for the E that gives it, with the same seeds."""
    # The hysteretic law: with the elastic one dP moves by a few % over the decade, below the
    # seed scatter, and no pressure drop identifies E (measured: E = 7.9e5 +- 1.5e6 Pa for a
    # truth of 3e5). Cut at 1 mm as the reduced E study, for its time step.
    D, H, E_true, seeds, law, cut = 0.050, 0.080, 3.0e5, a.seeds or 2, "linear-hysteretic", 1.0
    say()
    say("### Calibration recovers a known Young's modulus")
    say()
    say(f"Hysteretic law (`{law}`), size distribution cut at {cut:g} mm.")
    say()
    truth = [run_base_case(R, f"hyst_c{cut:g}_E{E_true:g}_s{s}", E=E_true, seed=s, D=D, H=H, law=law, cut=cut)
             for s in range(1, seeds + 1)]
    target, target_sd = run_stats(truth)["dp"]
    base = base_case_recipe(R, "recovery_base", seed=1, D=D, H=H, law=law, cut=cut)
    c = R.calibration("recovery", base, ["--target-dp-pa", f"{target:.6g}", "--range", "1e5", "1e6", "--seeds", seeds])
    if c["status"] == "not bracketed":
        say(f"Column {D * 1e3:g} x {H * 1e3:g} mm, seeds 1-{seeds}. Truth: E = {E_true:.3g} Pa gives dP = {target:.1f} +- "
            f"{target_sd:.1f} Pa. `sinterbed calibrate` refused: {c['message']}.")
        check("calibration recovers the known Young's modulus within the seed spread, with an uncertainty below "
              "half of it", False, "the truth's pressure drop is not bracketed by the range ends: dP(E) is not "
              "monotonic at this seed scatter")
        return dict(truth=E_true, target=target, target_sd=target_sd, calibration=c)
    say(f"Column {D * 1e3:g} x {H * 1e3:g} mm, seeds 1-{seeds}. Truth: E = {E_true:.3g} Pa gives dP = {target:.1f} +- "
        f"{target_sd:.1f} Pa. `sinterbed calibrate --target-dp-pa {target:.1f} --range 1e5 1e6 --seeds {seeds}` "
        f"({len(c['evaluations'])} evaluations, {c['status']}):")
    say()
    say("| E (Pa) | dP mean (Pa) | sd over seeds |")
    say("|---|---|---|")
    for e in c["evaluations"]:
        say(f"| {e['value']:.4g} | {e['mean']:.1f} | {e['sd']:.1f} |")
    say()
    say(f"Recovered E = {c['value']:.3g} +- {c['sd']:.2g} Pa (d ln dP / d ln E = {c['log_slope']:.3f}); truth {E_true:.3g} Pa. "
        "The uncertainty is the seed spread of the pressure drop through that slope: the flatter dP(E), the less one "
        "pressure drop identifies E.")
    # A recovery only counts when the answer is informative: an uncertainty as wide as the
    # search range would "recover" any E.
    informative = c["sd"] < 0.5 * E_true
    check("calibration recovers the known Young's modulus within the seed spread, with an uncertainty below "
          "half of it", informative and abs(c["value"] - E_true) <= c["sd"],
          f"{c['value']:.3g} +- {c['sd']:.2g} Pa vs {E_true:.3g} Pa"
          + ("" if informative else " (the seed spread through a flat dP(E) makes E unidentifiable here)"))
    return dict(truth=E_true, target=target, target_sd=target_sd, calibration=c)
