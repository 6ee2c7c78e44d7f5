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
