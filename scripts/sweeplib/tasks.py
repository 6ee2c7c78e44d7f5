"""The tasks the binary knows (`skillbridge tasks --json`) and where their primitives live."""
import json
import os
import subprocess

from . import ROOT, SweepError

# `skillbridge train --method` (src/cli/cmd_train.cc); the paper's six, in its tables' row order
METHODS = ["trpo", "ppo", "no-tp", "tp-task", "tp-sparse", "tp-dense"]
# the methods that run the task's primitives (and so need them trained)
HRL_METHODS = {"no-tp", "tp-task", "tp-sparse", "tp-dense"}

_cache = {}


def load_tasks(sb):
    """{name: spec dict} of every task of the binary sb (cached per binary)."""
    if sb in _cache:
        return _cache[sb]
    if not os.path.exists(sb):
        raise SweepError(f"{sb}: no skillbridge binary (build it, or set SB=path)")
    try:
        out = subprocess.run([sb, "tasks", "--json"], check=True, capture_output=True,
                             text=True).stdout
    except subprocess.CalledProcessError as e:
        raise SweepError(f"{sb} tasks --json failed with exit code {e.returncode}: "
                         f"{e.stderr.strip()}") from e
    _cache[sb] = {t["name"]: t for t in json.loads(out)}
    return _cache[sb]


def skills_dir(spec, libraries=None):
    """The skill library of a task's robot: the sweep's `skills` entry for it (libraries, robot
    -> absolute directory), else robots/<robot>/skills (the binary's default for --skills)."""
    if libraries and spec["robot"] in libraries:
        return libraries[spec["robot"]]
    return os.path.join(ROOT, "robots", spec["robot"], "skills")


def missing_primitives(spec, method, libraries=None):
    """The primitives of the task that method needs and that have no trained skill directory
    (<library>/<primitive>/latest.sbck); empty when nothing is missing."""
    if method not in HRL_METHODS:
        return []
    d = skills_dir(spec, libraries)
    return [p for p in spec.get("primitives", [])
            if not os.path.exists(os.path.join(d, p, "latest.sbck"))]
