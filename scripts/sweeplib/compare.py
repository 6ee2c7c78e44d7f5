"""Methods compared with intervals (scripts/compare): cells from several sweeps or reports pooled
by task and method, each pool's mean success count with a bootstrap interval, its distance from
the paper's tp-dense mean, and the paper's ordering tp-dense > tp-sparse > tp-task > no-tp tested
pair by pair (neighbours among the methods evaluated: tp-dense > no-tp when the two are all),
and tp-dense against each flat baseline (trpo, ppo) evaluated, as the paper's tables set them.

The interval resamples at two levels, as a sweep's noise has two sources: the seeds (a cell is
drawn with replacement from the pool's cells) and each cell's 50 evaluation episodes (its mean is
drawn from a normal with the cell's own standard error, std / sqrt(episodes)). With one seed only
the episodes' noise is left, which understates the spread between seeds; the table says so."""
import csv
import math
import os
from dataclasses import dataclass, field

import numpy as np

from . import SweepError, shown_path
from . import paper
from . import tables as T

ORDER = ["tp-dense", "tp-sparse", "tp-task", "no-tp"]  # the paper's claimed order, best first
FLAT = ["trpo", "ppo"]  # each compared with tp-dense, as the paper's tables do
FIELDS = ["arm", "task", "method", "seeds", "episodes", "mean", "std", "low", "high", "interval",
          "paper_mean", "paper_std", "sources"]


def _number(path, line, row, field, kind):
    value = row.get(field)
    try:
        return kind(value)
    except (TypeError, ValueError):
        raise SweepError(f"{shown_path(path)}:{line}: field '{field}': value '{value}' is not a "
                         f"number")


def cells_from_csv(path):
    """The evaluated cells of a report's cells.csv, as dicts."""
    out = []
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [k for k in ("task", "method", "seed", "state", "episodes", "mean_successes",
                               "std_successes") if k not in (reader.fieldnames or [])]
        if missing:
            raise SweepError(f"{shown_path(path)}:1: no column '{missing[0]}' (not a report's "
                             f"cells.csv)")
        for line, row in enumerate(reader, start=2):
            if row["state"] != "done" or not row["episodes"]:
                continue
            out.append({"task": row["task"], "method": row["method"],
                        "seed": _number(path, line, row, "seed", int),
                        "episodes": _number(path, line, row, "episodes", int),
                        "mean": _number(path, line, row, "mean_successes", float),
                        "std": _number(path, line, row, "std_successes", float),
                        "env_steps": _number(path, line, row, "env_steps", float)
                        if row.get("env_steps") else 0.0,
                        "source": shown_path(path)})
    return out


def cells_from_sweep(d):
    """The evaluated cells of a sweep directory (its cells' eval.json)."""
    rec = T.load_record(d)
    out = []
    for c, v in T.gather(d, rec).items():
        e = v["eval"]
        if not e or not e.get("episodes"):
            continue
        out.append({"task": c.task, "method": c.method, "seed": c.seed,
                    "episodes": int(e["episodes"]), "mean": float(e["mean_successes"]),
                    "std": float(e.get("std_successes", 0.0)),
                    "env_steps": float((v["meta"] or {}).get("env_steps", 0) or 0),
                    "source": shown_path(d)})
    return out


def load(paths, tasks=None):
    """Every evaluated cell of the given cells.csv files, report directories and sweep
    directories (of the given tasks, else all). The same task, method and seed from two sources
    is an error: two budgets or two libraries must not pool as two seeds."""
    cells = []
    for source in paths:
        # SOURCE::TASK[,TASK]: only those tasks of this source (a sweep that ran several tasks
        # on skills of which only some are current)
        p, _, only = source.partition("::")
        before = len(cells)
        if os.path.isfile(p):
            cells += cells_from_csv(p)
        elif os.path.isfile(os.path.join(p, "cells.csv")):
            cells += cells_from_csv(os.path.join(p, "cells.csv"))
        elif os.path.isdir(p):
            cells += cells_from_sweep(p)
        else:
            raise SweepError(f"{shown_path(p)}: no such file or directory")
        if only:
            keep = only.split(",")
            found = {c["task"] for c in cells[before:]}
            unknown = [t for t in keep if t not in found]
            if unknown:
                raise SweepError(f"{source}: no evaluated cell of task '{unknown[0]}' in "
                                 f"{shown_path(p)} (it has: {', '.join(sorted(found)) or 'none'})")
            cells[before:] = [c for c in cells[before:] if c["task"] in keep]
    cells = [c for c in cells if tasks is None or c["task"] in tasks]
    seen = {}
    for c in cells:
        key = (c["task"], c["method"], c["seed"])
        if key in seen and seen[key] != c["source"]:
            raise SweepError(f"{key[0]}/{key[1]}/seed{key[2]} is in both {seen[key]} and "
                             f"{c['source']}: pass one of them")
        seen[key] = c["source"]
    return cells


def pools(cells):
    """{(task, method): [cell, ...]}. Cells that trained nothing (no-tp) and evaluate alike are
    one evaluation repeated (eval's seed does not depend on the cell's), so they count once."""
    out = {}
    for c in cells:
        out.setdefault((c["task"], c["method"]), []).append(c)
    for key, group in out.items():
        if all(c["env_steps"] == 0 for c in group):
            distinct = {(c["episodes"], c["mean"], c["std"]) for c in group}
            if len(distinct) == 1:
                out[key] = [dict(group[0], untrained=True)]
    return out


def draws(group, rng, n):
    """n bootstrap draws of the pool's mean: seeds resampled, then each cell's episode noise."""
    means = np.array([c["mean"] for c in group])
    errors = np.array([c["std"] / math.sqrt(c["episodes"]) for c in group])
    pick = rng.integers(0, len(group), size=(n, len(group)))
    return (means[pick] + errors[pick] * rng.standard_normal(pick.shape)).mean(axis=1)


def summarise(key, group, rng, n, level):
    mean, std, episodes, _ = T.pooled([{"episodes": c["episodes"], "mean_successes": c["mean"],
                                        "std_successes": c["std"]} for c in group])
    d = draws(group, rng, n)
    low, high = _quantiles(d, (1.0 - level) / 2.0)
    # the variance of one seed's mean: as the seeds spread, but at least its episodes' noise
    # (seeds that happen to agree would otherwise claim a certainty they do not have)
    seed_var = (max(float(np.var([c["mean"] for c in group], ddof=1)),
                    float(np.mean([c["std"] ** 2 / c["episodes"] for c in group])))
                if len(group) > 1 else None)
    # an evaluation that no seed changes (no-tp): its episodes' noise, which more seeds keep
    fixed_var = group[0]["std"] ** 2 / group[0]["episodes"] if group[0].get("untrained") else 0.0
    p = paper.NUMBERS.get(key[0], {}).get(key[1])
    return {"arm": "sources", "task": key[0], "method": key[1], "seeds": len(group),
            "episodes": episodes,
            "mean": mean, "std": std, "low": low, "high": high,
            "interval": "seeds and episodes" if len(group) > 1 else "episodes only (1 seed)",
            "paper_mean": p[0] if p else None, "paper_std": p[1] if p else None,
            "sources": " ".join(sorted({c["source"] for c in group})), "seed_var": seed_var,
            "fixed_var": fixed_var, "_draws": d}


def _quantiles(d, tail):
    return float(np.quantile(d, tail)), float(np.quantile(d, 1.0 - tail))


def seeds_to_tell(difference, spread, fixed=0.0):
    """Seeds (per method) at which this difference would be two standard errors, were the
    difference and the spread (the sum of the compared pools' variances of one seed's mean) what
    they are now; `fixed` is a variance more seeds do not shrink (the paper's). math.inf when no
    number of seeds would do, None without a spread (a pool of one seed)."""
    if spread is None:
        return None
    room = (difference / 2.0) ** 2 - fixed
    if room <= 0:
        return math.inf
    return max(2, math.ceil(spread / room))


def verdict(low, high):
    return "above" if low > 0 else "below" if high < 0 else "within noise"


def _difference(a, b, tail):
    """a's pool against b's: the difference of the means, its interval, reading, seeds to tell."""
    low, high = _quantiles(a["_draws"] - b["_draws"], tail)
    diff = a["mean"] - b["mean"]
    # a pool that trains nothing adds a fixed variance; a one-seed pool that trains, no estimate
    trained = [p for p in (a, b) if not p["fixed_var"]]
    spread = (None if any(p["seed_var"] is None for p in trained)
              else sum(p["seed_var"] for p in trained))
    return {"task": a["task"], "difference": diff, "low": low, "high": high,
            "verdict": verdict(low, high),
            "seeds_to_tell": seeds_to_tell(diff, spread, a["fixed_var"] + b["fixed_var"])}


def _summaries(paths, tasks, rng, n, level):
    cells = load(paths, tasks)
    if not cells:
        raise SweepError("no evaluated cells in " + ", ".join(shown_path(p) for p in paths) +
                         (f" for task(s) {', '.join(tasks)}" if tasks else ""))
    method_rank = {m: i for i, (m, _, _) in enumerate(paper.ROWS)}
    return [summarise(k, g, rng, n, level) for k, g in
            sorted(pools(cells).items(), key=lambda kv: (kv[0][0], method_rank.get(kv[0][1], 99)))]


@dataclass
class Comparison:
    rows: list       # one per (task, method) pool of the sources
    pairs: list      # the paper's ordering, neighbour by neighbour; then tp-dense > each flat
    against: list    # tp-dense against the paper's tp-dense mean
    changed: list = field(default_factory=list)  # the --change sources' pools
    changes: list = field(default_factory=list)  # each changed pool against the same pool here


def compare(paths, tasks=None, level=0.95, n=20000, seed=1, change=None):
    """The sources' pools, the ordering pairs and tp-dense against the paper (its own episode
    noise included); with `change` (other sources: the same grid after one change), each of
    their pools against the sources' pool of the same task and method."""
    if not 0.5 <= level < 1.0:
        raise SweepError(f"--level: value '{level}' is not in [0.5, 1)")
    if n < 100:
        raise SweepError(f"--draws: value '{n}' is below 100")
    rng = np.random.default_rng(seed)
    rows = _summaries(paths, tasks, rng, n, level)
    by = {(r["task"], r["method"]): r for r in rows}
    tail = (1.0 - level) / 2.0
    result = Comparison(rows, [], [])
    for task in dict.fromkeys(r["task"] for r in rows):
        present = [m for m in ORDER if (task, m) in by]  # neighbours among those evaluated
        steps = list(zip(present, present[1:]))
        if "tp-dense" in present:  # the paper's tables also put it above the flat baselines
            steps += [("tp-dense", flat) for flat in FLAT if (task, flat) in by]
        for better, worse in steps:
            result.pairs.append({**_difference(by[(task, better)], by[(task, worse)], tail),
                                 "better": better, "worse": worse})
        r = by.get((task, "tp-dense"))
        if r is not None and r["paper_mean"] is not None:
            theirs = r["paper_mean"] + r["paper_std"] / math.sqrt(150) * rng.standard_normal(n)
            low, high = _quantiles(r["_draws"] - theirs, tail)
            diff = r["mean"] - r["paper_mean"]
            result.against.append({"task": task, "here": r["mean"], "paper": r["paper_mean"],
                                   "difference": diff, "low": low, "high": high,
                                   "verdict": verdict(low, high),
                                   "seeds_to_tell": seeds_to_tell(diff, r["seed_var"],
                                                                  (r["paper_std"] ** 2) / 150)})
    if change:
        result.changed = [dict(r, arm="change") for r in _summaries(change, tasks, rng, n, level)]
        for c in result.changed:
            base = by.get((c["task"], c["method"]))
            if base is not None:
                result.changes.append({**_difference(c, base, tail), "method": c["method"],
                                       "base": base["mean"], "changed": c["mean"]})
        if not result.changes:
            raise SweepError("--change: no task and method in both " +
                             ", ".join(shown_path(p) for p in change) + " and the sources")
    return result


def markdown(result, level, paths, change=None):
    rows, pairs, against = result.rows, result.pairs, result.against
    pct = f"{100 * level:g} %"
    out = ["Cells from " + ", ".join(f"`{shown_path(p)}`" for p in paths) + ".", "",
           f"Success count per task and method: pooled mean ± std over every seed's evaluation "
           f"episodes, and a {pct} bootstrap interval of the mean (seeds resampled, then each "
           f"seed's episode noise; with one seed, the episodes' noise only).", "",
           f"| task | method | seeds | episodes | here | {pct} interval | paper |",
           "|---|---|---|---|---|---|---|"]
    for r in rows:
        theirs = ("-" if r["paper_mean"] is None
                  else f"{r['paper_mean']:.2f} ± {r['paper_std']:.2f}")
        note = "" if r["seeds"] > 1 else " (1 seed)"
        out.append(f"| {r['task']} | {paper.LABEL.get(r['method'], r['method'])} | {r['seeds']} | "
                   f"{r['episodes']} | {r['mean']:.2f} ± {r['std']:.2f} | "
                   f"{r['low']:.2f} to {r['high']:.2f}{note} | {theirs} |")
    out += ["", "Seeds to tell: seeds per method at which the difference would be two standard "
            "errors, if it and the seeds' spread stayed as measured (against the paper, whose "
            "own noise no seed of ours shrinks, it can be never); a rough guide to where more "
            "seeds answer, '-' where a pool has one seed."]
    readings = {"above": "holds", "below": "reversed", "within noise": "within noise"}
    out += _differences(
        f"TP-Dense against the paper's TP-Dense mean (the paper's own noise taken as its std over "
        f"150 episodes): the difference and its {pct} interval.", "here against the paper",
        [(a, f"{a['here']:.2f} against {a['paper']:.2f}", a["verdict"]) for a in against])
    out += _differences(
        f"The paper's ordering, pair by pair: the difference of the means and its {pct} interval; "
        f"\"holds\" when the interval lies above zero.", "pair",
        [(p, f"{p['better']} > {p['worse']}", readings[p["verdict"]]) for p in pairs])
    if result.changes:
        out += _differences(
            "The change (" + ", ".join(f"`{shown_path(p)}`" for p in change) + ") against the "
            f"sources, per task and method: its pool's mean less theirs, and its {pct} interval.",
            "method: sources → change",
            [(c, f"{paper.LABEL.get(c['method'], c['method'])}: {c['base']:.2f} → "
                 f"{c['changed']:.2f}", c["verdict"]) for c in result.changes])
    return out


def _differences(intro, what, items):
    """A table of differences with their intervals: items are (record, label, reading)."""
    if not items:
        return []
    out = ["", intro, "", f"| task | {what} | difference | interval | reading | seeds to tell |",
           "|---|---|---|---|---|---|"]
    for rec, label, reading in items:
        n = rec["seeds_to_tell"]
        tell = "-" if n is None else "never" if n == math.inf else f"{n:,}" if n <= 10000 \
            else "> 10,000"
        out.append(f"| {rec['task']} | {label} | {rec['difference']:+.2f} | {rec['low']:+.2f} to "
                   f"{rec['high']:+.2f} | {reading} | {tell} |")
    return out


def rows_csv(rows):
    import io
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=FIELDS, extrasaction="ignore", lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: ("" if r[k] is None else round(r[k], 6) if isinstance(r[k], float)
                        else r[k]) for k in FIELDS})
    return buf.getvalue()


def plot(rows, path, plt):
    """Each task's pools (mean and interval) beside the paper's means: PATH as PNG and SVG."""
    tasks = list(dict.fromkeys(r["task"] for r in rows))
    fig, axes = plt.subplots(1, len(tasks), figsize=(max(5.0, 3.6 * len(tasks)), 3.4),
                             squeeze=False)
    for ax, task in zip(axes[0], tasks):
        mine = [r for r in rows if r["task"] == task]
        ys = range(len(mine))
        for y, r in zip(ys, mine):
            colour = "C2" if r["arm"] == "change" else "C0" if r["seeds"] > 1 else "C1"
            ax.errorbar(r["mean"], y, xerr=[[r["mean"] - r["low"]], [r["high"] - r["mean"]]],
                        fmt="o", color=colour, capsize=3)
            if r["paper_mean"] is not None:
                ax.plot(r["paper_mean"], y, "x", color="k")
        ax.set_yticks(list(ys))
        ax.set_yticklabels([f"{paper.LABEL.get(r['method'], r['method'])} ({r['seeds']})"
                            + (" changed" if r["arm"] == "change" else "") for r in mine])
        ax.set_title(task, fontsize=9)
        ax.set_xlabel("success count")
        ax.grid(axis="x", alpha=0.3)
    from matplotlib.lines import Line2D
    fig.legend(handles=[Line2D([], [], color="C0", marker="o", label="here, seeds (n)"),
                        Line2D([], [], color="C1", marker="o", label="here, one seed"),
                        *([Line2D([], [], color="C2", marker="o", label="--change")]
                          if any(r["arm"] == "change" for r in rows) else []),
                        Line2D([], [], color="k", marker="x", ls="", label="paper")],
               loc="lower center", ncol=4, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    base = os.path.splitext(path)[0]
    written = []
    for ext in (".png", ".svg"):
        tmp = base + ".tmp" + ext
        fig.savefig(tmp, dpi=120)
        os.replace(tmp, base + ext)
        written.append(base + ext)
    plt.close(fig)
    return written
