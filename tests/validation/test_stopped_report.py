"""A suite that stops at a failed run still writes its report: validate.py with a simulator that
always fails (/bin/false) must exit non-zero with the failed command, and leave report.md and
report.html holding what was computed before the failure (the published-velocity table, which
needs no run) and a section saying where and why it stopped."""
import os

import pytest

from child_runs import run_module


@pytest.fixture(scope="module")
def stopped(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("stopped"))
    res = run_module("validate", "glass-beads", "--only", "6mm", "--seeds", "1", "--sinterbed", "/bin/false",
                     "--out", out)
    md = os.path.join(out, "report.md")
    text = open(md).read() if os.path.exists(md) else ""
    return out, res, text


def test_exits_non_zero(stopped):
    _, res, _ = stopped
    assert res.returncode != 0, f"rc {res.returncode}"


def test_names_the_failed_command_on_stderr(stopped):
    _, res, _ = stopped
    assert "FAIL: sinterbed pack" in res.stderr, res.stderr.strip()[-200:]


def test_report_md_written(stopped):
    out = stopped[0]
    assert os.path.exists(os.path.join(out, "report.md")), f"{out}: {sorted(os.listdir(out))}"


def test_report_keeps_what_came_before_the_failure(stopped):
    assert "### The published velocities" in stopped[2], stopped[2][-400:]


def test_report_says_where_it_stopped(stopped):
    text = stopped[2]
    assert "## Stopped before the end" in text and "FAIL: sinterbed pack" in text, text[-400:]


def test_report_html_written(stopped):
    out = stopped[0]
    assert os.path.exists(os.path.join(out, "report.html")), f"{out}: {sorted(os.listdir(out))}"
