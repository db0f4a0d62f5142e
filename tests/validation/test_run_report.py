"""validation/plots/run_report.py on run folders written here with h5py (numbers chosen here, the
expected values computed here from their definitions, not from the report's code):
  - the set point: JPU = (F/A)(h/dP)^0.6 at 1000 mm H2O over 535 mm, with U the root of
    a U + b U^2 = 9806.65 Pa / 0.535 m, a and b through the run's one (U, dP/L) in Ergun's ratio
    b/a = 1.75 rho d32 / (150 mu (1 - eps)), b carried to the gas density at the set point's mean
    bed pressure (ideal gas at 101325 - 9806.65/2 Pa, 293.15 K);
  - bed mass = sum of (4/3) pi r^3 rho over particles of two materials of different densities,
    bulk density = mass / (pi D^2/4 H); the material parameters as the stored pack recipe gives
    them, read from the /metadata string datasets and from the older root attributes alike;
  - a --seeds folder (seed-1..3): mean, sample sd, min, max against numpy of the seeds' own values;
    with OUT/seeds.json listing two of them, those two only;
  - damaged folders (truncated bed.h5, a summary.json that is not JSON, a missing key, a key that
    is not a number there or in run.json or timings.json, a bed without /report, a pack recipe that is not TOML, one damaged seed of
    three): exit 2 and one line on stderr naming the file, no traceback; SINTERBED_DEBUG=1 shows it.
"""
import json
import math
import os
import shutil

import h5py
import numpy as np
import pytest

from child_runs import one_line_error, run_module
from validation.seed_stats import spread

RHO = {"granule": 2000.0, "heavy": 5000.0}
D_POT, BED_H = 0.05, 0.1
PACK = f"""seed = 7
[[materials]]
name = "granule"
density = {RHO['granule']}
youngs_modulus = 2.0e5
poisson_ratio = 0.3
[[materials]]
name = "heavy"
density = {RHO['heavy']}
youngs_modulus = 1.0e7
[[materials]]
name = "steel"
density = 7850.0
youngs_modulus = 2.0e11
[[interactions]]
materials = ["granule", "granule"]
pairs = "particle-particle"
normal = "linear-size"
friction = 0.7
restitution = 0.2
adhesion = "force-fraction"
adhesion_params = {{ force_fraction = 0.05, distance = 0.0001 }}
[[interactions]]
materials = ["steel", "granule"]
pairs = "particle-wall"
normal = "hertz"
friction = 0.4
restitution = 0.3
[pot]
diameter = {D_POT}
height = 0.2
wall_material = "steel"
[particles]
material = "granule"
sieve = [{{ lower = 0.002, upper = 0.004, mass_fraction = 0.5 }}, {{ lower = 0.004, upper = 0.008, mass_fraction = 0.5 }}]
"""


def write_run(folder, radii, materials, u, dp, eps, mu=1.8e-5, rho=1.19, recipe_as="dataset", blend="base_case",
              velocity=0.5):
    os.makedirs(os.path.join(folder, "bed"), exist_ok=True)
    os.makedirs(os.path.join(folder, "case/postProcessing/potGrate"), exist_ok=True)
    with h5py.File(os.path.join(folder, "bed/bed.h5"), "w") as f:
        f.attrs["schema"] = "sinterbed-bed/1"
        f["/particles/radius"] = np.asarray(radii, float)
        heavy = np.asarray(materials, bool)
        if recipe_as == "dataset":  # the layout of today's beds: string datasets under /metadata
            # names in another order than the recipe's: the particles' indices are into this list
            f["/particles/material"] = np.where(heavy, 0, 1).astype(np.uint16)
            f.create_dataset("metadata/recipe", data=PACK, dtype=h5py.string_dtype())
            f.create_dataset("metadata/material_names", data=["heavy", "granule", "steel"], dtype=h5py.string_dtype())
        else:                       # earlier beds: root attributes, the names one per line
            f["/particles/material"] = np.where(heavy, 1, 0).astype(np.uint16)
            f.attrs["recipe"] = PACK
            f.attrs["material_names"] = "granule\nheavy\nsteel"
        r = f.create_group("report")
        for k, v in dict(bed_height=BED_H, porosity_overall=0.45, porosity_core=0.40, mean_diameter=0.005,
                         coordination_number=5.0, mean_overlap=1e-5, settled=1).items():
            r.attrs[k] = v
        r["radial_porosity"] = np.array([[0.0, 1.0], [0.01, 0.4]])
        r["axial_porosity"] = np.array([[0.0, 0.5], [0.1, 0.4]])
    flow = dict(dp_bed_Pa=dp, dp_bed_mmH2O=dp / 9.80665, dp_pot_Pa=dp, bed_height_m=BED_H, bed_bottom_m=0.0,
                bed_top_m=BED_H, superficial_velocity_m_per_s=u, flow_m3_per_min=60 * u * math.pi * D_POT ** 2 / 4,
                jpu=1.0, mean_bed_porosity=eps, gas_viscosity_Pa_s=mu, gas_density_kg_per_m3=rho)
    with open(os.path.join(folder, "case/postProcessing/potGrate/summary.json"), "w") as f:
        json.dump(flow, f)
    with open(os.path.join(folder, "case/postProcessing/potGrate/axialProfile.csv"), "w") as f:
        f.write("# cell layers\nz_m,p_Pa,alpha\n0.0,%g,0.4\n0.05,%g,0.4\n0.1,0,0.4\n" % (dp, dp / 2))
    with open(os.path.join(folder, "run.json"), "w") as f:
        json.dump(dict(recipe="synthetic.toml", blend=blend, material="granule", cut_m=0.002, seed=7,
                       pot_diameter_m=D_POT, fill_height_m=BED_H, young_modulus_pa=None, force_fraction=None,
                       velocity_m_s=velocity, suction=False), f)


def expected_set_point(radii, u, dp, eps, mu, rho):
    d = 2 * np.asarray(radii)
    d32 = (d ** 3).sum() / (d ** 2).sum()
    ratio = 1.75 * rho * d32 / (150 * mu * (1 - eps))     # b / a
    g0 = dp / BED_H
    a = g0 / (u + ratio * u * u)                          # g0 = a u + (ratio a) u^2
    rho_sp = (101325.0 - 9806.65 / 2) / (287.05 * 293.15)
    b = ratio * a * rho_sp / rho
    g = 9806.65 / 0.535
    U = (-a + math.sqrt(a * a + 4 * b * g)) / (2 * b)
    return U, 60 * U * (535.0 / 1000.0) ** 0.6           # F/A in m/min, h 535 mm, dP 1000 mm H2O


def report(folder, env=None):
    return run_module("plots.run_report", str(folder), env=env)


U, DP, EPS, MU, RHO_GAS = 0.5, 2000.0, 0.42, 1.8e-5, 1.19
LAYOUTS = ["dataset", "attribute"]
SEED_CASES = [(2000.0, 0.42), (2300.0, 0.40), (1800.0, 0.44)]
FLOW_JSON = "case/postProcessing/potGrate/summary.json"


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    return str(tmp_path_factory.mktemp("run_report"))


@pytest.fixture(scope="module")
def bed():
    rng = np.random.default_rng(3)
    radii = rng.uniform(0.001, 0.004, 300)
    mats = (rng.random(300) < 0.2).astype(int)  # a fifth "heavy"
    return radii, mats


@pytest.fixture(scope="module")
def reported(work, bed):
    """One run folder per way of storing the pack recipe, each reported: layout -> (folder, run)."""
    radii, mats = bed
    done = {}
    for recipe_as in LAYOUTS:
        one = os.path.join(work, f"one_{recipe_as}")
        write_run(one, radii, mats, U, DP, EPS, MU, RHO_GAS, recipe_as=recipe_as)
        done[recipe_as] = (one, report(one))
    return done


@pytest.fixture(params=LAYOUTS)
def one(request, reported):
    """(layout, folder, its summary.json, its report.md) of a reported run folder."""
    folder, r = reported[request.param]
    assert r.returncode == 0, f"report of {folder} failed: {r.stderr.strip()[-500:]}"
    md = open(os.path.join(folder, "report.md")).read()
    return request.param, folder, json.load(open(os.path.join(folder, "summary.json"))), md


@pytest.mark.parametrize("recipe_as", LAYOUTS)
def test_report_of_a_run_folder_succeeds(reported, recipe_as):
    r = reported[recipe_as][1]
    assert r.returncode == 0, f"recipe as {recipe_as}: {r.stderr.strip()[-500:]}"


def test_set_point_velocity_over_535_mm(one, bed):
    recipe_as, _, s, _ = one
    want, _ = expected_set_point(bed[0], U, DP, EPS, MU, RHO_GAS)
    got = s["set_point"]["velocity_m_s"]
    assert abs(got / want - 1) < 1e-9, f"({recipe_as}) {got:.6f} m/s, expected {want:.6f}"


def test_jpu_at_the_set_point(one, bed):
    recipe_as, _, s, _ = one
    _, want = expected_set_point(bed[0], U, DP, EPS, MU, RHO_GAS)
    got = s["set_point"]["jpu"]
    assert abs(got / want - 1) < 1e-9, f"({recipe_as}) {got:.4f}, expected {want:.4f}"


def bed_mass(bed):
    radii, mats = bed
    return sum(4 / 3 * math.pi * r_ ** 3 * (RHO["heavy"] if m else RHO["granule"]) for r_, m in zip(radii, mats))


def test_bed_mass_two_materials(one, bed):
    recipe_as, _, s, _ = one
    mass = bed_mass(bed)
    assert abs(s["bed"]["mass_kg"] / mass - 1) < 1e-12, f"({recipe_as}) {s['bed']['mass_kg']:.6g} kg, expected {mass:.6g}"


def test_bulk_density(one, bed):
    recipe_as, _, s, _ = one
    bulk = bed_mass(bed) / (math.pi * D_POT ** 2 / 4 * BED_H)
    assert abs(s["bed"]["bulk_density_kg_m3"] / bulk - 1) < 1e-12, \
        f"({recipe_as}) {s['bed']['bulk_density_kg_m3']:.2f} kg/m3, expected {bulk:.2f}"


def test_material_parameters_from_the_stored_pack_recipe(one):
    recipe_as, _, s, _ = one
    m = s["material"]
    pp, pw = m["particle_particle"], m["particle_wall"]
    got = (m["young_modulus_pa"], m["poisson_ratio"], m["density_kg_m3"], pp["friction"], pp["restitution"],
           pp["adhesion_law"], pp["adhesion_params"].get("force_fraction"), pw["friction"], pw["normal_law"])
    want = (2.0e5, 0.3, 2000.0, 0.7, 0.2, "force-fraction", 0.05, 0.4, "hertz")
    assert got == want, f"({recipe_as}) {got}"


def test_report_md_leads_with_the_set_point_jpu_and_the_measured_pots(one, bed):
    recipe_as, folder, _, md = one
    _, J = expected_set_point(bed[0], U, DP, EPS, MU, RHO_GAS)
    assert (md.index("JPU = (F/A)") < md.index("## The run") and "measured pot" in md and f"{J:.2f}" in md
            and os.path.exists(os.path.join(folder, "published.png"))), f"({recipe_as}) expected JPU {J:.2f}: {md[:600]}"


def test_report_md_states_the_set_point_method(one):
    recipe_as, _, _, md = one
    # the synthetic run names no drag: Gidaspow's, whose dense branch is Ergun's (150, 1.75)
    assert "Ergun's constants (150, 1.75)" in md and "535 mm" in md, f"({recipe_as}) {md[:600]}"


def test_a_porosity_of_0_30_gives_another_set_point_velocity(work, bed):
    # The same bed at another porosity: the split moves and so does the answer (the check can fail).
    radii, mats = bed
    other = os.path.join(work, "other_eps")
    write_run(other, radii, mats, U, DP, 0.30, MU, RHO_GAS)
    r = report(other)
    s = json.load(open(os.path.join(other, "summary.json"))) if r.returncode == 0 else {}
    U42, _ = expected_set_point(radii, U, DP, EPS, MU, RHO_GAS)
    assert bool(s) and abs(s["set_point"]["velocity_m_s"] / U42 - 1) > 1e-3, \
        f"{s.get('set_point', {}).get('velocity_m_s')} m/s against {U42:.6f} at 0.42" if s else r.stderr.strip()[-500:]


@pytest.fixture(scope="module")
def seeds(work, bed):
    """Three seed folders (seed-1..3, each its own bed size, drop and porosity), reported together."""
    radii, mats = bed
    folder = os.path.join(work, "seeds")
    for k, (dp_k, eps_k) in enumerate(SEED_CASES, 1):
        write_run(os.path.join(folder, f"seed-{k}"), radii[: 200 + 30 * k], mats[: 200 + 30 * k], U, dp_k, eps_k,
                  MU, RHO_GAS)
    return folder, report(folder)


@pytest.fixture(scope="module")
def seeds_reported(seeds):
    folder, r = seeds
    assert r.returncode == 0, r.stderr.strip()[-500:]
    return folder


def test_report_of_a_seeds_folder_succeeds(seeds):
    r = seeds[1]
    assert r.returncode == 0, r.stderr.strip()[-500:]


@pytest.mark.parametrize("label", ["bed pressure drop", "JPU at the set point over 535 mm"])
def test_seed_spread_against_numpy(seeds_reported, bed, label):
    # Seeds: the spread against numpy of each seed's own expected values.
    s = json.load(open(os.path.join(seeds_reported, "summary.json")))
    if label == "bed pressure drop":
        values = [c[0] for c in SEED_CASES]
    else:
        values = [expected_set_point(bed[0][: 200 + 30 * k], U, dp_k, eps_k, MU, RHO_GAS)[1]
                  for k, (dp_k, eps_k) in enumerate(SEED_CASES, 1)]
    st = s["spread"][label]
    want = (np.mean(values), np.std(values, ddof=1), np.min(values), np.max(values))
    got = (st["mean"], st["sd"], st["min"], st["max"])
    assert np.allclose(got, want, rtol=1e-12, atol=0), f"{label}: {got} vs {want}"


def test_the_seeds_report_has_each_seeds_row(seeds_reported):
    md = open(os.path.join(seeds_reported, "report.md")).read()
    assert all(f"[seed-{k}](seed-{k}/report.md)" in md for k in (1, 2, 3)), md[:800]


def test_each_seed_folder_has_its_own_summary_json(seeds_reported):
    missing = [k for k in (1, 2, 3) if not os.path.exists(os.path.join(seeds_reported, f"seed-{k}", "summary.json"))]
    assert not missing, f"no summary.json in seed-{missing}"


def test_seeds_json_lists_the_seeds_counted(seeds_reported, tmp_path):
    # seeds.json names the seeds of this call: a seed-3 left by an earlier call is not counted.
    folder = str(tmp_path / "seeds")
    shutil.copytree(seeds_reported, folder)
    with open(os.path.join(folder, "seeds.json"), "w") as f:
        json.dump({"folders": ["seed-1", "seed-2"]}, f)
    r = report(folder)
    st = json.load(open(os.path.join(folder, "summary.json")))["spread"]["bed pressure drop"] if r.returncode == 0 else {}
    assert st.get("n") == 2 and st.get("max") == 2300.0, f"{st}" if st else r.stderr.strip()[-500:]


def test_one_seed_no_sd():
    one_value = spread([4.0])
    assert one_value["sd"] is None and one_value["mean"] == 4.0, one_value


# Damaged folders: one line naming the file, exit 2, no traceback.
def edit_flow(fn):
    def damage(folder):
        p = os.path.join(folder, FLOW_JSON)
        d = json.load(open(p))
        fn(d)
        json.dump(d, open(p, "w"))
    return damage


def write_file(rel, text):
    def damage(folder):
        with open(os.path.join(folder, rel), "w") as f:
            f.write(text)
    return damage


def truncate(folder):
    p = os.path.join(folder, "bed/bed.h5")
    os.truncate(p, os.path.getsize(p) // 3)


def no_report(folder):
    with h5py.File(os.path.join(folder, "bed/bed.h5"), "a") as f:
        del f["report"]


def bad_recipe(folder):
    with h5py.File(os.path.join(folder, "bed/bed.h5"), "a") as f:
        del f["metadata/recipe"]
        f.create_dataset("metadata/recipe", data="[[materials]\nname = ", dtype=h5py.string_dtype())


def no_axial_profile(folder):
    os.remove(os.path.join(folder, "case/postProcessing/potGrate/axialProfile.csv"))


DAMAGES = [
    ("truncated bed.h5", truncate, ["bed/bed.h5"], False),
    ("flow summary not JSON", write_file(FLOW_JSON, '{"dp_bed_Pa": 4'), [FLOW_JSON, "not JSON"], False),
    ("flow summary lacks dp_bed_Pa", edit_flow(lambda d: d.pop("dp_bed_Pa")), [FLOW_JSON, "dp_bed_Pa"], False),
    ("velocity not a number", edit_flow(lambda d: d.update(superficial_velocity_m_per_s="fast")),
     [FLOW_JSON, "superficial_velocity_m_per_s"], False),
    ("run.json not JSON", write_file("run.json", "nope"), ["run.json"], False),
    ("run.json velocity not a number", write_file("run.json", '{"blend": "base_case", "velocity_m_s": "0.68"}'),
     ["run.json", "velocity_m_s"], False),
    ("timings.json time not a number", write_file("timings.json", '{"pack_seconds": null}'),
     ["timings.json", "pack_seconds"], False),
    ("bed without /report", no_report, ["bed/bed.h5", "/report"], False),
    ("pack recipe not TOML", bad_recipe, ["bed/bed.h5", "TOML"], False),
    ("axial profile missing", no_axial_profile, ["axialProfile.csv", "missing"], False),
    ("one seed's bed truncated", truncate, [os.path.join("seed-2", "bed", "bed.h5")], True),
]


def damaged_copy(good, folder, damage, seed_folder=False):
    """A copy of the reported run folder good (three copies as seed-1..3 for a seeds folder), damaged
    by damage (in seed-2 for a seeds folder)."""
    if seed_folder:
        for k in (1, 2, 3):
            shutil.copytree(good, os.path.join(folder, f"seed-{k}"))
        target = os.path.join(folder, "seed-2")
    else:
        shutil.copytree(good, folder)
        target = folder
    damage(target)
    return folder


@pytest.fixture(scope="module")
def good(reported):
    folder, r = reported["dataset"]
    assert r.returncode == 0, r.stderr.strip()[-500:]
    return folder


@pytest.mark.parametrize("label,damage,names,seed_folder", DAMAGES, ids=[d[0].replace(" ", "-") for d in DAMAGES])
def test_a_damaged_folder_is_refused_in_one_line_naming_the_file(good, tmp_path, label, damage, names, seed_folder):
    folder = damaged_copy(good, str(tmp_path / "damaged"), damage, seed_folder)
    problem = one_line_error(report(folder), "sinterbed report", *names)
    assert not problem, f"damaged: {label}: {problem}"


def test_sinterbed_debug_shows_the_traceback(good, tmp_path):
    folder = damaged_copy(good, str(tmp_path / "truncated"), truncate)
    r = report(folder, env={"SINTERBED_DEBUG": "1"})
    assert r.returncode != 0 and "Traceback" in r.stderr, f"exit {r.returncode}: {r.stderr.strip()[-400:]}"
