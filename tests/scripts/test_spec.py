"""Sweep files: parsing, the grid, and errors naming file, line, field and value."""
import glob
import os

import pytest

from conftest import FAKE, ROOT, run_tool, write
from sweeplib import SweepError
from sweeplib import spec

GOOD = """name = "t"
tasks = ["walker-patrol", "jaco-serve"]
methods = ["tp-dense", "no-tp", "ppo"]
seeds = [1, 2]
steps = 5000
workers = 1
"""


def test_good_file_gives_the_grid_in_order(tmp_path):
    s = spec.load(write(tmp_path / "s.toml", GOOD), FAKE)
    assert [c.name for c in s.cells][:4] == [
        "walker-patrol/tp-dense/seed1", "walker-patrol/tp-dense/seed2",
        "walker-patrol/no-tp/seed1", "walker-patrol/no-tp/seed2"]
    assert len(s.cells) == 2 * 3 * 2
    assert [c.index for c in s.cells] == list(range(12))
    assert s.steps == {"walker-patrol": 5000, "jaco-serve": 5000}
    assert (s.workers, s.eval_episodes, s.eval_seed) == (1, 50, 1000)
    assert s.out == os.path.join(ROOT, "runs", "sweeps", "t")


def test_budget_per_task_table(tmp_path):
    text = GOOD.replace("steps = 5000\n", "") + "[steps]\nwalker-patrol = 7\njaco-serve = 9\n"
    s = spec.load(write(tmp_path / "s.toml", text), FAKE)
    assert s.steps == {"walker-patrol": 7, "jaco-serve": 9}


@pytest.mark.parametrize("text, line, words", [
    ('tasks = ["walker-patrol",\n  "walker-foo"]\nmethods = ["tp-dense"]\nseeds = [1]\nsteps = 9\n',
     2, ["field 'tasks'", "'walker-foo'", "unknown"]),
    ('tasks = ["walker-forward"]\nmethods = ["tp-dense"]\nseeds = [1]\nsteps = 9\n',
     1, ["'walker-forward'", "a primitive, not a complex task"]),
    ('tasks = ["walker-patrol"]\nmethods = [\n "tp-dense",\n "sac",\n]\nseeds = [1]\nsteps = 9\n',
     4, ["field 'methods'", "'sac'", "tp-dense"]),
    ('tasks = ["walker-patrol"]\nmethods = ["tp-dense"]\nseeds = [1]\n\n\nsteps = 0\n',
     6, ["field 'steps'", "value 0", "at least 1"]),
    ('tasks = ["walker-patrol"]\nmethods = ["tp-dense"]\nseeds = [1]\nsteps = 9\nworker = 2\n',
     5, ["field 'worker'", "unknown key", "workers"]),
    ('tasks = ["walker-patrol"]\nmethods = ["tp-dense"]\nseeds = [1]\n[steps]\nwalker-patrol = 0\n',
     5, ["field 'steps.walker-patrol'", "value 0"]),
    ('tasks = ["walker-patrol"]\nmethods = ["tp-dense"]\nseeds = [1]\n[steps]\nwalker-patrol = 3\n'
     'jaco-serve = 3\n', 6, ["field 'steps.jaco-serve'", "not a task of this sweep"]),
    ('tasks = ["walker-patrol"]\nmethods = ["tp-dense"]\nseeds = [3, 4, 3]\nsteps = 9\n',
     3, ["field 'seeds'", "listed twice"]),
    ('tasks = ["walker-patrol"]\nmethods = ["tp-dense"]\nseeds = [1]\nsteps = 9\nworkers = "2"\n',
     5, ["field 'workers'", "expected an integer"]),
    ('tasks = ["walker-patrol"]\nmethods = ["tp-dense"\nseeds = [1]\nsteps = 9\n',
     3, ["TOML syntax"]),
    ('tasks = ["walker-patrol"]\nmethods = ["tp-dense"]\nseeds = [1]\nsteps = 9\nextends = 3\n',
     5, ["field 'extends'", "value 3", "expected a sweep's directory"]),
    ('out = "runs/sweeps/a"\ntasks = ["walker-patrol"]\nmethods = ["tp-dense"]\nseeds = [1]\n'
     'steps = 9\nextends = "runs/sweeps/a"\n', 6, ["field 'extends'", "this sweep's own"]),
    ('tasks = ["walker-patrol"]\nmethods = ["tp-dense"]\nseeds = [1]\nsteps = 9\n[skills]\n'
     'jaco = "robots/jaco/skills"\n', 6, ["field 'skills.jaco'", "not a robot of this sweep's",
                                        "walker2d"]),
    ('tasks = ["walker-patrol"]\nmethods = ["tp-dense"]\nseeds = [1]\nsteps = 9\n[skills]\n'
     'walker2d = "runs/no/such/library"\n', 6, ["field 'skills.walker2d'",
                                               "'runs/no/such/library'", "no such directory"]),
    ('tasks = ["walker-patrol"]\nmethods = ["tp-dense"]\nseeds = [1]\nsteps = 9\n[skills]\n'
     'walker2d = 3\n', 6, ["field 'skills.walker2d'", "value 3", "expected a directory"]),
    ('tasks = ["walker-patrol"]\nmethods = ["tp-dense"]\nseeds = [1]\nsteps = 9\n'
     'skills = "robots"\n', 5, ["field 'skills'", "expected a table robot = directory"]),
])
def test_bad_input_names_file_line_and_field(tmp_path, text, line, words):
    path = write(tmp_path / "bad.toml", text)
    with pytest.raises(SweepError) as e:
        spec.load(path, FAKE)
    msg = str(e.value)
    assert msg.startswith(f"{path}:{line}: "), msg
    for w in words:
        assert w in msg, msg


def test_skills_table_names_a_library_per_robot(tmp_path):
    text = GOOD + '[skills]\nwalker2d = "robots/walker2d/skills"\n'
    s = spec.load(write(tmp_path / "s.toml", text), FAKE)
    assert s.skills == {"walker2d": os.path.join(ROOT, "robots", "walker2d", "skills")}
    # a setting that changes results, recorded relative to the repository
    assert s.settings()["skills"] == {"walker2d": "robots/walker2d/skills"}
    assert "skills" not in spec.load(write(tmp_path / "t.toml", GOOD), FAKE).settings()


def test_missing_required_key(tmp_path):
    with pytest.raises(SweepError, match=r"field 'seeds': missing"):
        spec.load(write(tmp_path / "s.toml", 'tasks = ["walker-patrol"]\nmethods = ["no-tp"]\n'
                                             'steps = 3\n'), FAKE)


def test_command_line_reports_bad_input_with_exit_2(tmp_path):
    path = write(tmp_path / "bad.toml", GOOD.replace("steps = 5000", "steps = 0"))
    r = run_tool("sweep", "--check", path, sb=FAKE)
    assert r.returncode == 2
    assert f"{path}:5: field 'steps': value 0: must be at least 1" in r.stderr


def test_repository_sweep_files_are_valid(real_sb):
    files = sorted(glob.glob(os.path.join(ROOT, "scripts", "sweeps", "*.toml")))
    assert len(files) >= 3
    for f in files:
        try:
            s = spec.load(f, real_sb)
        except SweepError as e:
            # a sweep on a candidate library that a session builds under runs/ (the file says
            # how): on a fresh clone it is absent, and the error says so by field
            assert "field 'skills." in str(e) and "no such directory" in str(e), str(e)
            continue
        assert s.cells
    paper = {os.path.basename(f): spec.load(f, real_sb) for f in files
             if os.path.basename(f).startswith("paper_table")}
    walker = paper["paper_table2_walker.toml"]
    jaco = paper["paper_table1_jaco.toml"]
    assert walker.tasks == ["walker-patrol", "walker-hurdle", "walker-obstacle-course"]
    assert jaco.tasks == ["jaco-repetitive-pick", "jaco-repetitive-catch", "jaco-serve"]
    for s in (walker, jaco):
        assert sorted(s.methods) == sorted(["trpo", "ppo", "no-tp", "tp-task", "tp-sparse",
                                            "tp-dense"])
        assert s.seeds == [1, 2, 3]
        assert s.settings() == walker.settings() | {"steps": s.steps}  # one shared directory


def test_set_table_gives_the_cells_overrides(tmp_path):
    text = GOOD + ('[set]\nproximity.learning_rate = 3e-4\n"ppo.lr_decay" = true\n'
                   'label.linear = "true"\nnum_workers = 4\n')
    s = spec.load(write(tmp_path / "s.toml", text.replace('"ppo"]', '"tp-sparse"]')), FAKE)
    assert s.overrides == {"proximity.learning_rate": "0.0003", "ppo.lr_decay": "true",
                           "label.linear": "true", "num_workers": "4"}
    assert s.set_argv() == ["--set", "proximity.learning_rate=0.0003", "--set", "ppo.lr_decay=true",
                            "--set", "label.linear=true", "--set", "num_workers=4"]
    assert s.settings()["set"] == s.overrides
    spec.check_overrides(s, FAKE)  # the fake binary accepts them for every task and method


@pytest.mark.parametrize("body, line, words", [
    ("[set]\nsteps_per_worker = 100\n", 8, ["field 'set.steps_per_worker'",
                                              "the sweep's key steps_per_worker"]),
    ("[set]\nmax_iters = 3\n", 8, ["field 'set.max_iters'", "the sweep's steps"]),
    ("[set]\na = [1, 2]\n", 8, ["field 'set.a'", "expected a number"]),
    ("[set]\nb = \"x,y=1\"\n", 8, ["field 'set.b'", "without spaces"]),
])
def test_bad_set_entries_name_their_line(tmp_path, body, line, words):
    with pytest.raises(SweepError) as e:
        spec.load(write(tmp_path / "s.toml", GOOD + body), FAKE)
    assert f"s.toml:{line}:" in str(e.value)
    for w in words:
        assert w in str(e.value)


def test_the_binary_refuses_a_set_key_at_its_line(tmp_path):
    text = GOOD + "[set]\nlabel.linear = true\nbogus.key = 1\n"
    s = spec.load(write(tmp_path / "s.toml", text), FAKE)
    with pytest.raises(SweepError) as e:
        spec.check_overrides(s, FAKE)
    assert "s.toml:9: field 'set.bogus.key': refused by `train --task walker-patrol" in str(e.value)
    assert "unknown setting" in str(e.value)
    # a key the HRL methods know but a flat baseline does not: named with that method
    s = spec.load(write(tmp_path / "s.toml", GOOD + "[set]\nproximity.steps = 5\n"), FAKE)
    with pytest.raises(SweepError, match=r"s.toml:8: field 'set.proximity.steps': refused by "
                                         r"`train --task walker-patrol --method ppo`"):
        spec.check_overrides(s, FAKE)
    r = run_tool("sweep", "--check", tmp_path / "s.toml", sb=FAKE)
    assert r.returncode == 2 and "field 'set.proximity.steps'" in r.stderr


def test_the_binary_refuses_a_set_value_out_of_range_at_its_line(tmp_path):
    # the binary's range checks say "config: field 'k'", not "--set"; still the key's line
    s = spec.load(write(tmp_path / "s.toml", GOOD + "[set]\nproximity.steps = -1\n"), FAKE)
    with pytest.raises(SweepError, match=r"s.toml:8: field 'set.proximity.steps': refused by "
                                         r"`train --task walker-patrol --method tp-dense`: "
                                         r"config: field 'proximity.steps': value '-1'"):
        spec.check_overrides(s, FAKE)
