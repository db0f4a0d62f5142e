#!/usr/bin/python3
"""CTest integration checks of the DEM -> CFD coupling (sinterbedCoupling).

A small bed of 6 mm beads is poured with `sinterbed pack` (the LIGGGHTS peer
protocol, shortened settle), then `sinterbed flow --bed-file` runs the
coupled pot-grate case. Expectations are computed independently of the solver:
Ergun's equation at the DEM bed's own overall porosity, the Eisfeld-Schnitzlein
(2001) wall-corrected correlation beside it, conservation of the solid volume,
the force balance between the drag on the particles and the pressure force.

    coupling_checks.py CHECK --sinterbed PATH --recipe-script PATH --workdir DIR
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys

# The correlations the validation suite reports (one implementation of each).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
from validation.correlations import eisfeld_schnitzlein, ergun  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "openfoam_case"))
from case_runner import check, failures, tool_env  # noqa: E402

def read_json(path):
    with open(path) as f:
        return json.load(f)


def latest_time(path):
    times = [n for n in os.listdir(path) if os.path.isdir(os.path.join(path, n)) and n != "0"
             and n.replace(".", "", 1).isdigit()]
    return max(times, key=float)


class Env:
    def __init__(self, a):
        self.a = a
        self.env = tool_env(a.sinterbed)
        os.makedirs(a.workdir, exist_ok=True)

    def allrun(self, case):
        return subprocess.run(["bash", os.path.join(case, "Allrun")], stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True, env=self.env)

    def post_process(self, case, *extra):
        res = subprocess.run(["packedBedFoam", "-case", case, "-postProcess", "-latestTime", *extra],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=self.env)
        return res.returncode, res.stdout

    def bed(self, d, n=0, settle=0.25, E=0):
        """Pour a bed (cached per call site) and return its HDF5 path."""
        out = os.path.join(self.a.workdir, f"bed_d{d}_n{n}" + (f"_E{E:g}" if E else ""))
        h5 = os.path.join(out, "bed.h5")
        if not os.path.exists(h5):
            os.makedirs(out, exist_ok=True)
            args = ["/usr/bin/python3", self.a.recipe_script, "--d", str(d), "--tsettle", str(settle)]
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
            # One thread: CTest runs checks side by side, and two DEM runs of two
            # threads each on two cores stall each other at every colour barrier.
            subprocess.run([self.a.sinterbed, "pack", os.path.join(out, "recipe.toml"), "-o", out, "-q",
                            "--threads", "1"],
                           check=True, stdout=subprocess.DEVNULL)
        return h5

    def flow(self, name, bed, *args, expect_fail=False, freeboard_mm=40):
        path = os.path.join(self.a.workdir, name)
        res = subprocess.run([self.a.sinterbed, "flow", "-o", path, "--bed-file", bed, "--diameter-mm", "70",
                              "--freeboard-mm", str(freeboard_mm), *map(str, args)], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
        if expect_fail:
            return res
        if res.returncode != 0:
            sys.exit(f"FAIL: sinterbed flow {name}:\n{res.stdout[-3000:]}")
        with open(os.path.join(path, "postProcessing/potGrate/summary.json")) as f:
            s = json.load(f)
        with open(os.path.join(path, "postProcessing/coupling/coupling.json")) as f:
            c = json.load(f)
        return s, c


def ergun_velocities(env):
    """A DEM bed gives Ergun's pressure drop at its own porosity: five velocities, within 5 %
    (6 mm beads: their small bed keeps the check short)."""
    d = 0.006
    bed = env.bed(d)
    for u in (0.5, 1.0, 1.5, 2.0, 2.5):
        s, c = env.flow(f"ergun_u{u}", bed, "--velocity", u, "--cell-size-mm", 6)
        eps = c["dem_porosity_overall"]
        mu, rho, us = s["gas_viscosity_Pa_s"], s["gas_density_kg_per_m3"], s["superficial_velocity_m_per_s"]
        grad = s["dp_bed_Pa"] / s["bed_height_m"]
        e = ergun(us, eps, d, mu, rho)
        es = eisfeld_schnitzlein(us, eps, d, 0.070, mu, rho)
        check(f"U = {u} m/s: bed drop vs Ergun at the DEM porosity {eps:.4f}", abs(grad / e - 1) < 0.05,
              f"{s['dp_bed_Pa']:.1f} Pa; Ergun {e * s['bed_height_m']:.1f} Pa ({100 * (grad / e - 1):+.2f} %), "
              f"Eisfeld-Schnitzlein {es * s['bed_height_m']:.1f} Pa ({100 * (grad / es - 1):+.2f} %)")


def conservation(env):
    """Mapping the particles onto the mesh keeps their solid volume (to 1e-6) for any smoothing
    width: a lost or doubled volume would shift the porosity and so the drag."""
    bed = env.bed(0.006)
    for width in (0, 1, 2):
        s, c = env.flow(f"conserve_w{width}", bed, "--velocity", 1.0, "--cell-size-mm", 6,
                        "--smoothing-width", width, "--max-iterations", 5)
        for key in ("solid_volume_deposited_m3", "solid_volume_smoothed_m3"):
            rel = c[key] / c["solid_volume_particles_m3"] - 1
            check(f"smoothing width {width}: {key}", abs(rel) < 1e-6, f"relative error {rel:.2e}")


def force_balance(env):
    """Momentum balance of a one-way (rigid) bed: the drag summed over the particles equals
    dP x A within 1 %, so the forces handed to the DEM are the ones the gas feels."""
    bed = env.bed(0.006)
    s, c = env.flow("balance", bed, "--velocity", 1.5, "--cell-size-mm", 6)
    drag = -c["drag_on_particles_N"][2]
    force = s["dp_bed_Pa"] * s["bed_area_m2"]
    check("drag on the particles vs bed dP x A", abs(drag / force - 1) < 0.01,
          f"{drag:.5g} N vs {force:.5g} N ({100 * (drag / force - 1):+.3f} %)")


def mesh_cells(env):
    """The answer does not hang on the mesh: the pressure drop changes by less than 3 %
    as the cell size grows from 1.5 particle diameters. With 6 mm beads in the
    70 mm pot the generator allows cells up to a quarter of the diameter
    (17.5 mm, 2.9 d); 6 d needs the 3 mm bed of the validation suite."""
    bed = env.bed(0.006)
    drops = {}
    for cs in (9, 12, 17.5):
        s, _ = env.flow(f"mesh_{cs}", bed, "--velocity", 1.41, "--cell-size-mm", cs)
        drops[cs] = s["dp_bed_Pa"]
    ref = drops.pop(9)
    for cs, dp in drops.items():
        check(f"cell {cs} mm ({cs / 6:.2f} d) vs 9 mm (1.5 d)", abs(dp / ref - 1) < 0.03,
              f"{dp:.2f} Pa vs {ref:.2f} Pa ({100 * (dp / ref - 1):+.2f} %)")


def parallel(env):
    """The coupled case under mpirun -np 2 deposits every sample exactly once and
    gives the serial pressure drop."""
    bed = env.bed(0.006)
    args = ["--velocity", 1.41, "--cell-size-mm", 6, "--tolerance", 1e-9, "--max-iterations", 1500]
    s1, c1 = env.flow("serial", bed, *args)
    s2, c2 = env.flow("parallel", bed, *args, "--np", 2)
    check("np 2 solid volume", abs(c2["solid_volume_smoothed_m3"] / c2["solid_volume_particles_m3"] - 1) < 1e-6,
          f"relative {c2['solid_volume_smoothed_m3'] / c2['solid_volume_particles_m3'] - 1:.2e}")
    dev = s2["dp_bed_Pa"] / s1["dp_bed_Pa"] - 1
    check("np 2 bed drop equals serial", abs(dev) < 1e-5, f"{s1['dp_bed_Pa']:.8g} vs {s2['dp_bed_Pa']:.8g} Pa ({dev:+.1e})")


def two_way(env):
    """Two-way coupling reaches a momentum balance: a soft bed of 6 mm beads (E = 1e6 Pa, so that the
    drag of 1.5 m/s air, about 1.5 times the beads' weight, squeezes it) advances under
    drag and gravity between solver iterations until it stops moving. At that steady
    state the drag summed over the particles equals dP x A within 1 %; the bed ends lower
    and denser than it was poured, and its pressure drop is higher than the same bed's
    held rigid (one-way)."""
    bed = env.bed(0.006, settle=0.2, E=1e6)
    common = ["--velocity", 1.5, "--cell-size-mm", 6]
    s1, c1 = env.flow("rigid", bed, *common)
    s2, c2 = env.flow("two_way", bed, *common, "--coupling", "two-way", "--dem-time-per-exchange", 0.02,
                      "--coupling-interval", 5, "--max-exchanges", 150)
    check("two-way: the bed came to rest", c2["bed_settled"] and c2["exchanges"] < 150,
          f"{c2['exchanges']} exchanges, {c2['dem_time_s']:.3f} s of DEM time, last largest displacement "
          f"{c2['last_max_displacement_m'] * 1e6:.2f} um")
    drag = -c2["drag_on_particles_N"][2]
    force = s2["dp_bed_Pa"] * s2["bed_area_m2"]
    check("two-way: drag on the particles vs bed dP x A", abs(drag / force - 1) < 0.01,
          f"{drag:.5g} N vs {force:.5g} N ({100 * (drag / force - 1):+.3f} %)")
    h0, h1 = c2["dem_bed_height_initial_m"], c2["dem_bed_height_m"]
    e0, e1 = c2["dem_porosity_initial"], c2["dem_porosity_overall"]
    check("two-way: the bed compacted under the drag", h1 < h0 - 1e-4 and e1 < e0,
          f"bed height {h0 * 1e3:.2f} -> {h1 * 1e3:.2f} mm, porosity {e0:.4f} -> {e1:.4f}")
    check("two-way: the compacted bed drops more pressure than the rigid one", s2["dp_bed_Pa"] > s1["dp_bed_Pa"],
          f"{s2['dp_bed_Pa']:.1f} Pa vs rigid {s1['dp_bed_Pa']:.1f} Pa "
          f"({100 * (s2['dp_bed_Pa'] / s1['dp_bed_Pa'] - 1):+.2f} %)")
    # Independent of the flow solution: Ergun at the compacted and at the poured bed's porosity
    # and height predicts the rise the coupled runs show (within 5 %).
    mu, rho, us = s2["gas_viscosity_Pa_s"], s2["gas_density_kg_per_m3"], s2["superficial_velocity_m_per_s"]
    expected = ergun(us, e1, 0.006, mu, rho) * h1 / (ergun(us, e0, 0.006, mu, rho) * h0)
    ratio = s2["dp_bed_Pa"] / s1["dp_bed_Pa"]
    check("two-way: rise of the pressure drop vs Ergun at the two beds", abs(ratio / expected - 1) < 0.05,
          f"{ratio:.4f} vs Ergun {expected:.4f}")
    check("two-way: the moved bed was written", os.path.exists(os.path.join(env.a.workdir, "two_way", "bedCoupled.h5")),
          "bedCoupled.h5")
    # Under mpirun -np 2 the bed is mapped again after each exchange, with samples moving between the
    # processors' cells: each is still deposited exactly once.
    s3, c3 = env.flow("two_way_np2", bed, *common, "--coupling", "two-way", "--dem-time-per-exchange", 0.02,
                      "--coupling-interval", 5, "--max-exchanges", 12, "--np", 2)
    check("two-way np 2: every sample deposited once after the remaps",
          c3["exchanges"] >= 2 and abs(c3["solid_volume_smoothed_m3"] / c3["solid_volume_particles_m3"] - 1) < 1e-6,
          f"{c3['exchanges']} exchanges, relative {c3['solid_volume_smoothed_m3'] / c3['solid_volume_particles_m3'] - 1:.2e}")


def bad_input(env):
    """Bad beds never run silently: missing, corrupt and misfitting bed files stop with a clear error."""
    missing = env.flow("bad_missing", "/nonexistent/bed.h5", "--velocity", 1, expect_fail=True)
    check("missing bed file", missing.returncode != 0 and "bed.h5" in missing.stdout, missing.stdout.strip()[-200:])
    junk = os.path.join(env.a.workdir, "junk.h5")
    with open(junk, "w") as f:
        f.write("not an HDF5 file\n")
    res = env.flow("bad_junk", junk, "--velocity", 1, expect_fail=True)
    check("corrupt bed file", res.returncode != 0 and "junk.h5" in res.stdout, res.stdout.strip()[-200:])
    bed = env.bed(0.006)
    res = subprocess.run([env.a.sinterbed, "flow", "-o", os.path.join(env.a.workdir, "bad_small"), "--bed-file", bed,
                          "--diameter-mm", "50"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    check("bed wider than the pot", res.returncode != 0 and "was packed in a 70 mm pot" in res.stdout
          and "--diameter-mm 50" in res.stdout, res.stdout.strip()[-200:])
    res = subprocess.run([env.a.sinterbed, "flow", "-o", os.path.join(env.a.workdir, "bad_tall"), "--bed-file", bed,
                          "--diameter-mm", "70", "--bed-height-mm", "50"], stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True)
    check("bed taller than the pot's bed section", res.returncode != 0 and "taller than" in res.stdout
          and "--bed-height-mm 50" in res.stdout, res.stdout.strip()[-200:])


def wall_fines(env):
    """Fines resting on the pot wall are in the pot. The mesh's wall is a polygon whose facets
    cut inside the circle (by 0.10 mm in the 70 mm pot at 6 mm cells: 24 facets, corners on the
    radius of the polygon of the pot's area), so the centre of a fine of a full size distribution
    (radii down to 0.065 mm) can lie outside the polygon. Such a bed maps, every particle's
    volume deposited; and a case whose coupling did not load stops instead of reporting a
    gas-only "bed" (OpenFOAM demotes a function object's load error to a warning)."""
    import h5py
    import numpy as np
    src = env.bed(0.006)
    bed = os.path.join(env.a.workdir, "wall_fines.h5")
    r_fine, r_pot, k = 30e-6, 0.035, 64
    with h5py.File(src, "r") as f_in, h5py.File(bed, "w") as f:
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
    s, c = env.flow("wall_fines", bed, "--velocity", 1.0, "--cell-size-mm", 6, "--max-iterations", 5)
    rel = c["solid_volume_deposited_m3"] / c["solid_volume_particles_m3"] - 1
    check(f"{k} fines of {r_fine * 1e6:.0f} um on the wall: the bed maps, every particle's volume deposited",
          abs(rel) < 1e-6 and c["particles"] == n + k, f"relative error {rel:.2e}")
    # The same case with its coupling entry taken out of controlDict: the solver must stop.
    case = os.path.join(env.a.workdir, "wall_fines")
    cd_path = os.path.join(case, "system", "controlDict")
    text = open(cd_path).read()
    start = text.index("    coupling\n")
    end = text.index("    potGrate\n")
    with open(cd_path, "w") as f:
        f.write(text[:start] + text[end:])
    subprocess.run(["bash", os.path.join(case, "Allclean")], check=True)
    res = env.allrun(case)
    check("a case without its coupling stops with a clear error",
          res.returncode != 0 and "no coupling function object has mapped a bed" in res.stdout,
          res.stdout.strip()[-300:])


def numbers_equal(a, b):
    return all(a[k] == b[k] for k in a if isinstance(a[k], (int, float)) and not isinstance(a[k], bool))


def postprocess(env):
    """packedBedFoam -postProcess on a finished coupled case maps the bed as the run did: the
    summary and the coupling report are the run's, bit for bit (not a pot without its bed,
    porosity 1); flowRatePatch on the superficial flux alphaPhi is the summary's flow. Without
    its bed file it stops with an error naming it and leaves the run's summary alone."""
    bed = env.bed(0.006)
    s, c = env.flow("postprocess", bed, "--velocity", 1.0, "--cell-size-mm", 10)
    case = os.path.join(env.a.workdir, "postprocess")
    rc, out = env.post_process(case)
    s2 = read_json(os.path.join(case, "postProcessing/potGrate/summary.json"))
    c2 = read_json(os.path.join(case, "postProcessing/coupling/coupling.json"))
    check("-postProcess: the run's summary", rc == 0 and numbers_equal(s, s2),
          f"exit {rc}; porosity {s2['mean_bed_porosity']!r} vs {s['mean_bed_porosity']!r}, dp {s2['dp_bed_Pa']!r} vs "
          f"{s['dp_bed_Pa']!r} Pa, JPU {s2['jpu']!r} vs {s['jpu']!r}")
    check("-postProcess: the run's coupling report", rc == 0 and numbers_equal(c, c2),
          f"drag {c2['drag_on_particles_N']} vs {c['drag_on_particles_N']} N")
    rc, out = env.post_process(case, "-func", "flowRatePatch(name=outlet,alphaPhi)")
    with open(os.path.join(case, "postProcessing", "flowRatePatch(name=outlet,alphaPhi)", latest_time(case),
                           "surfaceFieldValue.dat")) as f:
        rows = [line.split() for line in f if not line.startswith("#") and line.strip()]
    q = float(rows[-1][1])
    check("flowRatePatch on alphaPhi is the coupled run's flow", rc == 0 and abs(q / s["flow_m3_per_s"] - 1) < 1e-9,
          f"{q:.10g} vs {s['flow_m3_per_s']:.10g} m3/s")
    copy = os.path.join(case, "constant", "bed.h5")
    if os.path.exists(copy):
        os.rename(copy, copy + ".away")
    rc, out = env.post_process(case)
    s3 = read_json(os.path.join(case, "postProcessing/potGrate/summary.json"))
    check("-postProcess without its bed file: an error naming it, the summary untouched",
          rc != 0 and "FOAM FATAL" in out and "bed.h5" in out and s3 == s2,
          f"exit {rc}: " + out[out.find("FOAM FATAL"):][:300].replace("\n", " "))


def relocate(env):
    """The coupled case carries its bed (constant/bed.h5) and names it relatively: moved
    elsewhere, with the bed it was written from gone, cleaned and rerun, it gives the same
    summary and coupling report, bit for bit."""
    import filecmp
    src = env.bed(0.006)
    s, c = env.flow("relocate_here", src, "--velocity", 1.0, "--cell-size-mm", 10)
    home, away = os.path.join(env.a.workdir, "relocate_here"), os.path.join(env.a.workdir, "relocate_moved")
    copy = os.path.join(home, "constant", "bed.h5")
    check("the bed is copied into the case", os.path.exists(copy) and filecmp.cmp(src, copy, shallow=False),
          "constant/bed.h5")
    shutil.rmtree(away, ignore_errors=True)
    shutil.move(home, away)
    hidden = src + ".away"
    os.rename(src, hidden)
    try:
        subprocess.run(["bash", os.path.join(away, "Allclean")], check=True)
        res = env.allrun(away)
    finally:
        os.rename(hidden, src)
    ok = res.returncode == 0
    s2 = read_json(os.path.join(away, "postProcessing/potGrate/summary.json")) if ok else {}
    c2 = read_json(os.path.join(away, "postProcessing/coupling/coupling.json")) if ok else {}
    check("moved case, its source bed gone, reruns to the same summary", ok and numbers_equal(s, s2),
          f"exit {res.returncode}; dp {s2.get('dp_bed_Pa')!r} vs {s['dp_bed_Pa']!r} Pa" if ok else res.stdout[-400:])
    check("... and the same coupling report", ok and numbers_equal(c, c2),
          f"drag {c2.get('drag_on_particles_N')} vs {c['drag_on_particles_N']} N")


def read_vtp(path):
    """Point arrays of a VTK XML PolyData file with raw appended data (UInt64 headers), as the
    DEM's writer makes it: {name: array of shape (points, components)}."""
    import struct
    import xml.etree.ElementTree as ET
    import numpy as np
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


def drag_vtp(env):
    """The coupled run writes the bed with its drag for ParaView (postProcessing/coupling/
    particleDrag.vtp): one point per particle, at the bed's positions, with drag_force (N). Its
    z components sum to the total drag of the forces file (conservation), and that to the bed's
    dP times its cross-section (the force balance) within 1 %."""
    import h5py
    import numpy as np
    bed = env.bed(0.006)
    s, c = env.flow("drag_vtp", bed, "--velocity", 1.5, "--cell-size-mm", 6)
    case = os.path.join(env.a.workdir, "drag_vtp")
    vtp = os.path.join(case, "postProcessing", "coupling", "particleDrag.vtp")
    if not os.path.exists(vtp):
        check("the drag VTP is written", False, vtp)
        return
    arrays = read_vtp(vtp)
    with h5py.File(os.path.join(case, "particleForces.h5"), "r") as f:
        total_z = float(f["particles"].attrs["total_drag_force_z"])
        forces = f["particles/drag_force"][()]
    with h5py.File(bed, "r") as f:
        positions = f["particles/position"][()]
        radii = f["particles/radius"][()]
    drag = arrays["drag_force"]
    check("one VTP point per particle, at the bed's positions and radii", drag.shape == (len(radii), 3)
          and np.array_equal(arrays["Points"], positions) and np.array_equal(arrays["radius"][:, 0], radii),
          f"{drag.shape[0]} points, {len(radii)} particles")
    check("VTP drag_force is the forces file's, particle by particle", np.array_equal(drag, forces),
          f"largest difference {np.max(np.abs(drag - forces)):.3g} N")
    vz = float(np.sum(drag[:, 2]))
    check("sum of the VTP's drag z equals the forces file's total", abs(vz / total_z - 1) < 1e-9,
          f"{vz:.10g} vs {total_z:.10g} N")
    force = s["dp_bed_Pa"] * s["bed_area_m2"]
    check("... and the bed's dP x A", abs(-vz / force - 1) < 0.01, f"{-vz:.6g} N vs {force:.6g} N "
          f"({100 * (-vz / force - 1):+.3f} %)")


def superficial_inlet(env):
    """The velocity drive delivers the requested superficial velocity with a DEM bed. The bed's
    top particles (6 mm) stick up above the bed top into the cells at the pot's mouth (5 mm of
    freeboard in two layers; the smoothing moves no solid out of its layer, so a taller
    freeboard's mouth can be bare), so the porosity there is below 1 and varies across the inlet;
    the inlet sets U = U_s/alpha face by face, and the flow is U A to the solver's continuity
    (fixing the interstitial U at U_s would deliver less air)."""
    u = 0.68
    bed = env.bed(0.006)
    s, c = env.flow("superficial_inlet", bed, "--velocity", u, "--cell-size-mm", 10, freeboard_mm=5)
    case = os.path.join(env.a.workdir, "superficial_inlet")
    with open(os.path.join(case, "postProcessing/potGrate/axialProfile.csv")) as f:
        rows = [line.split(",") for line in f if line[0] not in "#z"]
    mouth = float(max(rows, key=lambda row: float(row[0]))[2])
    check("the bed's solid reaches the mouth's cells", mouth < 1 - 1e-5, f"porosity of the top cell layer {mouth:.6f}")
    us = s["superficial_velocity_m_per_s"]
    check("superficial velocity is the request", abs(us / u - 1) < 1e-6, f"{us:.10g} m/s vs {u} m/s ({us / u - 1:+.2e})")
    check("flow is U A", abs(s["flow_m3_per_s"] / (u * s["bed_area_m2"]) - 1) < 1e-6,
          f"{s['flow_m3_per_s']:.10g} m3/s vs {u * s['bed_area_m2']:.10g} m3/s")


def strict_json(path):
    """A JSON file parsed as JSON is defined: NaN, Infinity and trailing text are errors."""
    def refuse(name):
        raise ValueError(f"{path}: {name} is not JSON")
    with open(path) as f:
        return json.loads(f.read(), parse_constant=refuse)


def json_reports(env):
    """coupling.json and summary.json are JSON with the run's doubles in full: both parse strictly,
    counts are integers and flags booleans, each number the coupling printed in the log (the
    case's writePrecision digits) is the file's to those digits, and the total drag is, to the
    last bit, the one the forces file (HDF5 doubles) holds."""
    bed = env.bed(0.006)
    env.flow("json_reports", bed, "--velocity", 1.0, "--cell-size-mm", 10)
    case = os.path.join(env.a.workdir, "json_reports")
    try:
        c = strict_json(os.path.join(case, "postProcessing/coupling/coupling.json"))
        s = strict_json(os.path.join(case, "postProcessing/potGrate/summary.json"))
    except ValueError as e:
        check("the reports parse as JSON", False, str(e))
        return
    check("the reports parse as JSON", True, f"coupling.json {len(c)} entries, summary.json {len(s)}")
    check("counts are integers, the flag a boolean, the mode a string",
          all(type(c[k]) is int for k in ("particles", "samples_per_particle", "exchanges"))
          and c["bed_settled"] is True and c["mode"] == "oneWay",
          f"particles {c['particles']!r}, samples {c['samples_per_particle']!r}, exchanges {c['exchanges']!r}, "
          f"settled {c['bed_settled']!r}, mode {c['mode']!r}")
    with open(os.path.join(case, "system/controlDict")) as f:
        digits = int(re.search(r"^writePrecision\s+(\d+);", f.read(), re.M).group(1))
    with open(os.path.join(case, "log.packedBedFoam")) as f:
        log = f.read()
    count = re.findall(r"sinterbedCoupling coupling: (\d+) particles from", log)
    volumes = re.findall(r"solid volume: particles (\S+) m3, deposited (\S+) m3 \(rel\. \S+\), smoothed (\S+) m3", log)
    drags = re.findall(r"drag on the particles \((\S+) (\S+) (\S+)\) N", log)
    if not (count and volumes and drags):
        check("the log prints the coupling's numbers", False, "particles, solid volume or drag line missing")
        return
    check("particles is the log's count", c["particles"] == int(count[-1]), f"{c['particles']} vs {count[-1]}")
    pairs = list(zip(("solid_volume_particles_m3", "solid_volume_deposited_m3", "solid_volume_smoothed_m3"),
                     (c[k] for k in ("solid_volume_particles_m3", "solid_volume_deposited_m3", "solid_volume_smoothed_m3")),
                     volumes[-1]))
    pairs += [(f"drag_on_particles_N[{i}]", c["drag_on_particles_N"][i], drags[-1][i]) for i in range(3)]
    for key, value, printed in pairs:
        check(f"{key} is the log's to {digits} digits", float(f"{value:.{digits}g}") == float(printed),
              f"{value!r} vs {printed}")
    # In full: the forces file (HDF5, doubles) holds the same serial sum over the particles.
    import h5py
    with h5py.File(os.path.join(case, "particleForces.h5"), "r") as f:
        total = [float(f["particles"].attrs[f"total_drag_force_{x}"]) for x in "xyz"]
    check("drag_on_particles_N is particleForces.h5's total drag, bit for bit", c["drag_on_particles_N"] == total,
          f"{c['drag_on_particles_N']!r} vs {total!r}")


def shaped_bed(env):
    """A bed of rounded cubes reaches the drag as cubes. Their volume is deposited through their own
    bodies and kept (to 1e-6); every cell of the bed carries the cube's sphericity, stored in the
    bed file; and the drop is the one the same granules give as equal-volume spheres with that
    sphericity set by hand (within 2 %: the bodies only move solid within the smoothing length),
    some 10 % above the spheres' drop at sphericity 1. A --sphericity beside a shaped bed is
    refused: the shape would count twice."""
    import h5py
    out = os.path.join(env.a.workdir, "cubes")
    bed = os.path.join(out, "bed.h5")
    if not os.path.exists(bed):
        os.makedirs(out, exist_ok=True)
        recipe = subprocess.run(["/usr/bin/python3", env.a.recipe_script, "--d", "0.006", "--tsettle", "0.25",
                                 "--N", "600", "--E", "1e8"], check=True, stdout=subprocess.PIPE, text=True).stdout
        recipe = recipe.replace("poisson_ratio = 0.25\n", "poisson_ratio = 0.25\n\n[materials.shape]\n"
                                "kind = \"platonic\"\nsolid = \"cube\"\nrounding = 0.3\n", 1)
        with open(os.path.join(out, "recipe.toml"), "w") as f:
            f.write(recipe)
        subprocess.run([env.a.sinterbed, "pack", os.path.join(out, "recipe.toml"), "-o", out, "-q", "--threads", "1"],
                       check=True, stdout=subprocess.DEVNULL)
    with h5py.File(bed, "r") as f:
        psi = float(f["shapes/0"].attrs["sphericity"])
    # the same granules as equal-volume spheres: the shape datasets dropped
    spheres = os.path.join(env.a.workdir, "cubes_as_spheres.h5")
    shutil.copy(bed, spheres)
    with h5py.File(spheres, "r+") as f:
        for name in ("particles/orientation", "particles/bounding_radius", "particles/sphericity", "shapes"):
            del f[name]
    args = ("--velocity", 1.0, "--cell-size-mm", 6)
    s_shape, c_shape = env.flow("cubes_flow", bed, *args)
    s_hand, _ = env.flow("cubes_as_spheres_flow", spheres, *args, "--sphericity", f"{psi:.12g}")
    s_one, _ = env.flow("cubes_as_spheres_psi1_flow", spheres, *args)
    rel = c_shape["solid_volume_smoothed_m3"] / c_shape["solid_volume_particles_m3"] - 1
    check("the cubes' solid volume is kept", abs(rel) < 1e-6, f"relative error {rel:.2e}")
    with open(os.path.join(env.a.workdir, "cubes_flow", "log.packedBedFoam")) as f:
        line = re.search(r"shaped granules: sphericity (\S+) \.\. (\S+), surface-weighted harmonic mean ([-+.0-9eE]+)", f.read())
    check("every cell of the bed carries the cube's sphericity", line is not None
          and all(abs(float(v) / psi - 1) < 1e-9 for v in line.groups()),
          f"{line.groups() if line else 'no sphericity line in the log'} vs the bed file's {psi:.6f}")
    ratio = s_shape["dp_bed_Pa"] / s_hand["dp_bed_Pa"]
    check("the cubes' drop is the hand-set sphericity's", abs(ratio - 1) < 0.02,
          f"{s_shape['dp_bed_Pa']:.2f} Pa vs {s_hand['dp_bed_Pa']:.2f} Pa at sphericity {psi:.4f} ({100 * (ratio - 1):+.2f} %)")
    check("and above the spheres' at sphericity 1", s_shape["dp_bed_Pa"] > 1.05 * s_one["dp_bed_Pa"],
          f"{s_shape['dp_bed_Pa']:.2f} Pa vs {s_one['dp_bed_Pa']:.2f} Pa")
    res = env.flow("cubes_twice", bed, *args, "--sphericity", 0.8, expect_fail=True)
    check("--sphericity beside a shaped bed is refused", res.returncode != 0 and "--sphericity 0.8" in res.stdout
          and "shaped granules" in res.stdout, res.stdout.strip()[-300:])


CHECKS = {f.__name__: f for f in (ergun_velocities, conservation, force_balance, mesh_cells, parallel,
                                  two_way, bad_input, wall_fines, postprocess, relocate,
                                  drag_vtp, superficial_inlet, json_reports, shaped_bed)}

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("check", choices=sorted(CHECKS))
    ap.add_argument("--sinterbed", required=True)
    ap.add_argument("--recipe-script", required=True)
    ap.add_argument("--workdir", required=True)
    a = ap.parse_args()
    CHECKS[a.check](Env(a))
    if failures:
        sys.exit(f"{len(failures)} check(s) failed: {', '.join(failures)}")
