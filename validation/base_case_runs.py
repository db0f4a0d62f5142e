#!/usr/bin/python3
"""Recipes and runs of the base-case sinter mixture (`sinterbed run`), cached per geometry,
and their statistics over seeds."""
import os

from . import calibrate
from .json_files import read_json
from .published import PUB
from .runner import inputs_key, mean_sd


def base_case_recipe(R, name, E=None, ff=None, cut=0.5, seed=1, D=None, H=None, law=None, fast_mass=None, flow=()):
    lines_ = ["[granulation]", 'blend = "base_case"', 'material = "base_case_sinter"', f"cut_mm = {cut}", f"seed = {seed}",
              "[pot]", f"diameter_mm = {D * 1e3:g}", f"bed_height_mm = {H * 1e3:g}", "[dem]"]
    if fast_mass is not None:
        lines_.append(f"settle_fast_mass_fraction = {fast_mass:g}")
    if law is not None:
        lines_.append(f'normal_law = "{law}"')
    if E is not None:
        lines_.append(f"young_modulus_pa = {E:g}")
    if ff is not None:
        lines_.append(f"force_fraction = {ff:g}")
    lines_ += ["[flow]", 'drive = "velocity"', f"velocity_m_s = {PUB['base_case']['velocity_m_s']}", *flow]
    path = os.path.join(R.a.out, "recipes", name + ".toml")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("\n".join(lines_) + "\n")
    return path


def run_base_case(R, name, **kw):
    name = f"D{kw['D'] * 1e3:g}_H{kw['H'] * 1e3:g}_{name}"  # cached per geometry
    out = os.path.join(R.a.out, "runs", name)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    recipe = base_case_recipe(R, name, **kw)
    inputs = inputs_key(open(recipe).read())
    if not os.path.exists(os.path.join(out, "summary.json")):
        rec = R.recorded("runs", name, inputs)
        if rec is not None:
            return rec
        # `run` resumes a pack interrupted in this folder; its log keeps the earlier part
        R.run(["run", recipe, "-o", out, "--threads", R.a.threads], out + ".log", append=True)
    summary_path = os.path.join(out, "summary.json")
    summary = read_json(summary_path)
    R.keep_record("runs", name, inputs, summary, summary_path)
    return summary


def run_stats(runs):
    """Granule count, porosity and pressure drop (scaled to the fill height) over seeds: (mean, sd) each."""
    per_seed = [calibrate.dp_at_fill_height(r) for r in runs]
    return dict(n=mean_sd([r["bed"]["particles"] for r in runs]), eps=mean_sd([r["bed"]["porosity_overall"] for r in runs]),
                dp=mean_sd(per_seed), per_seed=per_seed)
