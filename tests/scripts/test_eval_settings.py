"""`skillbridge eval --set task.KEY=VALUE` and `--reference-task` (docs/cli.md): one policy
measured on other resets without copying its run directory. A run trained on a curriculum's reset
(task.* lines in its config.toml) evaluated with --reference-task must give the numbers of the same
policy without those lines, and --set must give the numbers of a run whose config has the line."""
import json
import shutil
import subprocess

from conftest import ROOT

SKILL = "robots/jaco/skills/jaco-catch"  # a shipped skill on the reference's reset


def evaluate(sb, run, *args):
    r = subprocess.run([sb, "eval", "--run", str(run), "--episodes", "3", "--seed", "100",
                        "--json", *args], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    out.pop("checkpoint")
    return out


def curriculum_copy(tmp_path, line):
    """The shipped skill as if trained with one task.* setting."""
    run = tmp_path / "run"
    run.mkdir()
    shutil.copy(f"{ROOT}/{SKILL}/latest.sbck", run)
    config = open(f"{ROOT}/{SKILL}/config.toml").read().splitlines()
    at = next(i for i, l in enumerate(config) if l.startswith("reward ="))
    config.insert(at + 1, line)
    (run / "config.toml").write_text("\n".join(config) + "\n")
    return run


def test_set_equals_a_run_trained_with_the_setting(real_sb, tmp_path):
    run = curriculum_copy(tmp_path, 'task.still_throw_prob = "1"')
    with_line = evaluate(real_sb, run)
    with_set = evaluate(real_sb, SKILL, "--set", "task.still_throw_prob=1")
    reference = evaluate(real_sb, SKILL)
    assert with_line["task_settings"] == with_set["task_settings"] == "still_throw_prob=1"
    assert with_line == with_set
    assert reference["task_settings"] == ""
    # the control: still throws are another reset, so the episodes differ
    assert reference["mean_return"] != with_set["mean_return"]


def test_reference_task_drops_the_runs_settings(real_sb, tmp_path):
    run = curriculum_copy(tmp_path, 'task.still_throw_prob = "1"')
    assert evaluate(real_sb, run, "--reference-task") == evaluate(real_sb, SKILL)
    # and --set after it applies on the reference's settings; a repeated key keeps one entry
    both = evaluate(real_sb, run, "--reference-task", "--set", "task.still_throw_prob=0.5")
    assert both["task_settings"] == "still_throw_prob=0.5"
    assert evaluate(real_sb, run, "--set", "task.still_throw_prob=0.5") == both


def refusal(sb, *args):
    r = subprocess.run([sb, "eval", "--run", SKILL, "--episodes", "1", *args],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 1, (r.returncode, r.stdout)
    return r.stderr


def test_non_task_and_unknown_keys_are_refused(real_sb):
    assert "key 'seed': eval changes only the task's settings" in refusal(real_sb, "--set", "seed=3")
    err = refusal(real_sb, "--set", "task.no_such_key=1")
    assert "unknown key 'no_such_key'" in err and "still_throw_prob" in err
    assert "still_throw_prob" in refusal(real_sb, "--set", "task.still_throw_prob=often")
