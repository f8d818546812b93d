"""Shared fixtures of the Python module's tests (issue 12; tests/CMakeLists.txt).

CTest runs each test_*.py with
  PYTHONPATH=build/python         the package built by the python/ target
  VAKHUM=build/vakhum             the CLI, the independent path some tests compare with
  VAKHUM_TEST_DATA_DIR=tests/data the guide's tables and worked examples
  VAKHUM_TREE=...                 the synthetic subject's repository (the browser_tree fixture)
A test that cannot run here skips, and fails instead when CI=true.
"""
import os
import subprocess
from pathlib import Path

import pytest

SOURCE_DIR = Path(__file__).resolve().parents[2]


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    """With CI=true every skip, however it came about, is a failure."""
    outcome = yield
    report = outcome.get_result()
    if os.environ.get("CI") == "true" and report.skipped:
        report.outcome = "failed"
        report.longrepr = f"CI=true and the test skipped: {report.longrepr}"


def require(condition, reason):
    """Skips the test when condition is false; fails it instead when CI=true."""
    if not condition:
        if os.environ.get("CI") == "true":
            pytest.fail(f"CI=true and {reason}")
        pytest.skip(reason)


@pytest.fixture(scope="session")
def cli():
    """Runs the vakhum CLI: cli(*args) -> CompletedProcess (checked, text)."""
    path = os.environ.get("VAKHUM")
    require(path and Path(path).exists(), "VAKHUM does not name the vakhum CLI")

    def run(*args, check=True):
        return subprocess.run([path, "--quiet", *map(str, args)], check=check, capture_output=True, text=True)

    return run


@pytest.fixture(scope="session")
def data_dir():
    return Path(os.environ.get("VAKHUM_TEST_DATA_DIR", SOURCE_DIR / "tests" / "data"))


@pytest.fixture(scope="session")
def tree():
    """The synthetic subject written as the guide's repository (DOC/, DATA/)."""
    path = os.environ.get("VAKHUM_TREE")
    require(path and (Path(path) / "DATA").is_dir(), "VAKHUM_TREE names no synthetic subject")
    return Path(path)


def guide_quantities(data_dir, name):
    """tests/data/<name>.tsv: quantity -> (tolerance, values)."""
    quantities = {}
    for line in (data_dir / f"{name}.tsv").read_text().splitlines():
        if line.startswith("#") or line.startswith("quantity\t"):
            continue
        fields = line.split("\t")
        quantities[fields[0]] = (float(fields[1]), [float(v) for v in fields[2:]])
    return quantities
