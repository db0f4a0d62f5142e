"""validation/parts.json is the one list of the suite's parts: every part the suite's code asks for
(a literal wanted("X") / named("X") in validation/*.py, the bead beds of the published table, the
Young's-modulus laws' parts) is in it under its suite; validate.py refuses a name that is not in
it, and a part of the other suite, naming what is allowed; and `sinterbed validate` (CTest names
it in SINTERBED) allows exactly the same parts."""
import glob
import json
import os
import re
import subprocess

from child_runs import run_module
from validation.base_case_studies import YOUNG_LAWS
from validation.published import PUB

HERE = os.path.dirname(os.path.abspath(__file__))
VAL = os.path.join(HERE, "..", "..", "validation")
LISTED = json.load(open(os.path.join(VAL, "parts.json")))
EVERY = [p for parts in LISTED.values() for p in parts]


def test_parts_json_has_the_two_suites():
    assert sorted(LISTED) == ["calibration", "glass-beads"], str(sorted(LISTED))


def test_every_literal_wanted_or_named_part_is_listed():
    # What the code asks for, read from the code itself (not from the list).
    asked = set()
    for path in glob.glob(os.path.join(VAL, "*.py")):
        asked |= set(re.findall(r"\b(?:wanted|named)\(\"([^\"]+)\"\)", open(path).read()))
    missing = sorted(asked - set(EVERY))
    assert not missing, f"missing {missing}"


def test_the_published_bead_beds_are_glass_beads_parts():
    beds = [b["bed"] for b in PUB["glass_beads"]["beds"]]
    assert all(b in LISTED.get("glass-beads", []) for b in beds), str(beds)


def test_the_youngs_modulus_laws_parts_are_calibration_parts():
    laws = [spec["part"] for spec in YOUNG_LAWS]
    assert all(p in LISTED.get("calibration", []) for p in laws), str(laws)


def validate_py(out, suite, only):
    return run_module("validate", suite, "--only", only, "--sinterbed", "/bin/false", "--out", str(out), timeout=120)


def test_validate_py_refuses_an_unknown_part_naming_the_allowed_ones(tmp_path):
    r = validate_py(tmp_path, "glass-beads", "no-such-part")
    assert r.returncode != 0 and "no-such-part" in r.stderr and all(p in r.stderr for p in LISTED["glass-beads"]), \
        r.stderr.strip()[-300:]


def test_validate_py_refuses_a_calibration_part_for_glass_beads_saying_whose_it_is(tmp_path):
    r = validate_py(tmp_path, "glass-beads", "young-elastic")
    assert r.returncode != 0 and "young-elastic" in r.stderr and "calibration" in r.stderr, r.stderr.strip()[-300:]


def test_validate_py_takes_young_hysteretic_for_calibration(tmp_path):
    # it runs, and fails only at the simulator /bin/false
    r = validate_py(tmp_path, "calibration", "young-hysteretic")
    assert "unknown part" not in r.stderr and "sinterbed" in r.stderr, r.stderr.strip()[-300:]


def test_sinterbed_validate_allows_exactly_the_parts_in_parts_json(sinterbed, tmp_path):
    r = subprocess.run([sinterbed, "validate", "calibration", "--only", "no-such-part", "-o", str(tmp_path / "unused")],
                       capture_output=True, text=True, timeout=60)
    m = re.search(r"allowed: ([^\n]*)", r.stdout + r.stderr)
    allowed = [p.strip() for p in m.group(1).split(",")] if m else []
    # The same names; the order it lists them in is its own (a JSON object's keys may come back sorted).
    assert r.returncode != 0 and sorted(allowed) == sorted(EVERY) and len(allowed) == len(EVERY), \
        f"sinterbed says {allowed}; parts.json {EVERY}"
