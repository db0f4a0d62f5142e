#!/usr/bin/python3
"""Holds the source tree to its size rules: no source file over MAX_FILE_LINES lines and no
function over MAX_FUNCTION_LINES lines, tests excepted. Python functions are found with the
standard ast module, C++ functions (lambdas included) with Universal Ctags' end-line field.
Prints each offence as PATH:LINE and exits 1 when there is one. The functions in EXCEPTIONS are
held to their own reason instead; an exception that no longer exceeds the limit is an offence
too, so the list cannot outlive its reasons.

  check_structure.py [ROOT]        (ROOT defaults to the repository holding this script)
"""
import ast
import os
import subprocess
import sys

MAX_FILE_LINES = 400
MAX_FUNCTION_LINES = 80
CPP_SUFFIXES = (".cpp", ".hpp", ".C", ".H", ".h")
SCRIPT_SUFFIXES = (".py", ".sh")
# (path, function): why it stays one body. The fused force kernels' arithmetic is contracted
# into fused multiply-adds as GCC inlines it inside one body; split into stages, the same
# expressions inlined differently and the pours' results changed in their last bits, which the
# recorded validation runs and the restart and thread tests rely on.
EXCEPTIONS = {
    ("dem/src/system_fused_family.cpp", "forceChunkFamilyOf"): "one body keeps its results' bits",
    ("dem/src/system_fused_hertz.cpp", "forceChunkHertzHistoryOf"): "one body keeps its results' bits",
}
# Folders that hold no product source: tests, build trees, caches, recorded data.
SKIPPED_DIRS = {"tests", ".git", ".cache", "recorded", "__pycache__"}


def source_files(root):
    for folder, dirs, files in os.walk(root):
        dirs[:] = sorted(d for d in dirs
                         if d not in SKIPPED_DIRS and not d.startswith("build") and not d.startswith("."))
        for name in sorted(files):
            if name.endswith(CPP_SUFFIXES + SCRIPT_SUFFIXES):
                yield os.path.join(folder, name)


def python_functions(path):
    tree = ast.parse(open(path, encoding="utf-8").read(), filename=path)
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            yield node.name, node.lineno, node.end_lineno


def cpp_functions(paths):
    """(path, name, first line, last line) of every C++ function and lambda, by ctags."""
    if not paths:
        return
    cmd = ["ctags", "--languages=C++", "--langmap=C++:+.C.H", "--kinds-C++=f",
           "--fields=+ne", "--output-format=u-ctags", "-o", "-"] + paths
    try:
        out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    except FileNotFoundError:
        sys.exit("check_structure: ctags (Universal Ctags) is not installed; scripts/bootstrap.sh installs it")
    for line in out.splitlines():
        cols = line.split("\t")
        if len(cols) < 4 or cols[0].startswith("!_"):
            continue
        fields = dict(c.split(":", 1) for c in cols[3:] if ":" in c)
        if "line" in fields and "end" in fields:
            yield cols[1], cols[0], int(fields["line"]), int(fields["end"])


def offences(root, exceptions=None):
    exceptions = EXCEPTIONS if exceptions is None else exceptions
    files = list(source_files(root))
    found, excepted = [], set()

    def long_function(path, name, first, last):
        rel = os.path.relpath(path, root)
        if (rel, name) in exceptions:
            excepted.add((rel, name))
            return
        found.append((path, first, f"function {name} has {last - first + 1} lines (at most {MAX_FUNCTION_LINES})"))

    for path in files:
        with open(path, encoding="utf-8", errors="replace") as f:
            n = sum(1 for _ in f)
        if n > MAX_FILE_LINES:
            found.append((path, 1, f"file has {n} lines (at most {MAX_FILE_LINES})"))
        if path.endswith(".py"):
            for name, first, last in python_functions(path):
                if last - first + 1 > MAX_FUNCTION_LINES:
                    long_function(path, name, first, last)
    for path, name, first, last in cpp_functions([p for p in files if p.endswith(CPP_SUFFIXES)]):
        if last - first + 1 > MAX_FUNCTION_LINES:
            long_function(path, "lambda" if name.startswith("__anon") else name, first, last)
    for rel, name in sorted(set(exceptions) - excepted):
        found.append((os.path.join(root, rel), 1, f"function {name} is excepted ({exceptions[(rel, name)]}) but "
                                                  f"is not over {MAX_FUNCTION_LINES} lines: drop its exception"))
    return sorted(found)


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1
                           else os.path.join(os.path.dirname(__file__), ".."))
    if not os.path.isdir(root):
        sys.exit(f"check_structure: ROOT '{root}' is not a folder")
    found = offences(root)
    for path, line, what in found:
        print(f"{os.path.relpath(path, root)}:{line}: {what}")
    if found:
        print(f"check_structure: {len(found)} offence(s)")
        return 1
    print("check_structure: every source file and function is within its size limits")
    return 0


if __name__ == "__main__":
    sys.exit(main())
