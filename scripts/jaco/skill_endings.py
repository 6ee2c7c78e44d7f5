#!/usr/bin/python3
"""How a Jaco skill's episodes end (docs/learning_results.md, session 19): success, ended early
without one (the task's failure rule: a dropped box or ball, a ball on the floor), or the time
limit. Per class: the share of episodes and their mean length.

    PYTHONPATH=build/python scripts/jaco/skill_endings.py SKILL_OR_RUN_DIR [--episodes 300]
        [--seed 7000] [--deterministic] [--set KEY=VALUE ...] [--json FILE]

Sampled actions come from the policy's own generator (load_policy's seed 0), not eval's stream,
so the rates match `skillbridge eval` in distribution, not episode by episode.
"""
import argparse
import json
import os
import sys
import tempfile

import skillbridge

CLASSES = ("success", "ended early", "time limit")


def parse_settings(pairs):
    settings = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or not key:
            sys.exit(f"skill_endings.py: --set {pair!r}: expected KEY=VALUE")
        try:
            settings[key] = float(value) if any(c in value for c in ".eE") else int(value)
        except ValueError:
            sys.exit(f"skill_endings.py: --set {pair!r}: value {value!r} is not a number")
    return settings


def play(policy, env, seed, deterministic):
    obs, _ = env.reset(seed=seed)
    steps = 0
    while True:
        obs, _, terminated, truncated, info = env.step(policy.act(obs, deterministic=deterministic))
        steps += 1
        if info["success"]:
            return "success", steps
        if terminated:
            return "ended early", steps
        if truncated:
            return "time limit", steps


def write_atomically(path, text):
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp_")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", help="a skill directory (robots/jaco/skills/<task>) or a train-skill run")
    ap.add_argument("--episodes", type=int, default=300)
    ap.add_argument("--seed", type=int, default=7000, help="first episode seed")
    ap.add_argument("--deterministic", action="store_true", help="the mean action (default: sampled)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a task key, as eval --set task.KEY=VALUE (repeatable)")
    ap.add_argument("--json", help="also write the counts here")
    args = ap.parse_args()
    if args.episodes < 1:
        ap.error(f"--episodes: value {args.episodes}: must be positive")
    try:
        policy = skillbridge.load_policy(args.run)
    except skillbridge.InputError as e:
        sys.exit(f"skill_endings.py: {e}")
    config = dict(policy.task_config or {})
    config.update(parse_settings(args.set))
    try:
        env = skillbridge.make(policy.task, reward=policy.reward, config=config)
    except skillbridge.InputError as e:
        sys.exit(f"skill_endings.py: --set: {e}")
    counts = {c: [0, 0] for c in CLASSES}  # class -> [episodes, summed length]
    for i in range(args.episodes):
        end, steps = play(policy, env, args.seed + i, args.deterministic)
        counts[end][0] += 1
        counts[end][1] += steps
    mode = "mean action" if args.deterministic else "sampled"
    print(f"{args.run} ({policy.task}, {mode}), {args.episodes} episodes "
          f"(seeds {args.seed}..{args.seed + args.episodes - 1}):")
    for name in CLASSES:
        n, total = counts[name]
        length = f"{total / n:.1f} steps" if n else "-"
        print(f"  {name:12s} {n:5d}  ({n / args.episodes:.3f}), mean length {length}")
    if args.json:
        out = {"run": args.run, "task": policy.task, "deterministic": args.deterministic,
               "episodes": args.episodes, "seed": args.seed, "settings": args.set,
               "ends": {c: {"episodes": counts[c][0],
                            "mean_length": counts[c][1] / counts[c][0] if counts[c][0] else None}
                        for c in CLASSES}}
        write_atomically(args.json, json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()
