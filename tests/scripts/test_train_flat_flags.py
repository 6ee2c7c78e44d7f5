"""`skillbridge train --method ppo|trpo` (issue 18): the flat baselines train one policy on the
task, so the flags that only the transition methods use are refused by name, before anything is
written, rather than silently dropped. The run stops after zero iterations when the refusal is
missing, so a regression fails here with exit code 0 instead of starting a training run."""
import os
import re
import subprocess

import pytest

from conftest import ROOT

# every flag of `train` that only the transition methods read, with a value where it takes one
HRL_ONLY = [["--skills", "robots/walker/skills"], ["--buffer-capacity", "1000"],
            ["--no-buffers-in-checkpoint"]]


def train(sb, run_dir, *args):
    cmd = [sb, "train", "--task", "walker-hurdle", "--run", str(run_dir), "--quiet",
           "--max-iterations", "0", *args]
    return subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)


@pytest.mark.parametrize("method", ["ppo", "trpo"])
@pytest.mark.parametrize("flag", HRL_ONLY, ids=[f[0] for f in HRL_ONLY])
def test_flat_baseline_refuses_a_transition_only_flag(real_sb, tmp_path, method, flag):
    run_dir = tmp_path / "run"
    r = train(real_sb, run_dir, "--method", method, *flag)
    assert r.returncode == 1, (r.returncode, r.stderr)
    assert f"error: {flag[0]}: not used by --method {method}" in r.stderr, r.stderr
    assert not os.path.exists(run_dir), "the refusal came after the run directory was made"


def test_several_refused_flags_still_refuse(real_sb, tmp_path):
    r = train(real_sb, tmp_path / "run", "--method", "ppo", "--buffer-capacity", "10",
              "--skills", "x")
    assert r.returncode == 1, r.stderr
    assert re.search(r"error: --(skills|buffer-capacity): not used by --method ppo", r.stderr)


def test_without_them_the_baseline_runs(real_sb, tmp_path):
    # the control: the same command line less the refused flags is accepted
    r = train(real_sb, tmp_path / "run", "--method", "ppo", "--workers", "1")
    assert r.returncode == 0, r.stderr
    assert os.path.isdir(tmp_path / "run")
