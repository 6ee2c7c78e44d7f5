"""scripts/jaco/skill_endings.py (docs/learning_results.md, session 19): every episode falls in
exactly one class, the JSON agrees with the printout, and bad --set values are refused by name."""
import json
import os
import subprocess
import sys


def run_script(root, *args):
    return subprocess.run([sys.executable, str(root / "scripts" / "jaco" / "skill_endings.py"),
                           *map(str, args)], capture_output=True, text=True, env=os.environ.copy())


def test_every_episode_has_one_ending(root, tmp_path):
    out_json = tmp_path / "ends.json"
    out = run_script(root, root / "robots" / "jaco" / "skills" / "jaco-pick", "--episodes", 3,
                     "--seed", 7000, "--deterministic", "--set", "random_steps=0",
                     "--json", out_json)
    assert out.returncode == 0, out.stderr
    ends = json.loads(out_json.read_text())["ends"]
    assert sum(e["episodes"] for e in ends.values()) == 3
    assert set(ends) == {"success", "ended early", "time limit"}
    for name, e in ends.items():
        assert f"{name:12s} {e['episodes']:5d}" in out.stdout


def test_bad_settings_are_refused_by_name(root):
    skill = root / "robots" / "jaco" / "skills" / "jaco-pick"
    bad_key = run_script(root, skill, "--episodes", 1, "--set", "no_such_key=1")
    assert bad_key.returncode != 0 and "no_such_key" in bad_key.stderr
    bad_value = run_script(root, skill, "--episodes", 1, "--set", "random_steps=x")
    assert bad_value.returncode != 0 and "random_steps=x" in bad_value.stderr
    no_run = run_script(root, "/nonexistent/skill", "--episodes", 1)
    assert no_run.returncode != 0 and "config.toml" in no_run.stderr
