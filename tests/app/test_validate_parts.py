"""One list of validation parts: `sinterbed validate --only` accepts exactly the parts of
validation/parts.json (the list validate.py reads) and hands them, as one argument each, to the
suite. A stand-in Python (SINTERBED_PYTHON) records what the suite would have been given, so no
pack runs here.

Environment: SINTERBED (the program), WORKDIR (a scratch folder), SINTERBED_SOURCE (the tree)."""
import json
import os
import shutil
import subprocess

import pytest

BIN = os.environ["SINTERBED"]
WORK = os.environ["WORKDIR"]
SRC = os.environ["SINTERBED_SOURCE"]
PARTS = [p for names in json.load(open(os.path.join(SRC, "validation", "parts.json"))).values() for p in names]


@pytest.fixture(scope="module")
def standin():
    """The environment whose SINTERBED_PYTHON writes its arguments to the returned record file."""
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    record = os.path.join(WORK, "argv.json")
    script = os.path.join(WORK, "python")
    with open(script, "w") as f:
        f.write(f"#!/usr/bin/python3\nimport json, sys\njson.dump(sys.argv[1:], open({record!r}, 'w'))\n")
    os.chmod(script, 0o755)
    return dict(os.environ, SINTERBED_PYTHON=script), record


def test_parts_json_lists_the_suites_parts():
    assert "young-elastic" in PARTS and "young-hysteretic" in PARTS and "3mm" in PARTS, \
        f"parts.json lists the suite's parts ({', '.join(PARTS)})"


@pytest.mark.parametrize("part", PARTS)
def test_each_part_is_accepted_and_reaches_the_suite_as_its_own_argument(standin, part):
    env, record = standin
    if os.path.exists(record):
        os.remove(record)
    r = subprocess.run([BIN, "validate", "--only", part, "-o", os.path.join(WORK, "out")],
                       capture_output=True, text=True, env=env)
    argv = json.load(open(record)) if os.path.exists(record) else []
    assert (r.returncode == 0 and argv[:2] == ["-m", "validation.validate"]
            and argv[argv.index("--only") + 1] == part if "--only" in argv else False), \
        f"--only {part} is accepted and reaches the suite as its own argument (rc {r.returncode}, {argv[-2:]})"


def test_an_unknown_part_is_refused_naming_it_and_every_allowed_part(standin):
    r = subprocess.run([BIN, "validate", "--only", "3mm,nosuch"], capture_output=True, text=True, env=standin[0])
    assert r.returncode != 0 and "nosuch" in r.stderr and all(p in r.stderr for p in PARTS), \
        f"an unknown part is refused, naming it and every allowed part: {r.stderr.strip()[-300:]!r}"
