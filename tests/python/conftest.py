"""Shared fixtures of the Python module's tests (tests/CMakeLists.txt runs
them with /usr/bin/python3 -m pytest, PYTHONPATH on the build tree's module
and VPPSIM_BINARY the built command line)."""

import csv
import os
import subprocess

import pytest

SOURCE = os.path.realpath(os.path.join(os.path.dirname(__file__), os.pardir, os.pardir))
SCENARIOS = os.path.join(SOURCE, "scenarios")


@pytest.fixture
def cli(tmp_path):
    """Runs the vppsim binary; returns the CompletedProcess."""
    binary = os.environ["VPPSIM_BINARY"]

    def run(*args, check=True):
        done = subprocess.run([binary, *args], cwd=tmp_path, capture_output=True, text=True)
        if check and done.returncode != 0:
            raise AssertionError(f"vppsim {' '.join(args)} exited {done.returncode}:\n{done.stderr}")
        return done

    return run


def read_csv(path):
    """{column: list of cells as text}, in column order."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {name: [row[i] for row in rows[1:]] for i, name in enumerate(rows[0])}
