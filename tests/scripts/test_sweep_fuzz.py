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


# what each input that once failed must give now (found by the fuzzer; each was a traceback
# instead of an error naming the file)
EXPECTED = {
    # tomllib recursed past Python's limit
    "sweep_deep_inline_tables.toml": r"TOML syntax: .*nested too deeply",
    "sweep_deep_nesting.toml": r"TOML syntax: .*nested too deeply",
    # tomllib's int() refused a 5003-digit integer (Python's 4300-digit conversion limit)
    "sweep_int_over_4300_digits.toml": r"a value tomllib cannot convert: Exceeds the limit",
    # a dotted key 1000 tables deep: the error message's repr() recursed past the limit
    "sweep_deep_value_in_message.toml": r":1: field 'tasks': value \{'0-0': \{.*\.\.\..*expected a "
                                        r"non-empty array",
}


@pytest.mark.parametrize("path", REGRESSIONS, ids=os.path.basename)
def test_each_regression_is_a_sweep_error(tmp_path, path, fake_sb):
    copy = shutil.copy(path, tmp_path / "input.toml")
    with pytest.raises(SweepError, match=r"input\.toml.*" + EXPECTED[os.path.basename(path)]):
        spec.load(str(copy), fake_sb[0])


def test_regressions_are_there():
    assert sorted(os.path.basename(p) for p in REGRESSIONS) == sorted(EXPECTED)


def test_bounded_fuzz_run_finds_nothing(real_sb, tmp_path):
    # 2000 seeded mutations of the repository's sweep files: each parses or raises SweepError
    r = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "tests", "fuzz", "sweep_fuzz.py"),
                        "--runs", "2000", "--seed", "17", "--sb", real_sb, "--out",
                        str(tmp_path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "2000 executions" in r.stdout and "0 crashes, 0 hangs" in r.stdout
    assert os.listdir(tmp_path) == []
