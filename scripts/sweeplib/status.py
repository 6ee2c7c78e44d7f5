"""`scripts/sweep --status FILE`: what is done, running and left, env steps, time to finish."""
import os

from . import shown_path
from . import cells as C


def collect(record, out, cells, starts=None):
    """One row per cell: cell, state, env steps so far, budget, env steps/s, result, reason,
    and the earlier sweep's run a pending cell would start from (starts: cell -> that run or
    None, extend.start_finder)."""
    rows = []
    for c in cells:
        d = C.cell_dir(out, c)
        run = os.path.join(d, "run")
        budget = 0 if c.method == "no-tp" else record["steps"][c.task]
        earlier = None if os.path.exists(run) or not starts else starts(c)
        last = C.last_progress(earlier or run)
        steps = C.env_steps(earlier or run)
        rate = None
        if last:
            try:
                wall = float(last.get("wall_s", "nan"))
                rate = steps / wall if wall > 0 else None
            except ValueError:
                pass
        ev = C.read_json(os.path.join(d, "eval.json"))
        failed = C.read_json(os.path.join(d, "failed.json"))
        rows.append({"cell": c, "state": C.state(d), "steps": steps, "budget": budget,
                     "rate": rate, "eval": ev, "reason": (failed or {}).get("reason"),
                     "extends": earlier})
    return rows


def _duration(s):
    if s < 90:
        return f"{s:.0f} s"
    if s < 5400:
        return f"{s / 60:.0f} min"
    return f"{s / 3600:.1f} h"


def estimate(rows, jobs):
    """(seconds, env steps/s per cell, cells at once) to finish the unfinished cells; seconds
    and rate are None before any cell has logged progress."""
    rates = [r["rate"] for r in rows if r["rate"]]
    left = [r for r in rows if r["state"] != "done"]
    remaining = sum(max(r["budget"] - r["steps"], 0) for r in left)
    at_once = max(1, min(jobs, len(left)))
    if not left or not remaining:
        return 0.0, (sum(rates) / len(rates) if rates else None), at_once
    if not rates:
        return None, None, at_once
    rate = sum(rates) / len(rates)
    return remaining / (rate * at_once), rate, at_once


def summary_line(rows, jobs):
    counts = {s: sum(1 for r in rows if r["state"] == s) for s in C.STATES}
    steps = sum(min(r["steps"], r["budget"]) if r["budget"] else 0 for r in rows)
    total = sum(r["budget"] for r in rows)
    pct = f" ({100 * steps / total:.0f} %)" if total else ""
    secs, rate, at_once = estimate(rows, jobs)
    if secs is None:
        eta = "time to finish unknown until a cell logs progress"
    elif secs == 0:
        eta = "finished" if not counts["running"] + counts["started"] + counts["pending"] + \
            counts["failed"] else "training finished; evaluations (or failed cells) left"
    else:
        eta = (f"about {_duration(secs)} to finish ({rate:.0f} env steps/s per cell, "
               f"{at_once} at once; evaluations not counted)")
    return (", ".join(f"{n} {s}" for s, n in counts.items() if n) +
            f"; env steps {steps} of {total}{pct}; {eta}")


def report(record, out, cells, jobs, starts=None):
    """The status table as text lines."""
    rows = collect(record, out, cells, starts)
    width = max([len(r["cell"].name) for r in rows] + [4])
    lines = [f"sweep {record['name']} ({', '.join(record.get('files', []))}): {len(rows)} cells in "
             f"{shown_path(out)}",
             f"{'cell':<{width}}  {'state':<8} {'env steps':>21}  result"]
    for r in rows:
        steps = f"{r['steps']} / {r['budget']}" if r["budget"] else "(none to train)"
        if r["eval"]:
            e = r["eval"]
            result = (f"success count {e['mean_successes']:.2f} ± "
                      f"{e.get('std_successes', float('nan')):.2f} ({e['episodes']} episodes)")
        elif r["reason"]:
            result = r["reason"]
        elif r["extends"] and r["budget"]:
            result = f"starts from {shown_path(os.path.dirname(r['extends']))}"
        elif r["state"] in ("running", "started") and r["rate"]:
            result = f"{r['rate']:.0f} env steps/s"
        else:
            result = ""
        lines.append(f"{r['cell'].name:<{width}}  {r['state']:<8} {steps:>21}  {result}")
    lines.append(summary_line(rows, jobs))
    return lines
