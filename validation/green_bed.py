#!/usr/bin/python3
"""The green base-case bed calibrated in the pot's own height: the plastic contact, Macdonald's
rough-particle Ergun constants, and the granules' sphericity fitted to the measured pot."""

from .base_case_runs import base_case_recipe
from .calibration_parameters import PARAMETERS
from .published import PUB
from .report import check, say


def green_bed(R, a):
    """`sinterbed calibrate --parameter sphericity` on the base case packed with the hysteretic
    law in a 70 mm x 535 mm column, against the measured 9,806 Pa at 0.68 m/s over 535 mm."""
    # Cut at 1 mm: 1.2 % of the mass, and half the plastic law's time-step cost (its step is
    # 12 times the elastic one's shorter). The 50 x 80 mm E study has the 0.5 mm cut 12 % above
    # the 1 mm cut in drop at 1e5 Pa, so the fitted sphericity holds for this cut only.
    D, H, cut, law, seeds = 0.070, 0.535, 1.0, "linear-hysteretic", a.seeds or 2
    target = PUB["base_case"]["measured_Pa"]
    spec = PARAMETERS["sphericity"]
    lo, hi = spec["plausible"]
    say()
    say("### The green bed in the pot's height: plastic contact, rough granules, fitted sphericity")
    say()
    base = base_case_recipe(R, "green_bed_535_base", seed=1, D=D, H=H, law=law, cut=cut,
                            flow=['drag = "Ergun"', 'ergun_preset = "macdonaldRough"'])
    c = R.calibration("green_bed_535", base, ["--parameter", "sphericity", "--range", lo, hi,
                                              "--target-dp-pa", target, "--seeds", seeds])
    say(f"Column {D * 1e3:g} x {H * 1e3:g} mm, `{law}` at the material's E, cut {cut:g} mm, Ergun with Macdonald's "
        f"rough constants (180, 4.0), seeds 1-{seeds}; target the measured {target:,} Pa at "
        f"{PUB['base_case']['velocity_m_s']} m/s over 535 mm. `sinterbed calibrate --parameter sphericity --range "
        f"{lo:g} {hi:g}` ({len(c['evaluations'])} evaluations, {c['status']}):")
    say()
    say("| sphericity | dP at the fill height, mean (Pa) | sd over seeds | per seed |")
    say("|---|---|---|---|")
    for e in c["evaluations"]:
        say(f"| {e['value']:.4g} | {e['mean']:,.0f} | {e['sd']:.0f} | {', '.join(f'{v:,.0f}' for v in e['per_seed'])} |")
    say()
    if c["status"] == "not bracketed":
        check("the measured pot lies inside the plausible sphericity range", False, c["message"])
        return dict(calibration=c)
    par = c["parameters"][0]
    say(f"Fitted sphericity **{c['value']:.3f}**"
        + (f" +- {c['sd']:.3f} (the seed spread through d ln dP / d ln psi = {c['log_slope']:.3f})" if len(c["seeds"]) > 1
           else f" (one seed: no spread; d ln dP / d ln psi = {c['log_slope']:.3f})")
        + f". Plausible {lo:g}-{hi:g}: {spec['plausible_source']}. It stands for {spec['stands_for']}.")
    check("the fitted sphericity lies in its physically plausible range", par["within_plausible"],
          f"{c['value']:.3f} in [{lo:g}, {hi:g}]")
    return dict(calibration=c)
