#!/usr/bin/env python3
"""Writes a skill's reached.json, or not_reached.json for one installed below its criterion
(docs/learning_results.md): how it was trained and how it did.

Usage: skill_reached.py OUT RUN_DIR TASK TASK_VERSION ALGO SEED SETTINGS INIT_FROM COMMAND \
           EVAL_JSON EVAL_DET_JSON [EVAL_CONFIRM_JSON]
Paths are written relative to the repository; eval JSON loses its machine-specific checkpoint path.
"""
import json
import os
import subprocess
import sys

from sweeplib.machine import cpu_model, memory_gib


def repo_relative(path, root):
    if not path or path == "-":
        return None
    return os.path.relpath(os.path.abspath(path), root)


def machine():
    return {"cpu": cpu_model(), "cores": os.cpu_count(), "memory_gib": memory_gib()}


def commit(root):
    """The commit the training binary was built from: SB_BINARY named skillbridge-<commit> (the
    pinned binaries of runs/bin/), else the repository's HEAD and whether its tree was clean."""
    binary = os.environ.get("SB_BINARY", "")
    name = os.path.basename(binary)
    if name.startswith("skillbridge-"):
        return name[len("skillbridge-"):], True, repo_relative(binary, root)

    def git(*args):
        return subprocess.run(["git", "-C", root, *args], capture_output=True, text=True).stdout.strip()
    return (git("rev-parse", "HEAD"), git("status", "--porcelain", "--untracked-files=no") == "",
            repo_relative(binary, root) if binary else None)


def config_value(path, key):
    """A top-level `key = value` of a run's config.toml, or None. Read line by line, not with
    tomllib: the trainer writes `task = "..."` beside `task.<key> = ...` lines, which TOML
    refuses (a key cannot be both a value and a table)."""
    with open(path) as f:
        for line in f:
            name, eq, value = line.partition("=")
            if eq and name.strip() == key:
                return value.split("#", 1)[0].strip().strip('"')
    return None


def last_progress_row(run_dir):
    with open(os.path.join(run_dir, "progress.csv")) as f:
        header = f.readline().strip().split(",")
        rows = f.readlines()
    return dict(zip(header, rows[-1].strip().split(","))) if rows else None


def training_chain(run_dir, root):
    """The runs this one grew from by warm starts (config.toml's init_from, followed back while it
    names a checkpoint in a run directory with a progress.csv), oldest first, then this run:
    each with its env steps and training wall-clock, so that a skill trained in stages states
    its whole budget. A stage's figures are its run directory's as they stand at the install."""
    chain, seen, here = [], set(), os.path.abspath(run_dir)
    while here not in seen:
        seen.add(here)
        row = last_progress_row(here)
        if row is None:
            break
        config = os.path.join(here, "config.toml")
        init = config_value(config, "init_from") if os.path.exists(config) else None
        init_path = os.path.join(root, init) if init else None
        chain.insert(0, {"run": repo_relative(here, root), "init_from": repo_relative(init_path, root),
                         "env_steps": int(row["env_steps"]), "train_wall_s": float(row["wall_s"])})
        if not init_path or not os.path.exists(os.path.join(os.path.dirname(init_path), "progress.csv")):
            break
        here = os.path.dirname(init_path)
    return chain


def evaluation(text):
    e = json.loads(text)
    e.pop("checkpoint", None)
    return e


def main():
    (out, run_dir, task, version, algo, seed, settings, init_from, command, ev, ev_det) = sys.argv[1:12]
    ev_confirm = sys.argv[12] if len(sys.argv) > 12 else ""
    root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
    row = last_progress_row(run_dir)
    sha, clean, binary = commit(root)
    doc = {
        "reached": not os.path.basename(out).startswith("not_reached"),
        "task": task,
        "task_version": int(version),
        "algorithm": algo,
        "seed": int(seed),
        "settings": settings if settings not in ("", "-") else None,
        "init_from": repo_relative(init_from, root),
        "command": command,
        "commit": sha,
        "tree_clean": clean,
        "binary": binary,
        "env_steps": int(row["env_steps"]),
        "iterations": int(row["iteration"]),
        "train_wall_s": float(row["wall_s"]),
        "machine": machine(),
        "criterion": "success_rate >= 0.9 over 100 fresh episodes, sampled actions, "
                     "with the training's randomisation (pushes, noise)",
        "evaluation": evaluation(ev),
        "evaluation_deterministic": evaluation(ev_det),
    }
    # train-skill --init-logstd: the warm start's log sigma, as the run's config.toml records it
    init_logstd = config_value(os.path.join(run_dir, "config.toml"), "init_logstd")
    if init_logstd is not None:
        doc["init_logstd"] = float(init_logstd)
    chain = training_chain(run_dir, root)
    if len(chain) > 1:
        # the earlier stages' budget belongs to this skill too (issue 13's 60 minutes per skill)
        doc["training_chain"] = chain
        doc["chain_env_steps"] = sum(c["env_steps"] for c in chain)
        doc["chain_train_wall_s"] = round(sum(c["train_wall_s"] for c in chain), 3)
    if ev_confirm:
        # the second, larger draw (other episodes) that a pass of the 100 must also pass
        doc["evaluation_confirm"] = evaluation(ev_confirm)
    tmp = out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(doc, f, indent=2)
        f.write("\n")
    os.replace(tmp, out)


if __name__ == "__main__":
    main()
