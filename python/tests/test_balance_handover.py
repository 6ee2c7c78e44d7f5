"""scripts/walker/balance_handover.py (docs/learning_results.md, session 19): the hand-over
counts add up, and a bad library or run is refused by name."""
import os
import re
import subprocess
import sys


def run_script(root, *args):
    return subprocess.run([sys.executable, str(root / "scripts" / "walker" / "balance_handover.py"),
                           *map(str, args)], capture_output=True, text=True, env=os.environ.copy())


def test_hand_overs_from_running_states_are_counted(root):
    out = run_script(root, "--library", root / "robots" / "walker2d" / "skills", "--episodes", 2)
    assert out.returncode == 0, out.stderr
    counts = re.findall(r"holds 100 steps in (\d+) of (\d+)", out.stdout)
    assert len(counts) == 2  # forward, then backward
    for held, started in counts:
        assert 0 <= int(held) <= int(started) <= 2


def test_bad_input_is_refused_by_name(root, tmp_path):
    no_library = run_script(root, "--library", tmp_path, "--episodes", 1)
    assert no_library.returncode != 0 and "config.toml" in no_library.stderr
    no_run = run_script(root, "--run", tmp_path / "missing", "--episodes", 1)
    assert no_run.returncode != 0 and "missing" in no_run.stderr
    alone = run_script(root, "--skills", tmp_path)
    assert alone.returncode != 0 and "--skills goes with --run" in alone.stderr
