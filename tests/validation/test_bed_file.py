"""The Python side's one bed reader (validation/bed_file.py) holds a file to the schema the packer
writes: a bed of another schema, or of none, is refused naming the file and both schemas, and a
file without the report's attributes is refused naming them; a well-formed bed is read, its
Sauter diameter the volume over the surface of its spheres (sum d^3 / sum d^2)."""
import os

import h5py
import numpy as np
import pytest

from validation.bed_file import BED_SCHEMA, bed_summary, read_bed
from validation.json_files import FolderError

RADII = np.array([1e-3, 2e-3, 2e-3])


def write_bed(path, schema=BED_SCHEMA, report=True):
    with h5py.File(path, "w") as f:
        if schema is not None:
            f.attrs["schema"] = schema
        f["/particles/radius"] = RADII
        f["/particles/material"] = np.zeros(len(RADII), np.uint16)
        f.create_dataset("metadata/recipe", data="[pot]\ndiameter = 0.07\n", dtype=h5py.string_dtype())
        rep = f.create_group("report")
        if report:
            for k, v in dict(bed_height=0.1, porosity_overall=0.4, porosity_core=0.38, mean_diameter=3.3e-3,
                             coordination_number=5.5, mean_overlap=1e-6, max_overlap=1e-5, settled=1).items():
                rep.attrs[k] = v
        rep["radial_porosity"] = np.array([[0.0, 1.0], [0.01, 0.4]])
        rep["axial_porosity"] = np.array([[0.0, 0.4], [0.1, 0.4]])
    return path


def test_a_bed_of_the_packers_schema_is_read(tmp_path):
    bed = read_bed(write_bed(str(tmp_path / "bed.h5")))
    assert bed["report"]["porosity_overall"] == 0.4
    # d32 of diameters 2, 4, 4 mm: (8 + 64 + 64) / (4 + 16 + 16) mm = 136/36 mm
    assert bed_summary(str(tmp_path / "bed.h5"))["d32_m"] == pytest.approx(136 / 36 * 1e-3, rel=1e-12)


@pytest.mark.parametrize("schema, shown", [("sinterbed-checkpoint/2", "sinterbed-checkpoint/2"),
                                           ("sinterbed-bed/2", "sinterbed-bed/2"), (None, "(none)")])
def test_a_file_of_another_schema_is_refused_naming_both(tmp_path, schema, shown):
    path = write_bed(str(tmp_path / "other.h5"), schema=schema)
    with pytest.raises(FolderError) as e:
        read_bed(path)
    assert path in str(e.value) and f"schema {shown}" in str(e.value) and BED_SCHEMA in str(e.value), str(e.value)


def test_a_report_without_its_attributes_is_refused_naming_them(tmp_path):
    path = write_bed(str(tmp_path / "bare.h5"), report=False)
    with pytest.raises(FolderError) as e:
        read_bed(path)
    assert "bed_height" in str(e.value) and os.path.basename(path) in str(e.value), str(e.value)
