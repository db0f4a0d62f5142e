"""`sinterbed analyse BED.h5`, on a bed file built here by hand, so that the expected values follow
from geometry and not from a pour:
* a body-centred cubic lattice of touching spheres (solid fraction pi sqrt(3)/8, porosity
  0.3198) in an 80 mm pot: the core porosity comes within 0.01 of it;
* the whole bed's porosity equals the one computed here from the lattice with exact sphere
  and spherical-cap volumes, below the bed top that the analysis reports (every sphere lies
  wholly inside the pot);
* the stored report is an old one (no d32, wrong porosities): `--update` replaces the
  analysis, keeps the pack's own fields (coordination number, wall time) and the particles,
  and marks the file; without --update the file is left as it was;
* --update through a symbolic link updates its target; a bed whose stored report is gone
  gets a new one;
* a shaped bed (flat plates and spheres, the plates all stood on end): its sphericity by number
  and by volume, the long axes' order 1 along the vertical and the short axes' 1 across it (P2
  -1/2), the spheres left out of both; an orientation that is not a unit quaternion is refused;
* bad input is refused with a message naming what is wrong: a file that is not a bed
  file, a truncated one, one without particles, a pot too narrow for the particles, a
  negative, NaN or 1e300 mm diameter, a recipe without the pot's diameter or whose stored pot
  is infinite or 1e300 m; a pot far wider than the bed is warned of.

Environment: SINTERBED (the program), WORKDIR (a scratch folder)."""
import hashlib
import math
import os
import re
import subprocess

import h5py
import numpy as np
import pytest

BIN = os.environ["SINTERBED"]
WORK = os.environ["WORKDIR"]

R_POT = 0.040  # m
A = 0.002  # sphere radius, m
L = 4 * A / math.sqrt(3)  # cube side of the lattice whose spheres touch along the diagonal
H_FILL = 0.060
BCC = 1 - math.pi * math.sqrt(3) / 8


def bcc_lattice():
    pts = []
    n = int(R_POT / L) + 2
    for k in range(int(H_FILL / L) + 2):
        for i in range(-n, n + 1):
            for j in range(-n, n + 1):
                for off in (0.0, 0.5):
                    x, y, z = (i + off) * L, (j + off) * L, A + (k + off) * L
                    if math.hypot(x, y) + A <= R_POT and z + A <= H_FILL:
                        pts.append((x, y, z))
    return np.array(pts)


PTS = bcc_lattice()


def write_bed(path, pts, recipe="[pot]\ndiameter = 0.08\n", schema="sinterbed-bed/1"):
    """A bed as `sinterbed pack` wrote it before the recipe moved to /metadata/recipe (an
    attribute on /), which every reader still accepts."""
    with h5py.File(path, "w") as f:
        f.attrs["schema"] = np.bytes_(schema)
        f.attrs["code_version"] = np.bytes_("hand-built")
        f.attrs["recipe"] = np.bytes_(recipe)
        g = f.create_group("particles")
        g["id"] = np.arange(len(pts), dtype=np.uint32)
        g["material"] = np.zeros(len(pts), dtype=np.uint16)
        g["radius"] = np.full(len(pts), A)
        g["position"] = pts
        g["velocity"] = np.zeros((len(pts), 3))
        r = f.create_group("report")
        # an old report: no sauter_diameter, and values that the analysis must replace
        for k, v in {"bed_height": 0.5, "mean_diameter": 2 * A, "porosity_overall": 0.9, "porosity_core": 0.8,
                     "radial_first_minimum_from_wall": 0.1, "coordination_number": 5.0, "wall_time": 12.0}.items():
            r.attrs[k] = v
        r["radial_porosity"] = np.array([[0.0, 0.9]])
        r["axial_porosity"] = np.array([[0.0, 0.9]])


def run(*args):
    p = subprocess.run([BIN, "analyse", *args], capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout + p.stderr


def digest(path):
    return hashlib.sha256(open(path, "rb").read()).hexdigest()


def solid_below(pts, top):
    """Solid volume of the spheres below the plane z = top (exact: whole spheres and caps)."""
    v = 0.0
    for z in pts[:, 2]:
        h = min(max(top - (z - A), 0.0), 2 * A)  # height of the part below the plane
        v += math.pi * h * h * (3 * A - h) / 3
    return v


@pytest.fixture(scope="module")
def lattice():
    """The hand-built BCC bed analysed once without --update: its path, the output and the file's
    digests before and after."""
    os.makedirs(WORK, exist_ok=True)
    bed = os.path.join(WORK, "bed.h5")
    write_bed(bed, PTS)
    before = digest(bed)
    rc, out = run(bed)
    print(out)
    m = re.search(r"porosity \(core\)\s+(\S+)\s+(\S+)", out)
    core_now = float(m.group(2)) if m else float("nan")
    return {"bed": bed, "rc": rc, "out": out, "match": m, "core": core_now, "before": before, "after": digest(bed)}


@pytest.fixture(scope="module")
def updated(lattice):
    """--update on that bed, and what the file then holds."""
    rc, out = run(lattice["bed"], "--update")
    with h5py.File(lattice["bed"], "r") as f:
        return {"rc": rc, "out": out, "attrs": dict(f["report"].attrs), "radial": f["report/radial_porosity"][...],
                "axial": f["report/axial_porosity"][...], "position": f["particles/position"][...]}


@pytest.fixture(scope="module")
def final_bed(lattice, updated):
    """A second --update of the updated bed: the bed every later refusal is tried on."""
    rc, out = run(lattice["bed"], "--update")
    return {"bed": lattice["bed"], "rc": rc, "out": out}


def test_analyse_of_a_hand_built_bcc_bed_exits_0(lattice):
    assert lattice["rc"] == 0, f"analyse of a hand-built BCC bed exits 0 (rc {lattice['rc']})"


def test_core_porosity_is_the_bcc_lattices_within_0_01(lattice):
    assert abs(lattice["core"] - BCC) < 0.01, f"core porosity {lattice['core']} within 0.01 of the BCC lattice's {BCC:.4f}"


def test_the_stored_old_core_porosity_is_shown_beside_it(lattice):
    m = lattice["match"]
    assert m is not None and m.group(1) == "0.8000", \
        f"the stored (old) core porosity is shown beside it: {m.group(0) if m else lattice['out'][-300:]}"


def test_a_report_without_d32_is_said_to_predate_it(lattice):
    assert "predates d32" in lattice["out"], f"a report without d32 is said to predate it: {lattice['out'][-300:]}"


def test_without_update_the_bed_file_is_unchanged(lattice):
    assert lattice["after"] == lattice["before"], "without --update the bed file is unchanged"


def test_update_exits_0(updated):
    assert updated["rc"] == 0, f"--update exits 0 (rc {updated['rc']}): {updated['out'][-300:]}"


def top_and_expected(updated):
    top = float(updated["attrs"]["bed_height"])
    return top, 1 - solid_below(PTS, top) / (math.pi * R_POT ** 2 * top)


def test_whole_bed_porosity_is_the_lattices_below_the_reported_top(updated):
    top, expect = top_and_expected(updated)
    eps_overall = float(updated["attrs"]["porosity_overall"])
    assert abs(eps_overall - expect) < 2e-4, \
        (f"whole-bed porosity {eps_overall:.5f} equals the lattice's below the reported top {1e3 * top:.2f} mm "
         f"({expect:.5f}, exact cap volumes)")


def test_the_bed_top_lies_inside_the_lattices_last_layer(updated):
    top = float(updated["attrs"]["bed_height"])
    assert H_FILL - L <= top <= H_FILL, f"bed top {1e3 * top:.2f} mm inside the lattice's last layer"


def test_the_updated_core_porosity_is_the_printed_one(lattice, updated):
    core = float(updated["attrs"]["porosity_core"])
    assert abs(core - lattice["core"]) < 5e-5, f"the updated core porosity {core} is the printed one {lattice['core']}"


def test_the_updated_report_has_d32_the_spheres_diameter(updated):
    d32 = float(updated["attrs"].get("sauter_diameter", float("nan")))
    assert abs(d32 - 2 * A) < 1e-12, f"the updated report has d32 = the spheres' diameter ({d32} m)"


def test_the_packs_own_fields_are_kept(updated):
    r = updated["attrs"]
    assert float(r["coordination_number"]) == 5.0 and float(r["wall_time"]) == 12.0, \
        (f"the pack's own fields (coordination number, wall time) are kept: "
         f"{float(r['coordination_number'])}, {float(r['wall_time'])}")


def test_the_updated_report_is_marked_reanalysed_by(updated):
    assert "reanalysed_by" in updated["attrs"], f"the updated report is marked reanalysed_by: {sorted(updated['attrs'])}"


def test_a_radial_profile_of_porosities_replaces_the_stored_one(updated):
    rad = updated["radial"]
    assert rad.shape[0] > 10 and rad.shape[1] == 2 and np.all((rad[:, 1] >= 0) & (rad[:, 1] <= 1)), \
        f"a radial profile of {rad.shape[0]} annuli, porosities in [0, 1], replaces the stored one"


def test_the_particles_are_unchanged(updated):
    assert np.array_equal(updated["position"], PTS), "the particles are unchanged"


def test_the_axial_profile_below_the_top_averages_to_the_whole_beds_porosity(updated):
    # the axial profile's slabs of equal thickness average, below the top, to the whole bed's porosity
    top, expect = top_and_expected(updated)
    ax = updated["axial"]
    below = ax[ax[:, 0] < top]
    dz = np.diff(ax[:, 0]).mean() if len(ax) > 1 else float("nan")
    assert len(below) > 10 and abs(below[:, 1].mean() - expect) < 0.5 * dz / top + 2e-3, \
        f"the axial profile below the top averages {below[:, 1].mean():.4f}, the whole bed's {expect:.4f}"


def test_a_second_update_reads_the_updated_file(final_bed):
    assert final_bed["rc"] == 0 and "predates d32" not in final_bed["out"], \
        f"a second --update reads the updated file, d32 stored (rc {final_bed['rc']}): {final_bed['out'][-300:]}"


def test_update_through_a_link_updates_its_target_and_the_link_stays():
    target = os.path.join(WORK, "target.h5")
    link = os.path.join(WORK, "link.h5")
    write_bed(target, PTS)
    if os.path.lexists(link):
        os.remove(link)
    os.symlink(target, link)
    rc, out = run(link, "--update")
    with h5py.File(target, "r") as f:
        updated = "reanalysed_by" in f["report"].attrs
    assert rc == 0 and os.path.islink(link) and updated, \
        f"--update through a link updates its target, the link stays (rc {rc}, target updated {updated}): {out[-300:]}"


def test_a_bed_without_a_stored_report_gets_a_new_one_from_update(lattice):
    norep = os.path.join(WORK, "no_report.h5")
    write_bed(norep, PTS)
    with h5py.File(norep, "a") as f:
        del f["report"]
    rc, out = run(norep, "--update")
    with h5py.File(norep, "r") as f:
        core = float(f["report"].attrs.get("porosity_core", float("nan")))
    assert rc == 0 and "missing or unreadable" in out and abs(core - lattice["core"]) < 5e-5, \
        f"a bed without a stored report gets a new one from --update (rc {rc}, core {core})"


# --- bad input

def test_a_bed_without_particles_is_refused():
    empty = os.path.join(WORK, "empty.h5")
    write_bed(empty, np.zeros((0, 3)))
    rc, out = run(empty)
    assert rc != 0 and "0 rows" in out and "at least one particle" in out, \
        f"a bed without particles is refused (rc {rc}): {out.strip()[-160:]}"


def test_a_diameter_of_nan_is_refused(final_bed):
    rc, out = run(final_bed["bed"], "--pot-diameter-mm", "nan")
    assert rc != 0 and "positive, finite" in out, f"a diameter of nan is refused (rc {rc}): {out.strip()[-160:]}"


def test_a_pot_far_wider_than_the_bed_is_warned_of(final_bed):
    rc, out = run(final_bed["bed"], "--pot-diameter-mm", "500")
    assert rc == 0 and "warning: no particle comes within one d32" in out, \
        f"a pot far wider than the bed is warned of (rc {rc}): {out.strip()[-300:]}"


@pytest.fixture(scope="module")
def other_schema():
    """--update of a file of another schema: its exit status, output and digests before and after."""
    other = os.path.join(WORK, "checkpoint_like.h5")
    write_bed(other, PTS, schema="sinterbed-checkpoint/2")
    b0 = digest(other)
    rc, out = run(other, "--update")
    return rc, out, b0, digest(other)


def test_a_file_of_another_schema_is_refused_naming_both_schemas(other_schema):
    rc, out, _, _ = other_schema
    assert rc != 0 and "sinterbed-bed/1" in out and "sinterbed-checkpoint/2" in out, \
        f"a file of another schema is refused, naming both schemas (rc {rc}): {out.strip()[-160:]}"


def test_the_refused_file_is_left_as_it_was(other_schema):
    assert other_schema[3] == other_schema[2], "the refused file is left as it was"


def test_a_truncated_bed_file_is_refused_with_a_message(final_bed):
    trunc = os.path.join(WORK, "truncated.h5")
    data = open(final_bed["bed"], "rb").read()
    open(trunc, "wb").write(data[: len(data) // 2])
    rc, out = run(trunc)
    assert rc == 1 and "truncated" in out, f"a truncated bed file is refused with a message (rc {rc}): {out.strip()[-160:]}"


def test_a_pot_narrower_than_the_bed_is_refused(final_bed):
    rc, out = run(final_bed["bed"], "--pot-diameter-mm", "50")
    assert rc != 0 and "outside a pot of diameter 50 mm" in out, \
        f"a pot narrower than the bed is refused (rc {rc}): {out.strip()[-160:]}"


def test_a_negative_diameter_is_refused_naming_the_option(final_bed):
    rc, out = run(final_bed["bed"], "--pot-diameter-mm", "-5")
    assert rc != 0 and "--pot-diameter-mm" in out, \
        f"a negative diameter is refused naming the option (rc {rc}): {out.strip()[-160:]}"


@pytest.fixture(scope="module")
def no_pot_bed():
    nopot = os.path.join(WORK, "no_pot.h5")
    write_bed(nopot, PTS, recipe="[pour]\nmass_rate = 1.0\n")
    return nopot


def test_a_recipe_without_the_pots_diameter_is_refused_saying_what_to_give(no_pot_bed):
    rc, out = run(no_pot_bed)
    assert rc != 0 and "pot.diameter" in out and "--pot-diameter-mm" in out, \
        f"a recipe without the pot's diameter is refused, saying what to give (rc {rc}): {out.strip()[-160:]}"


def test_with_pot_diameter_mm_the_same_bed_gives_the_same_core_porosity(lattice, no_pot_bed):
    rc, out = run(no_pot_bed, "--pot-diameter-mm", "80")
    m2 = re.search(r"porosity \(core\)\s+\S+\s+(\S+)", out)
    assert rc == 0 and m2 is not None and m2.group(1) == f"{lattice['core']:.4f}", \
        (f"with --pot-diameter-mm the same bed gives the same core porosity "
         f"({m2.group(1) if m2 else out.strip()[-160:]} vs {lattice['core']:.4f})")


# A stored pot outside a pack recipe's range ([0.001, 10] m wide, [0.001, 100] m tall) is refused,
# naming the file, the field and the value: a pot of inf or 1e300 m holds any bed, so every
# particle "fitted" it and the analysis ran over a pot of nothing (exit 0).
@pytest.mark.parametrize("recipe, field, value", [("[pot]\ndiameter = inf\n", "pot.diameter", "inf"),
                                                  ("[pot]\ndiameter = 1e300\n", "pot.diameter", "1e+300"),
                                                  ("[pot]\ndiameter = 0.08\nheight = inf\n", "pot.height", "inf")])
def test_a_stored_pot_out_of_range_is_refused_naming_the_file_the_field_and_the_value(recipe, field, value):
    badpot = os.path.join(WORK, "bad_pot.h5")
    write_bed(badpot, PTS, recipe=recipe)
    rc, out = run(badpot)
    assert rc != 0 and badpot in out and f"{field} = {value}:" in out and "[0.001, " in out, \
        (f"a stored {field} of {value} is refused, naming the file, the field and the value (rc {rc}): "
         f"{out.strip()[-200:]}")


def test_pot_diameter_mm_1e300_is_refused_giving_the_range(final_bed):
    rc, out = run(final_bed["bed"], "--pot-diameter-mm", "1e300")
    assert rc != 0 and "--pot-diameter-mm" in out and "[1, 10000] mm" in out, \
        f"--pot-diameter-mm 1e300 is refused, giving the range (rc {rc}): {out.strip()[-160:]}"


# A shaped bed by hand: the lattice's granules as flat rounded square plates (two materials:
# plates of sphericity 0.8, and spheres), every plate turned so that its short axis (the body z,
# of the largest moment) lies along the world x and its long one (body x) stands vertical.
@pytest.fixture(scope="module")
def shaped():
    path = os.path.join(WORK, "shaped.h5")
    write_bed(path, PTS)
    n = len(PTS)
    material = (np.arange(n) % 4 == 3).astype(np.uint16)  # every fourth a sphere
    with h5py.File(path, "r+") as f:
        f["particles/material"][...] = material
        c, s_ = math.cos(math.pi / 4), math.sin(math.pi / 4)
        f["particles/orientation"] = np.tile([c, 0.0, -s_, 0.0], (n, 1))  # -90 deg about y: body x -> z, body z -> x
        f["particles/sphericity"] = np.where(material == 0, 0.8, 1.0)
        for k, (verts, rounding, psi, moments) in enumerate(
                (([[sx * 0.5, sy * 0.3, sz * 0.05] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], 0.05, 0.8,
                  [0.04, 0.09, 0.12]),
                 ([[0.0, 0.0, 0.0]], 0.5, 1.0, [0.1, 0.1, 0.1]))):
            g = f.create_group(f"shapes/{k}")
            g["core_vertices"] = np.array(verts)
            g["principal_inertia_per_mass"] = np.array(moments)
            g.attrs["rounding"], g.attrs["sphericity"], g.attrs["bounding_radius"] = rounding, psi, 0.65
    rc, out = run(path)
    return {"path": path, "rc": rc, "out": out, "n": n, "plates": int(np.sum(material == 0))}


def axes(out, which):
    return re.search(which + r" axes\s+S (\S+), director (\S+) deg from the vertical, P2 (\S+) \((\d+) granules\)", out)


def test_a_shaped_beds_sphericity_by_number_and_by_volume(shaped):
    rc, out, n, plates = shaped["rc"], shaped["out"], shaped["n"], shaped["plates"]
    m = re.search(r"sphericity (\S+) by number, (\S+) by volume", out)
    by_number = (0.8 * plates + (n - plates)) / n
    assert (rc == 0 and m is not None and abs(float(m.group(1)) - by_number) < 1e-4
            and float(m.group(2)) == float(m.group(1))), \
        (f"a shaped bed's sphericity by number {by_number:.4f} and by volume (one size: the same): "
         f"{m.groups() if m else out.strip()[-300:]}")


def test_plates_on_end_have_long_axes_of_order_1_along_the_vertical_spheres_left_out(shaped):
    long_axis = axes(shaped["out"], "long")
    assert long_axis is not None and long_axis.groups() == ("1.000", "0.0", "+1.000", str(shaped["plates"])), \
        (f"plates standing on end: long axes S 1, vertical, P2 +1, the spheres left out: "
         f"{long_axis.groups() if long_axis else shaped['out'].strip()[-300:]}")


def test_plates_on_end_have_short_axes_of_order_1_across_the_vertical(shaped):
    short_axis = axes(shaped["out"], "short")
    assert short_axis is not None and short_axis.groups() == ("1.000", "90.0", "-0.500", str(shaped["plates"])), \
        (f"and their short axes S 1, horizontal, P2 -0.5: "
         f"{short_axis.groups() if short_axis else shaped['out'].strip()[-300:]}")


def test_an_orientation_that_is_not_a_unit_quaternion_is_refused_naming_the_particle(shaped):
    with h5py.File(shaped["path"], "r+") as f:
        f["particles/orientation"][5] = [2.0, 0.0, 0.0, 0.0]
    rc, out = run(shaped["path"])
    assert rc != 0 and "particle 5 has orientation (2, 0, 0, 0)" in out and "unit quaternion" in out, \
        f"an orientation that is not a unit quaternion is refused, naming the particle (rc {rc}): {out.strip()[-200:]}"
