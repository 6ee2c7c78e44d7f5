"""scripts/train_primitives.sh's decision on a fake binary: a skill is installed only when the
100 fresh episodes and the larger confirming draw both pass; a pass of the 100 alone trains on."""
import json
import os
import shutil
import subprocess

from conftest import FAKE, ROOT

ROW = "v3-walker-jump-push3"  # a LIBRARY row: walker-jump, 30 M env steps, skill@ref


def run_driver(tmp_path, rates, row=ROW, installed=None, **extra_env):
    """The driver in the foreground over a copy of the scripts it calls, in tmp_path;
    `installed` = (task's skill path under robots/, its reached.json text) before the run."""
    root = copy_scripts(tmp_path)
    if installed:
        (root / installed[0]).mkdir(parents=True)
        (root / installed[0] / "reached.json").write_text(installed[1])
    env = dict(driver_env(tmp_path, rates), ONLY=row, **extra_env)
    r = driver_command(root, env, "--driver")
    assert r.returncode == 0, r.stdout + r.stderr
    return root, r.stdout


def copy_scripts(tmp_path):
    """tmp_path/repo with a copy of the scripts the driver calls; returns that root."""
    root = tmp_path / "repo"
    (root / "scripts").mkdir(parents=True)
    for f in ("train_primitives.sh", "skill_reached.py"):
        shutil.copy(os.path.join(ROOT, "scripts", f), root / "scripts" / f)
    shutil.copytree(os.path.join(ROOT, "scripts", "sweeplib"), root / "scripts" / "sweeplib")
    return root


def driver_command(root, env, *args):
    return subprocess.run(["bash", str(root / "scripts" / "train_primitives.sh"), *args],
                          capture_output=True, text=True, env=env, timeout=300)


def driver_env(tmp_path, rates):
    """The driver's environment over the copy in tmp_path/repo, on the fake binary. Its python3
    is Debian's, as the tests' (a pyenv shim on PATH costs seconds a call)."""
    root = tmp_path / "repo"
    inherited = {k: v for k, v in os.environ.items() if k != "ONLY"}  # the tests choose the rows
    return dict(inherited, TRAIN_PRIMITIVES_ROOT=str(root), RUNS_DIR=str(root / "runs"), SB=FAKE,
                CHUNK="5", FAKE_SB_RATES=rates, NICENESS="0",
                FAKE_SB_LOG=str(tmp_path / "calls.jsonl"),
                PATH="/usr/bin:" + os.environ.get("PATH", ""))


def test_a_pass_of_the_100_that_the_confirmation_refutes_trains_on(tmp_path):
    root, log = run_driver(tmp_path, "7:0.95,100:0.92,500:0.85")
    assert f"{ROW}: passed the 100 episodes but not the confirmation; training on" in log
    assert "1000 confirming episodes (seed 500)" in log
    assert f"{ROW}: finished its steps without reaching the criterion" in log
    assert not (root / "robots").exists()
    evals = [json.loads(l) for l in (root / "runs" / ROW / "evals.jsonl").read_text().splitlines()]
    confirms = [e for e in evals if "eval_confirm" in e]
    # one per chunk (15 iterations in chunks of 5), and the last checkpoint once more after
    # the call that finds the budget used up
    assert [e["env_steps"] for e in confirms] == [10000000, 20000000, 30000000, 30000000]
    assert all(e["eval_confirm"]["episodes"] == 1000 for e in confirms)


def test_a_confirmed_pass_installs_the_skill_with_both_draws(tmp_path):
    root, log = run_driver(tmp_path, "7:0.95,100:0.92,500:0.91")
    assert f"{ROW}: criterion reached at 10000000 env steps; installing it" in log
    skill = root / "robots" / "walker2d" / "skills" / "walker-jump"
    reached = json.loads((skill / "reached.json").read_text())
    assert reached["evaluation"]["success_rate"] == 0.92 and reached["evaluation"]["seed"] == 100
    assert reached["evaluation_confirm"]["success_rate"] == 0.91
    assert reached["evaluation_confirm"]["episodes"] == 1000
    assert reached["task_version"] == 3 and reached["env_steps"] == 10000000
    # installed on the task's reference settings: the run's task.* lines are not in the skill
    assert "task." not in (skill / "config.toml").read_text()


def test_a_failed_100_needs_no_confirmation(tmp_path):
    _, log = run_driver(tmp_path, "7:0.95,100:0.88,500:0.99")
    assert "confirming episodes" not in log
    assert "criterion reached" not in log


def test_a_warm_start_with_its_own_log_sigma_is_passed_on_and_recorded(tmp_path):
    row = "v3-jaco-toss-narrow"  # init-from "robots/jaco/skills/jaco-toss/latest.sbck@logstd=-4.5"
    root, log = run_driver(tmp_path, "7:0.95,100:0.93,500:0.92", row=row)
    assert f"{row}: criterion reached" in log
    calls = [json.loads(l) for l in (tmp_path / "calls.jsonl").read_text().splitlines()]
    first = next(c for c in calls if c[0] == "train-skill")
    at = first.index("--init-from")
    assert first[at:at + 4] == ["--init-from", "robots/jaco/skills/jaco-toss/latest.sbck",
                                "--init-logstd", "-4.5"]
    # later chunks resume from the run's own checkpoint, without a warm start
    assert all("--init-from" not in c for c in calls if c[0] == "train-skill" and c != first)
    reached = json.loads((root / "robots" / "jaco" / "skills" / "jaco-toss" / "reached.json")
                         .read_text())
    assert reached["init_from"] == "robots/jaco/skills/jaco-toss/latest.sbck"
    assert reached["init_logstd"] == -4.5
    assert "--init-from robots/jaco/skills/jaco-toss/latest.sbck --init-logstd -4.5" in \
        reached["command"]


def test_a_failed_install_leaves_the_installed_skill_and_stops_the_driver(tmp_path):
    row, skill = "v3-jaco-toss-narrow", "robots/jaco/skills/jaco-toss"
    old = '{"reached": true, "command": "the installed skill"}'
    root, log = run_driver(tmp_path, "7:0.95,100:0.93,500:0.92", row=row,
                           installed=(skill, old), FAKE_SB_FAIL_COLLECT="1")
    assert f"{row}: installing into {skill} failed" in log
    assert f"driver stops at {row}" in log
    assert (root / skill / "reached.json").read_text() == old
    assert sorted(p.name for p in (root / skill).iterdir()) == ["reached.json"]
    assert not (root / (skill + ".installing")).exists()
    # and the run is not marked reached, so the next start trains on and tries again
    assert not (root / "runs" / row / "REACHED").exists()


def test_a_train_step_trains_its_whole_budget_whatever_its_checks_say(tmp_path):
    row = "v3-jaco-catch-residual-long"  # role "train", 6 M env steps
    root, log = run_driver(tmp_path, "7:0.99,100:0.99,500:0.99", row=row)
    assert "criterion reached" not in log and "100 episodes at" not in log
    assert f"{row}: trained all its steps; the next row starts from it" in log
    done = root / "runs" / row / "DONE"
    assert done.read_text().startswith("steps=6000000 ")
    evals = [json.loads(l) for l in (root / "runs" / row / "evals.jsonl").read_text().splitlines()]
    assert evals[-1]["env_steps"] == 6000000 and all("eval100" not in e for e in evals)
    assert not (root / "robots").exists()


def test_install_checks_a_finished_train_step_once_and_installs_it(tmp_path):
    row = "v3-jaco-catch-residual-long"
    root, _ = run_driver(tmp_path, "7:0.99,100:0.99,500:0.99", row=row)
    r = driver_command(root, driver_env(tmp_path, "7:0.5,100:0.93,500:0.92"), "install", row)
    assert r.returncode == 0, r.stdout + r.stderr
    reached = json.loads((root / "robots/jaco/skills/jaco-catch/reached.json").read_text())
    assert reached["evaluation"]["success_rate"] == 0.93
    assert reached["evaluation_confirm"]["success_rate"] == 0.92
    assert reached["env_steps"] == 6000000
    assert (root / "runs" / row / "REACHED").exists()


def test_install_refuses_a_run_below_the_criterion_and_installs_nothing(tmp_path):
    row = "v3-jaco-catch-residual-long"
    root, _ = run_driver(tmp_path, "7:0.99,100:0.99,500:0.99", row=row)
    r = driver_command(root, driver_env(tmp_path, "7:0.99,100:0.93,500:0.85"), "install", row)
    assert r.returncode == 1
    assert "the confirming draw is below the criterion" in r.stderr
    assert not (root / "robots").exists() and not (root / "runs" / row / "REACHED").exists()
    r = driver_command(root, driver_env(tmp_path, "7:0.99"), "install", "no-such-run")
    assert r.returncode == 2 and "no run no-such-run in LIBRARY" in r.stderr


def test_a_skill_trained_in_stages_records_every_stage_and_their_sum(tmp_path):
    first, second = "v3-jaco-catch-residual-wide", "v3-jaco-catch-residual-still"  # 8 M, then 12 M
    root, _ = run_driver(tmp_path, "7:0.99,100:0.99,500:0.99", row=f"{first} {second}")
    r = driver_command(root, driver_env(tmp_path, "7:0.5,100:0.95,500:0.94"), "install", second)
    assert r.returncode == 0, r.stdout + r.stderr
    reached = json.loads((root / "robots/jaco/skills/jaco-catch/reached.json").read_text())
    chain = reached["training_chain"]
    assert [c["run"] for c in chain] == [f"runs/{first}", f"runs/{second}"]
    assert chain[0]["init_from"] is None
    assert chain[1]["init_from"] == f"runs/{first}/latest.sbck"
    # the fake trains 2 M env steps per iteration in 10 s of wall-clock
    assert [c["env_steps"] for c in chain] == [8000000, 12000000]
    assert reached["chain_env_steps"] == 20000000 and reached["chain_train_wall_s"] == 100.0
    assert reached["env_steps"] == 12000000
    # train@ref: trained on still throws, checked and installed on the reference's task
    config = (root / "robots/jaco/skills/jaco-catch/config.toml").read_text()
    assert "task.still_throw_prob" not in config
    assert "task.still_throw_prob" in (root / "runs" / second / "config.toml").read_text()
    calls = [json.loads(l) for l in (tmp_path / "calls.jsonl").read_text().splitlines()]
    installs = [c for c in calls if c[0] == "eval" and f"runs/{second}" in " ".join(c)]
    assert installs and all("--reference-task" in c for c in installs[-3:])


def test_a_skill_trained_in_one_run_has_no_chain(tmp_path):
    row = "v3-jaco-catch-residual-long"  # warm-started from a run that is not there
    root, _ = run_driver(tmp_path, "7:0.99,100:0.99,500:0.99", row=row)
    r = driver_command(root, driver_env(tmp_path, "7:0.5,100:0.93,500:0.92"), "install", row)
    assert r.returncode == 0, r.stdout + r.stderr
    reached = json.loads((root / "robots/jaco/skills/jaco-catch/reached.json").read_text())
    assert "training_chain" not in reached and "chain_env_steps" not in reached


def test_start_on_a_checkout_whose_skills_are_all_current_trains_nothing(tmp_path):
    """A fresh clone ships every skill: the driver without ONLY must not retrain the table's
    recipes (its stage and train rows included); a task whose skill is out of date still trains."""
    root = copy_scripts(tmp_path)
    for t in ("walker-forward", "walker-backward", "walker-crawl", "walker-balance", "walker-jump",
              "jaco-pick", "jaco-catch", "jaco-toss", "jaco-hit"):
        robot = "jaco" if t.startswith("jaco") else "walker2d"
        skill = root / "robots" / robot / "skills" / t
        skill.mkdir(parents=True)
        version = 2 if robot == "jaco" else 3
        (skill / "reached.json").write_text(json.dumps({"task_version": version}))
    (root / "robots/jaco/skills/jaco-toss/reached.json").write_text(json.dumps({"task_version": 1}))
    r = driver_command(root, driver_env(tmp_path, "7:0.0,100:0.0,500:0.0"), "--driver")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "skills/jaco-catch is current: its rows are skipped" in r.stdout
    calls = [json.loads(l) for l in (tmp_path / "calls.jsonl").read_text().splitlines()]
    trained = {c[c.index("--task") + 1] for c in calls if c[0] == "train-skill"}
    assert trained == {"jaco-toss"}
