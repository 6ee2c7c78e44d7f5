#!/usr/bin/env python3
"""Table and learning curves of one complex task's method runs (scripts/results.sh).

    scripts/results_report.py RESULTS_DIR/TASK [--png FILE]

Reads every METHOD/eval.json (skillbridge eval --json) and METHOD/progress.csv under the task's
directory, prints a markdown table (success count mean +- std over the evaluated episodes, the
budget each method trained for, its training wall time) and writes the learning curves
(per-iteration mean success count of the training episodes against env steps) to
TASK/learning_curves.png, or to --png.
"""
import argparse
import csv
import json
import os
import sys

# tp-dense-long: the tp-dense run resumed with a larger budget (scripts/results.sh extend)
ORDER = ["trpo", "ppo", "no-tp", "tp-task", "tp-sparse", "tp-dense", "tp-dense-long"]
LABEL = {"trpo": "TRPO", "ppo": "PPO", "no-tp": "Without TP", "tp-task": "TP-Task",
         "tp-sparse": "TP-Sparse", "tp-dense": "TP-Dense (ours)",
         "tp-dense-long": "TP-Dense (ours), longer budget"}
REWARD = {"trpo": "dense", "ppo": "dense"}


def read_progress(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def success_column(rows):
    # HRL runs log mean_successes; skill runs (flat baselines) log success_rate per episode end
    for key in ("mean_successes", "mean_success_count", "success_rate"):
        if rows and key in rows[0]:
            return key
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("task_dir")
    ap.add_argument("--png", default=None)
    args = ap.parse_args()
    task = os.path.basename(os.path.normpath(args.task_dir))
    methods = [m for m in ORDER if os.path.isdir(os.path.join(args.task_dir, m))]
    if not methods:
        sys.exit(f"results_report.py: no method directories under {args.task_dir}")

    print(f"| method | reward | success count (mean ± std) | episodes | trained env steps | "
          f"training wall |")
    print("|---|---|---|---|---|---|")
    curves = {}
    no_tp_mean = None
    for m in methods:
        d = os.path.join(args.task_dir, m)
        rows = read_progress(os.path.join(d, "progress.csv"))
        steps = int(rows[-1]["env_steps"]) if rows else 0
        wall = float(rows[-1]["wall_s"]) if rows else 0.0
        col = success_column(rows)
        if rows and col:
            curves[m] = ([int(r["env_steps"]) for r in rows],
                         [float(r[col]) if r[col] not in ("", "nan") else float("nan")
                          for r in rows], col)
        ev_path = os.path.join(d, "eval.json")
        if os.path.exists(ev_path):
            with open(ev_path) as f:
                ev = json.load(f)
            cell = f"**{ev['mean_successes']:.2f} ± {ev.get('std_successes', float('nan')):.2f}**"
            episodes = ev["episodes"]
            if m == "no-tp":
                no_tp_mean = ev["mean_successes"]
        else:
            cell, episodes = "(not evaluated yet)", "-"
        budget = "none (evaluation only)" if m == "no-tp" else f"{steps / 1e6:.2f} M"
        wall_s = "-" if m == "no-tp" else f"{wall / 60:.1f} min"
        print(f"| {LABEL[m]} | {REWARD.get(m, 'sparse')} | {cell} | {episodes} | {budget} | "
              f"{wall_s} |")

    # per-primitive transition statistics of the HRL methods' evaluations
    hrl = [m for m in methods if m.startswith("tp-")]
    evals = {}
    for m in hrl:
        path = os.path.join(args.task_dir, m, "eval.json")
        if os.path.exists(path):
            with open(path) as f:
                evals[m] = json.load(f)
    if evals:
        print("\n| method | transition to | transitions (50 episodes) | success | mean length "
              "(env steps) | final P(s) |")
        print("|---|---|---|---|---|---|")
        fmt = lambda x, spec: "-" if x is None else format(x, spec)
        for m, ev in evals.items():
            for t in ev.get("transitions", []):
                if t["transitions"] == 0:
                    continue
                print(f"| {LABEL[m]} | {t['primitive']} | {t['transitions']} | "
                      f"{fmt(t['success_rate'], '.2f')} | {fmt(t['mean_length'], '.1f')} | "
                      f"{fmt(t['mean_final_proximity'], '.2f')} |")

    if not curves:
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    for m, (x, y, col) in curves.items():
        # a 10-iteration moving average: single iterations hold only a few episodes
        k = 10
        ys = [sum(v for v in y[max(0, i - k + 1):i + 1] if v == v) /
              max(1, sum(1 for v in y[max(0, i - k + 1):i + 1] if v == v)) for i in range(len(y))]
        label = LABEL[m] + (" (episodes with a success)" if col == "success_rate" else "")
        # the extended run repeats tp-dense's first iterations: draw it under, dotted
        style = dict(linestyle=":", zorder=1) if m == "tp-dense-long" else dict(zorder=2)
        ax.plot([v / 1e6 for v in x], ys, label=label, **style)
    if no_tp_mean is not None:
        ax.axhline(no_tp_mean, color="gray", linestyle="--",
                   label="Without TP (evaluation, nothing trained)")
    ax.set_xlabel("env steps (millions)")
    ax.set_ylabel("success count of training episodes")
    ax.set_title(f"{task}: training curves (10-iteration moving average)")
    ax.grid(alpha=0.3)
    ax.legend()
    out = args.png or os.path.join(args.task_dir, "learning_curves.png")
    tmp = out + ".tmp.png"
    fig.tight_layout()
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)
    print(f"\nlearning curves: {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
