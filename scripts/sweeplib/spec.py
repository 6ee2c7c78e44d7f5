"""A sweep file (TOML, docs/sweeps.md): tasks x methods x seeds and the budget per cell.

Every problem raises SweepError "FILE:LINE: field 'KEY': value V: what is wrong". tomllib
names the line of syntax errors only, so for the checks made here the key's (or the array
element's) line is found by scanning the text.
"""
import os
import re
import reprlib
import subprocess
import tempfile
import tomllib
from dataclasses import dataclass, field

from . import ROOT, SweepError, shown_path
from .tasks import HRL_METHODS, METHODS, load_tasks, skills_dir

_SHOWN = reprlib.Repr()  # how a bad value is shown in an error (bounded depth and length)
_SHOWN.maxstring = _SHOWN.maxother = 80

# key: (meaning, default or REQUIRED)
REQUIRED = object()
KEYS = {
    "name": ("the sweep's name (default: the file's stem)", None),
    "out": ("directory of the cells, relative to the repository root", None),
    "tasks": ("complex tasks (`skillbridge tasks`)", REQUIRED),
    "methods": ("methods: " + " | ".join(METHODS), REQUIRED),
    "seeds": ("training seeds", REQUIRED),
    "steps": ("env steps per cell: one integer, or a table task = steps", REQUIRED),
    "workers": ("W rollout threads per cell", 2),
    "jobs": ("cells at once (0: the cores divided by workers)", 0),
    "eval_episodes": ("evaluation episodes per cell", 50),
    "eval_seed": ("evaluation seed", 1000),
    "checkpoint_every": ("iterations between checkpoints", 25),
    "steps_per_worker": ("env steps per worker per iteration (0: the trainers' 10000)", 0),
    "skills": ("a table robot = skill library (a directory relative to the repository root) "
               "that the cells of that robot's tasks use instead of robots/<robot>/skills", None),
    "set": ("a table key = value of `train --set` overrides for every cell (the one change to "
            "measure: hrl/hrl_config.h keys, task.<key>, or the flat baselines' keys)", None),
    "extends": ("directory of an earlier sweep, relative to the repository root, whose finished "
                "cells at a smaller budget start this sweep's (they go on to this budget as if "
                "trained to it directly)", None),
}


@dataclass(frozen=True)
class Cell:
    task: str
    method: str
    seed: int
    index: int  # position in the grid (tasks, then methods, then seeds)

    @property
    def name(self):
        return f"{self.task}/{self.method}/seed{self.seed}"


@dataclass
class Sweep:
    path: str
    name: str
    out: str
    tasks: list
    methods: list
    seeds: list
    steps: dict  # task -> env steps
    workers: int
    jobs: int
    eval_episodes: int
    eval_seed: int
    checkpoint_every: int
    steps_per_worker: int
    extends: str = None  # absolute directory of the sweep whose cells start this one's
    skills: dict = field(default_factory=dict)  # robot -> absolute skill library directory
    overrides: dict = field(default_factory=dict)  # [set]: key -> value text, in file order
    # [set]: key -> its line in the file; None -> the table's own line
    override_lines: dict = field(default_factory=dict)
    cells: list = field(default_factory=list)

    def set_argv(self):
        """`train --set` arguments of every cell: the sweep's steps_per_worker and [set]."""
        items = ([f"steps_per_worker={self.steps_per_worker}"] if self.steps_per_worker else [])
        items += [f"{k}={v}" for k, v in self.overrides.items()]
        return [a for item in items for a in ("--set", item)]

    def settings(self):
        """What a cell's results depend on (sweep.json; a resumed sweep must match)."""
        settings = {"workers": self.workers, "eval_episodes": self.eval_episodes,
                    "eval_seed": self.eval_seed, "checkpoint_every": self.checkpoint_every,
                    "steps_per_worker": self.steps_per_worker, "steps": dict(self.steps)}
        if self.skills:  # only when set, so that sweeps recorded before the key still resume
            settings["skills"] = {r: shown_path(d) for r, d in sorted(self.skills.items())}
        if self.overrides:  # likewise
            settings["set"] = dict(self.overrides)
        return settings

    def record(self):
        """sweep.json: the grid and its settings, for --status and the report."""
        record = {"name": self.name, "files": [shown_path(self.path)], "tasks": self.tasks,
                  "methods": self.methods, "seeds": self.seeds, **self.settings()}
        if self.extends:  # not a setting: a cell started from it gives the same numbers
            record["extends"] = shown_path(self.extends)
        return record


class _Lines:
    """Finds where a key or an array element sits in the file's text."""

    def __init__(self, path, text):
        self.path = shown_path(path)
        self.lines = text.splitlines()

    def key(self, key, table=None):
        current = None
        pattern = re.compile(r'^\s*(?:"%s"|\'%s\'|%s)\s*=' % ((re.escape(key),) * 3))
        for i, line in enumerate(self.lines, 1):
            header = re.match(r"^\s*\[\s*([^\]]+?)\s*\]", line)
            if header:
                current = header.group(1).strip('"\'')
                if table is None and current == key:
                    return i
                continue
            if current == table and pattern.match(line):
                return i
        return 1

    def element(self, key, value):
        """The line of `value` inside the array of `key` (the key's line if not found)."""
        start = self.key(key)
        token = (re.compile(r'["\']%s["\']' % re.escape(value)) if isinstance(value, str)
                 else re.compile(r"(?<![\w.-])%s(?![\w.])" % re.escape(str(value))))
        depth = 0
        for i in range(start - 1, len(self.lines)):
            line = self.lines[i].split("#", 1)[0]
            part = line.split("=", 1)[1] if i == start - 1 and "=" in line else line
            if token.search(part):
                return i + 1
            depth += part.count("[") - part.count("]")
            if depth <= 0 and i > start - 1:
                break
        return start

    def fail(self, line, key, value, problem):
        # reprlib bounds the depth and length shown: a value nested thousands deep would
        # otherwise exceed Python's recursion limit inside repr() (found by tests/fuzz)
        shown = f" value {_SHOWN.repr(value)}:" if value is not None else ""
        raise SweepError(f"{self.path}:{line}: field '{key}':{shown} {problem}")


def _int(lines, key, value, minimum, line=None):
    if isinstance(value, bool) or not isinstance(value, int):
        lines.fail(line or lines.key(key), key, value, "expected an integer")
    if value < minimum:
        lines.fail(line or lines.key(key), key, value, f"must be at least {minimum}")
    return value


def _names(lines, key, value, known, what, others=()):
    if not isinstance(value, list) or not value:
        lines.fail(lines.key(key), key, value, f"expected a non-empty array of {what}")
    seen = set()
    for v in value:
        line = lines.element(key, v)
        if not isinstance(v, str):
            lines.fail(line, key, v, f"expected a string ({what})")
        if v in others:
            lines.fail(line, key, v, f"{others[v]}; the {what}: {', '.join(known)}")
        if v not in known:
            lines.fail(line, key, v, f"unknown; known {what}: {', '.join(known)}")
        if v in seen:
            lines.fail(line, key, v, "listed twice")
        seen.add(v)
    return list(value)


def load(path, sb, out=None):
    """Parses and checks the sweep file at path against the tasks of binary sb."""
    try:
        with open(path, "rb") as f:
            raw = f.read()
    except OSError as e:
        raise SweepError(f"{path}: cannot read: {e.strerror}") from e
    text = raw.decode("utf-8", errors="replace")
    lines = _Lines(path, text)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        m = re.search(r"\(at line (\d+), column (\d+)\)", str(e))
        where = f":{m.group(1)}" if m else ""
        raise SweepError(f"{lines.path}{where}: TOML syntax: {e}") from e
    except RecursionError as e:  # tomllib recurses per level of nested arrays and tables
        raise SweepError(f"{lines.path}: TOML syntax: arrays or tables nested too deeply") from e
    except ValueError as e:  # e.g. an integer over Python's 4300-digit conversion limit
        raise SweepError(f"{lines.path}: a value tomllib cannot convert: {e}") from e

    for key, value in data.items():
        if key not in KEYS:
            lines.fail(lines.key(key), key, None,
                       f"unknown key; the keys are: {', '.join(KEYS)} (docs/sweeps.md)")
    for key, (_, default) in KEYS.items():
        if default is REQUIRED and key not in data:
            raise SweepError(f"{lines.path}: field '{key}': missing ({KEYS[key][0]})")

    all_tasks = load_tasks(sb)
    complex_tasks = [n for n, t in all_tasks.items() if t.get("complex")]
    primitives = {n: "a primitive, not a complex task" for n in all_tasks if n not in complex_tasks}
    tasks = _names(lines, "tasks", data["tasks"], complex_tasks, "complex tasks", primitives)
    methods = _names(lines, "methods", data["methods"], METHODS, "methods")
    seeds = data["seeds"]
    if not isinstance(seeds, list) or not seeds:
        lines.fail(lines.key("seeds"), "seeds", seeds, "expected a non-empty array of integers")
    for s in seeds:
        _int(lines, "seeds", s, 0, lines.element("seeds", s))
        if seeds.count(s) > 1:
            lines.fail(lines.element("seeds", s), "seeds", s, "listed twice")

    steps = data["steps"]
    if isinstance(steps, dict):
        for t, n in steps.items():
            line = lines.key(t, table="steps")
            if t not in tasks:
                lines.fail(line, f"steps.{t}", None,
                           f"not a task of this sweep ({', '.join(tasks)})")
            _int(lines, f"steps.{t}", n, 1, line)
        for t in tasks:
            if t not in steps:
                raise SweepError(f"{lines.path}:{lines.key('steps')}: field 'steps': "
                                 f"no budget for task '{t}'")
        budget = {t: steps[t] for t in tasks}
    else:
        _int(lines, "steps", steps, 1)
        budget = {t: steps for t in tasks}

    opt = {}
    minimum = {"workers": 1, "jobs": 0, "eval_episodes": 1, "eval_seed": 0,
               "checkpoint_every": 1, "steps_per_worker": 0}
    for key, low in minimum.items():
        opt[key] = _int(lines, key, data[key], low) if key in data else KEYS[key][1]

    name = data.get("name", os.path.splitext(os.path.basename(path))[0])
    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9._-]*", name):
        lines.fail(lines.key("name"), "name", name, "expected letters, digits, '.', '_' or '-'")
    out_dir = out or data.get("out") or os.path.join("runs", "sweeps", name)
    if not isinstance(out_dir, str):
        lines.fail(lines.key("out"), "out", out_dir, "expected a path")
    out_dir = os.path.abspath(out_dir) if out else os.path.join(ROOT, out_dir)

    extends = data.get("extends")
    if extends is not None:
        if not isinstance(extends, str) or not extends:
            lines.fail(lines.key("extends"), "extends", extends, "expected a sweep's directory")
        extends = os.path.join(ROOT, extends)
        if os.path.realpath(extends) == os.path.realpath(out_dir):
            lines.fail(lines.key("extends"), "extends", data["extends"],
                       "is this sweep's own directory")

    libraries = {}
    if "skills" in data:
        table = data["skills"]
        if not isinstance(table, dict) or not table:
            lines.fail(lines.key("skills"), "skills", table,
                       "expected a table robot = directory, e.g. [skills] walker2d = \"...\"")
        robots = sorted({all_tasks[t]["robot"] for t in tasks})
        for robot, folder in table.items():
            line = lines.key(robot, table="skills")
            if robot not in robots:
                lines.fail(line, f"skills.{robot}", None,
                           f"not a robot of this sweep's tasks ({', '.join(robots)})")
            if not isinstance(folder, str) or not folder:
                lines.fail(line, f"skills.{robot}", folder, "expected a directory")
            where = os.path.join(ROOT, folder)
            if not os.path.isdir(where):
                lines.fail(line, f"skills.{robot}", folder,
                           "no such directory (relative to the repository root)")
            libraries[robot] = os.path.normpath(where)

    overrides, override_lines = _overrides(lines, data["set"]) if "set" in data else ({}, {})

    sweep = Sweep(path=path, name=name, out=out_dir, tasks=tasks, methods=methods,
                  seeds=list(seeds), steps=budget, extends=extends, skills=libraries,
                  overrides=overrides, override_lines=override_lines, **opt)
    i = 0
    for t in tasks:
        for m in methods:
            for s in seeds:
                sweep.cells.append(Cell(t, m, s, i))
                i += 1
    return sweep


# [set] keys that the sweep's own keys and budget decide
_SWEEP_OWNS = {"steps_per_worker": "the sweep's key steps_per_worker",
               "max_iters": "the sweep's steps", "max_env_steps": "the sweep's steps",
               "save_every": "the sweep's key checkpoint_every"}


def _flatten(table):
    """TOML's dotted keys (proximity.learning_rate = ...) as nested tables, back to dotted
    names, in file order (a stack, not recursion: the nesting has no bound of its own)."""
    stack = [("", iter(table.items()))]
    while stack:
        prefix, items = stack[-1]
        item = next(items, None)
        if item is None:
            stack.pop()
        elif isinstance(item[1], dict):
            stack.append((f"{prefix}{item[0]}.", iter(item[1].items())))
        else:
            yield f"{prefix}{item[0]}", item[1]


def _overrides(lines, table):
    """[set]: ({key: value as `--set` text}, {key: line, None: the table's line}), each problem
    named at its line."""
    if not isinstance(table, dict) or not table:
        lines.fail(lines.key("set"), "set", table,
                   "expected a table key = value, e.g. [set] proximity.learning_rate = 3e-4")
    out, where = {}, {None: lines.key("set")}
    for key, value in _flatten(table):
        line = where[key] = lines.key(key, table="set")
        if key in _SWEEP_OWNS:
            lines.fail(line, f"set.{key}", value, f"set by {_SWEEP_OWNS[key]}, not by [set]")
        if isinstance(value, bool):
            text = "true" if value else "false"
        elif isinstance(value, (int, float)):
            text = repr(value)
        elif isinstance(value, str) and value and not any(c in value for c in ",= \t\n"):
            text = value
        else:
            lines.fail(line, f"set.{key}", value,
                       "expected a number, true/false, or a string without spaces, ',' or '='")
        out[key] = text
    return out, where


def check_overrides(sweep, sb):
    """Asks the binary whether every (task, method) of the grid accepts the [set] overrides:
    `train --max-iterations 0` in a scratch directory, which refuses an unknown key or value
    before it trains. A refusal is a SweepError at the key's line; anything else (a primitive
    not trained, say) is left for the cell to report."""
    if not sweep.overrides:
        return
    specs = load_tasks(sb)
    with tempfile.TemporaryDirectory(prefix="sweep-set-") as scratch:
        for task in sweep.tasks:
            for method in sweep.methods:
                run = os.path.join(scratch, f"{task}-{method}")
                argv = [os.path.abspath(sb), "train", "--task", task, "--method", method,
                        "--steps", "1", "--workers", "1", "--run", run, "--max-iterations", "0",
                        "--quiet"]
                if method in HRL_METHODS and sweep.skills:
                    argv += ["--skills", skills_dir(specs[task], sweep.skills)]
                res = subprocess.run(argv + sweep.set_argv(), capture_output=True, text=True,
                                     cwd=ROOT)
                message = res.stderr.strip().splitlines()[-1] if res.stderr.strip() else ""
                m = re.search(r"field '([^']+)'", message)
                key = m.group(1) if m and m.group(1) in sweep.overrides else None
                # "--set: field ..." (an unknown key or a value that does not parse) or
                # "config: field '<a [set] key>' ..." (a value out of its range)
                if res.returncode != 0 and ("--set" in message or key is not None):
                    field_name = "set" + (f".{key}" if key else "")
                    detail = message.split("error: ", 1)[-1]
                    raise SweepError(f"{shown_path(sweep.path)}:{sweep.override_lines[key]}: "
                                     f"field '{field_name}': refused by `train --task {task} "
                                     f"--method {method}`: "
                                     f"{detail}")


def parse_shard(text):
    """'i/n' (1 <= i <= n) -> (i, n); SweepError otherwise."""
    m = re.fullmatch(r"\s*(\d+)\s*/\s*(\d+)\s*", text or "")
    if not m:
        raise SweepError(f"--shard: value {text!r}: expected i/n, e.g. 1/2")
    i, n = int(m.group(1)), int(m.group(2))
    if n < 1 or not 1 <= i <= n:
        raise SweepError(f"--shard: value {text!r}: out of range (i must be 1..n, n >= 1)")
    return i, n


def shard(cells, i, n):
    """The cells of shard i of n: every n-th cell of the grid, starting at the i-th, so that
    the n shards partition the grid and each gets a mix of tasks and methods."""
    return [c for c in cells if c.index % n == i - 1]


def check_shard(sweep, i, n):
    """SweepError when shard i/n of the sweep's grid would be empty (n above the cell count)."""
    if n > len(sweep.cells):
        raise SweepError(f"{shown_path(sweep.path)}: --shard {i}/{n}: the grid has "
                         f"{len(sweep.cells)} cells, so at most {len(sweep.cells)} shards")
