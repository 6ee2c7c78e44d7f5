"""The report's Markdown: success-count tables laid out like the paper's Tables 1 and 2, the
compute of every cell, the transitions of the evaluations, and the cells that are missing."""
import math
import os

from . import cells as C
from . import paper
from . import skills as K
from .spec import Cell
from .tasks import HRL_METHODS


def load_record(d):
    """sweep.json of a sweep directory; without one, the grid found in its subdirectories."""
    rec = C.read_json(os.path.join(d, "sweep.json"))
    if rec:
        return rec
    tasks, methods, seeds = [], [], []
    for t in sorted(os.listdir(d)) if os.path.isdir(d) else []:
        if not os.path.isdir(os.path.join(d, t)):
            continue
        for m in sorted(os.listdir(os.path.join(d, t))):
            for s in sorted(os.listdir(os.path.join(d, t, m))):
                if s.startswith("seed") and s[4:].isdigit():
                    tasks += [t] if t not in tasks else []
                    methods += [m] if m not in methods else []
                    seeds += [int(s[4:])] if int(s[4:]) not in seeds else []
    return {"name": os.path.basename(os.path.normpath(d)), "tasks": tasks, "methods": methods,
            "seeds": sorted(seeds), "steps": {}}


def grid(rec):
    out, i = [], 0
    for t in rec["tasks"]:
        for m in rec["methods"]:
            for s in rec["seeds"]:
                out.append(Cell(t, m, s, i))
                i += 1
    return out


def gather(d, rec):
    """{cell: {eval, meta, state, reason, dir}} for the grid of rec."""
    data = {}
    for c in grid(rec):
        cd = C.cell_dir(d, c)
        data[c] = {"dir": cd, "eval": C.read_json(os.path.join(cd, "eval.json")),
                   "meta": C.read_json(os.path.join(cd, "cell.json")) or {},
                   "state": C.state(cd) if os.path.isdir(cd) else "pending",
                   "reason": (C.read_json(os.path.join(cd, "failed.json")) or {}).get("reason")}
    return data


def pooled(evals):
    """Success count mean and std (population, as eval's) over the episodes of all seeds:
    (mean, std, episodes, seeds), or None."""
    evals = [e for e in evals if e]
    if not evals:
        return None
    n = sum(e["episodes"] for e in evals)
    mean = sum(e["episodes"] * e["mean_successes"] for e in evals) / n
    second = sum(e["episodes"] * (e.get("std_successes", 0.0) ** 2 + e["mean_successes"] ** 2)
                 for e in evals) / n
    return mean, math.sqrt(max(second - mean * mean, 0.0)), n, len(evals)


def _methods(rec):
    """The sweep's methods in the order of the paper's table rows."""
    return [m for m, _, _ in paper.ROWS if m in rec["methods"]]


def _evals(data, task, method):
    return [v["eval"] for c, v in data.items() if c.task == task and c.method == method]


def _here(data, rec, task, method):
    p = pooled(_evals(data, task, method))
    if p is None:
        return "missing"
    mean, std, _, seeds = p
    note = "" if seeds == len(rec["seeds"]) else f" ({seeds} of {len(rec['seeds'])} seeds)"
    return f"**{mean:.2f} ± {std:.2f}**{note}"


def success_tables(rec, data):
    lines = []
    methods = _methods(rec)
    groups = [(title, [(t, n) for t, n in tasks if t in rec["tasks"]])
              for title, tasks in paper.TABLES]
    known = {t for _, tasks in paper.TABLES for t, _ in tasks}
    others = [(t, t) for t in rec["tasks"] if t not in known]
    if others:
        groups.append(("Other tasks (not in the paper's tables)", others))
    for title, tasks in groups:
        if not tasks:
            continue
        lines += [f"### {title}", ""]
        head = "| | Reward |" + "".join(f" {name}: here | {name}: paper |" for _, name in tasks)
        lines += [head, "|---|---|" + "---|---|" * len(tasks)]
        for m in methods:
            row = f"| {paper.LABEL[m]} | {paper.REWARD[m]} |"
            for t, _ in tasks:
                row += f" {_here(data, rec, t, m)} | {paper.paper_cell(t, m)} |"
            lines.append(row)
        if any((t, m) in paper.FOOTNOTE for t, _ in tasks for m in methods):
            lines += ["", "\\* the paper's mark: TRPO's Hurdle reward \"was extensively "
                      "engineered, which is not directly comparable\" (its Table 2)."]
        lines.append("")
    return lines


def _millions(x):
    return f"{x / 1e6:.2f} M" if x >= 1e5 else f"{x:.0f}"


def compute_table(rec, data):
    lines = ["| task | method | seeds evaluated | env steps per cell | training wall-clock per "
             "cell | success count per seed | machine |", "|---|---|---|---|---|---|---|"]
    for t in rec["tasks"]:
        for m in _methods(rec):
            done = [(c, v) for c, v in data.items() if c.task == t and c.method == m and v["eval"]]
            if not done:
                continue
            steps = [v["meta"].get("env_steps", 0) for _, v in done]
            walls = [v["meta"].get("train_wall_s", 0.0) for _, v in done]
            machines = sorted({f"{v['meta'].get('machine', {}).get('cpus', '?')} cores, "
                               f"{v['meta'].get('machine', {}).get('cpu_model', '?')}"
                               for _, v in done})
            per_seed = ", ".join(f"{v['eval']['mean_successes']:.2f} (seed {c.seed})"
                                 for c, v in done)
            budget = ("none (evaluation only)" if m == "no-tp" else
                      " / ".join(sorted({_millions(s) for s in steps})))
            lo, hi = f"{min(walls) / 60:.1f}", f"{max(walls) / 60:.1f}"
            wall = "-" if m == "no-tp" else f"{lo}–{hi} min" if lo != hi else f"{lo} min"
            lines.append(f"| {t} | {paper.LABEL[m]} | {len(done)} | {budget} | {wall} | "
                         f"{per_seed} | {'; '.join(machines)} |")
    return lines


def transitions_table(rec, data):
    """Per HRL method and target primitive, pooled over seeds: the evaluations' transitions."""
    lines = ["| task | method | transition to | transitions | success | mean length (env "
             "steps) | final P(s) |", "|---|---|---|---|---|---|---|"]
    fmt = lambda x, spec: "-" if x is None else format(x, spec)  # noqa: E731
    for t in rec["tasks"]:
        for m in [m for m in ("tp-task", "tp-sparse", "tp-dense") if m in rec["methods"]]:
            acc = {}
            for e in _evals(data, t, m):
                for tr in (e or {}).get("transitions", []):
                    if not tr.get("transitions"):
                        continue
                    a = acc.setdefault(tr["primitive"], {"n": 0, "succ": 0.0, "len": 0.0,
                                                         "p": 0.0, "pn": 0})
                    n = tr["transitions"]
                    a["n"] += n
                    a["succ"] += n * (tr.get("success_rate") or 0.0)
                    a["len"] += n * (tr.get("mean_length") or 0.0)
                    if tr.get("mean_final_proximity") is not None:
                        a["p"] += n * tr["mean_final_proximity"]
                        a["pn"] += n
            for p, a in acc.items():
                lines.append(f"| {t} | {paper.LABEL[m]} | {p} | {a['n']} | "
                             f"{a['succ'] / a['n']:.2f} | {a['len'] / a['n']:.1f} | "
                             f"{fmt(a['p'] / a['pn'] if a['pn'] else None, '.2f')} |")
    return lines if len(lines) > 2 else []


def missing(rec, data):
    """Lines naming every cell of the grid without an evaluation, and why."""
    out = []
    for c, v in data.items():
        if v["eval"]:
            continue
        why = v["state"] + (f": {v['reason']}" if v["reason"] else "")
        out.append(f"- {c.name}: {why}")
    return out


def skills_table(rec, data):
    """Per task, the skills its evaluated cells ran on (cell.json, sweeplib/skills.py): one row
    per distinct set, with its cells, so that a report shows when cells used different skills."""
    lines = ["| task | skills (criterion, 100-episode success, commit, checkpoint sha256) | "
             "cells |", "|---|---|---|"]
    for t in rec["tasks"]:
        groups, unrecorded = {}, []
        for c, v in data.items():
            if c.task != t or not v["eval"] or c.method not in HRL_METHODS:
                continue
            if "skills" not in v["meta"]:
                unrecorded.append(c)
                continue
            sk = v["meta"]["skills"]
            key = tuple(sorted((p, e.get("sha256")) for p, e in sk.items()))
            groups.setdefault(key, (sk, []))[1].append(c)
        for sk, cells in groups.values():
            names = "; ".join(f"{p}: {K.describe(e)}" for p, e in sk.items())
            where = {data[c]["meta"].get("skills_dir") for c in cells} - {None}
            if where:  # the library the cells named (the sweep's `skills` or the default)
                names = f"{', '.join(sorted(where))}: {names}"
            lines.append(f"| {t} | {names} | "
                         f"{', '.join(f'{c.method}/seed{c.seed}' for c in cells)} |")
        if unrecorded:
            lines.append(f"| {t} | not recorded (the cells ran before sweeps recorded skills) | "
                         f"{', '.join(f'{c.method}/seed{c.seed}' for c in unrecorded)} |")
    return lines if len(lines) > 2 else []


CELLS_CSV_FIELDS = ["task", "method", "seed", "state", "env_steps", "train_wall_s", "episodes",
                    "mean_successes", "std_successes", "machine_cpus", "machine_cpu_model"]
TABLE_CSV_FIELDS = ["table", "task", "method", "seeds", "episodes", "mean_successes",
                    "std_successes", "paper_mean", "paper_std"]


def _csv(fields, rows):
    import csv
    import io
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=fields, lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
    return buf.getvalue()


def cells_csv(data):
    """One row per cell of the grid (evaluated or not), for other tools: empty fields where a
    cell has no evaluation or no cell.json."""
    rows = []
    for c, v in data.items():
        e, meta = v["eval"] or {}, v["meta"]
        machine = meta.get("machine", {})
        rows.append({"task": c.task, "method": c.method, "seed": c.seed, "state": v["state"],
                     "env_steps": meta.get("env_steps", ""),
                     "train_wall_s": meta.get("train_wall_s", ""),
                     "episodes": e.get("episodes", ""),
                     "mean_successes": e.get("mean_successes", ""),
                     "std_successes": e.get("std_successes", ""),
                     "machine_cpus": machine.get("cpus", ""),
                     "machine_cpu_model": machine.get("cpu_model", "")})
    return _csv(CELLS_CSV_FIELDS, rows)


def table_csv(rec, data):
    """The success tables as rows (task, method), pooled over seeds as report.md pools them, the
    paper's mean and std beside; a pair without evaluations has empty fields of its own."""
    title_of = {t: title for title, tasks in paper.TABLES for t, _ in tasks}
    rows = []
    for t in rec["tasks"]:
        for m in _methods(rec):
            p = pooled(_evals(data, t, m))
            ref = paper.NUMBERS.get(t, {}).get(m)
            rows.append({"table": title_of.get(t, "other"), "task": t, "method": m,
                         "seeds": p[3] if p else 0, "episodes": p[2] if p else 0,
                         "mean_successes": f"{p[0]:.6g}" if p else "",
                         "std_successes": f"{p[1]:.6g}" if p else "",
                         "paper_mean": ref[0] if ref else "", "paper_std": ref[1] if ref else ""})
    return _csv(TABLE_CSV_FIELDS, rows)


def subtasks_table(rec, data, most=8):
    """Per task and method, pooled over seeds: of the evaluation episodes that reached the k-th
    sub-task (success count >= k - 1), the share that completed it (count >= k), for k up to the
    largest count seen (at most `most`). An episode ends at its first failure or its time
    limit, so this shows where the success count is lost (e.g. the first catch, before any
    transition). Needs each eval.json's per-episode `successes`; cells without it are left
    out."""
    rows = []
    for t in rec["tasks"]:
        per_method = {}
        for m in _methods(rec):
            counts = [int(c) for e in _evals(data, t, m) if e and e.get("successes")
                      for c in e["successes"]]
            if counts:
                per_method[m] = counts
        if not per_method:
            continue
        top = min(max(max(c) for c in per_method.values()), most)
        rows.append((t, top, per_method))
    if not rows:
        return []
    width = max(top for _, top, _ in rows)
    lines = ["| task | method | episodes | " + " | ".join(f"sub-task {k}" for k in
                                                        range(1, width + 1)) + " |",
             "|---|---|---|" + "---|" * width]
    for t, top, per_method in rows:
        for m, counts in per_method.items():
            cells = []
            for k in range(1, width + 1):
                reached = sum(1 for c in counts if c >= k - 1)
                if k > top or reached == 0:
                    cells.append("")
                    continue
                done = sum(1 for c in counts if c >= k)
                cells.append(f"{done / reached:.3f} of {reached}")
            lines.append(f"| {t} | {paper.LABEL[m]} | {len(counts)} | " + " | ".join(cells) +
                         " |")
    return lines
