#!/usr/bin/python3
"""Learning curve of one `skillbridge train` run (transition policies), as PNG and SVG.

    scripts/plot_learning_curve.py RUN_DIR --out FILE_STEM [--baseline EVAL_JSON] [--title T]

Reads RUN_DIR/progress.csv (src/rl/hrl_log.cc's columns) and draws two panels against env
steps: the training episodes' success count (mean, shaded +- std), with an optional horizontal
line for a baseline's evaluation (`skillbridge eval --json`, e.g. the primitives without
transition policies); and, per transition policy, the share of its transitions labelled success
(the skill it leads into then succeeds). Writes FILE_STEM.png and FILE_STEM.svg atomically.
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"plot_learning_curve.py: cannot read {path}: {e.strerror}")
    if not rows:
        sys.exit(f"plot_learning_curve.py: {path} has no iterations yet")
    for key in ("env_steps", "mean_successes", "std_successes"):
        if key not in rows[0]:
            sys.exit(f"plot_learning_curve.py: {path} has no column '{key}' "
                     "(is it a `skillbridge train` run?)")
    return rows


def number(row, key, path, line):
    try:
        return float(row[key])
    except (TypeError, ValueError):
        sys.exit(f"plot_learning_curve.py: {path}:{line}: column '{key}' is not a number: "
                 f"{row.get(key)!r}")


def save_atomically(fig, stem):
    for ext in ("png", "svg"):
        final = f"{stem}.{ext}"
        tmp = f"{final}.tmp"
        fig.savefig(tmp, format=ext, dpi=120, bbox_inches="tight")
        os.replace(tmp, final)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("--out", required=True, help="output path without extension")
    ap.add_argument("--baseline", help="eval JSON drawn as a horizontal line")
    ap.add_argument("--baseline-label", default="without transition policies")
    ap.add_argument("--title", default=None)
    args = ap.parse_args()

    path = os.path.join(args.run_dir, "progress.csv")
    rows = read_rows(path)
    steps = [number(r, "env_steps", path, i + 2) / 1e6 for i, r in enumerate(rows)]
    mean = [number(r, "mean_successes", path, i + 2) for i, r in enumerate(rows)]
    std = [number(r, "std_successes", path, i + 2) for i, r in enumerate(rows)]
    primitives = sorted({k.split("/")[0] for k in rows[0] if k.endswith("/transition_success_rate")})

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6), sharex=True,
                                      gridspec_kw={"height_ratios": [3, 2]})
    top.plot(steps, mean, color="C1", label="with transition policies (training episodes)")
    top.fill_between(steps, [m - s for m, s in zip(mean, std)],
                     [m + s for m, s in zip(mean, std)], color="C1", alpha=0.2)
    if args.baseline:
        try:
            with open(args.baseline) as f:
                base = json.load(f)["mean_successes"]
        except (OSError, ValueError, KeyError) as e:
            sys.exit(f"plot_learning_curve.py: {args.baseline}: no eval JSON with "
                     f"'mean_successes' ({e})")
        top.axhline(base, color="C0", linestyle="--", label=f"{args.baseline_label} (evaluation)")
    top.set_ylabel("success count per episode")
    top.set_title(args.title or os.path.basename(os.path.normpath(args.run_dir)))
    top.grid(alpha=0.3)
    top.legend(loc="upper left", fontsize=8)
    for i, p in enumerate(primitives):
        col = f"{p}/transition_success_rate"
        ys = [number(r, col, path, j + 2) for j, r in enumerate(rows)]
        bottom.plot(steps, ys, color=f"C{i + 2}", label=f"transition to {p}")
    bottom.set_ylabel("transitions\nlabelled success")
    bottom.set_xlabel("env steps (millions)")
    bottom.set_ylim(-0.05, 1.05)
    bottom.grid(alpha=0.3)
    if primitives:
        bottom.legend(loc="lower right", fontsize=8)
    save_atomically(fig, args.out)


if __name__ == "__main__":
    main()
