"""scripts/sweep on a fake binary: cells run and evaluate, finished cells are skipped, started
ones resume, a failing cell does not stop the others, an interruption pauses and resumes."""
import json
import os
import signal
import subprocess
import time

from conftest import SCRIPTS, calls, run_tool, write
from sweeplib import skills as K

TEXT = """tasks = ["walker-patrol", "fake-untrained"]
methods = ["no-tp", "tp-dense"]
seeds = [1, 2]
steps = 4000
workers = 1
eval_episodes = 7
eval_seed = 5
checkpoint_every = 3
steps_per_worker = 1000
"""


def sweep_file(tmp_path, text=TEXT):
    return write(tmp_path / "s.toml", text.replace('steps = 4000', 'steps = 4000\nout = "%s"'
                                                   % (tmp_path / "out")))


def cell(tmp_path, name):
    return tmp_path / "out" / name


def trains(log):
    return [c for c in calls(log) if c[0] == "train"]


def test_runs_every_cell_then_skips_them(tmp_path, fake_sb):
    sb, log = fake_sb
    path = sweep_file(tmp_path)
    r = run_tool("sweep", path, sb=sb)
    assert r.returncode == 1, r.stdout + r.stderr  # the untrained task's cells fail
    out = r.stdout
    for s in (1, 2):
        for m in ("no-tp", "tp-dense"):
            d = cell(tmp_path, f"walker-patrol/{m}/seed{s}")
            ev = json.loads((d / "eval.json").read_text())
            assert ev["episodes"] == 7 and ev["seed"] == 5
            meta = json.loads((d / "cell.json").read_text())
            assert meta["budget_env_steps"] == 4000 and meta["workers"] == 1
            assert f"done   walker-patrol/{m}/seed{s}" in out
            assert not list(d.glob("*.tmp*"))  # atomic writes leave nothing behind
        failed = cell(tmp_path, f"fake-untrained/tp-dense/seed{s}") / "failed.json"
        reason = json.loads(failed.read_text())["reason"]
        assert "primitives not trained: fake-missing-skill" in reason
        assert "robots/walker2d/skills/fake-missing-skill/latest.sbck" in reason
    assert "FAILED fake-untrained/no-tp/seed1: primitives not trained" in out
    assert "4 done, 4 failed" in out
    # the train command of a cell
    t = next(c for c in trains(log) if "tp-dense" in c and "1" == c[c.index("--seed") + 1])
    for flag, value in [("--task", "walker-patrol"), ("--steps", "4000"), ("--workers", "1"),
                        ("--checkpoint-every", "3"), ("--set", "steps_per_worker=1000")]:
        assert t[t.index(flag) + 1] == value
    assert "--resume" not in t and "--skills" in t
    assert not any(c[c.index("--task") + 1] == "fake-untrained" for c in trains(log))

    # again: the finished cells are skipped, the failed ones tried again
    os.remove(log)
    r = run_tool("sweep", path, sb=sb)
    assert r.returncode == 1
    assert "4 done (skipped), 4 to run" in r.stdout
    assert trains(log) == [] and not [c for c in calls(log) if c[0] == "eval"]


def test_started_cell_resumes_and_broken_start_restarts(tmp_path, fake_sb):
    sb, log = fake_sb
    path = sweep_file(tmp_path, TEXT.replace(', "fake-untrained"', ""))
    started = cell(tmp_path, "walker-patrol/tp-dense/seed1") / "run"
    started.mkdir(parents=True)
    (started / "config.toml").write_text("x")
    (started / "latest.sbck").write_text("x")
    broken = cell(tmp_path, "walker-patrol/tp-dense/seed2") / "run"  # no checkpoint yet
    broken.mkdir(parents=True)
    (broken / "config.toml").write_text("x")
    r = run_tool("sweep", path, sb=sb)
    assert r.returncode == 0, r.stdout + r.stderr
    by_seed = {c[c.index("--seed") + 1]: c for c in trains(log) if "tp-dense" in c}
    assert "--resume" in by_seed["1"]
    assert "--resume" not in by_seed["2"]
    assert "start  walker-patrol/tp-dense/seed1 (resumes at" in r.stdout


def test_a_failing_cell_does_not_stop_the_others(tmp_path, fake_sb):
    sb, log = fake_sb
    path = sweep_file(tmp_path, TEXT.replace(', "fake-untrained"', ""))
    r = run_tool("sweep", path, "--jobs", "1", sb=sb,
                 env={"FAKE_SB_FAIL": "walker-patrol/no-tp"})
    assert r.returncode == 1
    assert "FAILED walker-patrol/no-tp/seed1: train exited with 1: skillbridge: error: fake " \
           "failure of walker-patrol/no-tp" in r.stdout
    assert (cell(tmp_path, "walker-patrol/tp-dense/seed2") / "eval.json").exists()
    # fixed: the next run retries the failed cells only, and removes failed.json
    r = run_tool("sweep", path, sb=sb)
    assert r.returncode == 0 and "2 done (skipped), 2 to run" in r.stdout
    assert not (cell(tmp_path, "walker-patrol/no-tp/seed1") / "failed.json").exists()


def test_interrupt_pauses_and_the_next_run_resumes(tmp_path, fake_sb):
    sb, log = fake_sb
    path = sweep_file(tmp_path, TEXT.replace(', "fake-untrained"', "").replace(
        '["no-tp", "tp-dense"]', '["tp-dense"]').replace("[1, 2]", "[1]"))
    started = tmp_path / "started"
    env = dict(os.environ, SB=sb, FAKE_SB_WAIT=str(started))
    p = subprocess.Popen(["/usr/bin/python3", os.path.join(SCRIPTS, "sweep"), path],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    while not started.exists():
        assert p.poll() is None, p.stdout.read()
        time.sleep(0.05)
    p.send_signal(signal.SIGTERM)
    out, _ = p.communicate()
    assert p.returncode == 3, out
    assert "paused walker-patrol/tp-dense/seed1 at 2000 env steps" in out
    d = cell(tmp_path, "walker-patrol/tp-dense/seed1")
    assert not (d / "eval.json").exists()
    r = run_tool("sweep", "--status", path, sb=sb)
    assert "walker-patrol/tp-dense/seed1  started" in r.stdout
    assert "2000 / 4000" in r.stdout
    r = run_tool("sweep", path, sb=sb)
    assert r.returncode == 0, r.stdout
    assert "--resume" in trains(log)[-1]
    assert (d / "eval.json").exists()


def test_changed_settings_in_the_same_directory_are_refused(tmp_path, fake_sb):
    sb, _ = fake_sb
    path = sweep_file(tmp_path, TEXT.replace(', "fake-untrained"', ""))
    assert run_tool("sweep", path, sb=sb).returncode == 0
    path2 = write(tmp_path / "s2.toml", open(path).read().replace("workers = 1", "workers = 2"))
    r = run_tool("sweep", path2, sb=sb)
    assert r.returncode == 2
    assert "sweep.json: field 'workers': value 1: the sweep file" in r.stderr
    # a grid may grow with the same settings
    path3 = write(tmp_path / "s3.toml", open(path).read().replace("[1, 2]", "[1, 2, 3]"))
    r = run_tool("sweep", path3, sb=sb)
    assert r.returncode == 0 and "4 done (skipped), 2 to run" in r.stdout
    rec = json.loads((tmp_path / "out" / "sweep.json").read_text())
    assert rec["seeds"] == [1, 2, 3]


def test_set_overrides_reach_every_train_and_a_changed_set_is_refused(tmp_path, fake_sb):
    sb, log = fake_sb
    text = TEXT.replace(', "fake-untrained"', "") + "\n[set]\nlabel.linear = true\n"
    path = sweep_file(tmp_path, text)
    assert run_tool("sweep", path, sb=sb).returncode == 0
    runs = [c for c in trains(log) if "--max-iterations" not in c]  # not the --set check's
    assert len(runs) == 4  # both methods, both seeds
    for t in runs:
        sets = [t[i + 1] for i, a in enumerate(t) if a == "--set"]
        assert sets == ["steps_per_worker=1000", "label.linear=true"]
    rec = json.loads((tmp_path / "out" / "sweep.json").read_text())
    assert rec["set"] == {"label.linear": "true"}
    # the same directory with another change, or none, is refused
    for body in ("[set]\nlabel.linear = false\n", ""):
        other = write(tmp_path / "s2.toml", open(path).read().split("[set]")[0] + body)
        r = run_tool("sweep", other, sb=sb)
        assert r.returncode == 2 and "sweep.json: field 'set'" in r.stderr


def test_a_cell_locked_by_another_process_is_left_alone(tmp_path, fake_sb):
    from sweeplib import cells as C
    sb, log = fake_sb
    path = sweep_file(tmp_path, TEXT.replace(', "fake-untrained"', "").replace("[1, 2]", "[1]"))
    lock = C.Lock(str(cell(tmp_path, "walker-patrol/tp-dense/seed1")))
    assert lock.held
    r = run_tool("sweep", path, sb=sb)
    lock.release()
    assert r.returncode == 3, r.stdout
    assert "skip   walker-patrol/tp-dense/seed1: another sweep process runs it" in r.stdout
    assert "1 done, 1 running elsewhere" in r.stdout
    assert not any("tp-dense" in c for c in trains(log))


def test_cells_record_their_skills_and_a_resume_on_other_skills_is_refused(tmp_path, fake_sb):
    sb, _ = fake_sb
    path = sweep_file(tmp_path, TEXT.replace(', "fake-untrained"', ""))
    # seed 1 of tp-dense was started on a skill that is not the installed one
    d = cell(tmp_path, "walker-patrol/tp-dense/seed1")
    (d / "run").mkdir(parents=True)
    (d / "run" / "config.toml").write_text("x")
    (d / "run" / "latest.sbck").write_text("x")
    patrol = {"robot": "walker2d",
              "primitives": ["walker-forward", "walker-backward", "walker-balance"]}
    installed = K.identify(patrol, "tp-dense")
    old = dict(installed, **{"walker-balance": dict(installed["walker-balance"],
                                                    sha256="0" * 16)})
    (d / "cell.json").write_text(json.dumps({"train_wall_s": 1.0, "train_calls": 1,
                                             "skills": old}))
    r = run_tool("sweep", path, sb=sb)
    assert r.returncode == 1, r.stdout + r.stderr
    reason = json.loads((d / "failed.json").read_text())["reason"]
    assert "the skills changed since the cell started: walker-balance (latest.sbck sha256 " \
           f"{'0' * 16} -> {installed['walker-balance']['sha256']})" in reason
    # every skill has its own digest (a checkpoint's CRC-32 would be the same for all)
    assert len({e["sha256"] for e in installed.values()}) == 3
    assert "robots/walker2d/skills" in reason and "walker-patrol/tp-dense/seed1" in reason
    assert not (d / "eval.json").exists()
    # the other cells ran and recorded the installed skills, with what reached.json says
    meta = json.loads((cell(tmp_path, "walker-patrol/tp-dense/seed2") / "cell.json").read_text())
    assert meta["skills"] == installed and meta["skills_recorded_at"] == "start"
    assert installed["walker-forward"]["criterion"] == "reached"
    assert 0.9 <= installed["walker-forward"]["success"] <= 1.0
    # the old skill back: the cell resumes
    (d / "cell.json").write_text(json.dumps({"train_wall_s": 1.0, "train_calls": 1,
                                             "skills": installed}))
    r = run_tool("sweep", path, sb=sb)
    assert r.returncode == 0, r.stdout + r.stderr
    assert (d / "eval.json").exists()


def test_a_sweep_skills_library_replaces_the_robots_default(tmp_path, fake_sb):
    sb, log = fake_sb
    library = tmp_path / "library"
    for p in ("walker-forward", "walker-backward"):  # walker-balance missing at first
        (library / p).mkdir(parents=True)
        (library / p / "latest.sbck").write_text(p)
    text = TEXT.replace(', "fake-untrained"', "").replace("[1, 2]", "[1]")
    path = sweep_file(tmp_path, text + f'[skills]\nwalker2d = "{library}"\n')
    r = run_tool("sweep", path, sb=sb)
    assert r.returncode == 1, r.stdout + r.stderr
    reason = json.loads((cell(tmp_path, "walker-patrol/tp-dense/seed1") / "failed.json")
                        .read_text())["reason"]
    assert f"primitives not trained: walker-balance (no {library}/walker-balance/latest.sbck)" \
        in reason
    (library / "walker-balance").mkdir()
    (library / "walker-balance" / "latest.sbck").write_text("walker-balance")
    os.remove(log)
    r = run_tool("sweep", path, sb=sb)
    assert r.returncode == 0, r.stdout + r.stderr
    t = next(c for c in trains(log) if "tp-dense" in c)
    assert t[t.index("--skills") + 1] == str(library)
    meta = json.loads((cell(tmp_path, "walker-patrol/tp-dense/seed1") / "cell.json").read_text())
    assert meta["skills_dir"] == str(library)
    assert meta["skills"]["walker-balance"]["criterion"] == "unrecorded"
    # the library is a setting: the same directory without it is refused
    r = run_tool("sweep", sweep_file(tmp_path, text), sb=sb)
    assert r.returncode == 2 and "field 'skills'" in r.stderr, r.stdout + r.stderr
