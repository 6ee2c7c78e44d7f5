"""scripts/report on a synthetic sweep directory: tables pooled over seeds beside the paper's,
the missing cells named, the figures written as PNG and SVG."""
import os

from conftest import FAKE, run_tool
from sweeplib import cells as C
from sweeplib import tables as T


def make_cell(out, task, method, seed, mean, std, episodes=50, steps=3000, transitions=None,
              skills=None):
    d = out / task / method / f"seed{seed}"
    (d / "run").mkdir(parents=True)
    C.write_json(str(d / "eval.json"), {"episodes": episodes, "mean_successes": mean,
                                        "std_successes": std, "transitions": transitions or []})
    C.write_json(str(d / "cell.json"), {"env_steps": steps + seed, "train_wall_s": 60.0 * seed,
                                        "machine": {"cpus": 2, "cpu_model": "Test CPU"},
                                        **({"skills": skills} if skills else {})})
    if method != "no-tp":
        rows = ["iteration,env_steps,wall_s,steps_per_s,mean_successes,"
                "walker-forward/transition_length,walker-forward/proximity_reward"]
        for i in range(1, 11):
            rows.append(f"{i},{i * 300 + seed},{i},300,{mean * i / 10},{i % 3},{0.1 * i}")
        (d / "run" / "progress.csv").write_text("\n".join(rows) + "\n")
    return d


def synthetic(tmp_path):
    out = tmp_path / "sweep"
    out.mkdir()
    C.write_json(str(out / "sweep.json"), {
        "name": "synthetic", "files": ["scripts/sweeps/x.toml"],
        "tasks": ["walker-patrol", "jaco-serve"], "methods": ["no-tp", "tp-dense"],
        "seeds": [1, 2], "steps": {"walker-patrol": 3000, "jaco-serve": 3000}, "workers": 1,
        "eval_episodes": 50, "eval_seed": 1000, "steps_per_worker": 0, "checkpoint_every": 10})
    tr = [{"primitive": "walker-forward", "transitions": 10, "success_rate": 0.5,
           "mean_length": 4.0, "mean_final_proximity": 0.8}]
    forward = {"sha256": "0badf00d0badf00d", "criterion": "reached", "success": 0.98,
               "commit": "abc1234"}
    make_cell(out, "walker-patrol", "tp-dense", 1, 1.0, 0.0, transitions=tr,
              skills={"walker-forward": forward})
    make_cell(out, "walker-patrol", "tp-dense", 2, 3.0, 0.0, transitions=tr,
              skills={"walker-forward": dict(forward, sha256="1234567812345678",
                                             criterion="not reached")})
    make_cell(out, "walker-patrol", "no-tp", 1, 1.0, 0.2)
    make_cell(out, "walker-patrol", "no-tp", 2, 1.0, 0.2)
    make_cell(out, "jaco-serve", "no-tp", 1, 0.1, 0.3)
    # jaco-serve/no-tp/seed2 never ran; jaco-serve/tp-dense failed
    for s in (1, 2):
        d = out / "jaco-serve" / "tp-dense" / f"seed{s}"
        d.mkdir(parents=True)
        C.write_json(str(d / "failed.json"), {"reason": "primitives not trained: jaco-toss"})
    return out


def test_pooled_over_seeds():
    # two seeds of 50 episodes: all 1s and all 3s -> mean 2, population std 1
    assert T.pooled([{"episodes": 50, "mean_successes": 1.0, "std_successes": 0.0},
                     {"episodes": 50, "mean_successes": 3.0, "std_successes": 0.0}]) == \
        (2.0, 1.0, 100, 2)
    assert T.pooled([None]) is None


def test_report_tables_missing_cells_and_figures(tmp_path):
    out = synthetic(tmp_path)
    r = run_tool("report", out, "--no-fig6", sb=FAKE)
    assert r.returncode == 0, r.stderr
    md = (out / "report" / "report.md").read_text()
    assert md == r.stdout.rstrip("\n") + "\n" or md in r.stdout
    # Table 1 (Jaco) and Table 2 (Walker), paper numbers beside
    assert "### Table 1: robotic manipulation (Jaco)" in md
    assert "### Table 2: locomotion (Walker2d)" in md
    assert "| TP-Dense (ours) | sparse | **2.00 ± 1.00** | 3.33 ± 1.38 |" in md
    assert "| Without TP | sparse | **1.00 ± 0.20** | 1.02 ± 0.14 |" in md
    assert "| Without TP | sparse | **0.10 ± 0.30** (1 of 2 seeds) | 0.11 ± 0.32 |" in md
    assert "| TP-Dense (ours) | sparse | missing | 0.92 ± 0.27 |" in md
    # intervals: two seeds of 1.0 and 3.0 (no episode noise) resample to 1, 2 or 3
    assert "## Intervals and the paper's ordering" in md
    assert "| walker-patrol | TP-Dense (ours) | 2 | 100 | 2.00 ± 1.00 | 1.00 to 3.00 |" in md
    # the order's neighbours among the methods evaluated: tp-dense against no-tp
    assert "| walker-patrol | tp-dense > no-tp | +1.00 |" in md
    # the missing cells, and why
    assert "### Missing cells (3 of 8; not in the tables)" in md
    assert "- jaco-serve/tp-dense/seed1: failed: primitives not trained: jaco-toss" in md
    assert "- jaco-serve/no-tp/seed2: pending" in md
    # compute and transitions
    assert "| walker-patrol | TP-Dense (ours) | 2 | 3001 / 3002 | 1.0–2.0 min |" in md
    assert "| walker-patrol | TP-Dense (ours) | walker-forward | 20 | 0.50 | 4.0 | 0.80 |" in md
    # the skills of each task's cells: a row per distinct set, older cells as not recorded
    assert "| walker-patrol | walker-forward: reached, 0.98, commit abc1234, " \
           "sha256 0badf00d0badf00d | tp-dense/seed1 |" in md
    assert "| walker-patrol | walker-forward: not reached, 0.98, commit abc1234, " \
           "sha256 1234567812345678 | tp-dense/seed2 |" in md
    assert "| walker-patrol | not recorded (the cells ran before sweeps recorded skills) | " \
           "no-tp/seed1, no-tp/seed2 |" in md
    # figures, linked relative to the report and written as PNG and SVG
    for stem in ("fig_intervals", "fig4_success", "fig5_transitions_walker-patrol"):
        for ext in ("png", "svg"):
            assert (out / "report" / f"{stem}.{ext}").stat().st_size > 1000
    assert "![Figure 4](fig4_success.png)" in md
    assert str(tmp_path) not in md.replace(f"`{out}`", "")  # no machine paths but the one given


def test_report_without_sweep_json_finds_the_cells(tmp_path):
    out = synthetic(tmp_path)
    os.remove(out / "sweep.json")
    r = run_tool("report", out, "--no-fig6", "--out", tmp_path / "rep", sb=FAKE)
    assert r.returncode == 0, r.stderr
    md = (tmp_path / "rep" / "report.md").read_text()
    assert "**2.00 ± 1.00**" in md
    rec = T.load_record(str(out))
    assert rec["tasks"] == ["jaco-serve", "walker-patrol"] and rec["seeds"] == [1, 2]


def test_report_of_nothing_is_an_error(tmp_path):
    r = run_tool("report", tmp_path / "nope", sb=FAKE)
    assert r.returncode == 2 and "no such directory" in r.stderr


def test_report_writes_its_tables_as_csv(tmp_path):
    import csv
    out = synthetic(tmp_path)
    r = run_tool("report", out, "--no-fig6", sb=FAKE)
    assert r.returncode == 0, r.stderr
    with open(out / "report" / "table.csv", newline="") as f:
        table = {(row["task"], row["method"]): row for row in csv.DictReader(f)}
    # every task x method of the grid, pooled as report.md pools them, the paper's beside
    assert len(table) == 4
    patrol = table[("walker-patrol", "tp-dense")]
    assert (patrol["seeds"], patrol["episodes"]) == ("2", "100")
    assert float(patrol["mean_successes"]) == 2.0 and float(patrol["std_successes"]) == 1.0
    assert (patrol["paper_mean"], patrol["paper_std"]) == ("3.33", "1.38")
    assert patrol["table"] == "Table 2: locomotion (Walker2d)"
    serve = table[("jaco-serve", "tp-dense")]
    assert (serve["seeds"], serve["mean_successes"]) == ("0", "")
    with open(out / "report" / "cells.csv", newline="") as f:
        cells = {(row["task"], row["method"], row["seed"]): row for row in csv.DictReader(f)}
    assert len(cells) == 8
    done = cells[("walker-patrol", "tp-dense", "2")]
    assert (done["state"], done["env_steps"], done["episodes"]) == ("done", "3002", "50")
    assert float(done["mean_successes"]) == 3.0
    assert cells[("jaco-serve", "tp-dense", "1")]["state"] == "failed"
    assert cells[("jaco-serve", "no-tp", "2")]["mean_successes"] == ""


def test_report_shows_where_the_success_count_is_lost(tmp_path):
    out = synthetic(tmp_path)
    # per-episode counts of two seeds: seed 1 loses 1 of 4 episodes at the first sub-task, seed 2
    # one at the third; sub-task k's share is of the episodes that reached it
    for seed, counts in ((1, [0, 2, 2, 2]), (2, [2, 2, 3, 1])):
        p = out / "walker-patrol" / "tp-dense" / f"seed{seed}" / "eval.json"
        e = C.read_json(str(p))
        e.update(episodes=len(counts), successes=counts,
                 mean_successes=sum(counts) / len(counts))
        C.write_json(str(p), e)
    r = run_tool("report", out, "--no-fig6", sb=FAKE)
    assert r.returncode == 0, r.stderr
    md = (out / "report" / "report.md").read_text()
    assert "## Sub-tasks in the evaluations" in md
    # counts 0, 2, 2, 2, 2, 2, 3, 1: sub-task 1 completed by 7 of 8, 2 by 6 of the 7 that reached
    # it, 3 by 1 of 6
    assert "| walker-patrol | TP-Dense (ours) | 8 | 0.875 of 8 | 0.857 of 7 | 0.167 of 6 |" in md
    # cells whose eval.json has no per-episode counts (no-tp here) are left out
    assert "| walker-patrol | Without TP |" not in md.split("## Sub-tasks")[1].split("##")[0]
