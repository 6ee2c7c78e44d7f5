"""A real sweep with the built binary: two cells of walker-patrol (no-tp and tp-dense, a few
thousand env steps), their evaluations, --status, and the report with all its figures."""
import json
import os

from conftest import run_tool, write

TEXT = """name = "e2e"
tasks = ["walker-patrol"]
methods = ["no-tp", "tp-dense"]
seeds = [1]
steps = 3000
workers = 1
steps_per_worker = 1000
checkpoint_every = 1
eval_episodes = 3
out = "%s"
"""


def test_tiny_real_sweep_and_report(tmp_path, real_sb):
    out = tmp_path / "out"
    path = write(tmp_path / "e2e.toml", TEXT % out)
    r = run_tool("sweep", path, sb=real_sb)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "2 done" in r.stdout
    for m in ("no-tp", "tp-dense"):
        d = out / "walker-patrol" / m / "seed1"
        ev = json.loads((d / "eval.json").read_text())
        assert ev["episodes"] == 3 and ev["task"] == "walker-patrol" and ev["method"] == m
        assert len(ev["successes"]) == 3
    run = out / "walker-patrol" / "tp-dense" / "seed1" / "run"
    assert (run / "latest.sbck").exists()
    steps = json.loads((run.parent / "cell.json").read_text())["env_steps"]
    assert steps >= 3000

    # a second run has nothing to do
    r = run_tool("sweep", path, sb=real_sb)
    assert r.returncode == 0 and "2 done (skipped), 0 to run" in r.stdout
    r = run_tool("sweep", "--status", path, sb=real_sb)
    assert r.returncode == 0
    assert r.stdout.splitlines()[-1].startswith("2 done; env steps 3000 of 3000 (100 %)")

    r = run_tool("report", out, "--fig6-episodes", "1", sb=real_sb)
    assert r.returncode == 0, r.stderr
    md = (out / "report" / "report.md").read_text()
    assert "| Without TP | sparse | **" in md and "| TP-Dense (ours) | sparse | **" in md
    assert "Missing cells" not in md
    names = set(os.listdir(out / "report"))
    for stem in ("fig4_success", "fig5_transitions_walker-patrol"):
        assert {f"{stem}.png", f"{stem}.svg"} <= names
    # Figure 6 needs the Python module built with the binary
    if os.path.isdir(os.path.join(os.path.dirname(real_sb), "python", "skillbridge")):
        assert {"fig6_pca_walker-patrol.png", "fig6_pca_walker-patrol.svg"} <= names, md


def _progress_without_clocks(run):
    """progress.csv's rows without the columns that measure time."""
    rows = (run / "progress.csv").read_text().splitlines()
    header = rows[0].split(",")
    keep = [i for i, k in enumerate(header) if "wall" not in k and "per_s" not in k]
    return [[r.split(",")[i] for i in keep] for r in rows]


def test_an_extended_sweep_gives_the_numbers_of_a_direct_one(tmp_path, real_sb):
    base = (TEXT.replace('name = "e2e"', 'name = "base"').replace("steps = 3000", "steps = 2000")
            .replace("checkpoint_every = 1", "checkpoint_every = 5")
            .replace('methods = ["no-tp", "tp-dense"]', 'methods = ["tp-dense"]'))
    r = run_tool("sweep", write(tmp_path / "base.toml", base % (tmp_path / "base")), sb=real_sb)
    assert r.returncode == 0, r.stdout + r.stderr
    longer = base.replace('name = "base"', 'name = "longer"').replace("steps = 2000", "steps = 4000")
    r = run_tool("sweep", write(tmp_path / "direct.toml", longer % (tmp_path / "direct")),
                 sb=real_sb)
    assert r.returncode == 0, r.stdout + r.stderr
    extended = longer + 'extends = "%s"\n' % (tmp_path / "base")
    ext_file = write(tmp_path / "ext.toml", extended % (tmp_path / "ext"))
    r = run_tool("sweep", "--status", ext_file, sb=real_sb)
    assert r.returncode == 0 and "starts from " in r.stdout, r.stdout + r.stderr
    r = run_tool("sweep", ext_file, sb=real_sb)
    assert r.returncode == 0, r.stdout + r.stderr
    cell = "walker-patrol/tp-dense/seed1"
    direct, ext = tmp_path / "direct" / cell, tmp_path / "ext" / cell
    ran = json.loads((tmp_path / "base" / cell / "cell.json").read_text())["env_steps"]
    assert 2000 <= ran < 4000  # iterations end on whole episodes
    assert "extend walker-patrol/tp-dense/seed1: from " in r.stdout
    assert f"resumes at {ran} of 4000 env steps" in r.stdout
    strip = ("wall_s", "checkpoint")
    ev_direct, ev_ext = (json.loads((d / "eval.json").read_text()) for d in (direct, ext))
    assert {k: v for k, v in ev_direct.items() if k not in strip} == \
        {k: v for k, v in ev_ext.items() if k not in strip}
    assert _progress_without_clocks(direct / "run") == _progress_without_clocks(ext / "run")
    meta = json.loads((ext / "cell.json").read_text())
    assert meta["extends"]["env_steps"] == ran
    assert meta["env_steps"] == json.loads((direct / "cell.json").read_text())["env_steps"]
    assert meta["train_calls"] == 2  # the earlier cell's call and this one's

    # on other settings the earlier cells do not fit: the cell trains from the start
    other = extended.replace("steps_per_worker = 1000", "steps_per_worker = 500")
    r = run_tool("sweep", write(tmp_path / "other.toml", other % (tmp_path / "other")),
                 sb=real_sb)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "sweep.json: steps_per_worker 1000 against this sweep's 500; from the start" in r.stdout
