"""bed.h5 describes itself to a reader that has not seen this project (h5py, HDFView, ParaView):
* every numeric dataset has a "units" string attribute, the one its quantity has (m, m/s,
  rad/s, m3, 1), and /particles/diameter is twice the radius;
* the strings are HDF5 variable-length UTF-8 strings (h5py reads the attributes as str), the
  stored recipe is the recipe file's text;
* the radial and axial porosity profiles name their columns with their units, also after
  `sinterbed analyse --update` rewrote them;
* code_commit names a commit of this checkout (HEAD or one before it) beside code_version;
* bed.xmf beside bed.h5 is well-formed XDMF whose Polyvertex grid names datasets of bed.h5
  that exist, with the dimensions and number types it gives; with ParaView's pvpython on the
  machine, ParaView's own choice of reader opens it to one point and one cell per particle at
  the stored positions, with radius, diameter, velocity and material.

Environment: SINTERBED (the program), WORKDIR (a scratch folder), SINTERBED_SOURCE (the tree)."""
import json
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tiny_pack import pack_command, tiny_recipe_text  # noqa: E402

BIN = os.environ["SINTERBED"]
WORK = os.environ["WORKDIR"]
SRC = os.environ["SINTERBED_SOURCE"]
OUT = os.path.join(WORK, "packed")
BED, XMF = os.path.join(OUT, "bed.h5"), os.path.join(OUT, "bed.xmf")

UNITS = {"particles/id": "1", "particles/material": "1", "particles/radius": "m", "particles/diameter": "m",
         "particles/liquid": "m3", "particles/position": "m", "particles/velocity": "m/s",
         "particles/angular_velocity": "rad/s", "report/radial_porosity": "m, 1", "report/axial_porosity": "m, 1",
         "xdmf/vertices": "1"}
COLUMNS = {"report/radial_porosity": ["distance_from_wall (m)", "porosity (1)"],
           "report/axial_porosity": ["height (m)", "porosity (1)"]}
NUMPY = {("Float", "8"): np.float64, ("Float", "4"): np.float32, ("UInt", "4"): np.uint32, ("UInt", "2"): np.uint16,
         ("Int", "4"): np.int32, ("Int", "8"): np.int64}


def numeric_datasets(f):
    found = {}
    f.visititems(lambda name, o: found.__setitem__(name, o) if isinstance(o, h5py.Dataset)
                 and h5py.check_string_dtype(o.dtype) is None else None)
    return found


def profile_labels(f):
    """{profile: (its column names, its units attribute)}."""
    return {name: ([str(c) for c in f[name].attrs.get("columns", [])], f[name].attrs.get("units")) for name in COLUMNS}


@pytest.fixture(scope="module")
def packed():
    """The tiny pack: the recipe text and the pack's exit status."""
    os.makedirs(WORK, exist_ok=True)
    recipe = os.path.join(WORK, "tiny.toml")
    text = tiny_recipe_text(os.path.join(SRC, "benchmarks", "dem", "make_pour_recipe.py"))
    with open(recipe, "w") as f:
        f.write(text)
    shutil.rmtree(OUT, ignore_errors=True)
    p = subprocess.run(pack_command(BIN, recipe, OUT), capture_output=True, text=True, timeout=300)
    return text, p


@pytest.fixture(scope="module")
def bed(packed):
    """What bed.h5 holds as the pack wrote it."""
    text, p = packed
    assert p.returncode == 0, f"the tiny pack runs (rc {p.returncode}): {p.stderr[-300:]}"
    with h5py.File(BED, "r") as f:
        b = {"text": text, "units": {name: ds.attrs.get("units") for name, ds in numeric_datasets(f).items()},
             "radius": f["particles/radius"][()],
             "diameter": f["particles/diameter"][()] if "particles/diameter" in f else None,
             "attrs": {key: f.attrs.get(key) for key in ("schema", "code_version", "code_commit", "recipe_path")},
             "string_info": {name: h5py.check_string_dtype(f[name].dtype) if name in f else None
                             for name in ("metadata/recipe", "metadata/material_names")},
             "recipe": f["metadata/recipe"].asstr()[()] if "metadata/recipe" in f else None,
             "material_names": list(f["metadata/material_names"].asstr()[()]) if "metadata/material_names" in f
             else None,
             "profiles": profile_labels(f),
             "radial": f["report/radial_porosity"][()], "axial": f["report/axial_porosity"][()],
             "positions": f["particles/position"][()]}
    b["n"] = len(b["radius"])
    return b


@pytest.fixture(scope="module")
def updated(bed):
    """The profiles' labels after `sinterbed analyse --update` rewrote them."""
    subprocess.run([BIN, "analyse", BED, "--update"], capture_output=True, text=True, timeout=120)
    with h5py.File(BED, "r") as f:
        return profile_labels(f)


@pytest.fixture(scope="module")
def xmf_root(updated):
    """The root element of bed.xmf."""
    try:
        root = ET.parse(XMF).getroot()
    except (OSError, ET.ParseError) as e:
        pytest.fail(f"bed.xmf is well-formed XML ({e})")
    return root


def test_the_tiny_pack_runs(packed):
    p = packed[1]
    assert p.returncode == 0, f"the tiny pack runs (rc {p.returncode}): {p.stderr[-300:]}"


def test_every_numeric_dataset_has_the_units_of_its_quantity(bed):
    assert bed["units"] == UNITS, f"every numeric dataset has the units of its quantity: {bed['units']}"


def test_units_are_read_by_h5py_as_str(bed):
    assert all(isinstance(u, str) for u in bed["units"].values()), f"units are read by h5py as str: {bed['units']}"


def test_particles_diameter_is_twice_the_radius(bed):
    assert bed["diameter"] is not None and np.array_equal(bed["diameter"], 2 * bed["radius"]), \
        "/particles/diameter is twice the radius"


@pytest.mark.parametrize("key", ["schema", "code_version", "code_commit", "recipe_path"])
def test_the_attribute_is_read_as_str(bed, key):
    assert isinstance(bed["attrs"][key], str), f"attribute {key} is read as str: {bed['attrs'][key]!r}"


@pytest.mark.parametrize("name", ["metadata/recipe", "metadata/material_names"])
def test_the_metadata_is_a_variable_length_utf8_string_dataset(bed, name):
    info = bed["string_info"][name]
    assert info is not None and info.encoding == "utf-8" and info.length is None, \
        f"{name} is a variable-length UTF-8 string dataset ({info})"


def test_metadata_recipe_is_the_recipe_files_text(bed):
    assert bed["recipe"] == bed["text"], "/metadata/recipe is the recipe file's text"


def test_metadata_material_names_is_glass(bed):
    assert bed["material_names"] == ["glass"], f"/metadata/material_names is ['glass'] ({bed['material_names']})"


@pytest.mark.parametrize("name", list(COLUMNS))
def test_the_packed_profile_names_its_columns_with_their_units(bed, name):
    got, units = bed["profiles"][name]
    assert got == COLUMNS[name] and units == "m, 1", f"packed: {name} names its columns {got}, units {units!r}"


def test_the_profiles_are_distances_within_the_pot_and_porosities(bed):
    rad, axial = bed["radial"], bed["axial"]
    assert (rad[:, 0].min() >= 0 and rad[:, 0].max() <= 0.015 and axial[:, 0].min() >= 0
            and np.all((rad[:, 1] >= 0) & (rad[:, 1] <= 1))), \
        (f"the profiles' first columns are distances within the 30 mm pot ({rad[:, 0].min()}..{rad[:, 0].max()} m, "
         f"axial from {axial[:, 0].min()} m), their second porosities in [0, 1] ({rad[:, 1].min()}..{rad[:, 1].max()})")


def test_code_commit_is_this_checkouts_head_or_an_ancestor(bed):
    commit = bed["attrs"]["code_commit"] or ""
    git = ["git", "-C", SRC]
    if subprocess.run(git + ["rev-parse", "--git-dir"], capture_output=True).returncode == 0:
        known = subprocess.run(git + ["merge-base", "--is-ancestor", commit, "HEAD"], capture_output=True).returncode == 0
        assert commit != "unknown" and known, f"code_commit {commit} is this checkout's HEAD or one of its ancestors"
    else:
        assert commit == "unknown", f"outside a git checkout code_commit is 'unknown' ({commit})"


@pytest.mark.parametrize("name", list(COLUMNS))
def test_the_updated_profile_names_its_columns_with_their_units(updated, name):
    got, units = updated[name]
    assert got == COLUMNS[name] and units == "m, 1", \
        f"after analyse --update: {name} names its columns {got}, units {units!r}"


# --- bed.xmf

def the_grid(root):
    grids = root.findall("./Domain/Grid")
    assert len(grids) == 1, f"one grid ({len(grids)})"
    return grids[0]


def test_the_xmf_root_element_is_xdmf(xmf_root):
    assert xmf_root.tag == "Xdmf", f"the root element is Xdmf ({xmf_root.tag})"


def test_the_xmf_has_one_grid(xmf_root):
    the_grid(xmf_root)


def test_the_xmf_topology_is_a_polyvertex_of_one_element_per_particle(xmf_root, bed):
    topo = the_grid(xmf_root).find("Topology")
    assert (topo is not None and topo.get("TopologyType") == "Polyvertex"
            and topo.get("NumberOfElements") == str(bed["n"])), \
        f"a Polyvertex topology of {bed['n']} elements ({topo.attrib if topo is not None else None})"


def test_the_xmf_geometry_is_xyz(xmf_root):
    geo = the_grid(xmf_root).find("Geometry")
    assert geo is not None and geo.get("GeometryType") == "XYZ", \
        f"an XYZ geometry ({geo.attrib if geo is not None else None})"


@pytest.fixture(scope="module")
def data_items(xmf_root):
    """[(DataItem text, its dimensions and number type, whether bed.h5 has that dataset so, the
    dataset's shape and type)] and {dataset: its values}."""
    items, seen = [], {}
    with h5py.File(BED, "r") as f:
        for item in the_grid(xmf_root).iter("DataItem"):
            file, _, dataset = item.text.strip().partition(":")
            dims = tuple(int(x) for x in item.get("Dimensions").split())
            kind = NUMPY.get((item.get("NumberType"), item.get("Precision")))
            ok = (item.get("Format") == "HDF" and os.path.samefile(os.path.join(os.path.dirname(XMF), file), BED)
                  and dataset in f and f[dataset].shape == dims and f[dataset].dtype == kind)
            items.append((ok, f"DataItem {item.text.strip()}: {dims} {kind.__name__ if kind else None} is "
                              f"{f[dataset].shape if dataset in f else 'missing'} {f[dataset].dtype if dataset in f else ''}"))
            seen[dataset] = f[dataset][()] if dataset in f else None
    return items, seen


def test_every_data_item_names_a_dataset_of_the_bed_with_its_dimensions_and_type(data_items):
    items = data_items[0]
    assert items and all(ok for ok, _ in items), "\n".join(what for ok, what in items if not ok) or "no DataItem"


def test_the_xmf_geometry_is_particles_position(data_items, bed):
    seen = data_items[1]
    assert seen.get("/particles/position") is not None and np.array_equal(seen["/particles/position"],
                                                                          bed["positions"]), \
        "the geometry is /particles/position"


def test_the_xmf_topologys_vertices_are_the_particles_rows(data_items, bed):
    seen = data_items[1]
    assert seen.get("/xdmf/vertices") is not None and np.array_equal(seen["/xdmf/vertices"], np.arange(bed["n"])), \
        "the topology's vertices are the particles' rows 0..N-1"


@pytest.mark.parametrize("name, kind", [("radius", "Scalar"), ("diameter", "Scalar"), ("velocity", "Vector"),
                                        ("material", "Scalar")])
def test_the_xmf_attribute_has_its_type(xmf_root, name, kind):
    attrs = {e.get("Name"): e.get("AttributeType") for e in the_grid(xmf_root).findall("Attribute")}
    assert attrs.get(name) == kind, f"attribute {name} is a {kind} ({attrs.get(name)})"


PROBE = """
import json, sys
from paraview.simple import OpenDataFile
from paraview import servermanager as sm
from vtk.util.numpy_support import vtk_to_numpy
r = OpenDataFile(sys.argv[1]); r.UpdatePipeline()
d = sm.Fetch(r)
while d.IsA("vtkMultiBlockDataSet"): d = d.GetBlock(0)
pd = d.GetPointData()
print("RESULT " + json.dumps({"reader": r.GetXMLName(), "points": d.GetNumberOfPoints(), "cells": d.GetNumberOfCells(),
      "arrays": sorted(pd.GetArrayName(k) for k in range(pd.GetNumberOfArrays())),
      "xyz": vtk_to_numpy(d.GetPoints().GetData()).tolist()}))
"""


def test_paraview_opens_bed_xmf_to_one_point_and_cell_per_particle_at_the_stored_positions(updated, bed):
    pvpython = shutil.which("pvpython")
    if not pvpython:
        pytest.skip("opening bed.xmf in ParaView: no pvpython on this machine (apt-get install paraview)")
    script = os.path.join(WORK, "paraview_probe.py")
    with open(script, "w") as f:
        f.write(PROBE)
    p = subprocess.run([pvpython, script, os.path.abspath(XMF)], capture_output=True, text=True, timeout=300)
    line = [ln for ln in p.stdout.splitlines() if ln.startswith("RESULT ")]
    got = json.loads(line[-1][7:]) if line else {}
    n = bed["n"]
    assert (got.get("points") == n and got.get("cells") == n
            and {"radius", "diameter", "velocity", "material"} <= set(got.get("arrays", []))
            and np.array_equal(np.array(got.get("xyz")), bed["positions"])), \
        (f"ParaView ({got.get('reader')}) opens bed.xmf: {got.get('points')} points, {got.get('cells')} cells at the "
         f"stored positions, arrays {got.get('arrays')} (rc {p.returncode}: {p.stderr.strip()[-200:] if not got else ''})")
