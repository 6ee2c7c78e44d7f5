#!/usr/bin/python3
"""Walker-jump policies' success rate against the curb's position (docs/learning_results.md,
session 14): for each curb centre X, `skillbridge eval` with task.curb_x=X,
task.curb_randomness=0 and the training's pushes and noise. Prints a table per run; --png
draws them, one line per run.

    scripts/walker/jump_by_curb.py RUN_DIR [RUN_DIR ...] [--from 5.5 --to 8.5 --step 0.1] [--episodes 30]
        [--seed 300] [--deterministic] [--png FILE] [--json FILE]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile


def success_at(sb, run, x, episodes, seed, deterministic):
    cmd = [sb, "eval", "--run", run, "--episodes", str(episodes), "--seed", str(seed), "--json",
           "--set", f"task.curb_x={x:.3f},task.curb_randomness=0"]
    if deterministic:
        cmd.append("--deterministic")
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])["success_rate"]


def write_atomically(path, write):
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp_")
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", help="run or skill directories of walker-jump")
    ap.add_argument("--from", dest="lo", type=float, default=5.5, help="first curb centre, m")
    ap.add_argument("--to", dest="hi", type=float, default=8.5, help="last curb centre, m")
    ap.add_argument("--step", type=float, default=0.1, help="m between positions")
    ap.add_argument("--episodes", type=int, default=30, help="episodes per position")
    ap.add_argument("--seed", type=int, default=300, help="eval --seed")
    ap.add_argument("--deterministic", action="store_true", help="the mean action")
    ap.add_argument("--png", help="write a plot of the table")
    ap.add_argument("--labels", help="comma-separated legend labels, one per run (default: the paths)")
    ap.add_argument("--json", dest="json_out", help="write the table as JSON")
    ap.add_argument("--sb", default=os.environ.get("SB", "build/skillbridge"),
                    help="the skillbridge binary (default $SB or build/skillbridge)")
    args = ap.parse_args()
    if args.step <= 0 or args.hi < args.lo or args.episodes < 1:
        sys.exit("jump_by_curb.py: need --step > 0, --to >= --from and --episodes >= 1")
    labels = args.labels.split(",") if args.labels else list(args.runs)
    if len(labels) != len(args.runs):
        sys.exit(f"jump_by_curb.py: --labels: {len(labels)} labels for {len(args.runs)} runs")
    for run in args.runs:
        if not os.path.isdir(run):
            sys.exit(f"jump_by_curb.py: {run}: no such run directory")
    count = int(round((args.hi - args.lo) / args.step)) + 1
    xs = [args.lo + i * args.step for i in range(count)]
    results = []
    for run, label in zip(args.runs, labels):
        print(run)
        rows = []
        for x in xs:
            rate = success_at(args.sb, run, x, args.episodes, args.seed, args.deterministic)
            rows.append({"curb_x": round(x, 3), "success_rate": rate})
            print(f"{x:6.2f} m  {rate:5.2f}", flush=True)
        mean = sum(r["success_rate"] for r in rows) / len(rows)
        print(f"mean over positions {mean:.3f}")
        results.append({"run": run, "label": label, "positions": rows, "mean": mean})
    summary = {"episodes_per_position": args.episodes, "seed": args.seed,
               "deterministic": args.deterministic, "runs": results}
    if args.json_out:
        write_atomically(args.json_out, lambda p: open(p, "w").write(json.dumps(summary, indent=1)))
    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 3.4))
        for r in results:
            ax.plot([p["curb_x"] for p in r["positions"]], [p["success_rate"] for p in r["positions"]],
                    marker="o", markersize=3, label=f'{r["label"]} (mean {r["mean"]:.2f})')
        ax.axhline(0.9, color="grey", linestyle="--", linewidth=1, label="criterion 0.9")
        ax.set_xlabel("curb centre (m)")
        ax.set_ylabel("success rate")
        ax.set_ylim(0, 1.02)
        mode = "mean action" if args.deterministic else "sampled"
        ax.set_title(f"walker-jump: success by curb position ({args.episodes} {mode} episodes each, "
                     f"pushes on)", fontsize=9)
        ax.legend(loc="lower left", fontsize=7)
        fig.tight_layout()
        write_atomically(args.png, lambda p: fig.savefig(p, format="png", dpi=110))


if __name__ == "__main__":
    main()
