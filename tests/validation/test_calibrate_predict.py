"""validation/calibrate.py and validation/predict.py against a stand-in simulator whose bed follows
a known law, so every answer is known in closed form:
    dP/L = s (a U + b U^2),  s = K_blend (E / E0)^S (f / f0)^S f_seed,
K_blend 1 for the base blend and 2 for the coarser one, f the force fraction, f_seed a factor per
seed (the seed scatter); the run's set-point JPU is J0 / s. Checked:
  - an output folder that holds another recipe's runs: calibrating recipe B there gives B's own E,
    E0 (target / (G0 K_B f_1))^(1/S), not recipe A's (the runs are made again, and the log says
    so), and a repeat of B reuses B's runs (no new run);
  - predict into a folder of an earlier prediction with another calibrated E gives the set point
    of the new E: the root of s a U + s b U^2 = 9806.65 Pa / 0.535 m;
  - after calibrating E or the force fraction, the reference blend is recognised in predict (its
    measured JPU shown beside it), another blend is not;
  - the calibrated parameter's sd is the seed-to-seed standard deviation (n - 1) through the slope,
    labelled so, with the standard error sd / sqrt(n) and the 95 % interval of Student's t at
    n - 1 degrees of freedom (4.303 for three seeds, from the tables).
"""
import json
import math
import os

import pytest

from child_runs import run_module
from standin import write_standin

A_VISC, B_INERT, H, U0 = 1000.0, 5000.0, 0.2, 0.68   # the law at s = 1, the column, the recipe's velocity
E0, F0, S, J0 = 1.05e5, 0.1, -0.5, 30.0
K_BLEND = {"base_case": 1.0, "coarser": 2.0}
SEED_FACTOR = {1: 0.97, 2: 1.03, 3: 1.00}
RHO_SP = (101325.0 - 9806.65 / 2) / (287.05 * 293.15)  # the gas at the set point: the fit's density is moot
G_SP = 9806.65 / 0.535

STANDIN = f'''#!/usr/bin/python3
# stand-in for `sinterbed run RECIPE -o OUT [--threads N] [--bed-file B] [--velocity U] [--seeds N]`
import json, os, sys, tomllib
args = sys.argv[1:]
recipe, out = args[1], args[args.index("-o") + 1]
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "runs.log"), "a") as f:
    f.write(" ".join(args) + "\\n")
r = tomllib.load(open(recipe, "rb"))
blend = r["granulation"]["blend"]
E = r.get("dem", {{}}).get("young_modulus_pa", {E0!r})
ff = r.get("dem", {{}}).get("force_fraction", {F0!r})
def write(d, seed, u):
    s = {K_BLEND!r}[blend] * (E / {E0!r}) ** {S!r} * (ff / {F0!r}) ** {S!r} * {SEED_FACTOR!r}[seed]
    g = s * ({A_VISC!r} * u + {B_INERT!r} * u * u)
    os.makedirs(os.path.join(d, "bed"), exist_ok=True)
    open(os.path.join(d, "bed", "bed.h5"), "w").write("bed of seed %d" % seed)
    flow = dict(dp_bed_Pa=g * {H!r}, dp_at_fill_height_Pa=g * {H!r}, superficial_velocity_m_per_s=u,
                bed_height_m={H!r}, mean_bed_porosity=0.4, gas_density_kg_per_m3={RHO_SP!r})
    json.dump(dict(flow=flow, inputs=dict(fill_height_m={H!r}), set_point=dict(jpu={J0!r} / s),
                   bed=dict(pot_diameter_m=0.07, porosity_overall=0.4, porosity_core=0.39, particles=100,
                            bed_height_m={H!r})), open(os.path.join(d, "summary.json"), "w"))
    sieve = [dict(lower_m=0.002, upper_m=0.01 if blend == "coarser" else 0.00475, mass_fraction=1.0)]
    inputs = dict(material=dict(name="sinter", young_modulus_pa=E,
                                adhesion=dict(law="constant_force_fraction", force_fraction=ff)),
                  sieve_classes=sieve, sauter_mean_packed_m=0.004)
    json.dump(dict(laws=dict(drag="Gidaspow"), setup=dict(fill_height_m={H!r}), inputs=inputs,
                   code_version="0.1.0", blend=blend), open(os.path.join(d, "run.json"), "w"))
u = float(args[args.index("--velocity") + 1]) if "--velocity" in args else {U0!r}
seed = r["granulation"].get("seed", 1)
if "--bed-file" in args:  # the flow on a packed bed: that bed's seed
    seed = int(open(args[args.index("--bed-file") + 1]).read().split()[-1])
if "--seeds" in args:
    for k in range(int(args[args.index("--seeds") + 1])):
        write(os.path.join(out, "seed-%d" % (k + 1)), seed + k, u)
    json.dump(dict(seeds=[]), open(os.path.join(out, "seeds.json"), "w"))
else:
    write(out, seed, u)
'''


def recipe_text(blend, **dem):
    text = f'[granulation]\nblend = "{blend}"\nseed = 1\n[flow]\nvelocity_m_s = {U0}\n'
    if dem:
        text += "[dem]\n" + "".join(f"{k} = {v!r}\n" for k, v in dem.items())
    return text


@pytest.fixture
def work(tmp_path):
    """(folder, stand-in, number of runs the stand-in has made so far)."""
    sim = write_standin(str(tmp_path), STANDIN)
    log = tmp_path / "runs.log"
    return tmp_path, sim, lambda: len(log.read_text().splitlines()) if log.exists() else 0


def calibrate(sim, recipe, out, *args):
    r = run_module("calibrate", str(recipe), "--sinterbed", sim, "--out", str(out), *args)
    assert r.returncode == 0, r.stdout[-500:] + r.stderr[-500:]
    return r, json.load(open(os.path.join(out, "calibration.json")))


def g0(s):
    """The drop over the column's fill height at the recipe's velocity, at scale s."""
    return s * (A_VISC * U0 + B_INERT * U0 * U0) * H


def test_a_folder_of_another_recipes_runs_calibrates_the_new_recipe_from_its_own_runs(work):
    tmp, sim, runs = work
    (tmp / "a.toml").write_text(recipe_text("base_case"))
    (tmp / "b.toml").write_text(recipe_text("coarser"))
    target = 400.0
    out = tmp / "cal"
    calibrate(sim, tmp / "a.toml", out, "--target-dp-pa", str(target), "--seeds", "1")
    r, c = calibrate(sim, tmp / "b.toml", out, "--target-dp-pa", str(target), "--seeds", "1")
    e_b = E0 * (target / g0(K_BLEND["coarser"] * SEED_FACTOR[1])) ** (1 / S)
    assert abs(c["value"] / e_b - 1) < 1e-6, f"E {c['value']:.6g} Pa, recipe B's own {e_b:.6g} Pa"
    assert "run again" in r.stdout, r.stdout[-500:]
    before = runs()
    r, again = calibrate(sim, tmp / "b.toml", out, "--target-dp-pa", str(target), "--seeds", "1")
    assert runs() == before and abs(again["value"] / e_b - 1) < 1e-6, \
        f"{runs() - before} runs made by a repeat of the same calibration; E {again['value']:.6g} Pa"


def set_point_root(s):
    a, b = s * A_VISC, s * B_INERT
    return (-a + math.sqrt(a * a + 4 * b * G_SP)) / (2 * b)


def predict(sim, out, cal, *blends, seeds=2):
    args = ["--sinterbed", sim, "--out", str(out), "--calibration", str(cal), "--seeds", str(seeds),
            "--velocities", "0.3", "0.68", "1.2"]
    for name, recipe in blends:
        args += ["--blend", name, str(recipe)]
    r = run_module("predict", *args)
    assert r.returncode == 0, r.stdout[-500:] + r.stderr[-500:]
    return r, json.load(open(os.path.join(out, "prediction.json")))


def hand_calibration(path, e):
    path.write_text(json.dumps(dict(parameters=[dict(name="young_modulus_pa", value=e, sd=0.0)],
                                    target=dict(kind="dp_pa", value=400.0), reference=dict(inputs={}),
                                    laws={}, setup={})))


def test_predict_into_an_earlier_predictions_folder_uses_the_new_calibration(work):
    tmp, sim, _ = work
    out = tmp / "pred"
    out.mkdir()
    recipe = out / "base.toml"   # the front end rewrites each blend's recipe with the calibrated values
    for e in (1e5, 4e5):
        recipe.write_text(recipe_text("base_case", young_modulus_pa=e))
        hand_calibration(tmp / f"cal_{e:g}.json", e)
        r, p = predict(sim, out, tmp / f"cal_{e:g}.json", ("base", recipe))
    for k, bed in enumerate(p["blends"][0]["seeds"]):
        want = set_point_root((4e5 / E0) ** S * SEED_FACTOR[k + 1])
        assert abs(bed["velocity_m_s"] / want - 1) < 1e-9, \
            f"seed {k + 1}: {bed['velocity_m_s']:.6f} m/s, the new E's {want:.6f} m/s"
    assert "run again" in r.stdout, r.stdout[-500:]


@pytest.mark.parametrize("parameter,lo,hi", [("young_modulus_pa", "1e5", "1e6"), ("force_fraction", "0.02", "0.5")])
def test_the_reference_blend_is_recognised_after_its_parameter_was_calibrated(work, parameter, lo, hi):
    tmp, sim, _ = work
    (tmp / "ref.toml").write_text(recipe_text("base_case"))
    target_jpu = 40.0
    _, c = calibrate(sim, tmp / "ref.toml", tmp / "cal", "--target-jpu", str(target_jpu), "--parameter", parameter,
                     "--range", lo, hi, "--seeds", "2")
    value = c["parameters"][0]["value"]
    # what the front end writes for each blend: the reference recipe, the blend, the calibrated value
    (tmp / "base.toml").write_text(recipe_text("base_case", **{parameter: value}))
    (tmp / "coarser.toml").write_text(recipe_text("coarser", **{parameter: value}))
    out = tmp / "pred"
    out.mkdir()
    _, p = predict(sim, out, tmp / "cal" / "calibration.json", ("base", tmp / "base.toml"),
                   ("coarser", tmp / "coarser.toml"))
    ref = {b["name"]: b["reference_blend"] for b in p["blends"]}
    assert ref == {"base": True, "coarser": False}, ref
    rows = {line.split("|")[1].strip(): line for line in open(out / "prediction.md") if line.startswith("| ")}
    assert rows["base"].rstrip().endswith(f"| {target_jpu:.1f} |"), rows["base"]
    assert rows["coarser"].rstrip().endswith("|  |"), rows["coarser"]


def test_the_parameters_sd_is_labelled_seed_to_seed_with_the_mean_and_its_95_percent_interval(work):
    tmp, sim, _ = work
    (tmp / "ref.toml").write_text(recipe_text("base_case"))
    fs = [SEED_FACTOR[k] for k in (1, 2, 3)]
    n = len(fs)
    mean_f = sum(fs) / n
    sd_f = math.sqrt(sum((f - mean_f) ** 2 for f in fs) / (n - 1))
    e_true = 4e5
    target = g0((e_true / E0) ** S * mean_f)
    r, c = calibrate(sim, tmp / "ref.toml", tmp / "cal", "--target-dp-pa", str(target), "--seeds", str(n))
    p = c["parameters"][0]
    sd = e_true * (sd_f / mean_f) / abs(S)  # the seed-to-seed spread of the answer through the slope
    se = sd / math.sqrt(n)
    t = 4.303  # Student's t, 0.975, 2 degrees of freedom (tables)
    assert abs(p["value"] / e_true - 1) < 0.01, p["value"]
    assert abs(p["sd"] / sd - 1) < 0.02, f"sd {p['sd']:.4g}, expected {sd:.4g}"
    assert "seed-to-seed" in p["sd_meaning"] and "n - 1" in p["sd_meaning"], p.get("sd_meaning")
    assert abs(p["se"] / se - 1) < 0.02, f"standard error {p['se']:.4g}, expected {se:.4g}"
    lo, hi = p["ci95"]
    assert abs((hi - lo) / 2 / (t * se) - 1) < 0.02 and abs((hi + lo) / 2 / p["value"] - 1) < 1e-12, \
        f"95 % interval {lo:.4g}-{hi:.4g}, expected +- {t * se:.4g} about {p['value']:.4g}"
    assert c["se"] == p["se"] and c["ci95"] == p["ci95"]
    assert "seed-to-seed standard deviation" in r.stdout and "95 % interval" in r.stdout, r.stdout[-400:]


def test_one_seed_predicts_without_a_spread(work):
    """One seed has no spread: the table and the log give the mean alone, at the seed's own root."""
    tmp, sim, _ = work
    out = tmp / "pred1"
    out.mkdir()
    recipe = out / "base.toml"
    recipe.write_text(recipe_text("base_case", young_modulus_pa=2e5))
    hand_calibration(tmp / "cal_one.json", 2e5)
    r, p = predict(sim, out, tmp / "cal_one.json", ("base", recipe), seeds=1)
    want = set_point_root((2e5 / E0) ** S * SEED_FACTOR[1])
    got = p["blends"][0]["stats"]["velocity_m_s"]["mean"]
    assert abs(got / want - 1) < 1e-9, f"{got:.6f} m/s, the root {want:.6f} m/s"
    assert f"{want:.3f} m/s" in r.stdout and "±" not in r.stdout.split("set point over 535 mm:")[1].split("\n")[0], r.stdout[-500:]


def test_the_flow_is_given_through_the_pot_the_prediction_stands_for(work):
    """The set-point velocity times the pot's section: the study's 140 mm pot unless another is
    named, whatever column the beds were packed in (70 mm here)."""
    tmp, sim, _ = work
    recipe = tmp / "flow_base.toml"
    recipe.write_text(recipe_text("base_case", young_modulus_pa=2e5))
    hand_calibration(tmp / "cal_flow.json", 2e5)
    for name, extra, d in (("pot140", (), 0.140), ("pot300", ("--pot-diameter-m", "0.3"), 0.300)):
        out = tmp / name
        out.mkdir()
        args = ["--sinterbed", sim, "--out", str(out), "--calibration", str(tmp / "cal_flow.json"), "--seeds", "2",
                "--velocities", "0.3", "0.68", "1.2", "--blend", "base", str(recipe), *extra]
        r = run_module("predict", *args)
        assert r.returncode == 0, r.stdout[-500:] + r.stderr[-500:]
        p = json.load(open(os.path.join(out, "prediction.json")))
        for bed in p["blends"][0]["seeds"]:
            want = 60 * bed["velocity_m_s"] * math.pi * d * d / 4
            assert abs(bed["flow_m3_per_min"] / want - 1) < 1e-12, f"{bed['flow_m3_per_min']} m3/min, {want} through {d} m"
        assert f"flow through the {1e3 * d:g} mm pot" in open(os.path.join(out, "prediction.md")).read()
