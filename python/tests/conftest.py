"""Shared fixtures of the pytest suite of the Python API (ctest PythonApi)."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("DEMDFN_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))
EXAMPLES = SOURCE / "examples"


@pytest.fixture(scope="session")
def program():
    """The demdfn program of the same build (ctest sets DEMDFN_BINARY)."""
    binary = os.environ.get("DEMDFN_BINARY")
    if not binary or not os.path.exists(binary):
        pytest.skip("DEMDFN_BINARY not set: the comparison with the program runs under ctest")
    return binary


def run_program(program, *args):
    """Runs the program; returns its completed process (stdout, stderr, returncode)."""
    return subprocess.run([program, *map(str, args)], capture_output=True, text=True,
                          timeout=300)


def summary_of(folder):
    return json.loads((pathlib.Path(folder) / "summary.json").read_text())


def golden_hashes():
    """tests/golden/state_hashes.csv: scenario -> hash (hex) of the program's runs."""
    table = {}
    for line in (SOURCE / "tests" / "golden" / "state_hashes.csv").read_text().splitlines():
        if line and not line.startswith("#") and not line.startswith("scenario"):
            name, value = line.split(",")
            table[name] = int(value, 16)
    return table
