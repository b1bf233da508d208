"""Shared fixtures of the lpctl Python tests (run by CTest with PYTHONPATH=build/python, the lpctl
executable in LPCTL_EXECUTABLE and the Netlib copies in LPCTL_TEST_DATA_DIR)."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def lpctl_exe():
    """The lpctl executable of the same build (the command line the module must agree with)."""
    exe = os.environ.get("LPCTL_EXECUTABLE", str(ROOT / "build" / "app" / "lpctl"))
    if not os.access(exe, os.X_OK):
        pytest.fail("no lpctl executable at %s (set LPCTL_EXECUTABLE)" % exe)
    return exe


@pytest.fixture(scope="session")
def data_dir():
    return pathlib.Path(os.environ.get("LPCTL_TEST_DATA_DIR", str(ROOT / "tests" / "data")))


@pytest.fixture
def run_cli(lpctl_exe):
    """Runs `lpctl ARGS...`; returns the CompletedProcess (text)."""
    def run(*args, check=True):
        p = subprocess.run([lpctl_exe, *map(str, args)], capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError("lpctl %s: exit %d: %s" % (" ".join(map(str, args)), p.returncode, p.stderr))
        return p
    return run
