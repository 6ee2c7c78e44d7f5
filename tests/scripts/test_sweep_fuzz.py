"""The sweep file parser against tests/fuzz/sweep_fuzz.py's findings, and a bounded fuzz run."""
import glob
import os
import shutil
import subprocess

import pytest

from conftest import ROOT, real_binary
from sweeplib import SweepError
from sweeplib import spec

REGRESSIONS = sorted(glob.glob(os.path.join(ROOT, "tests", "fuzz", "regressions", "sweep_*.toml")))


@pytest.mark.parametrize("path", REGRESSIONS, ids=os.path.basename)
def test_deep_nesting_is_a_sweep_error_not_a_recursion_error(tmp_path, path, fake_sb):
    # found by the fuzzer: tomllib recursed past Python's limit and the tool died with a
    # RecursionError traceback instead of naming the file
    copy = shutil.copy(path, tmp_path / "deep.toml")
    with pytest.raises(SweepError, match=r"deep\.toml: TOML syntax: .*nested too deeply"):
        spec.load(str(copy), fake_sb[0])


def test_regressions_are_there():
    assert len(REGRESSIONS) == 2


def test_bounded_fuzz_run_finds_nothing(real_sb, tmp_path):
    # 2000 seeded mutations of the repository's sweep files: each parses or raises SweepError
    r = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "tests", "fuzz", "sweep_fuzz.py"),
                        "--runs", "2000", "--seed", "17", "--sb", real_sb, "--out",
                        str(tmp_path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "2000 executions" in r.stdout and "0 crashes, 0 hangs" in r.stdout
    assert os.listdir(tmp_path) == []
