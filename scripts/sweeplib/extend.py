"""A sweep that extends an earlier one (`extends`, docs/sweeps.md): a cell starts from the same
cell of that sweep when it finished at a budget no larger than this one's, on the same workers,
steps per worker and skills. The trainers have no schedule over the budget (the learning-rate
decay, off by default and in every sweep, is refused) and a resume continues bit for bit, so
the cell ends as if trained to this budget directly; the extension only saves the compute
already spent. Without a usable earlier cell it trains from the start.
"""
import os
import shutil

from . import shown_path
from . import cells as C
from . import skills as K


def earlier_cell(sweep, cell, skills):
    """(directory, cell.json) of the earlier sweep's cell that can start this one, or
    (None, why not)."""
    src = C.cell_dir(sweep.extends, cell)
    shown = shown_path(src)
    if not os.path.exists(os.path.join(src, "eval.json")):
        return None, f"{shown} is not finished"
    if not os.path.exists(os.path.join(src, "run", "latest.sbck")):
        return None, f"{shown}/run has no checkpoint"
    settings = C.read_json(os.path.join(sweep.extends, "sweep.json")) or {}
    for key in ("workers", "steps_per_worker"):
        if settings.get(key) != getattr(sweep, key):
            return None, (f"{shown_path(sweep.extends)}/sweep.json: {key} {settings.get(key)} "
                          f"against this sweep's {getattr(sweep, key)}")
    if settings.get("set", {}) != sweep.overrides:
        return None, (f"{shown_path(sweep.extends)}/sweep.json: set {settings.get('set', {})} "
                      f"against this sweep's {sweep.overrides}")
    # the one schedule over the budget there is: a learning rate decayed to zero at its end
    config = os.path.join(src, "run", "config.toml")
    if not os.path.exists(config):
        return None, f"{shown}/run has no config.toml"
    with open(config) as f:
        if any(line.replace(" ", "").startswith("ppo.lr_decay=true") for line in f):
            return None, f"{shown}/run/config.toml: ppo.lr_decay = true ties the run to its budget"
    meta = C.read_json(os.path.join(src, "cell.json")) or {}
    budget = sweep.steps[cell.task]
    done = C.env_steps(os.path.join(src, "run"))
    if done > budget:
        return None, f"{shown} ran {done} env steps, more than this budget ({budget})"
    if "skills" not in meta:
        return None, f"{shown}/cell.json records no skills"
    changed = K.differences(meta["skills"], skills)
    if changed:
        return None, f"{shown} ran on other skills: " + "; ".join(changed)
    return src, meta


def copy_run(src, run):
    """Copies the earlier cell's run directory to run, whole or not at all."""
    partial = run + ".extending"
    shutil.rmtree(partial, ignore_errors=True)
    shutil.copytree(os.path.join(src, "run"), partial)
    os.replace(partial, run)


def started_meta(src, src_meta):
    """This cell's cell.json as it starts from the earlier cell: its training wall-clock and
    calls carry over, so that the compute recorded is the whole budget's."""
    return {"train_wall_s": src_meta.get("train_wall_s", 0.0),
            "train_calls": src_meta.get("train_calls", 0),
            "skills": src_meta["skills"],
            "skills_recorded_at": src_meta.get("skills_recorded_at", "start"),
            "extends": {"cell": shown_path(src), "env_steps": C.env_steps(os.path.join(src, "run")),
                        "train_wall_s": src_meta.get("train_wall_s", 0.0)}}


def start_finder(sweep, specs):
    """cell -> the earlier run directory the cell would start from now, or None: what
    `--status` shows for a pending cell (specs: the binary's tasks by name)."""
    def find(cell):
        if not sweep.extends:
            return None
        src, _ = earlier_cell(sweep, cell, K.identify(specs[cell.task], cell.method, sweep.skills))
        return os.path.join(src, "run") if src else None
    return find
