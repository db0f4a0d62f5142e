"""Shared set-up of the validation package's tests: the package is imported as validation.X with
the repository root on sys.path, and its modules run as `python3 -m validation.MODULE` in child
processes, which find it through PYTHONPATH; the sinterbed binary comes from CTest's SINTERBED."""
import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)
os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (ROOT, os.environ.get("PYTHONPATH")) if p)


@pytest.fixture(scope="session")
def sinterbed():
    """The sinterbed binary CTest names in SINTERBED; a test that needs it fails without it."""
    path = os.environ.get("SINTERBED")
    if not path:
        pytest.fail("SINTERBED is not set: the path of the sinterbed binary (CTest sets it)")
    return path
