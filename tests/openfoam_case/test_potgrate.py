"""Integration tests of packedBedFoam on generated pot-grate cases, one CTest test a class
(openfoam.ergun_sweep for TestErgunSweep, and so on).

Each test writes a case with `sinterbed case`, runs its Allrun and compares what potGrateReport
wrote (postProcessing/potGrate/summary.json) with an analytic expectation computed here,
independently of the C++ code: Ergun's equation with sphericity, its inverse for a given pressure
drop, the parallel-annuli integral for a radial porosity profile, the JPU formula, the ideal gas
law at the mean bed pressure.

Environment: SINTERBED (the program), WORKDIR (a scratch folder)."""
import json
import math
import os
import re
import shutil
import subprocess
import sys

import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from case_runner import CaseRunner  # noqa: E402

G0 = 9.80665  # 1 mm H2O = 9.80665 Pa
# A pot small enough for a test to run it several times in a few seconds.
TINY = ["--diameter-mm", 50, "--bed-height-mm", 50, "--freeboard-mm", 20, "--cell-size-mm", 10]


def ergun_gradient(us, eps, d, phi, mu, rho):
    """-dp/dz of Ergun's equation with d replaced by phi*d, superficial velocity us."""
    dphi = phi * d
    return (150.0 * mu * (1 - eps) ** 2 * us / (eps ** 3 * dphi ** 2)
            + 1.75 * rho * (1 - eps) * us * abs(us) / (eps ** 3 * dphi))


def ergun_velocity(grad, eps, d, phi, mu, rho):
    """Superficial velocity for a pressure gradient: the positive root of Ergun's quadratic."""
    dphi = phi * d
    a = 1.75 * rho * (1 - eps) / (eps ** 3 * dphi)
    b = 150.0 * mu * (1 - eps) ** 2 / (eps ** 3 * dphi ** 2)
    return (-b + math.sqrt(b * b + 4 * a * grad)) / (2 * a)


def jpu(flow_m3s, area, h_m, dp_pa):
    return flow_m3s * 60.0 / area * (h_m * 1000.0 / (dp_pa / G0)) ** 0.6


@pytest.fixture(scope="module")
def r():
    return CaseRunner(os.environ["SINTERBED"], os.environ["WORKDIR"])


class TestErgunSweep:
    """Uniform columns reproduce Ergun with sphericity within 1 % from the viscous to the
    inertial regime (Re_p 1..2000), the base every other test builds on."""

    @pytest.mark.parametrize("phi, re", [(phi, re) for phi in (1.0, 0.75) for re in (1, 10, 100, 1000, 2000)])
    def test_a_uniform_column_gives_ergun_within_1_percent(self, r, phi, re):
        d, eps, mu0, rho = 0.003, 0.40, 1.8e-5, 1.2
        us = re * mu0 / (rho * d)  # Re_p built on the superficial velocity and d
        path = r.case(f"sweep_phi{phi}_re{re}", "--diameter-mm", 50, "--bed-height-mm", 100,
                      "--freeboard-mm", 20, "--cell-size-mm", 5, "--velocity", us,
                      "--porosity", eps, "--particle-diameter-mm", d * 1e3, "--sphericity", phi,
                      "--density", "constant")
        r.set_entry(path, "constant/gasProperties", "viscosity", "constant")
        r.set_entry(path, "constant/gasProperties", "mu", mu0)
        s = r.run(path)
        exact = ergun_gradient(s["superficial_velocity_m_per_s"], eps, d, phi, mu0, rho) * s["bed_height_m"]
        dev = s["dp_bed_Pa"] / exact - 1
        assert abs(dev) < 0.01, \
            f"Ergun phi={phi} Re_p={re}: dp_bed {s['dp_bed_Pa']:.6g} Pa vs Ergun {exact:.6g} Pa ({100 * dev:+.3f} %)"


class TestEndCells:
    """Bed ends cutting through coarse cells (a real bed top seldom falls on a mesh face).

    The mesh has 14 mm cells along z; the bed is declared to start 7 mm above the grid and to end
    6.5 mm below the mesh face, so both end cells are cut. The naive cell-mean drag must miss
    Ergun by more than 1 % (the test can see the problem) and the layered end-cell treatment must
    be within 1 %."""

    @pytest.fixture(scope="class")
    def deviation(self, r):
        """{end-cell mode: the bed drop's relative deviation from Ergun}."""
        d, eps = 0.003, 0.40
        results = {}
        for mode in ("cellMean", "layered"):
            path = r.case(f"endcells_{mode}", "--diameter-mm", 70, "--bed-height-mm", 210,
                          "--freeboard-mm", 28, "--cell-size-mm", 7, "--axial-cell-size-mm", 14,
                          "--velocity", 1.0, "--porosity", eps, "--end-cells", mode)
            r.set_entry(path, "constant/bedProperties", "bedBottom", 0.007)
            r.set_entry(path, "constant/bedProperties", "bedTop", 0.2035)
            s = r.run(path)
            exact = ergun_gradient(s["superficial_velocity_m_per_s"], eps, d, 1.0,
                                   s["gas_viscosity_Pa_s"], s["gas_density_kg_per_m3"]) * (0.2035 - 0.007)
            results[mode] = s["dp_bed_Pa"] / exact - 1
        return results

    def test_cut_end_cells_make_the_cell_mean_drag_visibly_wrong(self, deviation):
        assert abs(deviation["cellMean"]) > 0.01, \
            f"cut end cells, cellMean drag is visibly wrong: {100 * deviation['cellMean']:+.2f} % from Ergun"

    def test_cut_end_cells_leave_the_layered_drag_within_1_percent(self, deviation):
        assert abs(deviation["layered"]) < 0.01, \
            f"cut end cells, layered drag within 1 %: {100 * deviation['layered']:+.3f} % from Ergun"


class TestSuction:
    """The suction drive (the pot-grate test fixes the suction, the answer is the flow): at
    1000 mm H2O the flow is Ergun's inverse within 1 %, and the JPU is the formula's."""

    @pytest.fixture(scope="class")
    def s(self, r):
        return r.run(r.case("suction", "--drive", "suction", "--suction-mmH2O", 1000, "--diameter-mm", 140,
                            "--bed-height-mm", 535, "--cell-size-mm", 7, "--porosity", 0.40))

    def test_the_suction_flow_is_ergun_inverse_within_1_percent(self, s):
        us = ergun_velocity(9806.65 / s["bed_height_m"], 0.40, 0.003, 1.0, s["gas_viscosity_Pa_s"],
                            s["gas_density_kg_per_m3"])
        q_exact = us * s["bed_area_m2"]
        dev = s["flow_m3_per_s"] / q_exact - 1
        assert abs(dev) < 0.01, \
            (f"suction flow at 9806.65 Pa vs Ergun inverse: flow {s['flow_m3_per_s']:.6g} m3/s vs {q_exact:.6g} m3/s "
             f"({100 * dev:+.3f} %); bed drop {s['dp_bed_Pa']:.1f} Pa of {9806.65:.1f} Pa suction")

    def test_the_reported_jpu_equals_the_formula(self, s):
        expected_jpu = jpu(s["flow_m3_per_s"], s["bed_area_m2"], s["bed_height_m"], s["dp_bed_Pa"])
        assert abs(s["jpu"] / expected_jpu - 1) < 1e-6, \
            f"reported JPU equals the formula: {s['jpu']:.6g} vs {expected_jpu:.6g} JPU"

    def test_m3_per_min_is_60_m3_per_s(self, s):
        assert abs(s["flow_m3_per_min"] - 60 * s["flow_m3_per_s"]) < 1e-9 * s["flow_m3_per_min"], \
            f"m3/min is 60 m3/s: {s['flow_m3_per_min']:.6g} m3/min, {s['flow_m3_per_s']:.6g} m3/s"


class TestRadialProfile:
    """Wall channelling: looser near the wall -> more flow than the uniform bed of the same mean
    porosity; matches the parallel-annuli estimate within 3 %."""
    # The wall porosity stays below Gidaspow's switch at 0.8, so the dense
    # (Ergun) branch holds everywhere and the annuli integral uses Ergun.
    d, core, wall, lam, D = 0.003, 0.38, 0.75, 0.003, 0.070
    R = D / 2
    # Area-mean porosity of alpha(r) = core + (wall - core) exp(-(R - r)/lam), exactly.
    # int_0^R 2 r exp(-(R-r)/lam) dr / R^2
    mean_eps = core + (wall - core) * 2 * (lam * R - lam ** 2 * (1 - math.exp(-R / lam))) / R ** 2

    @pytest.fixture(scope="class")
    def runs(self, r):
        """The profiled bed's summary and the uniform bed's of its mean porosity."""
        common = ["--drive", "suction", "--suction-mmH2O", 500, "--diameter-mm", self.D * 1e3,
                  "--bed-height-mm", 200, "--cell-size-mm", 2.5, "--axial-cell-size-mm", 10]
        prof = r.run(r.case("radial_profile", *common, "--porosity", self.core, "--radial-profile", "exponential",
                            "--wall-porosity", self.wall, "--decay-length-mm", self.lam * 1e3))
        unif = r.run(r.case("radial_uniform", *common, "--porosity", self.mean_eps))
        return prof, unif

    def test_the_profile_beds_mean_porosity_equals_the_analytic_mean(self, runs):
        prof = runs[0]
        assert abs(prof["mean_bed_porosity"] - self.mean_eps) < 2e-3, \
            f"profile bed mean porosity equals the analytic mean: {prof['mean_bed_porosity']:.5f} vs {self.mean_eps:.5f}"

    def test_a_looser_wall_gives_more_flow_than_the_uniform_bed(self, runs):
        prof, unif = runs
        assert prof["flow_m3_per_s"] > unif["flow_m3_per_s"], \
            (f"looser wall gives more flow than the uniform bed: {prof['flow_m3_per_s']:.5g} vs "
             f"{unif['flow_m3_per_s']:.5g} m3/s (+{100 * (prof['flow_m3_per_s'] / unif['flow_m3_per_s'] - 1):.1f} %)")

    def test_the_profile_flow_is_the_parallel_annuli_estimate_within_3_percent(self, runs):
        prof = runs[0]
        core, wall, lam, R = self.core, self.wall, self.lam, self.R
        grad = prof["dp_bed_Pa"] / prof["bed_height_m"]
        mu, rho = prof["gas_viscosity_Pa_s"], prof["gas_density_kg_per_m3"]
        n = 20000
        q = 0.0
        for i in range(n):  # midpoint rule over annuli
            rr = (i + 0.5) * R / n
            eps = core + (wall - core) * math.exp(-(R - rr) / lam)
            q += 2 * math.pi * rr * (R / n) * ergun_velocity(grad, eps, self.d, 1.0, mu, rho)
        q *= prof["bed_area_m2"] / (math.pi * R ** 2)  # the polygonal mesh's area
        dev = prof["flow_m3_per_s"] / q - 1
        assert abs(dev) < 0.03, \
            f"profile flow vs parallel annuli: {prof['flow_m3_per_s']:.5g} vs {q:.5g} m3/s ({100 * dev:+.2f} %)"


class TestMeshIndependence:
    """The standard pot mesh is fine enough: halving the cell size, with a radial profile,
    changes the bed drop by less than 1 %."""

    def test_halving_the_cell_size_changes_the_bed_drop_by_less_than_1_percent(self, r):
        common = ["--velocity", 0.68, "--radial-profile", "exponential", "--porosity", 0.40,
                  "--wall-porosity", 0.75, "--decay-length-mm", 3]
        std = r.run(r.case("mesh_standard", *common))
        fine = r.run(r.case("mesh_refined", *common, "--cell-size-mm", 2.5))
        dev = fine["dp_bed_Pa"] / std["dp_bed_Pa"] - 1
        assert abs(dev) < 0.01, \
            (f"mesh independence (5 mm vs 2.5 mm cells): {std['dp_bed_Pa']:.2f} vs {fine['dp_bed_Pa']:.2f} Pa "
             f"({100 * dev:+.3f} %)")


class TestParallel:
    """Parallel runs give the serial answer: decomposePar + mpirun -np 2 equals serial to 1e-6
    relative (the decomposition must not change the physics)."""

    @pytest.fixture(scope="class")
    def runs(self, r):
        common = ["--diameter-mm", 70, "--bed-height-mm", 200, "--cell-size-mm", 5, "--velocity", 1.0,
                  "--radial-profile", "exponential", "--wall-porosity", 0.9, "--tolerance", 1e-9,
                  "--max-iterations", 2000]
        paths = [r.case("serial", *common), r.case("parallel", *common, "--np", 2)]
        for p in paths:
            r.set_entry(p, "system/fvSolution", "PIMPLE/residualTolerance", 1e-10)
        return r.run(paths[0], np=1), r.run(paths[1], np=2)

    def test_the_bed_drop_on_2_ranks_equals_the_serial_one(self, runs):
        s1, s2 = runs
        dev = s2["dp_bed_Pa"] / s1["dp_bed_Pa"] - 1
        assert abs(dev) < 1e-6, \
            f"parallel np=2 equals serial: {s1['dp_bed_Pa']:.10g} vs {s2['dp_bed_Pa']:.10g} Pa ({dev:+.2e})"

    def test_the_flow_on_2_ranks_equals_the_serial_one(self, runs):
        s1, s2 = runs
        assert abs(s2["flow_m3_per_s"] / s1["flow_m3_per_s"] - 1) < 1e-6, \
            f"parallel flow equals serial: {s1['flow_m3_per_s']:.10g} vs {s2['flow_m3_per_s']:.10g} m3/s"


class TestTransient:
    """Transient (PIMPLE) run from rest: after 0.5 s the bed drop reaches Ergun's steady value."""

    def test_a_transient_run_reaches_ergun_at_0_5_s(self, r):
        s = r.run(r.case("transient", "--diameter-mm", 50, "--bed-height-mm", 100, "--cell-size-mm", 5,
                         "--velocity", 1.0, "--transient"))
        exact = ergun_gradient(s["superficial_velocity_m_per_s"], 0.40, 0.003, 1.0, s["gas_viscosity_Pa_s"],
                               s["gas_density_kg_per_m3"]) * s["bed_height_m"]
        dev = s["dp_bed_Pa"] / exact - 1
        assert abs(dev) < 0.01 and abs(s["time"] - 0.5) < 1e-9, \
            f"transient run reaches Ergun: t = {s['time']} s: {s['dp_bed_Pa']:.2f} Pa vs {exact:.2f} Pa ({100 * dev:+.2f} %)"


class TestGasDensity:
    """The gas is air sucked in at ambient pressure through the pot mouth: its density is the ideal
    gas's at the mean bed pressure relative to the mouth, whatever the case fixes at its outlet
    (a velocity-driven case fixes the outlet at 0, so its mouth is at +dP). Ideal gas law here:
    rho = p M / (R T), M = 28.9647 g/mol, R = 8.314462618 J/(mol K)."""

    @pytest.mark.parametrize("label, args", [("velocity drive, 2.5 m/s", ["--velocity", 2.5]),
                                             ("suction, 1000 mm H2O", ["--drive", "suction", "--suction-mmH2O", 1000])])
    def test_the_gas_density_is_the_ideal_gas_at_the_mean_bed_pressure_relative_to_the_mouth(self, r, label, args):
        common = ["--diameter-mm", 50, "--bed-height-mm", 200, "--freeboard-mm", 20, "--cell-size-mm", 5,
                  "--porosity", 0.4]
        path = r.case("gas_" + label.split(",")[0].replace(" ", "_"), *common, *args)
        entries = {}
        with open(os.path.join(path, "constant/gasProperties")) as f:
            for line in f:
                parts = line.split("//")[0].replace(";", " ").split()
                if len(parts) == 2:
                    entries[parts[0]] = parts[1]
        p_amb, T = float(entries["ambientPressure"]), float(entries["temperature"])
        s = r.run(path)
        p_mean = p_amb + 0.5 * (s["p_bed_top_Pa"] + s["p_bed_bottom_Pa"]) - s["p_inlet_Pa"]
        expected = p_mean * 28.9647e-3 / (8.314462618 * T)
        dev = s["gas_density_kg_per_m3"] / expected - 1
        assert abs(dev) < 1e-4 and p_mean < p_amb - 0.4 * s["dp_bed_Pa"], \
            (f"gas density at the mean bed pressure relative to the mouth, {label}: "
             f"{s['gas_density_kg_per_m3']:.6g} kg/m3 vs {expected:.6g} at {p_mean:.0f} Pa "
             f"(bed dP {s['dp_bed_Pa']:.0f} Pa, mouth {s['p_inlet_Pa']:.0f} Pa; {100 * dev:+.4f} %)")


BAD_ENTRIES = [
    ("negative diameter", "constant/bedProperties", "prescribed/diameter", -0.003, ["diameter", "-0.003", "(0, inf)"]),
    ("porosity above 1", "constant/bedProperties", "prescribed/porosity", 1.2, ["porosity", "1.2", "(0, 1]"]),
    ("porosity zero", "constant/bedProperties", "prescribed/porosity", 0, ["porosity", "(0, 1]"]),
    ("unknown source", "constant/bedProperties", "source", "magic", ["source magic", "prescribed, fields, registry"]),
    ("unknown drag model", "constant/bedProperties", "dragModel", "Stokes", ["dragModel Stokes", "Gidaspow"]),
    ("unknown endCells", "constant/bedProperties", "endCells", "smart", ["endCells smart", "layered, cellMean"]),
    ("unknown switching", "constant/bedProperties", "GidaspowCoeffs/switching", "soft", ["switching soft", "sharp", "blended"]),
    ("negative temperature", "constant/gasProperties", "temperature", -5, ["temperature", "-5", "> 0"]),
    ("unknown mouth patch", "constant/gasProperties", "mouthPatch", "sky", ["mouthPatch sky", "no such patch", "top"]),
    ("missing field", "constant/bedProperties", "source", "fields", ["alpha.air", "missing"]),
    # The report never falls back to another field (the interstitial phi; a bed-less pot).
    ("report flux missing", "system/controlDict", "functions/potGrate/flux", "alphaPhiTypo",
     ["superficial flux alphaPhiTypo", "interstitial"]),
    ("report porosity missing", "system/controlDict", "functions/potGrate/alpha", "alpha.typo",
     ["fluid-fraction field alpha.typo"]),
    # The inlet's U = U_s/alpha needs the porosity at the mouth; no silent guess.
    ("inlet porosity missing", "0/U", "boundaryField/top/alpha", "alpha.typo",
     ["superficialVelocityInlet", "alpha.typo", "not in the object registry"]),
]


class TestBadInput:
    """Bad input never runs silently: an invalid entry stops packedBedFoam with a FatalError
    naming it."""

    @pytest.mark.parametrize("label, dictionary, entry, value, needles", BAD_ENTRIES, ids=[c[0] for c in BAD_ENTRIES])
    def test_an_invalid_entry_stops_the_solver_naming_it(self, r, label, dictionary, entry, value, needles):
        path = r.case("bad_" + label.replace(" ", "_"), "--diameter-mm", 50, "--bed-height-mm", 50,
                      "--cell-size-mm", 10)
        r.set_entry(path, dictionary, entry, value)
        res = r.run(path, expect_fail=True)
        with open(os.path.join(path, "log.packedBedFoam")) as f:
            log = f.read()
        excerpt = log[log.find("FOAM FATAL"):][:300].replace("\n", " ") if "FOAM FATAL" in log else log[-300:]
        assert res.returncode != 0 and "FOAM FATAL" in log and all(n in log for n in needles), \
            f"bad input: {label} (rc {res.returncode}): {excerpt}"

    def test_the_generator_refuses_porosity_1_5_before_writing_a_case(self, r):
        res = subprocess.run([r.sinterbed, "case", "-o", os.path.join(r.workdir, "never"), "--porosity", "1.5"],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        assert res.returncode != 0 and "bed.porosity = 1.5" in res.stdout and "(0, 1]" in res.stdout, \
            f"generator refuses porosity 1.5 (rc {res.returncode}): {res.stdout.strip()}"


LIMITS = [
    ("cell size 1e-9 mm", ["--cell-size-mm", "1e-9"],
     ["mesh.cell_size_mm = 1e-09:", "cells, more than the limit of 2e+07"]),
    ("pot diameter 1e300 mm", ["--diameter-mm", "1e300"], ["pot.diameter_mm = 1e+300:", "[10, 5000] mm"]),
    ("bed height 1e300 mm", ["--bed-height-mm", "1e300"], ["pot.bed_height_mm = 1e+300:", "[10, 5000] mm"]),
    ("bed height 2 mm", ["--bed-height-mm", "2"], ["pot.bed_height_mm = 2:", "[10, 5000] mm"]),
    ("temperature 1e300 K", ["--temperature-K", "1e300"], ["flow.temperature_k = 1e+300:", "[170, 1900] K"]),
    ("temperature 20 K", ["--temperature-K", "20"], ["flow.temperature_k = 20:", "[170, 1900] K"]),
    ("velocity 1e300 m/s", ["--velocity", "1e300"], ["flow.velocity_m_s = 1e+300:", "(0, 30] m/s"]),
    ("suction 9000 mm H2O", ["--drive", "suction", "--suction-mmH2O", "9000"],
     ["flow.suction_mm_h2o = 9000:", "at most half the ambient pressure, 5166.14 mm H2O"]),
    ("particle 1e-5 mm", ["--particle-diameter-mm", "1e-5"], ["bed.particle_diameter_mm = 1e-05:", "[0.001, 5000] mm"]),
]


class TestGeneratorLimits:
    """Impossible cases are refused before anything is written: each error names the field, the
    value and the allowed range (the cell count against its limit for a mesh too fine)."""

    @pytest.mark.parametrize("label, args, needles", LIMITS, ids=[c[0] for c in LIMITS])
    def test_an_impossible_case_is_refused_naming_the_field_the_value_and_the_range(self, r, label, args, needles):
        out = os.path.join(r.workdir, "limit_" + label.replace(" ", "_"))
        shutil.rmtree(out, ignore_errors=True)
        res = subprocess.run([r.sinterbed, "case", "-o", out, *args], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
        assert res.returncode != 0 and all(n in res.stdout for n in needles) and not os.path.exists(out), \
            f"generator refuses {label}: {res.stdout.strip()[-300:] or f'exit {res.returncode}'}"


def flow(r, path, *args):
    """`sinterbed flow` into PATH (not cleared first); its summary."""
    res = subprocess.run([r.sinterbed, "flow", "-o", path, *map(str, args)], stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True)
    assert res.returncode == 0, f"sinterbed flow -o {path} exited {res.returncode}:\n{res.stdout[-3000:]}"
    with open(os.path.join(path, "postProcessing/potGrate/summary.json")) as f:
        return json.load(f)


class TestRerun:
    """`sinterbed flow` into the folder of an earlier run starts afresh: the rerun's answer is a
    fresh folder's and Ergun's at the new velocity (or porosity), not the old run's restarted.
    A non-empty folder that is not a sinterbed case is refused, its files untouched."""

    @pytest.fixture(scope="class")
    def runs(self, r):
        """A run at 0.9 m/s, then at 0.5 m/s in the same folder, one at 0.5 m/s in a fresh folder, and
        one at porosity 0.45 in the first folder."""
        path, fresh = os.path.join(r.workdir, "rerun"), os.path.join(r.workdir, "rerun_fresh")
        for p in (path, fresh):
            shutil.rmtree(p, ignore_errors=True)
        flow(r, path, *TINY, "--velocity", 0.9)
        again = flow(r, path, *TINY, "--velocity", 0.5)
        ref = flow(r, fresh, *TINY, "--velocity", 0.5)
        looser = flow(r, path, *TINY, "--velocity", 0.5, "--porosity", 0.45)
        return again, ref, looser

    def test_a_rerun_at_0_5_m_s_after_0_9_m_s_reports_0_5_m_s(self, runs):
        again = runs[0]
        assert abs(again["superficial_velocity_m_per_s"] - 0.5) < 1e-6, \
            f"rerun at 0.5 m/s after 0.9 m/s reports 0.5 m/s: {again['superficial_velocity_m_per_s']:.6g} m/s"

    def test_a_rerun_equals_a_fresh_folders_run(self, runs):
        again, ref, _ = runs
        assert abs(again["dp_bed_Pa"] / ref["dp_bed_Pa"] - 1) < 1e-9 and again["time"] == ref["time"], \
            (f"rerun equals a fresh folder's run: {again['dp_bed_Pa']:.6f} Pa after {again['time']:g} iterations "
             f"vs fresh {ref['dp_bed_Pa']:.6f} Pa after {ref['time']:g}")

    def test_the_reruns_bed_drop_is_erguns_at_0_5_m_s(self, runs):
        again = runs[0]
        exact = ergun_gradient(0.5, 0.40, 0.003, 1.0, again["gas_viscosity_Pa_s"], again["gas_density_kg_per_m3"]) * 0.050
        assert abs(again["dp_bed_Pa"] / exact - 1) < 0.01, \
            f"rerun's bed drop is Ergun's at 0.5 m/s: {again['dp_bed_Pa']:.2f} Pa vs {exact:.2f} Pa"

    def test_a_rerun_at_porosity_0_45_is_erguns_at_0_45(self, runs):
        looser = runs[2]
        exact = ergun_gradient(0.5, 0.45, 0.003, 1.0, looser["gas_viscosity_Pa_s"], looser["gas_density_kg_per_m3"]) * 0.050
        assert abs(looser["dp_bed_Pa"] / exact - 1) < 0.01 and abs(looser["mean_bed_porosity"] - 0.45) < 1e-9, \
            (f"rerun at porosity 0.45 is Ergun's at 0.45: {looser['dp_bed_Pa']:.2f} Pa vs {exact:.2f} Pa, "
             f"porosity {looser['mean_bed_porosity']:.6g}")

    def test_a_folder_of_other_files_is_refused_naming_it_untouched(self, r):
        foreign = os.path.join(r.workdir, "not_a_case")
        shutil.rmtree(foreign, ignore_errors=True)
        os.makedirs(os.path.join(foreign, "100"))
        for name in ("thesis.tex", "100/results.csv"):
            with open(os.path.join(foreign, name), "w") as f:
                f.write("a user's file\n")
        res = subprocess.run([r.sinterbed, "flow", "-o", foreign, *map(str, TINY)], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
        kept = all(os.path.exists(os.path.join(foreign, n)) for n in ("thesis.tex", "100/results.csv"))
        assert (res.returncode != 0 and foreign in res.stdout and "not a sinterbed case" in res.stdout and kept
                and not os.path.exists(os.path.join(foreign, "system"))), \
            f"a folder of other files is refused, naming it, untouched (rc {res.returncode}): {res.stdout.strip()[-300:]}"


def file_list(path):
    """Every file and folder under PATH, relative to it."""
    out = set()
    for root, dirs, files in os.walk(path):
        for name in dirs + files:
            out.add(os.path.relpath(os.path.join(root, name), path))
    return out


def text_files_naming(path, needle):
    """Files under PATH (logs aside) whose text contains NEEDLE."""
    hits = []
    for root, _, files in os.walk(path):
        for name in files:
            if name.startswith("log."):
                continue
            with open(os.path.join(root, name), "rb") as f:
                if needle.encode() in f.read():
                    hits.append(os.path.relpath(os.path.join(root, name), path))
    return hits


class TestRelocate:
    """A case folder can be moved (or tarred) and rerun: nothing in it names the folder it was
    written in, and its Allrun finds the solver through PATH, not through the build that wrote
    it. Run, move, clean and rerun: the same summary, bit for bit; rerun the moved folder as it
    is (a restart from its latest time): the same answer to the convergence tolerance."""

    @pytest.fixture(scope="class")
    def moved(self, r):
        """The case run in one folder and moved to another: the first run's summary, the folders."""
        home, away = os.path.join(r.workdir, "relocate_here"), os.path.join(r.workdir, "relocate_moved")
        for p in (home, away):
            shutil.rmtree(p, ignore_errors=True)
        r.case("relocate_here", *TINY, "--velocity", 1.0)
        first = r.run(home)
        shutil.move(home, away)
        return {"first": first, "home": home, "away": away}

    @pytest.fixture(scope="class")
    def restarted(self, r, moved):
        return r.run(moved["away"])

    @pytest.fixture(scope="class")
    def cleaned_rerun(self, r, moved, restarted):
        subprocess.run(["bash", os.path.join(moved["away"], "Allclean")], check=True)
        return r.run(moved["away"])

    def test_no_file_of_the_moved_case_names_its_first_folder(self, moved):
        named = text_files_naming(moved["away"], moved["home"])
        assert not named, f"no file of the moved case names its first folder: {', '.join(named)}"

    def test_no_dictionary_names_the_build_folder(self, r, moved):
        build = os.path.dirname(os.path.dirname(os.path.abspath(r.sinterbed)))
        named = [f for f in text_files_naming(moved["away"], build) if f != "Allrun"]
        assert not named, f"no dictionary names the build folder: {', '.join(named)}"

    def test_the_moved_case_rerun_as_it_is_restarts_to_the_same_answer(self, moved, restarted):
        first = moved["first"]
        dev = restarted["dp_bed_Pa"] / first["dp_bed_Pa"] - 1
        assert abs(dev) < 1e-4, \
            f"moved case rerun as it is (restart): {restarted['dp_bed_Pa']:.6f} vs {first['dp_bed_Pa']:.6f} Pa ({dev:+.1e})"

    def test_the_moved_case_cleaned_and_rerun_gives_the_same_summary(self, moved, cleaned_rerun):
        first, again = moved["first"], cleaned_rerun
        differ = [k for k in first if isinstance(first[k], (int, float)) and again[k] != first[k]]
        assert not differ, \
            (f"moved case cleaned and rerun gives the same summary: {again['dp_bed_Pa']!r} vs {first['dp_bed_Pa']!r} Pa, "
             f"flow {again['flow_m3_per_s']!r} vs {first['flow_m3_per_s']!r} m3/s (differ: {differ})")

    def test_allrun_without_the_solver_on_path_says_what_to_source(self, moved, cleaned_rerun):
        env = {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/tmp")}
        res = subprocess.run([os.path.join(moved["away"], "Allrun")], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True, env=env)
        assert (res.returncode != 0 and "packedBedFoam is not on PATH" in res.stdout
                and "sinterbed-env.sh" in res.stdout), \
            f"Allrun without the solver on PATH says what to source (rc {res.returncode}): {res.stdout.strip()[-300:]}"


def latest_time(path):
    times = [n for n in os.listdir(path) if os.path.isdir(os.path.join(path, n)) and n != "0"
             and n.replace(".", "", 1).isdigit()]
    return max(times, key=float)


def fields_case(r):
    """A `fields` case, which reads its bed from 0/: the fields a prescribed run wrote."""
    source = r.case("allclean_bed", *TINY)
    r.run(source)
    path = r.case("allclean_fields", *TINY, "--source", "fields")
    for name in ("alpha.air", "dp", "sphericity", "U.particles", "bedFraction"):
        shutil.copy(os.path.join(source, latest_time(source), name), os.path.join(path, "0", name))
    return path


class TestAllclean:
    """Allclean removes exactly what Allrun made: after run + clean the case holds the files it was
    written with and the user's own, no more and no fewer (serial and parallel runs, and a
    `fields` case, whose bed is the user's 0/ files)."""

    @pytest.fixture(scope="class", params=["np 1", "np 2", "fields case"])
    def run_and_clean(self, request, r):
        """The case's files as written (with a user's own), after its run and after Allclean."""
        label = request.param
        if label == "fields case":
            path, np = fields_case(r), 1
        else:
            np = int(label[3:])
            path = r.case(f"allclean_np{np}", *TINY, "--np", np)
        os.makedirs(os.path.join(path, "1st-try"))
        with open(os.path.join(path, "1st-try", "notes.txt"), "w") as f:
            f.write("a user's file whose name starts with a digit\n")
        written = file_list(path)
        r.run(path, np=np)
        ran = file_list(path)
        subprocess.run(["bash", os.path.join(path, "Allclean")], check=True)
        return label, written, ran, file_list(path)

    def test_the_run_made_files(self, run_and_clean):
        label, written, ran, _ = run_and_clean
        assert len(ran - written) > 5, f"{label}: the run made files: {len(ran - written)} new"

    def test_allclean_leaves_the_written_case(self, run_and_clean):
        label, written, _, cleaned = run_and_clean
        assert cleaned == written, \
            (f"{label}: Allclean leaves the written case: left {sorted(cleaned - written)[:6]}, "
             f"removed {sorted(written - cleaned)[:6]}")


def post_process(r, path, *extra):
    """packedBedFoam -postProcess -latestTime on a finished case: (exit status, output)."""
    res = subprocess.run(["packedBedFoam", "-case", path, "-postProcess", "-latestTime", *extra],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=r.env)
    return res.returncode, res.stdout


def read_summary(path):
    with open(os.path.join(path, "postProcessing/potGrate/summary.json")) as f:
        return json.load(f)


class TestPostprocess:
    """packedBedFoam -postProcess on a finished case reports what the run reported, bit for bit;
    a case whose bed cannot be had stops with a clear error and leaves the run's summary alone
    (never a summary of a pot without its bed, porosity 1)."""

    @pytest.fixture(scope="class")
    def replayed(self, r):
        """The run's summary, -postProcess's exit status and the summary it wrote."""
        path = r.case("postprocess", *TINY, "--velocity", 1.0, "--radial-profile", "exponential",
                      "--wall-porosity", 0.6)
        run = r.run(path)
        rc, _ = post_process(r, path)
        return {"path": path, "run": run, "rc": rc, "pp": read_summary(path)}

    def test_post_process_latest_time_reproduces_the_runs_summary(self, replayed):
        rc, run, pp = replayed["rc"], replayed["run"], replayed["pp"]
        same = all(pp[k] == run[k] for k in run if isinstance(run[k], (int, float)))
        assert rc == 0 and same, \
            (f"-postProcess -latestTime reproduces the run's summary: exit {rc}; dp {pp['dp_bed_Pa']!r} vs "
             f"{run['dp_bed_Pa']!r} Pa, porosity {pp['mean_bed_porosity']!r} vs {run['mean_bed_porosity']!r}, "
             f"rho {pp['gas_density_kg_per_m3']!r} vs {run['gas_density_kg_per_m3']!r}")

    def test_post_process_without_a_bed_stops_with_a_clear_error_and_leaves_the_summary(self, r, replayed):
        # A registry bed with no coupling to map it and no written bed fields: an error, not porosity 1.
        path = replayed["path"]
        r.set_entry(path, "constant/bedProperties", "source", "registry")
        os.remove(os.path.join(path, latest_time(path), "alpha.air"))
        rc, out = post_process(r, path)
        after = read_summary(path)
        assert (rc != 0 and "FOAM FATAL" in out and "no coupling function object has mapped a bed" in out
                and after == replayed["pp"]), \
            (f"-postProcess without a bed stops with a clear error: exit {rc}, porosity in the summary "
             f"{after['mean_bed_porosity']}: " + out[out.find("FOAM FATAL"):][:250].replace("\n", " "))


class TestSuperficialFlux:
    """phi is the interstitial flux, alphaPhi the superficial one (the flow): flowRatePatch, the
    standard function object, on alphaPhi gives the summary's flow (the velocity times the pot's
    area), on phi the flow over the porosity at the outlet (the grid, porosity 0.4: 2.5 times)."""

    @pytest.fixture(scope="class")
    def flows(self, r):
        path = r.case("superficial_flux", *TINY, "--velocity", 1.0, "--porosity", 0.4)
        s = r.run(path)
        flows = {}
        for flux in ("alphaPhi", "phi"):
            rc, out = post_process(r, path, "-func", f"flowRatePatch(name=outlet,{flux})")
            dat = os.path.join(path, "postProcessing", f"flowRatePatch(name=outlet,{flux})", latest_time(path),
                               "surfaceFieldValue.dat")
            with open(dat) as f:
                rows = [line.split() for line in f if not line.startswith("#") and line.strip()]
            flows[flux] = float(rows[-1][1]) if rc == 0 and rows else float("nan")
        return s, flows

    def test_flow_rate_patch_on_alpha_phi_is_the_flow(self, flows):
        s, flows = flows
        area_flow = 1.0 * s["bed_area_m2"]
        assert (abs(flows["alphaPhi"] / s["flow_m3_per_s"] - 1) < 1e-9
                and abs(flows["alphaPhi"] / area_flow - 1) < 1e-6), \
            (f"flowRatePatch on alphaPhi is the flow: {flows['alphaPhi']:.10g} vs summary {s['flow_m3_per_s']:.10g} "
             f"m3/s, U A {area_flow:.10g}")

    def test_flow_rate_patch_on_phi_is_the_flow_over_the_outlet_porosity(self, flows):
        flows = flows[1]
        assert abs(flows["phi"] / flows["alphaPhi"] - 2.5) < 1e-6, \
            (f"flowRatePatch on phi is the flow over the outlet porosity: {flows['phi']:.10g} m3/s, "
             f"{flows['phi'] / flows['alphaPhi']:.6f} x the flow")


class TestSuperficialInlet:
    """The velocity drive fixes the SUPERFICIAL velocity at the mouth (the air flow per unit
    area), whatever the porosity there. A bed filled to the mouth (no freeboard) and looser at
    the wall, so that the porosity varies across the inlet, reports the requested velocity and
    a flow of U A. (Fixing the interstitial velocity there would deliver the mouth's porosity
    times the request: about 0.45 U here.)"""
    u = 0.68

    @pytest.fixture(scope="class")
    def run(self, r):
        path = r.case("superficial_inlet", "--diameter-mm", 50, "--bed-height-mm", 50, "--freeboard-mm", 0,
                      "--cell-size-mm", 10, "--velocity", self.u, "--porosity", 0.4, "--radial-profile", "exponential",
                      "--wall-porosity", 0.7, "--decay-length-mm", 5)
        s = r.run(path)
        with open(os.path.join(path, "postProcessing/potGrate/axialProfile.csv")) as f:
            rows = [line.split(",") for line in f if line[0] not in "#z"]
        return s, float(max(rows, key=lambda row: float(row[0]))[2])

    def test_the_bed_reaches_the_mouth(self, run):
        mouth = run[1]
        assert mouth < 0.6, f"the bed reaches the mouth: porosity of the top cell layer {mouth:.4f}"

    def test_the_superficial_velocity_is_the_request(self, run):
        us, u = run[0]["superficial_velocity_m_per_s"], self.u
        assert abs(us / u - 1) < 1e-6, f"superficial velocity is the request: {us:.10g} m/s vs {u} m/s ({us / u - 1:+.2e})"

    def test_the_flow_is_u_a(self, run):
        s, u = run[0], self.u
        area = s["bed_area_m2"]
        assert abs(s["flow_m3_per_s"] / (u * area) - 1) < 1e-6, \
            f"flow is U A: {s['flow_m3_per_s']:.10g} m3/s vs {u * area:.10g} m3/s"

    def test_the_area_is_the_pots_cross_section(self, run):
        area, circle = run[0]["bed_area_m2"], math.pi * 0.025 ** 2
        assert abs(area / circle - 1) < 1e-3, \
            f"the area is the pot's cross-section (the mesh's polygon): {area:.6g} m2 vs pi D^2/4 = {circle:.6g} m2"


def strict_json(path):
    """A JSON file parsed as JSON is defined: NaN, Infinity and trailing text are errors."""
    def refuse(name):
        raise ValueError(f"{path}: {name} is not JSON")
    with open(path) as f:
        return json.loads(f.read(), parse_constant=refuse)


def same_to_printed_digits(value, printed, digits):
    """VALUE, written with DIGITS significant digits, is the number PRINTED."""
    return float(f"{value:.{digits - 1}e}") == float(printed)


DAT_KEYS = {"pBedTop": "p_bed_top_Pa", "pBedBottom": "p_bed_bottom_Pa", "dpBed": "dp_bed_Pa",
            "dpBed_mmH2O": "dp_bed_mmH2O", "pInlet": "p_inlet_Pa", "pOutlet": "p_outlet_Pa", "dpPot": "dp_pot_Pa",
            "flow_m3s": "flow_m3_per_s", "flow_m3min": "flow_m3_per_min", "Us": "superficial_velocity_m_per_s",
            "JPU": "jpu"}
LOG_KEYS = ("dp_bed_Pa", "dp_bed_mmH2O", "dp_pot_Pa", "flow_m3_per_min", "superficial_velocity_m_per_s", "jpu")
ARITHMETIC = {"flow_m3_per_min": lambda s: 60 * s["flow_m3_per_s"],
              "superficial_velocity_m_per_s": lambda s: s["flow_m3_per_s"] / s["bed_area_m2"],
              "dp_bed_Pa": lambda s: s["p_bed_top_Pa"] - s["p_bed_bottom_Pa"],
              "dp_pot_Pa": lambda s: s["p_inlet_Pa"] - s["p_outlet_Pa"],
              "bed_height_m": lambda s: s["bed_top_m"] - s["bed_bottom_m"],
              "dp_bed_per_length_Pa_per_m": lambda s: s["dp_bed_Pa"] / s["bed_height_m"]}


class TestSummaryJson:
    """summary.json is JSON with the run's doubles in full: it parses strictly; each number equals
    the one the report printed in its .dat file (13 significant digits) and its log line (the
    case's writePrecision) to the printed digits; and the derived entries are, to the last bit,
    the arithmetic of the others (m3/min = 60 m3/s, U = Q/A, the drops the pressure differences),
    which no shortened number passes."""

    @pytest.fixture(scope="class")
    def case(self, r):
        path = r.case("summary_json", *TINY, "--velocity", 0.9, "--radial-profile", "exponential", "--wall-porosity", 0.6)
        r.run(path)
        return path

    @pytest.fixture(scope="class")
    def s(self, case):
        try:
            return strict_json(os.path.join(case, "postProcessing/potGrate/summary.json"))
        except ValueError as e:
            pytest.fail(f"summary.json parses as JSON: {e}")

    @pytest.fixture(scope="class")
    def dat(self, case):
        """The last row of the report's .dat file, by column."""
        with open(os.path.join(case, "postProcessing/potGrate/0/potGrate.dat")) as f:
            lines = [line for line in f if line.strip()]
        columns = lines[[i for i, line in enumerate(lines) if line.startswith("#")][-1]].lstrip("#").split()
        return dict(zip(columns, lines[-1].split()))

    @pytest.fixture(scope="class")
    def logged(self, case):
        """The case's writePrecision and the log's last report line, by summary key."""
        with open(os.path.join(case, "system/controlDict")) as f:
            precision = int(re.search(r"^writePrecision\s+(\d+);", f.read(), re.M).group(1))
        with open(os.path.join(case, "log.packedBedFoam")) as f:
            lines = re.findall(r"potGrateReport potGrate: bed dP = (\S+) Pa \((\S+) mm H2O\), pot dP = (\S+) Pa, "
                               r"flow = (\S+) m3/min, Us = (\S+) m/s, JPU = (\S+)", f.read())
        assert lines, "the log prints the report: no potGrateReport line in log.packedBedFoam"
        return precision, dict(zip(LOG_KEYS, lines[-1]))

    def test_summary_json_parses_as_json(self, s):
        assert isinstance(s, dict), f"summary.json parses as a JSON object: {type(s).__name__}"

    @pytest.mark.parametrize("col", list(DAT_KEYS))
    def test_the_summary_number_is_the_dats_to_its_printed_digits(self, s, dat, col):
        key = DAT_KEYS[col]
        digits = len(dat[col].split("e")[0].replace("-", "").replace(".", ""))
        assert same_to_printed_digits(s[key], dat[col], digits), \
            f"summary {key} is the .dat's {col} to its {digits} digits: {s[key]!r} vs {dat[col]}"

    @pytest.mark.parametrize("key", LOG_KEYS)
    def test_the_summary_number_is_the_logs_to_the_write_precision(self, s, logged, key):
        precision, printed = logged[0], logged[1][key]
        assert float(f"{s[key]:.{precision}g}") == float(printed), \
            f"summary {key} is the log's to {precision} digits: {s[key]!r} vs {printed}"

    @pytest.mark.parametrize("key", list(ARITHMETIC))
    def test_the_derived_summary_entry_is_its_arithmetic_bit_for_bit(self, s, logged, key):
        value = ARITHMETIC[key](s)
        assert s[key] == value, f"summary {key} is its arithmetic, bit for bit: {s[key]!r} vs {value!r}"
