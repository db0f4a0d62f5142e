"""Integration tests of the DEM -> CFD coupling (sinterbedCoupling), one CTest test a class
(coupling.ergun_velocities for TestErgunVelocities, and so on).

A small bed of 6 mm beads is poured with `sinterbed pack` (the LIGGGHTS peer protocol, shortened
settle), then `sinterbed flow --bed-file` runs the coupled pot-grate case. Expectations are
computed independently of the solver: Ergun's equation at the DEM bed's own overall porosity, the
Eisfeld-Schnitzlein (2001) wall-corrected correlation beside it, conservation of the solid volume,
the force balance between the drag on the particles and the pressure force.

Environment: SINTERBED (the program), WORKDIR (a scratch folder), SINTERBED_SOURCE (the tree)."""
import filecmp
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np
import pytest

# The correlations the validation suite reports (one implementation of each).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
from validation.correlations import eisfeld_schnitzlein, ergun  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "openfoam_case"))
from case_runner import tool_env  # noqa: E402


def read_json(path):
    with open(path) as f:
        return json.load(f)


def latest_time(path):
    times = [n for n in os.listdir(path) if os.path.isdir(os.path.join(path, n)) and n != "0"
             and n.replace(".", "", 1).isdigit()]
    return max(times, key=float)


def numbers_equal(a, b):
    return all(a[k] == b[k] for k in a if isinstance(a[k], (int, float)) and not isinstance(a[k], bool))


def strict_json(path):
    """A JSON file parsed as JSON is defined: NaN, Infinity and trailing text are errors."""
    def refuse(name):
        raise ValueError(f"{path}: {name} is not JSON")
    with open(path) as f:
        return json.loads(f.read(), parse_constant=refuse)


class Env:
    def __init__(self, sinterbed, recipe_script, workdir):
        self.sinterbed, self.recipe_script, self.workdir = sinterbed, recipe_script, workdir
        self.env = tool_env(sinterbed)
        os.makedirs(workdir, exist_ok=True)

    def allrun(self, case):
        return subprocess.run(["bash", os.path.join(case, "Allrun")], stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True, env=self.env)

    def post_process(self, case, *extra):
        res = subprocess.run(["packedBedFoam", "-case", case, "-postProcess", "-latestTime", *extra],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=self.env)
        return res.returncode, res.stdout

    def bed(self, d, n=0, settle=0.25, E=0):
        """Pour a bed (kept in the work folder for the tests after) and return its HDF5 path."""
        out = os.path.join(self.workdir, f"bed_d{d}_n{n}" + (f"_E{E:g}" if E else ""))
        h5 = os.path.join(out, "bed.h5")
        if not os.path.exists(h5):
            os.makedirs(out, exist_ok=True)
            args = ["/usr/bin/python3", self.recipe_script, "--d", str(d), "--tsettle", str(settle)]
            if n:
                args += ["--N", str(n)]
            if E:
                args += ["--E", str(E)]
            recipe = subprocess.run(args, check=True, stdout=subprocess.PIPE, text=True).stdout
            if E:
                # Soft beads: pour gently (the zone rides 1 cm above the bed) and allow the
                # overlaps a soft bead makes on landing.
                recipe = recipe.replace("initial_velocity = -1.0", "initial_velocity = -0.7\nfollow_gap = 0.01")
                recipe += "\n[checks]\nmax_overlap_ratio = 1.0\n"
            with open(os.path.join(out, "recipe.toml"), "w") as f:
                f.write(recipe)
            # One thread: CTest runs tests side by side, and two DEM runs of two
            # threads each on two cores stall each other at every colour barrier.
            subprocess.run([self.sinterbed, "pack", os.path.join(out, "recipe.toml"), "-o", out, "-q",
                            "--threads", "1"],
                           check=True, stdout=subprocess.DEVNULL)
        return h5

    def flow(self, name, bed, *args, expect_fail=False, freeboard_mm=40):
        path = os.path.join(self.workdir, name)
        res = subprocess.run([self.sinterbed, "flow", "-o", path, "--bed-file", bed, "--diameter-mm", "70",
                              "--freeboard-mm", str(freeboard_mm), *map(str, args)], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
        if expect_fail:
            return res
        assert res.returncode == 0, f"sinterbed flow {name} exited {res.returncode}:\n{res.stdout[-3000:]}"
        return (read_json(os.path.join(path, "postProcessing/potGrate/summary.json")),
                read_json(os.path.join(path, "postProcessing/coupling/coupling.json")))


@pytest.fixture(scope="module")
def env():
    return Env(os.environ["SINTERBED"],
               os.path.join(os.environ["SINTERBED_SOURCE"], "benchmarks", "dem", "make_pour_recipe.py"),
               os.environ["WORKDIR"])


@pytest.fixture(scope="module")
def bed6(env):
    """The bed of 6 mm beads most tests use."""
    return env.bed(0.006)


class TestErgunVelocities:
    """A DEM bed gives Ergun's pressure drop at its own porosity: five velocities, within 5 %
    (6 mm beads: their small bed keeps the test short)."""

    @pytest.mark.parametrize("u", [0.5, 1.0, 1.5, 2.0, 2.5])
    def test_the_bed_drop_is_erguns_at_the_dem_porosity_within_5_percent(self, env, bed6, u):
        d = 0.006
        s, c = env.flow(f"ergun_u{u}", bed6, "--velocity", u, "--cell-size-mm", 6)
        eps = c["dem_porosity_overall"]
        mu, rho, us = s["gas_viscosity_Pa_s"], s["gas_density_kg_per_m3"], s["superficial_velocity_m_per_s"]
        grad = s["dp_bed_Pa"] / s["bed_height_m"]
        e = ergun(us, eps, d, mu, rho)
        es = eisfeld_schnitzlein(us, eps, d, 0.070, mu, rho)
        assert abs(grad / e - 1) < 0.05, \
            (f"U = {u} m/s: bed drop vs Ergun at the DEM porosity {eps:.4f}: {s['dp_bed_Pa']:.1f} Pa; "
             f"Ergun {e * s['bed_height_m']:.1f} Pa ({100 * (grad / e - 1):+.2f} %), "
             f"Eisfeld-Schnitzlein {es * s['bed_height_m']:.1f} Pa ({100 * (grad / es - 1):+.2f} %)")


class TestConservation:
    """Mapping the particles onto the mesh keeps their solid volume (to 1e-6) for any smoothing
    width: a lost or doubled volume would shift the porosity and so the drag."""

    @pytest.fixture(scope="class", params=[0, 1, 2])
    def mapped(self, request, env, bed6):
        width = request.param
        return width, env.flow(f"conserve_w{width}", bed6, "--velocity", 1.0, "--cell-size-mm", 6,
                               "--smoothing-width", width, "--max-iterations", 5)[1]

    @pytest.mark.parametrize("key", ["solid_volume_deposited_m3", "solid_volume_smoothed_m3"])
    def test_the_mapped_solid_volume_is_the_particles_to_1e_6(self, mapped, key):
        width, c = mapped
        rel = c[key] / c["solid_volume_particles_m3"] - 1
        assert abs(rel) < 1e-6, f"smoothing width {width}: {key}: relative error {rel:.2e}"


class TestForceBalance:
    """Momentum balance of a one-way (rigid) bed: the drag summed over the particles equals
    dP x A within 1 %, so the forces handed to the DEM are the ones the gas feels."""

    def test_the_drag_on_the_particles_is_the_bed_dp_times_a_within_1_percent(self, env, bed6):
        s, c = env.flow("balance", bed6, "--velocity", 1.5, "--cell-size-mm", 6)
        drag = -c["drag_on_particles_N"][2]
        force = s["dp_bed_Pa"] * s["bed_area_m2"]
        assert abs(drag / force - 1) < 0.01, \
            f"drag on the particles vs bed dP x A: {drag:.5g} N vs {force:.5g} N ({100 * (drag / force - 1):+.3f} %)"


class TestMeshCells:
    """The answer does not hang on the mesh: the pressure drop changes by less than 3 % as the
    cell size grows from 1.5 particle diameters. With 6 mm beads in the 70 mm pot the generator
    allows cells up to a quarter of the diameter (17.5 mm, 2.9 d); 6 d needs the 3 mm bed of the
    validation suite."""

    @pytest.fixture(scope="class")
    def reference(self, env, bed6):
        return env.flow("mesh_9", bed6, "--velocity", 1.41, "--cell-size-mm", 9)[0]["dp_bed_Pa"]

    @pytest.mark.parametrize("cs", [12, 17.5])
    def test_a_coarser_mesh_changes_the_drop_by_less_than_3_percent(self, env, bed6, reference, cs):
        dp = env.flow(f"mesh_{cs}", bed6, "--velocity", 1.41, "--cell-size-mm", cs)[0]["dp_bed_Pa"]
        assert abs(dp / reference - 1) < 0.03, \
            (f"cell {cs} mm ({cs / 6:.2f} d) vs 9 mm (1.5 d): {dp:.2f} Pa vs {reference:.2f} Pa "
             f"({100 * (dp / reference - 1):+.2f} %)")


class TestParallel:
    """The coupled case under mpirun -np 2 deposits every sample exactly once and gives the serial
    pressure drop."""

    @pytest.fixture(scope="class")
    def runs(self, env, bed6):
        args = ["--velocity", 1.41, "--cell-size-mm", 6, "--tolerance", 1e-9, "--max-iterations", 1500]
        return env.flow("serial", bed6, *args), env.flow("parallel", bed6, *args, "--np", 2)

    def test_on_2_ranks_every_sample_is_deposited_once(self, runs):
        c2 = runs[1][1]
        rel = c2["solid_volume_smoothed_m3"] / c2["solid_volume_particles_m3"] - 1
        assert abs(rel) < 1e-6, f"np 2 solid volume: relative {rel:.2e}"

    def test_the_bed_drop_on_2_ranks_equals_the_serial_one(self, runs):
        s1, s2 = runs[0][0], runs[1][0]
        dev = s2["dp_bed_Pa"] / s1["dp_bed_Pa"] - 1
        assert abs(dev) < 1e-5, \
            f"np 2 bed drop equals serial: {s1['dp_bed_Pa']:.8g} vs {s2['dp_bed_Pa']:.8g} Pa ({dev:+.1e})"


class TestTwoWay:
    """Two-way coupling reaches a momentum balance: a soft bed of 6 mm beads (E = 1e6 Pa, so that
    the drag of 1.5 m/s air, about 1.5 times the beads' weight, squeezes it) advances under drag
    and gravity between solver iterations until it stops moving. At that steady state the drag
    summed over the particles equals dP x A within 1 %; the bed ends lower and denser than it was
    poured, and its pressure drop is higher than the same bed's held rigid (one-way)."""
    common = ["--velocity", 1.5, "--cell-size-mm", 6]

    @pytest.fixture(scope="class")
    def soft(self, env):
        return env.bed(0.006, settle=0.2, E=1e6)

    @pytest.fixture(scope="class")
    def runs(self, env, soft):
        """The soft bed held rigid, and coupled two-way."""
        rigid = env.flow("rigid", soft, *self.common)
        two_way = env.flow("two_way", soft, *self.common, "--coupling", "two-way", "--dem-time-per-exchange", 0.02,
                           "--coupling-interval", 5, "--max-exchanges", 150)
        return rigid, two_way

    def test_the_bed_came_to_rest(self, runs):
        c2 = runs[1][1]
        assert c2["bed_settled"] and c2["exchanges"] < 150, \
            (f"two-way: the bed came to rest: {c2['exchanges']} exchanges, {c2['dem_time_s']:.3f} s of DEM time, "
             f"last largest displacement {c2['last_max_displacement_m'] * 1e6:.2f} um")

    def test_the_drag_on_the_particles_is_the_bed_dp_times_a_within_1_percent(self, runs):
        s2, c2 = runs[1]
        drag = -c2["drag_on_particles_N"][2]
        force = s2["dp_bed_Pa"] * s2["bed_area_m2"]
        assert abs(drag / force - 1) < 0.01, \
            f"two-way: drag on the particles vs bed dP x A: {drag:.5g} N vs {force:.5g} N ({100 * (drag / force - 1):+.3f} %)"

    def test_the_bed_compacted_under_the_drag(self, runs):
        c2 = runs[1][1]
        h0, h1 = c2["dem_bed_height_initial_m"], c2["dem_bed_height_m"]
        e0, e1 = c2["dem_porosity_initial"], c2["dem_porosity_overall"]
        assert h1 < h0 - 1e-4 and e1 < e0, \
            f"two-way: the bed compacted under the drag: bed height {h0 * 1e3:.2f} -> {h1 * 1e3:.2f} mm, porosity {e0:.4f} -> {e1:.4f}"

    def test_the_compacted_bed_drops_more_pressure_than_the_rigid_one(self, runs):
        s1, s2 = runs[0][0], runs[1][0]
        assert s2["dp_bed_Pa"] > s1["dp_bed_Pa"], \
            (f"two-way: the compacted bed drops more pressure than the rigid one: {s2['dp_bed_Pa']:.1f} Pa vs rigid "
             f"{s1['dp_bed_Pa']:.1f} Pa ({100 * (s2['dp_bed_Pa'] / s1['dp_bed_Pa'] - 1):+.2f} %)")

    def test_the_rise_of_the_drop_is_erguns_at_the_two_beds_within_5_percent(self, runs):
        # Independent of the flow solution: Ergun at the compacted and at the poured bed's porosity
        # and height predicts the rise the coupled runs show (within 5 %).
        s1, (s2, c2) = runs[0][0], runs[1]
        h0, h1 = c2["dem_bed_height_initial_m"], c2["dem_bed_height_m"]
        e0, e1 = c2["dem_porosity_initial"], c2["dem_porosity_overall"]
        mu, rho, us = s2["gas_viscosity_Pa_s"], s2["gas_density_kg_per_m3"], s2["superficial_velocity_m_per_s"]
        expected = ergun(us, e1, 0.006, mu, rho) * h1 / (ergun(us, e0, 0.006, mu, rho) * h0)
        ratio = s2["dp_bed_Pa"] / s1["dp_bed_Pa"]
        assert abs(ratio / expected - 1) < 0.05, \
            f"two-way: rise of the pressure drop vs Ergun at the two beds: {ratio:.4f} vs Ergun {expected:.4f}"

    def test_the_moved_bed_was_written(self, env, runs):
        assert os.path.exists(os.path.join(env.workdir, "two_way", "bedCoupled.h5")), \
            "two-way: the moved bed was written (bedCoupled.h5)"

    def test_on_2_ranks_every_sample_is_deposited_once_after_the_remaps(self, env, soft, runs):
        # Under mpirun -np 2 the bed is mapped again after each exchange, with samples moving between the
        # processors' cells: each is still deposited exactly once.
        c3 = env.flow("two_way_np2", soft, *self.common, "--coupling", "two-way", "--dem-time-per-exchange", 0.02,
                      "--coupling-interval", 5, "--max-exchanges", 12, "--np", 2)[1]
        rel = c3["solid_volume_smoothed_m3"] / c3["solid_volume_particles_m3"] - 1
        assert c3["exchanges"] >= 2 and abs(rel) < 1e-6, \
            f"two-way np 2: every sample deposited once after the remaps: {c3['exchanges']} exchanges, relative {rel:.2e}"


class TestBadInput:
    """Bad beds never run silently: missing, corrupt and misfitting bed files stop with a clear error."""

    def test_a_missing_bed_file_is_refused_naming_it(self, env):
        res = env.flow("bad_missing", "/nonexistent/bed.h5", "--velocity", 1, expect_fail=True)
        assert res.returncode != 0 and "bed.h5" in res.stdout, f"missing bed file (rc {res.returncode}): {res.stdout.strip()[-200:]}"

    def test_a_corrupt_bed_file_is_refused_naming_it(self, env):
        junk = os.path.join(env.workdir, "junk.h5")
        with open(junk, "w") as f:
            f.write("not an HDF5 file\n")
        res = env.flow("bad_junk", junk, "--velocity", 1, expect_fail=True)
        assert res.returncode != 0 and "junk.h5" in res.stdout, f"corrupt bed file (rc {res.returncode}): {res.stdout.strip()[-200:]}"

    def test_a_bed_wider_than_the_pot_is_refused(self, env, bed6):
        res = subprocess.run([env.sinterbed, "flow", "-o", os.path.join(env.workdir, "bad_small"), "--bed-file", bed6,
                              "--diameter-mm", "50"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        assert res.returncode != 0 and "was packed in a 70 mm pot" in res.stdout and "--diameter-mm 50" in res.stdout, \
            f"bed wider than the pot (rc {res.returncode}): {res.stdout.strip()[-200:]}"

    def test_a_bed_taller_than_the_pots_bed_section_is_refused(self, env, bed6):
        res = subprocess.run([env.sinterbed, "flow", "-o", os.path.join(env.workdir, "bad_tall"), "--bed-file", bed6,
                              "--diameter-mm", "70", "--bed-height-mm", "50"], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
        assert res.returncode != 0 and "taller than" in res.stdout and "--bed-height-mm 50" in res.stdout, \
            f"bed taller than the pot's bed section (rc {res.returncode}): {res.stdout.strip()[-200:]}"


class TestWallFines:
    """Fines resting on the pot wall are in the pot. The mesh's wall is a polygon whose facets cut
    inside the circle (by 0.10 mm in the 70 mm pot at 6 mm cells: 24 facets, corners on the radius
    of the polygon of the pot's area), so the centre of a fine of a full size distribution (radii
    down to 0.065 mm) can lie outside the polygon. Such a bed maps, every particle's volume
    deposited; and a case whose coupling did not load stops instead of reporting a gas-only "bed"
    (OpenFOAM demotes a function object's load error to a warning)."""
    r_fine, r_pot, k = 30e-6, 0.035, 64

    @pytest.fixture(scope="class")
    def mapped(self, env, bed6):
        """The 6 mm bed with k fines on the wall at every facet angle: its particle count and the
        coupling report of its run."""
        bed = os.path.join(env.workdir, "wall_fines.h5")
        r_fine, r_pot, k = self.r_fine, self.r_pot, self.k
        with h5py.File(bed6, "r") as f_in, h5py.File(bed, "w") as f:
            for key, val in f_in.attrs.items():
                f.attrs[key] = val
            for name in f_in:
                if name != "particles":
                    f_in.copy(name, f)
            g = f.create_group("particles")
            n = len(f_in["particles/radius"])
            z0 = float(np.median(f_in["particles/position"][:, 2]))
            phi = 2 * np.pi * (np.arange(k) + 0.5) / k   # every facet angle, mid-facet ones among them
            fines_x = np.stack([(r_pot - r_fine) * np.cos(phi), (r_pot - r_fine) * np.sin(phi), np.full(k, z0)], axis=1)
            for name, ds in f_in["particles"].items():
                a = ds[()]
                extra = np.repeat(a[:1], k, axis=0)   # the other columns of one real particle
                if name == "radius":
                    extra = np.full(k, r_fine)
                elif name == "position":
                    extra = fines_x
                elif name in ("velocity", "angular_velocity"):
                    extra = np.zeros_like(extra)
                g.create_dataset(name, data=np.concatenate([a, extra]))
        return n, env.flow("wall_fines", bed, "--velocity", 1.0, "--cell-size-mm", 6, "--max-iterations", 5)[1]

    def test_fines_on_the_wall_map_every_particles_volume_deposited(self, mapped):
        n, c = mapped
        rel = c["solid_volume_deposited_m3"] / c["solid_volume_particles_m3"] - 1
        assert abs(rel) < 1e-6 and c["particles"] == n + self.k, \
            (f"{self.k} fines of {self.r_fine * 1e6:.0f} um on the wall: the bed maps, every particle's volume "
             f"deposited: relative error {rel:.2e}, {c['particles']} particles of {n + self.k}")

    def test_a_case_without_its_coupling_stops_with_a_clear_error(self, env, mapped):
        # The same case with its coupling entry taken out of controlDict: the solver must stop.
        case = os.path.join(env.workdir, "wall_fines")
        cd_path = os.path.join(case, "system", "controlDict")
        text = open(cd_path).read()
        start = text.index("    coupling\n")
        end = text.index("    potGrate\n")
        with open(cd_path, "w") as f:
            f.write(text[:start] + text[end:])
        subprocess.run(["bash", os.path.join(case, "Allclean")], check=True)
        res = env.allrun(case)
        assert res.returncode != 0 and "no coupling function object has mapped a bed" in res.stdout, \
            f"a case without its coupling stops with a clear error (rc {res.returncode}): {res.stdout.strip()[-300:]}"


class TestPostprocess:
    """packedBedFoam -postProcess on a finished coupled case maps the bed as the run did: the
    summary and the coupling report are the run's, bit for bit (not a pot without its bed,
    porosity 1); flowRatePatch on the superficial flux alphaPhi is the summary's flow. Without its
    bed file it stops with an error naming it and leaves the run's summary alone."""

    @pytest.fixture(scope="class")
    def replayed(self, env, bed6):
        s, c = env.flow("postprocess", bed6, "--velocity", 1.0, "--cell-size-mm", 10)
        case = os.path.join(env.workdir, "postprocess")
        rc, _ = env.post_process(case)
        return {"case": case, "s": s, "c": c, "rc": rc,
                "s2": read_json(os.path.join(case, "postProcessing/potGrate/summary.json")),
                "c2": read_json(os.path.join(case, "postProcessing/coupling/coupling.json"))}

    def test_post_process_gives_the_runs_summary(self, replayed):
        rc, s, s2 = replayed["rc"], replayed["s"], replayed["s2"]
        assert rc == 0 and numbers_equal(s, s2), \
            (f"-postProcess: the run's summary: exit {rc}; porosity {s2['mean_bed_porosity']!r} vs "
             f"{s['mean_bed_porosity']!r}, dp {s2['dp_bed_Pa']!r} vs {s['dp_bed_Pa']!r} Pa, JPU {s2['jpu']!r} vs {s['jpu']!r}")

    def test_post_process_gives_the_runs_coupling_report(self, replayed):
        rc, c, c2 = replayed["rc"], replayed["c"], replayed["c2"]
        assert rc == 0 and numbers_equal(c, c2), \
            f"-postProcess: the run's coupling report (exit {rc}): drag {c2['drag_on_particles_N']} vs {c['drag_on_particles_N']} N"

    def test_flow_rate_patch_on_alpha_phi_is_the_coupled_runs_flow(self, env, replayed):
        case, s = replayed["case"], replayed["s"]
        rc, _ = env.post_process(case, "-func", "flowRatePatch(name=outlet,alphaPhi)")
        with open(os.path.join(case, "postProcessing", "flowRatePatch(name=outlet,alphaPhi)", latest_time(case),
                               "surfaceFieldValue.dat")) as f:
            rows = [line.split() for line in f if not line.startswith("#") and line.strip()]
        q = float(rows[-1][1])
        assert rc == 0 and abs(q / s["flow_m3_per_s"] - 1) < 1e-9, \
            f"flowRatePatch on alphaPhi is the coupled run's flow (exit {rc}): {q:.10g} vs {s['flow_m3_per_s']:.10g} m3/s"

    def test_post_process_without_its_bed_file_stops_naming_it_and_leaves_the_summary(self, env, replayed):
        case = replayed["case"]
        copy = os.path.join(case, "constant", "bed.h5")
        if os.path.exists(copy):
            os.rename(copy, copy + ".away")
        rc, out = env.post_process(case)
        s3 = read_json(os.path.join(case, "postProcessing/potGrate/summary.json"))
        assert rc != 0 and "FOAM FATAL" in out and "bed.h5" in out and s3 == replayed["s2"], \
            (f"-postProcess without its bed file: an error naming it, the summary untouched: exit {rc}: "
             + out[out.find("FOAM FATAL"):][:300].replace("\n", " "))


class TestRelocate:
    """The coupled case carries its bed (constant/bed.h5) and names it relatively: moved elsewhere,
    with the bed it was written from gone, cleaned and rerun, it gives the same summary and
    coupling report, bit for bit."""

    @pytest.fixture(scope="class")
    def first(self, env, bed6):
        """The run in its first folder: its summary and coupling report, and whether the bed was copied in."""
        s, c = env.flow("relocate_here", bed6, "--velocity", 1.0, "--cell-size-mm", 10)
        copy = os.path.join(env.workdir, "relocate_here", "constant", "bed.h5")
        return s, c, os.path.exists(copy) and filecmp.cmp(bed6, copy, shallow=False)

    @pytest.fixture(scope="class")
    def moved(self, env, bed6, first):
        """The case moved, its source bed hidden, cleaned and rerun: the result and its reports."""
        home, away = os.path.join(env.workdir, "relocate_here"), os.path.join(env.workdir, "relocate_moved")
        shutil.rmtree(away, ignore_errors=True)
        shutil.move(home, away)
        hidden = bed6 + ".away"
        os.rename(bed6, hidden)
        try:
            subprocess.run(["bash", os.path.join(away, "Allclean")], check=True)
            res = env.allrun(away)
        finally:
            os.rename(hidden, bed6)
        ok = res.returncode == 0
        s2 = read_json(os.path.join(away, "postProcessing/potGrate/summary.json")) if ok else {}
        c2 = read_json(os.path.join(away, "postProcessing/coupling/coupling.json")) if ok else {}
        return res, s2, c2

    def test_the_bed_is_copied_into_the_case(self, first):
        assert first[2], "the bed is copied into the case (constant/bed.h5)"

    def test_the_moved_case_its_source_bed_gone_reruns_to_the_same_summary(self, first, moved):
        s, (res, s2, _) = first[0], moved
        ok = res.returncode == 0
        assert ok and numbers_equal(s, s2), \
            ("moved case, its source bed gone, reruns to the same summary: "
             + (f"exit {res.returncode}; dp {s2.get('dp_bed_Pa')!r} vs {s['dp_bed_Pa']!r} Pa" if ok else res.stdout[-400:]))

    def test_and_the_same_coupling_report(self, first, moved):
        c, (res, _, c2) = first[1], moved
        assert res.returncode == 0 and numbers_equal(c, c2), \
            f"... and the same coupling report: drag {c2.get('drag_on_particles_N')} vs {c['drag_on_particles_N']} N"


def read_vtp(path):
    """Point arrays of a VTK XML PolyData file with raw appended data (UInt64 headers), as the
    DEM's writer makes it: {name: array of shape (points, components)}."""
    with open(path, "rb") as f:
        blob = f.read()
    start = blob.index(b'<AppendedData encoding="raw">')
    data = blob.index(b"_", start) + 1
    head = blob[:start].decode() + "</VTKFile>"
    head = re.sub(r"<VTKFile[^>]*>", "<VTKFile>", head, count=1)
    root = ET.fromstring(head.replace("<?xml version=\"1.0\"?>", ""))
    out = {}
    for da in root.iter("DataArray"):
        assert da.get("type") == "Float64" or da.get("Name") in ("connectivity", "offsets")
        at = data + int(da.get("offset"))
        (n,) = struct.unpack("<Q", blob[at:at + 8])
        dtype = "<f8" if da.get("type") == "Float64" else "<i8"
        values = np.frombuffer(blob[at + 8:at + 8 + n], dtype=dtype)
        name = da.get("Name") or "Points"
        out[name] = values.reshape(-1, int(da.get("NumberOfComponents", "1")))
    return out


class TestDragVtp:
    """The coupled run writes the bed with its drag for ParaView (postProcessing/coupling/
    particleDrag.vtp): one point per particle, at the bed's positions, with drag_force (N). Its z
    components sum to the total drag of the forces file (conservation), and that to the bed's dP
    times its cross-section (the force balance) within 1 %."""

    @pytest.fixture(scope="class")
    def written(self, env, bed6):
        s, _ = env.flow("drag_vtp", bed6, "--velocity", 1.5, "--cell-size-mm", 6)
        case = os.path.join(env.workdir, "drag_vtp")
        vtp = os.path.join(case, "postProcessing", "coupling", "particleDrag.vtp")
        assert os.path.exists(vtp), f"the drag VTP is written: {vtp}"
        arrays = read_vtp(vtp)
        with h5py.File(os.path.join(case, "particleForces.h5"), "r") as f:
            total_z = float(f["particles"].attrs["total_drag_force_z"])
            forces = f["particles/drag_force"][()]
        with h5py.File(bed6, "r") as f:
            positions = f["particles/position"][()]
            radii = f["particles/radius"][()]
        return {"s": s, "arrays": arrays, "total_z": total_z, "forces": forces, "positions": positions, "radii": radii}

    def test_one_vtp_point_per_particle_at_the_beds_positions_and_radii(self, written):
        arrays, radii = written["arrays"], written["radii"]
        drag = arrays["drag_force"]
        assert (drag.shape == (len(radii), 3) and np.array_equal(arrays["Points"], written["positions"])
                and np.array_equal(arrays["radius"][:, 0], radii)), \
            f"one VTP point per particle, at the bed's positions and radii: {drag.shape[0]} points, {len(radii)} particles"

    def test_the_vtp_drag_force_is_the_forces_files_particle_by_particle(self, written):
        drag, forces = written["arrays"]["drag_force"], written["forces"]
        assert np.array_equal(drag, forces), \
            f"VTP drag_force is the forces file's, particle by particle: largest difference {np.max(np.abs(drag - forces)):.3g} N"

    def test_the_sum_of_the_vtp_drag_z_is_the_forces_files_total(self, written):
        vz, total_z = float(np.sum(written["arrays"]["drag_force"][:, 2])), written["total_z"]
        assert abs(vz / total_z - 1) < 1e-9, f"sum of the VTP's drag z equals the forces file's total: {vz:.10g} vs {total_z:.10g} N"

    def test_the_sum_of_the_vtp_drag_z_is_the_bed_dp_times_a_within_1_percent(self, written):
        s, vz = written["s"], float(np.sum(written["arrays"]["drag_force"][:, 2]))
        force = s["dp_bed_Pa"] * s["bed_area_m2"]
        assert abs(-vz / force - 1) < 0.01, \
            f"... and the bed's dP x A: {-vz:.6g} N vs {force:.6g} N ({100 * (-vz / force - 1):+.3f} %)"


class TestSuperficialInlet:
    """The velocity drive delivers the requested superficial velocity with a DEM bed. The bed's top
    particles (6 mm) stick up above the bed top into the cells at the pot's mouth (5 mm of freeboard
    in two layers; the smoothing moves no solid out of its layer, so a taller freeboard's mouth can
    be bare), so the porosity there is below 1 and varies across the inlet; the inlet sets
    U = U_s/alpha face by face, and the flow is U A to the solver's continuity (fixing the
    interstitial U at U_s would deliver less air)."""
    u = 0.68

    @pytest.fixture(scope="class")
    def run(self, env, bed6):
        s, _ = env.flow("superficial_inlet", bed6, "--velocity", self.u, "--cell-size-mm", 10, freeboard_mm=5)
        with open(os.path.join(env.workdir, "superficial_inlet", "postProcessing/potGrate/axialProfile.csv")) as f:
            rows = [line.split(",") for line in f if line[0] not in "#z"]
        return s, float(max(rows, key=lambda row: float(row[0]))[2])

    def test_the_beds_solid_reaches_the_mouths_cells(self, run):
        mouth = run[1]
        assert mouth < 1 - 1e-5, f"the bed's solid reaches the mouth's cells: porosity of the top cell layer {mouth:.6f}"

    def test_the_superficial_velocity_is_the_request(self, run):
        us, u = run[0]["superficial_velocity_m_per_s"], self.u
        assert abs(us / u - 1) < 1e-6, f"superficial velocity is the request: {us:.10g} m/s vs {u} m/s ({us / u - 1:+.2e})"

    def test_the_flow_is_u_a(self, run):
        s, u = run[0], self.u
        assert abs(s["flow_m3_per_s"] / (u * s["bed_area_m2"]) - 1) < 1e-6, \
            f"flow is U A: {s['flow_m3_per_s']:.10g} m3/s vs {u * s['bed_area_m2']:.10g} m3/s"


VOLUME_KEYS = ("solid_volume_particles_m3", "solid_volume_deposited_m3", "solid_volume_smoothed_m3")


class TestJsonReports:
    """coupling.json and summary.json are JSON with the run's doubles in full: both parse strictly,
    counts are integers and flags booleans, each number the coupling printed in the log (the
    case's writePrecision digits) is the file's to those digits, and the total drag is, to the
    last bit, the one the forces file (HDF5 doubles) holds."""

    @pytest.fixture(scope="class")
    def case(self, env, bed6):
        env.flow("json_reports", bed6, "--velocity", 1.0, "--cell-size-mm", 10)
        return os.path.join(env.workdir, "json_reports")

    @pytest.fixture(scope="class")
    def reports(self, case):
        try:
            return (strict_json(os.path.join(case, "postProcessing/coupling/coupling.json")),
                    strict_json(os.path.join(case, "postProcessing/potGrate/summary.json")))
        except ValueError as e:
            pytest.fail(f"the reports parse as JSON: {e}")

    @pytest.fixture(scope="class")
    def logged(self, case, reports):
        """The case's writePrecision and the log's last particle count, solid volumes and drag."""
        with open(os.path.join(case, "system/controlDict")) as f:
            digits = int(re.search(r"^writePrecision\s+(\d+);", f.read(), re.M).group(1))
        with open(os.path.join(case, "log.packedBedFoam")) as f:
            log = f.read()
        count = re.findall(r"sinterbedCoupling coupling: (\d+) particles from", log)
        volumes = re.findall(r"solid volume: particles (\S+) m3, deposited (\S+) m3 \(rel\. \S+\), smoothed (\S+) m3", log)
        drags = re.findall(r"drag on the particles \((\S+) (\S+) (\S+)\) N", log)
        assert count and volumes and drags, \
            "the log prints the coupling's numbers: particles, solid volume or drag line missing"
        printed = dict(zip(VOLUME_KEYS, volumes[-1]))
        printed.update({f"drag_on_particles_N[{i}]": drags[-1][i] for i in range(3)})
        return digits, int(count[-1]), printed

    def test_the_reports_parse_as_json(self, reports):
        c, s = reports
        assert isinstance(c, dict) and isinstance(s, dict), \
            f"the reports parse as JSON objects: coupling.json {type(c).__name__}, summary.json {type(s).__name__}"

    def test_counts_are_integers_the_flag_a_boolean_the_mode_a_string(self, reports):
        c = reports[0]
        assert (all(type(c[k]) is int for k in ("particles", "samples_per_particle", "exchanges"))
                and c["bed_settled"] is True and c["mode"] == "oneWay"), \
            (f"counts are integers, the flag a boolean, the mode a string: particles {c['particles']!r}, samples "
             f"{c['samples_per_particle']!r}, exchanges {c['exchanges']!r}, settled {c['bed_settled']!r}, "
             f"mode {c['mode']!r}")

    def test_particles_is_the_logs_count(self, reports, logged):
        c = reports[0]
        assert c["particles"] == logged[1], f"particles is the log's count: {c['particles']} vs {logged[1]}"

    @pytest.mark.parametrize("key", list(VOLUME_KEYS) + [f"drag_on_particles_N[{i}]" for i in range(3)])
    def test_the_number_is_the_logs_to_the_write_precision(self, reports, logged, key):
        c = reports[0]
        value = c["drag_on_particles_N"][int(key[-2])] if key.startswith("drag") else c[key]
        digits, printed = logged[0], logged[2][key]
        assert float(f"{value:.{digits}g}") == float(printed), \
            f"{key} is the log's to {digits} digits: {value!r} vs {printed}"

    def test_drag_on_particles_is_the_forces_files_total_bit_for_bit(self, case, reports, logged):
        # In full: the forces file (HDF5, doubles) holds the same serial sum over the particles.
        c = reports[0]
        with h5py.File(os.path.join(case, "particleForces.h5"), "r") as f:
            total = [float(f["particles"].attrs[f"total_drag_force_{x}"]) for x in "xyz"]
        assert c["drag_on_particles_N"] == total, \
            f"drag_on_particles_N is particleForces.h5's total drag, bit for bit: {c['drag_on_particles_N']!r} vs {total!r}"


class TestShapedBed:
    """A bed of rounded cubes reaches the drag as cubes. Their volume is deposited through their own
    bodies and kept (to 1e-6); every cell of the bed carries the cube's sphericity, stored in the
    bed file; and the drop is the one the same granules give as equal-volume spheres with that
    sphericity set by hand (within 2 %: the bodies only move solid within the smoothing length),
    some 10 % above the spheres' drop at sphericity 1. A --sphericity beside a shaped bed is
    refused: the shape would count twice."""
    args = ("--velocity", 1.0, "--cell-size-mm", 6)

    @pytest.fixture(scope="class")
    def cubes(self, env):
        """The poured bed of rounded cubes and the cube's sphericity it stores."""
        out = os.path.join(env.workdir, "cubes")
        bed = os.path.join(out, "bed.h5")
        if not os.path.exists(bed):
            os.makedirs(out, exist_ok=True)
            recipe = subprocess.run(["/usr/bin/python3", env.recipe_script, "--d", "0.006", "--tsettle", "0.25",
                                     "--N", "600", "--E", "1e8"], check=True, stdout=subprocess.PIPE, text=True).stdout
            recipe = recipe.replace("poisson_ratio = 0.25\n", "poisson_ratio = 0.25\n\n[materials.shape]\n"
                                    "kind = \"platonic\"\nsolid = \"cube\"\nrounding = 0.3\n", 1)
            with open(os.path.join(out, "recipe.toml"), "w") as f:
                f.write(recipe)
            subprocess.run([env.sinterbed, "pack", os.path.join(out, "recipe.toml"), "-o", out, "-q", "--threads", "1"],
                           check=True, stdout=subprocess.DEVNULL)
        with h5py.File(bed, "r") as f:
            return bed, float(f["shapes/0"].attrs["sphericity"])

    @pytest.fixture(scope="class")
    def runs(self, env, cubes):
        """The cubes' run, and the same granules' as equal-volume spheres (the shape datasets dropped)
        at the cube's sphericity set by hand and at sphericity 1."""
        bed, psi = cubes
        spheres = os.path.join(env.workdir, "cubes_as_spheres.h5")
        shutil.copy(bed, spheres)
        with h5py.File(spheres, "r+") as f:
            for name in ("particles/orientation", "particles/bounding_radius", "particles/sphericity", "shapes"):
                del f[name]
        shape = env.flow("cubes_flow", bed, *self.args)
        hand = env.flow("cubes_as_spheres_flow", spheres, *self.args, "--sphericity", f"{psi:.12g}")[0]
        one = env.flow("cubes_as_spheres_psi1_flow", spheres, *self.args)[0]
        return shape, hand, one

    def test_the_cubes_solid_volume_is_kept(self, runs):
        c_shape = runs[0][1]
        rel = c_shape["solid_volume_smoothed_m3"] / c_shape["solid_volume_particles_m3"] - 1
        assert abs(rel) < 1e-6, f"the cubes' solid volume is kept: relative error {rel:.2e}"

    def test_every_cell_of_the_bed_carries_the_cubes_sphericity(self, env, cubes, runs):
        psi = cubes[1]
        with open(os.path.join(env.workdir, "cubes_flow", "log.packedBedFoam")) as f:
            line = re.search(r"shaped granules: sphericity (\S+) \.\. (\S+), surface-weighted harmonic mean ([-+.0-9eE]+)", f.read())
        assert line is not None and all(abs(float(v) / psi - 1) < 1e-9 for v in line.groups()), \
            (f"every cell of the bed carries the cube's sphericity: "
             f"{line.groups() if line else 'no sphericity line in the log'} vs the bed file's {psi:.6f}")

    def test_the_cubes_drop_is_the_hand_set_sphericitys_within_2_percent(self, cubes, runs):
        s_shape, s_hand = runs[0][0], runs[1]
        ratio = s_shape["dp_bed_Pa"] / s_hand["dp_bed_Pa"]
        assert abs(ratio - 1) < 0.02, \
            (f"the cubes' drop is the hand-set sphericity's: {s_shape['dp_bed_Pa']:.2f} Pa vs {s_hand['dp_bed_Pa']:.2f} Pa "
             f"at sphericity {cubes[1]:.4f} ({100 * (ratio - 1):+.2f} %)")

    def test_and_above_the_spheres_at_sphericity_1(self, runs):
        s_shape, s_one = runs[0][0], runs[2]
        assert s_shape["dp_bed_Pa"] > 1.05 * s_one["dp_bed_Pa"], \
            f"and above the spheres' at sphericity 1: {s_shape['dp_bed_Pa']:.2f} Pa vs {s_one['dp_bed_Pa']:.2f} Pa"

    def test_sphericity_beside_a_shaped_bed_is_refused(self, env, cubes, runs):
        res = env.flow("cubes_twice", cubes[0], *self.args, "--sphericity", 0.8, expect_fail=True)
        assert res.returncode != 0 and "--sphericity 0.8" in res.stdout and "shaped granules" in res.stdout, \
            f"--sphericity beside a shaped bed is refused (rc {res.returncode}): {res.stdout.strip()[-300:]}"
