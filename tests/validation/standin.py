#!/usr/bin/python3
"""Stand-in simulators for the validation scripts' tests: a Python script written as an
executable that the script under test calls where it would call `sinterbed`."""
import os


def write_standin(folder, text, name="sinterbed"):
    """Write text as the executable folder/name and return its path."""
    path = os.path.join(folder, name)
    with open(path, "w") as f:
        f.write(text)
    os.chmod(path, 0o755)
    return path
