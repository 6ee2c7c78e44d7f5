"""scripts/sweep --status: done, running, failed, left; env steps; time to finish."""
import json
import os

from conftest import run_tool, write
from sweeplib import cells as C

TEXT = """tasks = ["walker-patrol", "fake-untrained"]
methods = ["no-tp", "tp-dense"]
seeds = [1]
steps = 1000
workers = 1
out = "%s"
"""


def test_status_of_a_partial_sweep(tmp_path, fake_sb):
    sb, _ = fake_sb
    out = tmp_path / "out"
    path = write(tmp_path / "s.toml", TEXT % out)
    r = run_tool("sweep", "--status", path, sb=sb)
    assert r.returncode == 0, r.stderr
    assert "4 pending; env steps 0 of 2000 (0 %); time to finish unknown" in r.stdout
    # one cell done, one started halfway (progress at 250 env steps/s), one failed
    done = out / "walker-patrol/no-tp/seed1"
    done.mkdir(parents=True)
    C.write_json(str(done / "eval.json"), {"episodes": 50, "mean_successes": 1.1,
                                           "std_successes": 0.3})
    run = out / "walker-patrol/tp-dense/seed1/run"
    run.mkdir(parents=True)
    (run / "latest.sbck").write_text("x")
    (run / "progress.csv").write_text("iteration,env_steps,wall_s\n1,250,1\n2,500,2\n")
    failed = out / "fake-untrained/tp-dense/seed1"
    failed.mkdir(parents=True)
    C.write_json(str(failed / "failed.json"), {"reason": "primitives not trained: x"})
    r = run_tool("sweep", "--status", path, "--jobs", "1", sb=sb)
    lines = {line.split()[0]: line for line in r.stdout.splitlines()[2:-1]}
    assert "done" in lines["walker-patrol/no-tp/seed1"]
    assert "success count 1.10 ± 0.30 (50 episodes)" in lines["walker-patrol/no-tp/seed1"]
    assert "started" in lines["walker-patrol/tp-dense/seed1"]
    assert "500 / 1000" in lines["walker-patrol/tp-dense/seed1"]
    assert "failed" in lines["fake-untrained/tp-dense/seed1"]
    assert "primitives not trained: x" in lines["fake-untrained/tp-dense/seed1"]
    assert "pending" in lines["fake-untrained/no-tp/seed1"]
    summary = r.stdout.splitlines()[-1]
    assert summary.startswith("1 done, 1 failed, 1 started, 1 pending; env steps 500 of 2000")
    # 1500 env steps left at 250 per second, one cell at a time
    assert "about 6 s to finish (250 env steps/s per cell, 1 at once" in summary


def test_running_cell_is_seen_through_its_lock(tmp_path):
    d = tmp_path / "cell"
    lock = C.Lock(str(d))
    assert lock.held and C.state(str(d)) == "running"
    assert not C.Lock(str(d)).held  # a second sweep process skips it
    lock.release()
    assert C.state(str(d)) == "pending"


def test_write_atomic_replaces_whole(tmp_path):
    p = str(tmp_path / "f.json")
    C.write_json(p, {"a": 1})
    C.write_json(p, {"a": 2})
    assert json.load(open(p)) == {"a": 2}
    assert os.listdir(tmp_path) == ["f.json"]
