"""The recipe reference in docs/user-guide/recipe-reference.md is what `sinterbed reference` prints
from the tables that read the recipes (regenerate it with `sinterbed reference > FILE` when a field
changes), and every field in it has a unit column, a default, what is allowed and a meaning.

Environment: SINTERBED (the program), SINTERBED_SOURCE (the tree)."""
import os
import subprocess

import pytest

BIN = os.environ["SINTERBED"]
DOC = os.path.join(os.environ["SINTERBED_SOURCE"], "docs", "user-guide", "recipe-reference.md")


@pytest.fixture(scope="module")
def printed():
    p = subprocess.run([BIN, "reference"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_the_document_is_the_generated_reference(printed):
    assert open(DOC).read() == printed, "docs/user-guide/recipe-reference.md is stale: regenerate it with `sinterbed reference`"


def field_rows(text):
    return [line for line in text.splitlines() if line.startswith("| `")]


def test_every_run_recipe_key_is_listed(printed):
    keys = {row.split("`")[1] for row in field_rows(printed)}
    for key in ("granulation.blend", "granulation.cut_mm", "pot.diameter_mm", "dem.normal_law", "dem.young_modulus_pa",
                "flow.drive", "flow.suction_mm_h2o", "flow.max_exchanges"):
        assert key in keys, key


def test_every_case_recipe_key_is_listed(printed):
    case = printed[printed.index("## Case recipe"):]
    keys = {row.split("`")[1] for row in field_rows(case)}
    for key in ("pot.diameter_mm", "mesh.cell_size_mm", "flow.velocity_m_s", "flow.suction_mm_h2o",
                "flow.temperature_k", "flow.density_model", "flow.density_kg_m3", "bed.dem_time_per_exchange_s",
                "solver.end_time_s", "solver.delta_t_s", "solver.np"):
        assert key in keys, key
    for old in ("flow.superficial_velocity", "flow.suction_mmH2O", "flow.rho", "solver.delta_t"):
        assert old not in keys, old


def test_every_field_has_a_default_what_is_allowed_and_a_meaning(printed):
    rows = field_rows(printed)
    assert len(rows) > 30
    for row in rows:
        cells = [c.strip() for c in row.strip("|").split(" | ")]
        assert len(cells) == 5, row
        key, unit, default, allowed, meaning = cells
        assert default and allowed and len(meaning) > 10, row
        if key.rstrip("`").endswith("_mm"):
            assert unit == "mm", row
