"""The packed bed file (bed.h5, schema sinterbed-bed/1) as the Python side reads it: one reader
for the report, the suite and calibration, refusing another schema and naming the file and what
is wrong (FolderError), never a bare KeyError or h5py message. The C++ side's reader is
dem/src/io/bed_file.cpp; the schema string is the one both write and check."""
import os

import h5py
import numpy as np

from .json_files import FolderError

BED_SCHEMA = "sinterbed-bed/1"
# What every reader needs of /report (the packer's analysis writes them).
REPORT_ATTRS = ("bed_height", "porosity_overall", "porosity_core", "mean_diameter")


def _text(value):
    if isinstance(value, np.ndarray):
        value = value[()] if value.shape == () else value.item(0)
    return value.decode() if isinstance(value, bytes) else str(value)


def sauter_diameter(radius):
    """d32 = sum d^3 / sum d^2 of the (equal-volume) radii: the bed's volume over its surface."""
    d = 2 * np.asarray(radius, float)
    return float((d ** 3).sum() / (d ** 2).sum()) if len(d) else float("nan")


def read_bed(path):
    """The packed bed: radius, material index and names, pack recipe text, /report attributes,
    radial and axial porosity profiles."""
    if not os.path.exists(path):
        raise FolderError(path, "missing")
    try:
        with h5py.File(path, "r") as f:
            need = [n for n in ("/particles/radius", "/report", "/report/radial_porosity", "/report/axial_porosity")
                    if n not in f]
            if need:
                raise FolderError(path, f"not a packed bed: no {', '.join(need)}")
            schema = _text(f.attrs["schema"]) if "schema" in f.attrs else "(none)"
            if schema != BED_SCHEMA:
                raise FolderError(path, f"schema {schema} is not a bed file's ({BED_SCHEMA}, written by sinterbed pack "
                                        "as OUT/bed.h5)")
            rep = {k: v.item() if hasattr(v, "item") else v for k, v in f["/report"].attrs.items()}
            missing = [k for k in REPORT_ATTRS if k not in rep]
            if missing:
                raise FolderError(path, f"/report lacks the attribute(s) {', '.join(missing)}")
            # The pack recipe: the string dataset /metadata/recipe (no size limit), else the root
            # attribute "recipe" of beds written before it moved there.
            if "metadata/recipe" in f and isinstance(f["metadata/recipe"], h5py.Dataset):
                recipe = _text(f["metadata/recipe"][()])
            elif "recipe" in f.attrs:
                recipe = _text(f.attrs["recipe"])
            else:
                raise FolderError(path, "holds no pack recipe (neither a /metadata/recipe dataset nor a recipe "
                                        "attribute)")
            radius = f["/particles/radius"][...]
            material = f["/particles/material"][...] if "/particles/material" in f else np.zeros(len(radius), int)
            if "metadata/material_names" in f:
                names = [_text(n) for n in f["metadata/material_names"][()]]
            else:
                names = _text(f.attrs["material_names"]).split("\n") if "material_names" in f.attrs else None
            # a shaped bed's granules' sphericity (the drag's), absent for spheres
            sphericity = f["/particles/sphericity"][...] if "/particles/sphericity" in f else None
            return dict(radius=radius, material=material, material_names=names, recipe_text=recipe, report=rep,
                        radial=f["/report/radial_porosity"][...], axial=f["/report/axial_porosity"][...],
                        sphericity=sphericity)
    except FolderError:
        raise
    except (OSError, KeyError, ValueError, TypeError) as e:  # h5py: truncated, not HDF5, unreadable object
        raise FolderError(path, f"cannot be read as a bed file ({e})") from None


def bed_summary(h5):
    """What the suite reads of a packed bed: counts, porosities, height, Sauter diameter, profiles,
    and what says how far the bed is from rigid spheres at rest (coordination, overlaps over the
    mean diameter, whether the settle met its thresholds; None for a bed.h5 older than that)."""
    bed = read_bed(h5)
    rep, r, radial, axial = bed["report"], bed["radius"], bed["radial"], bed["axial"]
    need = [k for k in ("coordination_number", "mean_overlap", "max_overlap") if k not in rep]
    if need:
        raise FolderError(h5, f"/report lacks the attribute(s) {', '.join(need)}")
    d32 = sauter_diameter(r)
    return {"particles": int(len(r)), "porosity": float(rep["porosity_overall"]),
            "porosity_core": float(rep["porosity_core"]), "bed_height_m": float(rep["bed_height"]), "d32_m": d32,
            "mean_diameter_m": float(rep["mean_diameter"]), "radial_porosity": radial.tolist(),
            "axial_porosity": axial.tolist(), "coordination_number": float(rep["coordination_number"]),
            "mean_overlap_of_d": float(rep["mean_overlap"] / rep["mean_diameter"]),
            "max_overlap_of_d": float(rep["max_overlap"] / rep["mean_diameter"]),
            "settled": int(rep["settled"]) if "settled" in rep else None}
