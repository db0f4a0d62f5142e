"""The validation package's modules run as child processes, as the front end runs them, and the
shape of their refusals (the repository root is on PYTHONPATH: conftest.py puts it there)."""
import os
import subprocess
import sys


def run_module(module, *args, env=None, timeout=300):
    """Runs validation.MODULE as a child process, as the front end does; returns the completed run."""
    return subprocess.run([sys.executable, "-m", "validation." + module, *args], capture_output=True, text=True,
                          timeout=timeout, env=dict(os.environ, **(env or {})))


def one_line_error(r, prog, *names):
    """Why r is not a clean refusal (exit 2, one stderr line `PROG: error: ...` naming every one of
    names, no traceback), or "" when it is one."""
    err = r.stderr.strip().splitlines()
    ok = (r.returncode == 2 and len(err) == 1 and err[0].startswith(f"{prog}: error: ")
          and all(n in err[0] for n in names) and "Traceback" not in r.stdout + r.stderr)
    return "" if ok else f"exit {r.returncode}: {r.stderr.strip()[-400:]}"
