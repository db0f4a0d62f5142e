"""A pack whose recipe text is longer than an HDF5 attribute can hold (64 KiB) finishes and stores
it whole: a recipe with a 110 kB comment, one whose material has a 70,000 character name, and one
with 2,000 sieve classes each pack a tiny bed; bed.h5 and checkpoint.h5 hold the recipe text,
byte for byte, as the string dataset /metadata/recipe (the material names as
/metadata/material_names); `--resume` reads it back from the checkpoint, and `sinterbed analyse`
takes the pot's diameter from it. Files written before, with the text as attributes on /, are
still read.

Environment: SINTERBED (the program), WORKDIR (a scratch folder), SINTERBED_SOURCE (the tree)."""
import glob
import os
import re
import shutil
import subprocess
import sys

import h5py
import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tiny_pack import pack_command, tiny_recipe_text  # noqa: E402

BIN = os.environ["SINTERBED"]
WORK = os.environ["WORKDIR"]
SRC = os.environ["SINTERBED_SOURCE"]
BASE = tiny_recipe_text(os.path.join(SRC, "benchmarks", "dem", "make_pour_recipe.py"))
LONG_NAME = "glass_" + "g" * 70000
CLASSES = 2000
WIDTH = 0.001 / CLASSES  # 5 to 6 mm in classes of equal width and mass
SIEVE = ",\n  ".join(f"{{lower = {0.005 + k * WIDTH:.9f}, upper = {0.005 + (k + 1) * WIDTH:.9f}, "
                     f"mass_fraction = {1 / CLASSES}}}" for k in range(CLASSES))
assert re.search(r"^diameter = 0\.006$", BASE, re.M)
VARIANTS = {
    "long_comment": BASE + "".join("# " + "x" * 98 + "\n" for _ in range(1100)),
    "long_material_name": BASE.replace('"glass"', f'"{LONG_NAME}"'),
    "sieve_2000": re.sub(r"^diameter = 0\.006$", f"sieve = [\n  {SIEVE}\n]", BASE, flags=re.M),
}
POT_LINE = "pot diameter 30 mm (its recipe's)"


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout + p.stderr


def write_recipe(name, text):
    os.makedirs(WORK, exist_ok=True)
    recipe = os.path.join(WORK, name + ".toml")
    with open(recipe, "w") as f:
        f.write(text)
    return recipe


@pytest.fixture(scope="module", params=list(VARIANTS))
def variant(request):
    """A variant packed, what its files then hold, its --resume and its analysis."""
    name = request.param
    text = VARIANTS[name]
    recipe = write_recipe(name, text)
    out = os.path.join(WORK, name)
    shutil.rmtree(out, ignore_errors=True)
    rc, log = run(pack_command(BIN, recipe, out))
    bed, ckpt = os.path.join(out, "bed.h5"), os.path.join(out, "checkpoint.h5")
    v = {"name": name, "text": text, "rc": rc, "log": log,
         "finished": rc == 0 and os.path.exists(bed) and os.path.exists(ckpt)
         and not glob.glob(os.path.join(out, "*.tmp"))}
    if rc != 0:
        return v
    v["stored"] = {}
    for path in (bed, ckpt):
        with h5py.File(path, "r") as f:
            v["stored"][os.path.basename(path)] = f["metadata/recipe"].asstr()[()] if "metadata/recipe" in f else None
    with h5py.File(bed, "r") as f:
        v["names"] = [n for n in f["metadata/material_names"].asstr()[()]]
    v["resume"] = run(pack_command(BIN, recipe, out, "--resume"))
    v["analyse"] = run([BIN, "analyse", bed])
    return v


def packed(v):
    assert v["rc"] == 0, f"{v['name']}: the pack finishes (rc {v['rc']}: {v['log'].strip()[-200:]})"
    return v


@pytest.mark.parametrize("name", list(VARIANTS))
def test_the_recipe_is_longer_than_64_kib(name):
    size = len(VARIANTS[name].encode())
    assert size > 65536, f"{name}: the recipe is {size} bytes, more than 64 KiB"


def test_the_pack_finishes_with_bed_and_checkpoint_and_no_tmp_left(variant):
    assert variant["finished"], \
        (f"{variant['name']}: the pack finishes with bed.h5 and checkpoint.h5, no .tmp left "
         f"(rc {variant['rc']}: {variant['log'].strip()[-200:]})")


@pytest.mark.parametrize("file", ["bed.h5", "checkpoint.h5"])
def test_the_file_holds_the_recipe_text_byte_for_byte(variant, file):
    v = packed(variant)
    stored, text = v["stored"][file], v["text"]
    got = "no /metadata/recipe" if stored is None else f"{len(stored)} characters of the recipe's {len(text)}"
    assert stored == text, f"{v['name']}: {file} holds the recipe text byte for byte ({got})"


def test_metadata_material_names_holds_the_material(variant):
    v = packed(variant)
    expect = LONG_NAME if v["name"] == "long_material_name" else "glass"
    assert v["names"] == [expect], \
        f"{v['name']}: /metadata/material_names is [{expect[:12]}...], not [{', '.join(n[:12] for n in v['names'])}]"


def test_resume_reads_the_recipe_back_from_the_checkpoint(variant):
    v = packed(variant)
    rc, log = v["resume"]
    assert rc == 0 and "restarted from" in log, \
        f"{v['name']}: --resume reads the recipe back from the checkpoint (rc {rc}: {log.strip()[-200:]})"


def test_analyse_takes_the_30_mm_pot_from_the_stored_recipe(variant):
    v = packed(variant)
    rc, log = v["analyse"]
    assert rc == 0 and POT_LINE in log, \
        f"{v['name']}: analyse takes the 30 mm pot from the stored recipe (rc {rc}: {log.strip()[-200:]})"


# Files written before the text moved to /metadata hold it as fixed-length attributes on /:
# they are still read (a checkpoint resumed, a bed's pot diameter found).
@pytest.fixture(scope="module")
def old_form():
    recipe = write_recipe("tiny", BASE)
    out = os.path.join(WORK, "old_form")
    shutil.rmtree(out, ignore_errors=True)
    run(pack_command(BIN, recipe, out))
    for path in (os.path.join(out, "bed.h5"), os.path.join(out, "checkpoint.h5")):
        with h5py.File(path, "a") as f:
            for key in ("recipe", "walls"):
                if "metadata/" + key in f:
                    f.attrs[key] = np.bytes_(f["metadata/" + key].asstr()[()].encode())
            del f["metadata"]
    resumed = run(pack_command(BIN, recipe, out, "--resume"))
    with h5py.File(os.path.join(out, "bed.h5"), "a") as f:  # the resumed pack wrote a new bed: back to the old form
        f.attrs["recipe"] = np.bytes_(f["metadata/recipe"].asstr()[()].encode())
        del f["metadata"]
    return resumed, run([BIN, "analyse", os.path.join(out, "bed.h5")])


def test_a_checkpoint_with_the_recipe_as_an_attribute_is_resumed(old_form):
    rc, log = old_form[0]
    assert rc == 0 and "restarted from" in log, \
        f"a checkpoint with the recipe as an attribute is resumed (rc {rc}: {log.strip()[-200:]})"


def test_a_bed_with_the_recipe_as_an_attribute_gives_its_pot_diameter(old_form):
    rc, log = old_form[1]
    assert rc == 0 and POT_LINE in log, \
        f"a bed with the recipe as an attribute gives its pot diameter (rc {rc}: {log.strip()[-200:]})"
