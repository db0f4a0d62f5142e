"""The pot's set point (1000 mm H2O over 535 mm) of an exact Ergun bed, from either method, against
the closed form, the constants chosen here:
  - the bed: Ergun's dP/L = a U + c rho U^2, a = 150 mu (1 - eps)^2 / (eps^3 (psi d)^2),
    c = 1.75 (1 - eps) / (eps^3 psi d) (the drag's Ergun branch takes psi d), rho the gas at the
    case's mean bed pressure (ideal gas at 101325 Pa - dP/2, 293.15 K); the set point is the root
    of a U + c rho_sp U^2 = 9806.65 Pa / 0.535 m with rho_sp at 101325 - 9806.65 / 2 Pa;
  - predict.py's curve (three velocities on one bed, a stand-in simulator writing the cases, each
    at its own gas density, with and without the density in the flow summary) gives that root:
    a fit that took the cases as one gas (about 1.20 kg/m3 against 1.146 at the set point) was
    1.9 % low;
  - the run report's single-run set point (the Ergun split of one velocity) gives the same root at
    sphericity 0.6, whether the sphericity comes from run.json or from a shaped bed's granules
    (bed.h5 /particles/sphericity): the split at d32 instead of psi d32 was 2.9 % off in JPU.
"""
import json
import math
import os

import h5py
import numpy as np
import pytest

from child_runs import run_module
from standin import write_standin

P0, R_AIR, T = 101325.0, 287.05, 293.15
SET_POINT, POT = 9806.65, 0.535
MU = 1.716e-5 * (T / 273.15) ** 1.5 * (273.15 + 110.4) / (T + 110.4)  # Sutherland, as air() at 20 C
EPS, D32, PSI = 0.40, 0.004, 0.6
A = 150 * MU * (1 - EPS) ** 2 / (EPS ** 3 * (PSI * D32) ** 2)
C = 1.75 * (1 - EPS) / (EPS ** 3 * PSI * D32)
H = 0.2      # the simulated column's bed height (m)
D_POT = 0.07


def rho_at(dp):
    return (P0 - dp / 2) / (R_AIR * T)


def case(u, h=H, law=(A, C)):
    """(gradient, gas density) of the bed at velocity u: the density at the mean bed pressure,
    which depends on the drop (a fixed point, converged to rounding)."""
    a, c = law
    rho = rho_at(0)
    for _ in range(60):
        g = a * u + c * rho * u * u
        rho = rho_at(g * h)
    return a * u + c * rho * u * u, rho


RHO_SP = rho_at(SET_POINT)
B_SP = C * RHO_SP
G_SP = SET_POINT / POT
U_SP = (-A + math.sqrt(A * A + 4 * B_SP * G_SP)) / (2 * B_SP)
JPU_SP = 60 * U_SP * (535.0 / 1000.0) ** 0.6
VELOCITIES = (0.3, 0.68, 1.2)


STANDIN = f'''#!/usr/bin/python3
# stand-in for `sinterbed run RECIPE [--seeds N | --bed-file B --velocity U] -o OUT`: an exact Ergun
# bed, each case at the gas of its mean bed pressure
import json, os, sys
args = sys.argv[1:]
out = args[args.index("-o") + 1]
A, C, H = {A!r}, {C!r}, {H!r}
with_gas = os.environ.get("STANDIN_GAS", "1") == "1"
def case(u):
    rho = ({P0!r} - 0) / ({R_AIR!r} * {T!r})
    for _ in range(60):
        g = A * u + C * rho * u * u
        rho = ({P0!r} - g * H / 2) / ({R_AIR!r} * {T!r})
    g = A * u + C * rho * u * u
    f = dict(dp_bed_Pa=g * H, superficial_velocity_m_per_s=u, bed_height_m=H, mean_bed_porosity={EPS!r})
    if with_gas:
        f.update(gas_density_kg_per_m3=rho, gas_viscosity_Pa_s={MU!r})
    return f
def write(d, u):
    os.makedirs(os.path.join(d, "bed"), exist_ok=True)
    open(os.path.join(d, "bed", "bed.h5"), "w").write("bed")
    json.dump(dict(flow=case(u), bed=dict(pot_diameter_m={D_POT!r}, porosity_overall=0.4, porosity_core=0.39,
                                          particles=100, bed_height_m=H), inputs=dict(fill_height_m=H)),
              open(os.path.join(d, "summary.json"), "w"))
    json.dump(dict(inputs=dict(material=dict(name="m", young_modulus_pa=1e5), sauter_mean_packed_m={D32!r}),
                   blend="b"), open(os.path.join(d, "run.json"), "w"))
u = float(args[args.index("--velocity") + 1]) if "--velocity" in args else 0.68
if "--seeds" in args:
    for k in range(1, int(args[args.index("--seeds") + 1]) + 1):
        write(os.path.join(out, "seed-%d" % k), u)
    json.dump(dict(seeds=[]), open(os.path.join(out, "seeds.json"), "w"))
else:
    write(out, u)
'''

CALIBRATION = dict(parameters=[dict(name="young_modulus_pa", value=1e5, sd=0.0)],
                   target=dict(kind="dp_pa", value=500.0), reference=dict(inputs={}), laws={}, setup={})


@pytest.mark.parametrize("gas", ["in the flow summary", "not in the flow summary"])
def test_predicts_curve_gives_the_closed_form_set_point(tmp_path, gas):
    # what makes the check able to fail: the curve's gases are over 3 % denser than the set point's
    assert min(case(u)[1] for u in VELOCITIES) / RHO_SP - 1 > 0.03
    sim = write_standin(str(tmp_path), STANDIN)
    recipe = tmp_path / "recipe.toml"
    recipe.write_text('[granulation]\nblend = "b"\n')
    cal = tmp_path / "cal.json"
    cal.write_text(json.dumps(CALIBRATION))
    out = tmp_path / "pred"
    out.mkdir()
    r = run_module("predict", "--sinterbed", sim, "--out", str(out), "--calibration", str(cal), "--seeds", "2",
                   "--velocities", *map(str, VELOCITIES), "--blend", "b", str(recipe),
                   env={"STANDIN_GAS": "1" if gas == "in the flow summary" else "0"})
    assert r.returncode == 0, r.stdout[-300:] + r.stderr[-500:]
    p = json.load(open(out / "prediction.json"))
    bed = p["blends"][0]["seeds"][0]
    assert abs(bed["velocity_m_s"] / U_SP - 1) < 1e-9 and abs(bed["jpu"] / JPU_SP - 1) < 1e-9, \
        f"U {bed['velocity_m_s']:.6f} m/s, JPU {bed['jpu']:.4f}; closed form {U_SP:.6f} m/s, {JPU_SP:.4f}"
    assert abs(bed["forchheimer"]["b_Pa_s2_per_m3"] / B_SP - 1) < 1e-9, bed["forchheimer"]


PACK = f"""seed = 1
[[materials]]
name = "granule"
density = 2000.0
youngs_modulus = 1.0e5
[pot]
diameter = {D_POT}
height = 0.3
[particles]
material = "granule"
diameter = {D32}
"""


def write_run(folder, run_sphericity, bed_sphericity, law=(A, C), laws=None):
    """A run folder of one velocity (0.68 m/s) on a bed of 4 mm granules (d32 = 4 mm exactly) whose
    gradient follows `law` (a, c); run.json names the drag `laws` when given."""
    u = 0.68
    g, rho = case(u, law=law)
    n = 400
    os.makedirs(os.path.join(folder, "bed"))
    os.makedirs(os.path.join(folder, "case/postProcessing/potGrate"))
    with h5py.File(os.path.join(folder, "bed/bed.h5"), "w") as f:
        f.attrs["schema"] = "sinterbed-bed/1"
        f["/particles/radius"] = np.full(n, D32 / 2)
        f["/particles/material"] = np.zeros(n, np.uint16)
        if bed_sphericity is not None:
            f["/particles/sphericity"] = np.full(n, bed_sphericity)
        f.create_dataset("metadata/recipe", data=PACK, dtype=h5py.string_dtype())
        f.create_dataset("metadata/material_names", data=["granule"], dtype=h5py.string_dtype())
        rep = f.create_group("report")
        for k, v in dict(bed_height=H, porosity_overall=EPS, porosity_core=EPS, mean_diameter=D32).items():
            rep.attrs[k] = v
        rep["radial_porosity"] = np.array([[0.0, 1.0], [0.01, EPS]])
        rep["axial_porosity"] = np.array([[0.0, EPS], [H, EPS]])
    flow = dict(dp_bed_Pa=g * H, dp_bed_mmH2O=g * H / 9.80665, dp_pot_Pa=g * H, bed_height_m=H, bed_bottom_m=0.0,
                bed_top_m=H, superficial_velocity_m_per_s=u, flow_m3_per_min=60 * u * math.pi * D_POT ** 2 / 4,
                jpu=1.0, mean_bed_porosity=EPS, gas_viscosity_Pa_s=MU, gas_density_kg_per_m3=rho)
    with open(os.path.join(folder, "case/postProcessing/potGrate/summary.json"), "w") as f:
        json.dump(flow, f)
    with open(os.path.join(folder, "case/postProcessing/potGrate/axialProfile.csv"), "w") as f:
        f.write("# cell layers\nz_m,p_Pa,alpha\n0.0,%g,0.4\n%g,0,0.4\n" % (g * H, H))
    run = dict(recipe="synthetic.toml", blend="b", material="granule", seed=1, pot_diameter_m=D_POT,
               fill_height_m=H, velocity_m_s=u, suction=False)
    if run_sphericity is not None:
        run["sphericity"] = run_sphericity
    if laws is not None:
        run["laws"] = laws
    with open(os.path.join(folder, "run.json"), "w") as f:
        json.dump(run, f)


@pytest.mark.parametrize("where", ["run.json", "shaped bed"])
def test_the_single_runs_set_point_splits_at_the_sphericity_times_d32(tmp_path, where):
    folder = str(tmp_path / "run")
    write_run(folder, PSI if where == "run.json" else 1.0, PSI if where == "shaped bed" else None)
    r = run_module("plots.run_report", folder)
    assert r.returncode == 0, r.stderr[-500:]
    sp = json.load(open(os.path.join(folder, "summary.json")))["set_point"]
    assert abs(sp["velocity_m_s"] / U_SP - 1) < 1e-9 and abs(sp["jpu"] / JPU_SP - 1) < 1e-9, \
        f"({where}) U {sp['velocity_m_s']:.6f} m/s, JPU {sp['jpu']:.4f}; closed form {U_SP:.6f} m/s, {JPU_SP:.4f}"


def ergun_form(big_a, big_b, d):
    """(a, c) of an Ergun-form law with constants (A, B) at the module's porosity and gas, drag diameter d."""
    return big_a * MU * (1 - EPS) ** 2 / (EPS ** 3 * d * d), big_b * (1 - EPS) / (EPS ** 3 * d)


def root(a, c):
    b = c * RHO_SP
    return (-a + math.sqrt(a * a + 4 * b * G_SP)) / (2 * b)


def eisfeld_schnitzlein(d):
    """Eisfeld and Schnitzlein (2001), spheres: K1 = 154, k1 = 1.15, k2 = 0.87, at d / D_POT."""
    aw = 1 + 2 * d / (3 * D_POT * (1 - EPS))
    bw = (1.15 * (d / D_POT) ** 2 + 0.87) ** 2
    return ergun_form(154 * aw ** 2, aw / bw, d)


@pytest.mark.parametrize("laws, law", [
    (dict(drag="Ergun", ergun_preset="macdonaldRough"), ergun_form(180, 4.0, D32)),
    (dict(drag="Ergun", ergun_preset="macdonaldSmooth"), ergun_form(180, 1.8, D32)),
    (dict(drag="Ergun", ergun_preset=""), ergun_form(150, 1.75, D32)),
    (dict(drag="EisfeldSchnitzlein", ergun_preset=""), eisfeld_schnitzlein(D32)),
], ids=["macdonaldRough", "macdonaldSmooth", "ergun", "EisfeldSchnitzlein"])
def test_the_single_runs_set_point_splits_in_the_ratio_of_the_runs_own_drag(tmp_path, laws, law):
    """Macdonald's rough constants put 1.9 times Ergun's share into the inertial term; splitting a
    rough bed's one velocity in Ergun's ratio had put its set point 2.4 % high."""
    folder = str(tmp_path / "run")
    write_run(folder, 1.0, None, law=law, laws=laws)
    r = run_module("plots.run_report", folder)
    assert r.returncode == 0, r.stderr[-500:]
    sp = json.load(open(os.path.join(folder, "summary.json")))["set_point"]
    want = root(*law)
    assert abs(sp["velocity_m_s"] / want - 1) < 1e-9, f"U {sp['velocity_m_s']:.6f} m/s; closed form {want:.6f} m/s"
