"""Figure 6: a 2-D PCA of the primitives' initiation sets with transition trajectories coloured
by the predicted proximity.

Initiation sets: the .sbis files of `skillbridge collect` in the run's skills directory (format:
src/rl/initiation_set.h), read here with numpy. Transitions: evaluation episodes of the HRL run
played by the Python module's `load_run(run, sampled=True)` (transitions sample, as `eval`;
transitions that end before their first env step have no state to draw),
whose step info names who acts next, whether it is a transition and the target's proximity
clip(P(s), 0, 1) at that state (docs/python.md). One panel per target primitive: the PCA is
fitted on the standardised initiation sets of the same observation size (the predictor's input,
the first N entries of the complex observation), every transition to that target projected
onto it.
"""
import os
import struct
import sys
import tomllib
import zlib

import numpy as np

from . import ROOT

PRIM_COLORS = ["tab:red", "tab:green", "tab:orange", "tab:blue", "tab:brown"]


def read_sbis(path):
    """(task, obs_dim, states (N x obs_dim) float32) of an initiation-set file."""
    with open(path, "rb") as f:
        b = f.read()
    if len(b) < 16 or b[:8] != b"SBINIT\r\n":
        raise ValueError(f"{path}: not an initiation-set file")
    if zlib.crc32(b[:-4]) & 0xFFFFFFFF != struct.unpack_from("<I", b, len(b) - 4)[0]:
        raise ValueError(f"{path}: checksum mismatch (truncated or corrupted)")
    pos = 8
    u32 = lambda: struct.unpack_from("<I", b, pos)[0]  # noqa: E731
    version = u32(); pos += 4
    if version != 1:
        raise ValueError(f"{path}: field 'version': value {version}: expected 1")
    n = u32(); pos += 4
    task = b[pos:pos + n].decode(); pos += n
    pos += 4  # task version
    groups = u32(); pos += 4
    for _ in range(groups):
        n = u32(); pos += 4 + n + 4
    obs_dim = u32(); pos += 4
    pos += 16  # portion
    pos += 4  # episodes run
    kept = u32(); pos += 4 + 4 * kept
    count = struct.unpack_from("<Q", b, pos)[0]; pos += 8
    states = np.frombuffer(b, dtype="<f4", count=count * obs_dim, offset=pos)
    return task, obs_dim, states.reshape(count, obs_dim)


def import_module(sb):
    """The skillbridge Python module built next to binary sb (build/python), else this checkout's
    build/python, or an error text. Why the second: a pinned binary (runs/bin/) has no module
    beside it, and Debian's python3 would otherwise import whichever checkout scripts/build.sh
    built last (its .pth file), which resolves a run's relative skills against that checkout."""
    for i, path in enumerate((os.path.join(os.path.dirname(os.path.abspath(sb)), "python"),
                              os.path.join(ROOT, "build", "python"))):
        if os.path.isdir(path) and path not in sys.path:
            sys.path.insert(i, path)
    try:
        import skillbridge
        return skillbridge, None
    except ImportError as e:
        return None, (f"the Python module is not importable ({e}); it is built with the "
                      f"binary when pybind11-dev is installed (docs/python.md)")


def transitions(module, run_dir, episodes, seed):
    """Transitions of `episodes` evaluation episodes: dicts with target, states (T x obs),
    proximity (T) and the hand-over state (where the primitive takes over, or None)."""
    run = module.load_run(run_dir, sampled=True)
    out = []
    for e in range(episodes):
        run.reset(seed + e)
        cur = None
        while True:
            obs, _, term, trunc, info = run.step()
            if info["in_transition"]:
                if cur is None or cur["target"] != info["controller"]:
                    if cur:
                        out.append(cur)
                    cur = {"target": info["controller"], "states": [], "proximity": [],
                           "end": None}
                cur["states"].append(np.array(obs, dtype=float))
                p = info["proximity"]
                cur["proximity"].append(np.nan if p is None else p)
            elif cur is not None:
                cur["end"] = np.array(obs, dtype=float)
                out.append(cur)
                cur = None
            if term or trunc:
                break
        if cur:
            out.append(cur)
    return out


def _pca(sets):
    """Mean, scale and 2 principal axes of the standardised rows of the sets."""
    rows = np.concatenate([s[np.linspace(0, len(s) - 1, min(len(s), 4000)).astype(int)]
                           for s in sets]).astype(float)
    mean, scale = rows.mean(axis=0), rows.std(axis=0)
    scale[scale < 1e-9] = 1.0
    z = (rows - mean) / scale
    _, sv, vt = np.linalg.svd(z, full_matrices=False)
    explained = sv[:2] ** 2 / (sv ** 2).sum()
    return mean, scale, vt[:2].T, explained


def figure6(run_dir, task_spec, out_dir, plt, module, episodes=3, seed=1000, per_panel=6):
    """Writes fig6_pca_<task>.png/svg; returns (paths, note) with note describing what it shows."""
    with open(os.path.join(run_dir, "config.toml"), "rb") as f:
        skills = tomllib.load(f).get("skills")
    # a run names its skills relative to the repository when they lie inside it
    skills = os.path.join(os.environ.get("SKILLBRIDGE_ROOT") or ROOT, skills)
    prims = task_spec["primitives"]
    sets = {}
    for p in prims:
        path = os.path.join(skills, p, "initiation_set.sbis")
        if os.path.exists(path):
            sets[p] = read_sbis(path)[2]
    if not sets:
        return [], "no initiation sets (run `skillbridge collect` on the skills)"
    trans = transitions(module, run_dir, episodes, seed)
    targets = [p for p in prims if p in sets]
    fig, axes = plt.subplots(1, len(targets), figsize=(5.5 * len(targets), 4.8), squeeze=False,
                             constrained_layout=True)
    sc = None
    shown = 0
    for ax, p in zip(axes[0], targets):
        dim = sets[p].shape[1]
        same = [q for q in targets if sets[q].shape[1] == dim]
        mean, scale, axes2, explained = _pca([sets[q] for q in same])
        proj = lambda x: ((np.asarray(x)[..., :dim] - mean) / scale) @ axes2  # noqa: E731
        for q in same:
            s = sets[q]
            pts = proj(s[np.linspace(0, len(s) - 1, min(len(s), 1500)).astype(int)])
            ax.scatter(pts[:, 0], pts[:, 1], s=3, alpha=0.25,
                       color=PRIM_COLORS[prims.index(q) % len(PRIM_COLORS)],
                       label=f"initiation set of {q}")
        mine = [t for t in trans if t["target"] == p][:per_panel]
        for t in mine:
            pts = proj(np.array(t["states"]))
            if t["end"] is not None:
                pts_all = np.vstack([pts, proj(t["end"][None, :])])
            else:
                pts_all = pts
            ax.plot(pts_all[:, 0], pts_all[:, 1], color="k", linewidth=0.8, alpha=0.6)
            sc = ax.scatter(pts[:, 0], pts[:, 1], c=t["proximity"], cmap="viridis", vmin=0,
                            vmax=1, s=22, edgecolors="k", linewidths=0.3, zorder=3)
            ax.scatter(pts[:1, 0], pts[:1, 1], marker="s", s=50, facecolors="none",
                       edgecolors="k", zorder=4)
            if t["end"] is not None:
                ax.scatter(pts_all[-1:, 0], pts_all[-1:, 1], marker="*", s=90, color="k",
                           zorder=4)
        shown += len(mine)
        n_all = sum(1 for t in trans if t["target"] == p)
        ax.set_title(f"transitions to {p}: {len(mine)} of {n_all} shown")
        ax.set_xlabel(f"PC 1 ({100 * explained[0]:.0f} %)")
        ax.set_ylabel(f"PC 2 ({100 * explained[1]:.0f} %)")
        ax.legend(fontsize=7, markerscale=3, loc="best")
    if sc is not None:
        fig.colorbar(sc, ax=axes[0].tolist(), label="predicted proximity P(s)")
    fig.suptitle(f"Figure 6, {task_spec['name']}: initiation sets (PCA of standardised states) "
                 f"and transitions (square: start, star: hand-over)", fontsize=10)
    from .curves import _save
    paths = _save(fig, out_dir, f"fig6_pca_{task_spec['name']}")
    plt.close(fig)
    return paths, (f"{len(trans)} transitions of one env step or more in {episodes} evaluation "
                   f"episodes (seeds {seed}–{seed + episodes - 1}, transitions sampled), "
                   f"{shown} drawn")
