"""The size rules' checker finds what it should and nothing else, on small trees made here."""
import importlib.util
import os

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location(
    "check_structure", os.path.join(HERE, "..", "..", "scripts", "check_structure.py"))
check = importlib.util.module_from_spec(spec)
spec.loader.exec_module(check)


def python_function(lines):
    body = "".join(f"    x{i} = {i}\n" for i in range(lines - 2))
    return f"def f():\n{body}    return 0\n"


def cpp_function(lines, lambda_=False):
    body = "".join(f"  int x{i} = {i};\n" for i in range(lines - 2))
    if lambda_:
        return f"void g() {{\n  auto h = [&]() {{\n{body}  }};\n}}\n"
    return f"int f() {{\n{body}}}\n"


def write(root, rel, text):
    path = os.path.join(root, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def messages(root, exceptions=None):
    return [what for _, _, what in check.offences(str(root), exceptions or {})]


@pytest.mark.parametrize("lines,expected", [(80, 0), (81, 1)])
def test_python_function_length(tmp_path, lines, expected):
    write(tmp_path, "pkg/a.py", python_function(lines))
    found = messages(tmp_path)
    assert len(found) == expected
    if expected:
        assert "function f has 81 lines" in found[0]


@pytest.mark.parametrize("lines,expected", [(80, 0), (81, 1)])
def test_cpp_function_length(tmp_path, lines, expected):
    write(tmp_path, "lib/a.cpp", cpp_function(lines))
    write(tmp_path, "lib/b.C", cpp_function(lines))
    assert len(messages(tmp_path)) == 2 * expected


def test_a_long_lambda_inside_a_short_enclosing_function_is_found(tmp_path):
    # The lambda's 82 lines put its enclosing function at 84.
    write(tmp_path, "lib/a.cpp", cpp_function(82, lambda_=True))
    found = messages(tmp_path)
    assert "function lambda has 82 lines (at most 80)" in found
    assert "function g has 84 lines (at most 80)" in found


def test_file_length_and_skipped_folders(tmp_path):
    long_file = "".join(f"x{i} = {i}\n" for i in range(401))
    write(tmp_path, "pkg/long.py", long_file)
    write(tmp_path, "tests/long.py", long_file)
    write(tmp_path, "build-X/long.py", long_file)
    write(tmp_path, "pkg/long.txt", long_file)
    found = messages(tmp_path)
    assert found == ["file has 401 lines (at most 400)"]


def test_an_excepted_function_is_held_to_its_reason_and_a_stale_exception_is_an_offence(tmp_path):
    write(tmp_path, "lib/kernel.cpp", cpp_function(120))
    allowed = {("lib/kernel.cpp", "f"): "one body keeps its bits"}
    assert messages(tmp_path, allowed) == []
    write(tmp_path, "lib/kernel.cpp", cpp_function(60))
    found = messages(tmp_path, allowed)
    assert len(found) == 1 and "is excepted (one body keeps its bits) but is not over 80 lines" in found[0]


def test_the_repository_exceptions_name_existing_files():
    root = os.path.join(HERE, "..", "..")
    for rel, _ in check.EXCEPTIONS:
        assert os.path.isfile(os.path.join(root, rel)), rel
