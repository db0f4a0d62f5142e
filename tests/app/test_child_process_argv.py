"""Output paths are only ever paths: `sinterbed flow` and `sinterbed report` start their stages
from argument vectors, so a folder name with a quote and a command substitution in it neither
breaks them nor runs the command; and a report of a damaged folder is one clear line.

Environment: SINTERBED (the program), WORKDIR (a scratch folder)."""
import os
import shutil
import subprocess

import pytest

BIN = os.environ["SINTERBED"]
WORK = os.environ["WORKDIR"]
MARKER = os.path.join(WORK, "INJECTED")
# Relative to the work folder, where the stages run: a substitution that ran would leave INJECTED there.
HOSTILE = "it's $(touch INJECTED) `touch INJECTED`"
# Command substitutions are allowed in an OpenFOAM file name; quotes and white space are not.
ODD_NAME = "case$(touch${IFS}INJECTED)`touch${IFS}INJECTED`"
# A small prescribed-porosity case.
CASE = ["--diameter-mm", 50, "--bed-height-mm", 100, "--freeboard-mm", 20, "--cell-size-mm", 10,
        "--velocity", 0.5, "--porosity", 0.4, "--particle-diameter-mm", 4]


def run(*args):
    return subprocess.run([BIN, *map(str, args)], cwd=WORK, capture_output=True, text=True, timeout=600)


def dp(out):
    for line in out.splitlines():
        if "bed pressure drop" in line:
            return float(line.split()[3])
    return float("nan")


@pytest.fixture(scope="module")
def flows():
    """The case in a plain folder and in one with command substitutions in its name."""
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    return run("flow", "-o", "plain", *CASE), run("flow", "-o", ODD_NAME, *CASE)


@pytest.fixture(scope="module")
def quoted(flows):
    """flow asked for a folder whose name holds a quote."""
    return run("flow", "-o", HOSTILE, *CASE)


@pytest.fixture(scope="module")
def damaged_report(quoted):
    """`sinterbed report` of a hostile-named folder that is not a finished run."""
    bad = os.path.join(WORK, HOSTILE)
    os.makedirs(os.path.join(bad, "bed"), exist_ok=True)
    os.makedirs(os.path.join(bad, "case", "postProcessing", "potGrate"), exist_ok=True)
    with open(os.path.join(bad, "bed", "bed.h5"), "wb") as f:
        f.write(b"not an HDF5 file")
    with open(os.path.join(bad, "case", "postProcessing", "potGrate", "summary.json"), "w") as f:
        f.write("{ truncated")
    return run("report", bad)


def test_flow_runs_in_a_plain_folder(flows):
    plain = flows[0]
    assert plain.returncode == 0, f"flow in a plain folder (rc {plain.returncode}): {plain.stderr[-300:]}"


def test_flow_runs_in_a_folder_whose_name_holds_command_substitutions(flows):
    odd = flows[1]
    assert odd.returncode == 0, f"flow in a folder named {ODD_NAME!r} (rc {odd.returncode}): {odd.stderr[-300:]}"


def test_no_command_in_the_folders_name_is_run_by_flow(flows):
    assert not os.path.exists(MARKER), "no command in the folder's name was run by flow"


def test_the_same_case_gives_the_same_drop_in_both_folders(flows):
    plain, odd = flows
    assert dp(plain.stdout) == dp(odd.stdout) and dp(plain.stdout) > 0, \
        f"the same case gives the same drop in both folders ({dp(plain.stdout)} / {dp(odd.stdout)} Pa)"


def test_flow_refuses_a_folder_openfoam_cannot_use_before_writing_anything(quoted):
    assert (quoted.returncode != 0 and "single quote" in quoted.stderr and "OpenFOAM" in quoted.stderr
            and not os.path.exists(os.path.join(WORK, HOSTILE))), \
        (f"flow refuses a folder OpenFOAM cannot use, before writing anything (rc {quoted.returncode}): "
         f"{quoted.stderr.strip()[-200:]!r}")


def test_no_command_in_a_refused_folders_name_is_run(quoted):
    assert not os.path.exists(MARKER), "no command in a refused folder's name was run"


def test_report_of_a_damaged_folder_fails(damaged_report):
    assert damaged_report.returncode != 0, f"report of a damaged folder fails (rc {damaged_report.returncode})"


def test_no_command_in_the_folders_name_is_run_by_report(damaged_report):
    assert not os.path.exists(MARKER), "no command in the folder's name was run by report"


def test_report_of_a_damaged_folder_gives_a_message_not_a_traceback(damaged_report):
    assert "Traceback" not in damaged_report.stderr, \
        f"report of a damaged folder gives a message, not a traceback: {damaged_report.stderr[-400:]!r}"
