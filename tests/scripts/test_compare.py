"""scripts/compare: cells of several sources pooled by task and method, intervals that follow
the seeds' spread, the paper's ordering read pair by pair, and bad input named."""
import os

import pytest

from conftest import FAKE, run_tool
from sweeplib import SweepError
from sweeplib import cells as C
from sweeplib import compare as K

HEADER = "task,method,seed,state,env_steps,train_wall_s,episodes,mean_successes,std_successes\n"


def cells_csv(path, rows):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(HEADER + "".join(
        f"{t},{m},{s},done,{steps},1.0,50,{mean},{std}\n" for t, m, s, steps, mean, std in rows))
    return str(path)


def by_method(rows):
    return {(r["task"], r["method"]): r for r in rows}


def test_pools_over_sources_and_reads_the_ordering(tmp_path):
    a = cells_csv(tmp_path / "a" / "cells.csv", [
        ("walker-patrol", "tp-dense", 1, 24e6, 4.0, 0.5),
        ("walker-patrol", "tp-dense", 2, 24e6, 4.2, 0.5),
        ("walker-patrol", "no-tp", 1, 0, 1.0, 0.2),
        ("walker-patrol", "no-tp", 2, 0, 1.0, 0.2)])
    b = cells_csv(tmp_path / "b.csv", [
        ("walker-patrol", "tp-dense", 3, 24e6, 3.8, 0.5),
        ("walker-patrol", "tp-sparse", 1, 24e6, 4.4, 0.5),
        ("walker-patrol", "tp-sparse", 2, 24e6, 4.6, 0.5),
        ("walker-patrol", "tp-task", 1, 24e6, 2.0, 0.3)])
    res = K.compare([str(tmp_path / "a"), b], n=4000)
    rows, pairs, against = res.rows, res.pairs, res.against
    r = by_method(rows)
    dense = r[("walker-patrol", "tp-dense")]
    assert dense["seeds"] == 3 and dense["episodes"] == 150
    assert dense["mean"] == pytest.approx(4.0)
    # pooled population std: within-seed variance plus the seeds' spread
    assert dense["std"] == pytest.approx((0.25 + (0.04 + 0 + 0.04) / 3) ** 0.5)
    assert dense["low"] < dense["mean"] < dense["high"]
    # no-tp trained nothing and evaluates alike under every seed: one evaluation, not two seeds
    assert r[("walker-patrol", "no-tp")]["seeds"] == 1
    assert "1 seed" in r[("walker-patrol", "no-tp")]["interval"]
    read = {(p["better"], p["worse"]): p["verdict"] for p in pairs}
    assert read[("tp-dense", "tp-sparse")] == "below"   # 4.0 against 4.5: reversed
    assert read[("tp-sparse", "tp-task")] == "above"
    assert read[("tp-task", "no-tp")] == "above"
    assert against[0]["task"] == "walker-patrol" and against[0]["paper"] == 3.33
    assert against[0]["verdict"] == "above"
    # seeds to tell: tp-dense's seed means 4.0, 4.2, 3.8 (sample variance 0.04) against the
    # paper's 3.33 (its noise 1.38^2 / 150): 0.04 / (0.335^2 - 0.0127) -> 1, at least 2;
    # tp-sparse against tp-task: one seed, none
    assert against[0]["seeds_to_tell"] == 2
    tell = {(p["better"], p["worse"]): p["seeds_to_tell"] for p in pairs}
    assert tell[("tp-dense", "tp-sparse")] == 2  # (0.04 + 0.02) / 0.25^2 = 0.96
    assert tell[("tp-sparse", "tp-task")] is None
    # no-tp trains nothing: its episodes' noise (0.2^2 / 50) is fixed, tp-task's one seed has no
    # spread to estimate; tp-dense against no-tp alone would count tp-dense's spread only
    assert tell[("tp-task", "no-tp")] is None
    assert K._difference(r[("walker-patrol", "tp-dense")], r[("walker-patrol", "no-tp")],
                         0.025)["seeds_to_tell"] == 2  # 0.04 / (1.5^2 - 0.0008)
    assert K.seeds_to_tell(0.1, 0.5) == 200 and K.seeds_to_tell(0.0, 0.5) == float("inf")
    assert K.seeds_to_tell(0.1, 0.5, fixed=0.003) == float("inf")  # the paper's noise alone
    # seeds that agree exactly still carry their episodes' noise
    same = cells_csv(tmp_path / "same.csv", [("jaco-serve", "tp-dense", s, 1, 0.96, 0.2)
                                             for s in (1, 2, 3)])
    assert K.compare([same], n=500).rows[0]["seed_var"] == pytest.approx(0.04 / 50)


def test_the_interval_widens_with_the_seeds_spread_and_repeats_by_seed(tmp_path):
    tight = cells_csv(tmp_path / "t.csv", [("walker-hurdle", "tp-dense", s, 1, 3.0, 1.0)
                                           for s in (1, 2, 3)])
    wide = cells_csv(tmp_path / "w.csv", [("walker-hurdle", "tp-dense", s, 1, m, 1.0)
                                          for s, m in ((1, 2.0), (2, 3.0), (3, 4.0))])
    t = K.compare([tight], n=4000).rows[0]
    w = K.compare([wide], n=4000).rows[0]
    assert w["high"] - w["low"] > 3 * (t["high"] - t["low"])
    again = K.compare([wide], n=4000).rows[0]
    assert (again["low"], again["high"]) == (w["low"], w["high"])
    other = K.compare([wide], n=4000, seed=2).rows[0]
    assert (other["low"], other["high"]) != (w["low"], w["high"])


def test_the_same_cell_from_two_sources_is_refused(tmp_path):
    a = cells_csv(tmp_path / "a.csv", [("walker-patrol", "tp-dense", 1, 1, 3.0, 1.0)])
    b = cells_csv(tmp_path / "b.csv", [("walker-patrol", "tp-dense", 1, 1, 3.5, 1.0),
                                       ("walker-hurdle", "tp-dense", 1, 1, 3.5, 1.0)])
    with pytest.raises(SweepError, match="walker-patrol/tp-dense/seed1 is in both"):
        K.compare([a, b], n=200)
    # taking only the hurdle from b, or only the hurdle overall, resolves it
    rows = K.compare([a, b + "::walker-hurdle"], n=200).rows
    assert {r["task"] for r in rows} == {"walker-patrol", "walker-hurdle"}
    assert len(K.compare([a, b], tasks=["walker-hurdle"], n=200).rows) == 1
    with pytest.raises(SweepError, match="no evaluated cell of task 'walker-serve'"):
        K.compare([b + "::walker-serve"], n=200)


def test_bad_input_names_file_line_and_field(tmp_path):
    p = tmp_path / "bad.csv"
    p.write_text(HEADER + "walker-patrol,tp-dense,one,done,1,1,50,3.0,1.0\n")
    with pytest.raises(SweepError, match=r"bad.csv:2: field 'seed': value 'one'"):
        K.compare([str(p)], n=200)
    p.write_text("task,method\nwalker-patrol,tp-dense\n")
    with pytest.raises(SweepError, match=r"bad.csv:1: no column 'seed'"):
        K.compare([str(p)], n=200)
    with pytest.raises(SweepError, match="no such file"):
        K.compare([str(tmp_path / "absent")], n=200)
    ok = cells_csv(tmp_path / "ok.csv", [("walker-patrol", "tp-dense", 1, 1, 3.0, 1.0)])
    with pytest.raises(SweepError, match="--level"):
        K.compare([ok], level=1.5)
    with pytest.raises(SweepError, match="no evaluated cells"):
        K.compare([ok], tasks=["jaco-serve"])


def test_a_sweep_directory_reads_its_cells_eval(tmp_path):
    out = tmp_path / "sweep"
    for seed, mean in ((1, 2.0), (2, 4.0)):
        d = out / "walker-patrol" / "tp-dense" / f"seed{seed}"
        d.mkdir(parents=True)
        C.write_json(str(d / "eval.json"), {"episodes": 50, "mean_successes": mean,
                                            "std_successes": 1.0})
        C.write_json(str(d / "cell.json"), {"env_steps": 1000})
    (out / "walker-patrol" / "tp-dense" / "seed3").mkdir()  # not evaluated: left out
    r = K.compare([str(out)], n=500).rows[0]
    assert (r["seeds"], r["mean"]) == (2, pytest.approx(3.0))


def test_the_command_writes_markdown_csv_and_plots(tmp_path):
    src = cells_csv(tmp_path / "r" / "cells.csv", [
        ("walker-patrol", "tp-dense", 1, 1, 3.0, 1.0),
        ("walker-patrol", "tp-dense", 2, 1, 3.4, 1.0),
        ("walker-patrol", "tp-sparse", 1, 1, 2.0, 1.0)])
    res = run_tool("compare", src, "--out", tmp_path / "c.md", "--csv", tmp_path / "c.csv",
                   "--plot", tmp_path / "c.png", "--draws", 500, sb=FAKE)
    assert res.returncode == 0, res.stderr
    assert "| walker-patrol | tp-dense > tp-sparse |" in res.stdout
    assert (tmp_path / "c.md").read_text() == res.stdout
    assert (tmp_path / "c.csv").read_text().startswith("arm,task,method,seeds,episodes,mean")
    assert os.path.getsize(tmp_path / "c.png") > 0 and os.path.getsize(tmp_path / "c.svg") > 0
    bad = run_tool("compare", tmp_path / "nothing.csv", sb=FAKE)
    assert bad.returncode == 2 and "compare: error:" in bad.stderr


def test_a_change_is_read_against_the_same_pool_of_the_sources(tmp_path):
    base = cells_csv(tmp_path / "base.csv", [("walker-patrol", "tp-dense", s, 1, m, 1.0)
                                             for s, m in ((1, 3.0), (2, 3.2), (3, 2.8))] +
                     [("walker-patrol", "no-tp", 1, 0, 1.4, 0.5)])
    # the same seeds after one change: a separate arm, so no duplicate-cell error
    changed = cells_csv(tmp_path / "changed.csv", [("walker-patrol", "tp-dense", s, 1, m, 1.0)
                                                   for s, m in ((1, 4.0), (2, 4.2), (3, 3.8))])
    res = K.compare([base], n=4000, change=[changed])
    assert len(res.changes) == 1
    c = res.changes[0]
    assert (c["method"], c["base"], c["changed"]) == ("tp-dense", 3.0, pytest.approx(4.0))
    assert c["difference"] == pytest.approx(1.0) and c["verdict"] == "above"
    md = "\n".join(K.markdown(res, 0.95, [base], [changed]))
    assert "| walker-patrol | TP-Dense (ours): 3.00 → 4.00 | +1.00 |" in md
    with pytest.raises(SweepError, match="--change: no task and method in both"):
        K.compare([base], n=200, change=[cells_csv(tmp_path / "c2.csv", [
            ("walker-hurdle", "tp-dense", 1, 1, 3.0, 1.0)])])


def test_tp_dense_is_compared_with_each_flat_baseline(tmp_path):
    """The paper's tables put tp-dense above TRPO and PPO too: a pair for each one evaluated."""
    path = cells_csv(tmp_path / "cells.csv", [
        row for seed, dense, trpo in [(1, 3.0, 4.0), (2, 3.2, 3.8), (3, 3.1, 3.9)]
        for row in [("walker-patrol", "tp-dense", seed, 100, dense, 1.0),
                    ("walker-patrol", "trpo", seed, 100, trpo, 1.0)]])
    res = K.compare([path], n=2000)
    pairs = {(p["better"], p["worse"]): p for p in res.pairs}
    assert list(pairs) == [("tp-dense", "trpo")]
    assert pairs[("tp-dense", "trpo")]["difference"] == pytest.approx(3.1 - 3.9)
    assert pairs[("tp-dense", "trpo")]["verdict"] == "below"
