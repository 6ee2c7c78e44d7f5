"""Figures 4 and 5 from the cells' progress.csv files.

Figure 4: the training episodes' success count per iteration (column mean_successes, both in
HRL and flat runs) against env steps, one line per method: the mean over seeds of each seed's
moving average, interpolated onto common env steps, shaded ± one std over seeds (with two or
more seeds). Without TP trains nothing: its evaluation is a dashed line.

Figure 5: per target primitive, the transitions' mean length (env steps, column
`<primitive>/transition_length`) and mean summed proximity reward
(`<primitive>/proximity_reward`,
tp-dense and tp-sparse; tp-task's column holds its task reward and is left out), same averaging.
"""
import os

import numpy as np

from . import cells as C
from . import paper

COLOR = {"tp-dense": "tab:blue", "trpo": "tab:purple", "ppo": "m", "tp-task": "tab:green",
         "tp-sparse": "goldenrod", "no-tp": "gray"}


def _smooth(y, k):
    """Trailing moving average of k points that skips NaNs (NaN where the window has none)."""
    out = np.full(len(y), np.nan)
    for i in range(len(y)):
        w = y[max(0, i - k + 1):i + 1]
        w = w[~np.isnan(w)]
        if len(w):
            out[i] = w.mean()
    return out


def _column(rows, key):
    xs, ys = [], []
    for r in rows:
        try:
            xs.append(float(r["env_steps"]))
            v = r.get(key, "")
            ys.append(float(v) if v not in ("", None) else np.nan)
        except (KeyError, ValueError):
            continue
    return np.array(xs), np.array(ys)


def seed_band(runs, key):
    """(x, mean, std, seeds) over the runs (lists of progress rows), or None."""
    curves = []
    for rows in runs:
        x, y = _column(rows, key)
        if len(x) < 1 or np.all(np.isnan(y)):
            continue
        k = max(1, min(10, len(y) // 5))
        y = _smooth(y, k)
        ok = ~np.isnan(y)
        curves.append((x[ok], y[ok]))
    if not curves:
        return None
    lo = max(c[0][0] for c in curves)
    hi = min(c[0][-1] for c in curves)
    if hi <= lo:
        grid = np.array([hi])
    else:
        grid = np.linspace(lo, hi, 200)
    ys = np.array([np.interp(grid, x, y) for x, y in curves])
    return grid, ys.mean(axis=0), ys.std(axis=0), len(curves)


def _runs(data, task, method):
    return [C.read_progress(os.path.join(v["dir"], "run")) for c, v in sorted(
        data.items(), key=lambda kv: kv[0].seed) if c.task == task and c.method == method
        and os.path.exists(os.path.join(v["dir"], "run", "progress.csv"))]


def _units(data):
    """(divisor, axis label) for env steps: millions from 100 k on, else thousands."""
    top = max((C.env_steps(os.path.join(v["dir"], "run")) for v in data.values()), default=0)
    return (1e6, "env steps (millions)") if top >= 1e5 else (1e3, "env steps (thousands)")


def _plot_band(ax, band, label, color, div):
    x, mean, std, n = band
    ax.plot(x / div, mean, color=color, label=f"{label} ({n} seed{'s' if n > 1 else ''})")
    if n > 1:
        ax.fill_between(x / div, mean - std, mean + std, color=color, alpha=0.2, linewidth=0)


def _save(fig, out_dir, stem):
    paths = []
    for ext in ("png", "svg"):
        path = os.path.join(out_dir, f"{stem}.{ext}")
        tmp = f"{path}.tmp.{os.getpid()}.{ext}"
        fig.savefig(tmp, dpi=110)
        os.replace(tmp, path)
        paths.append(path)
    return paths


def figure4(rec, data, out_dir, plt):
    tasks = [t for t in rec["tasks"]
             if any(_runs(data, t, m) for m in rec["methods"] if m != "no-tp")
             or any(v["eval"] for c, v in data.items() if c.task == t)]
    if not tasks:
        return []
    div, xlabel = _units(data)
    fig, axes = plt.subplots(1, len(tasks), figsize=(5.5 * len(tasks), 4.2), squeeze=False)
    for ax, t in zip(axes[0], tasks):
        for m, label, _ in paper.ROWS:
            if m not in rec["methods"]:
                continue
            if m == "no-tp":
                evals = [v["eval"] for c, v in data.items() if c.task == t and c.method == m
                         and v["eval"]]
                if evals:
                    mean = sum(e["mean_successes"] for e in evals) / len(evals)
                    ax.axhline(mean, color=COLOR[m], linestyle="--",
                               label=f"{label} (evaluation; nothing trained)")
                continue
            band = seed_band(_runs(data, t, m), "mean_successes")
            if band:
                _plot_band(ax, band, label, COLOR[m], div)
        ax.set_title(t)
        ax.set_xlabel(xlabel)
        ax.set_ylabel("success count (training episodes)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Figure 4: success count in training, mean over seeds (± 1 std)", fontsize=10)
    fig.tight_layout()
    paths = _save(fig, out_dir, "fig4_success")
    plt.close(fig)
    return paths


def _primitives(rows):
    return [k[:-len("/transition_length")] for k in (rows[0] if rows else {})
            if k.endswith("/transition_length")]


def figure5(rec, data, out_dir, plt):
    """One figure per task with HRL runs; returns the paths written."""
    paths = []
    hrl = [m for m in ("tp-dense", "tp-sparse", "tp-task") if m in rec["methods"]]
    div, xlabel = _units(data)
    for t in rec["tasks"]:
        runs = {m: _runs(data, t, m) for m in hrl}
        runs = {m: r for m, r in runs.items() if r and r[0]}
        if not runs:
            continue
        prims = _primitives(next(iter(runs.values()))[0])
        fig, axes = plt.subplots(2, len(prims), figsize=(4.5 * len(prims), 6.5), squeeze=False)
        for j, p in enumerate(prims):
            for m, r in runs.items():
                band = seed_band(r, f"{p}/transition_length")
                if band:
                    _plot_band(axes[0][j], band, paper.LABEL[m], COLOR[m], div)
                if m != "tp-task":
                    band = seed_band(r, f"{p}/proximity_reward")
                    if band:
                        _plot_band(axes[1][j], band, paper.LABEL[m], COLOR[m], div)
            axes[0][j].set_title(f"transitions to {p}")
            axes[0][j].set_ylabel("mean transition length (env steps)")
            axes[1][j].set_ylabel("mean proximity reward per transition")
            for i in (0, 1):
                axes[i][j].set_xlabel(xlabel)
                axes[i][j].grid(alpha=0.3)
                if axes[i][j].lines:
                    axes[i][j].legend(fontsize=8)
        fig.suptitle(f"Figure 5, {t}: transition length and proximity reward in training",
                     fontsize=10)
        fig.tight_layout()
        paths += _save(fig, out_dir, f"fig5_transitions_{t}")
        plt.close(fig)
    return paths
