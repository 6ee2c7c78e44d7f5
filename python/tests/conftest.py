"""Shared fixtures, and the rule that a session which ran no test fails: pytest already exits 5
when it collects nothing (ctest counts that as a failure); a session where every test was
skipped or deselected fails here too, so the Python suite can never pass by running nothing."""
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(os.environ.get("SKILLBRIDGE_ROOT", pathlib.Path(__file__).resolve().parents[2]))
_passed = 0


def pytest_runtest_logreport(report):
    global _passed
    if report.when == "call" and report.passed:
        _passed += 1


def pytest_sessionfinish(session, exitstatus):
    if exitstatus == 0 and _passed == 0:
        session.exitstatus = 1
        print("\nskillbridge: no Python test passed (all skipped or none collected): failing")


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def cli():
    """Runs the skillbridge executable of this build (SKILLBRIDGE_BIN, set by ctest)."""
    exe = os.environ.get("SKILLBRIDGE_BIN") or str(ROOT / "build" / "skillbridge")
    assert os.path.exists(exe), f"{exe}: the skillbridge executable (set SKILLBRIDGE_BIN)"

    def run(*args):
        out = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
        assert out.returncode == 0, f"skillbridge {' '.join(map(str, args))}: {out.stderr}"
        return out.stdout

    return run


@pytest.fixture(scope="session")
def skill_dir(root):
    return root / "robots" / "walker2d" / "skills" / "walker-forward"


def random_actions(space_low, space_high, n, seed):
    import numpy as np

    rng = np.random.default_rng(seed)
    return [rng.uniform(space_low, space_high) for _ in range(n)]
