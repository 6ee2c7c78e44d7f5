#!/usr/bin/python3
"""How a walker-jump policy's episodes end (docs/learning_results.md, sessions 6 and 16).

Per sampled episode (session 6): success, or the curb contact that ended it (body, point,
normal), or a fall:

    PYTHONPATH=build/python scripts/walker/jump_failures.py RUN_DIR [--curb-height 0.05] [--episodes 14]

With --classes (session 16), the share of the episodes in each of five ends, once with the
task's pushes and once without them (task.prob_apply_force=0), so that what the pushes add
shows: success; hit the curb (the collision term: a curb contact ends the episode); fell before
the curb (torso below 0.8 m, the curb not yet passed); fell after it; time limit. "Passed" is
the curb observation's front distance (obs[26]) gone negative once.

    PYTHONPATH=build/python scripts/walker/jump_failures.py RUN_DIR --classes --episodes 300 --seed 500
"""
import argparse
import json
import os

import numpy as np
import skillbridge

CLASSES = ("success", "hit the curb", "fell before the curb", "fell after the curb", "time limit")


def list_episodes(policy, env, args):
    for episode in range(args.episodes):
        _, _, info = policy.play(env, args.seed + episode, deterministic=False)
        curb = [c for c in env.physics.contacts() if "curb" in c["body_a"] + c["body_b"]]
        if info["success"]:
            print(f"{episode}: success")
        elif curb:
            c = curb[0]
            print(f"{episode}: {c['body_a']} on {c['body_b']} at {np.round(c['position'], 3)}, "
                  f"normal {np.round(c['normal'], 2)}")
        else:
            print(f"{episode}: ended without a curb contact (torso height {env.physics.qpos[1]:.2f} m)")


def end_of(policy, env, seed, rng):
    obs, _ = env.reset(seed=seed)
    passed = False
    while True:
        obs, _, terminated, truncated, info = env.step(policy.act(obs, deterministic=False, rng=rng))
        passed = passed or obs[26] < 0.0
        if info["success"]:
            return "success"
        if terminated:
            if info["reward_terms"]["collision"] < 0.0:
                return "hit the curb"
            return "fell after the curb" if passed else "fell before the curb"
        if truncated:
            return "time limit"


def count_ends(policy, config, args):
    env = skillbridge.make("walker-jump", config=config)
    rng = skillbridge.Rng(args.seed)
    counts = dict.fromkeys(CLASSES, 0)
    for i in range(args.episodes):
        counts[end_of(policy, env, args.seed + i, rng)] += 1
    return counts


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run")
    ap.add_argument("--curb-height", type=float, default=None, help="task.curb_height (half-height)")
    ap.add_argument("--episodes", type=int, default=14)
    ap.add_argument("--seed", type=int, default=2000, help="first episode seed")
    ap.add_argument("--classes", action="store_true",
                    help="the share of each end, with and without the pushes")
    ap.add_argument("--json", help="with --classes: also write the counts to this file")
    args = ap.parse_args()
    policy = skillbridge.load_policy(args.run)
    config = {} if args.curb_height is None else {"curb_height": args.curb_height}
    if not args.classes:
        list_episodes(policy, skillbridge.make("walker-jump", config=config), args)
        return
    ends = {"reference pushes": count_ends(policy, config, args),
            "no pushes": count_ends(policy, {**config, "prob_apply_force": 0.0}, args)}
    print(f"{args.run}: {args.episodes} sampled episodes from seed {args.seed}")
    print(f"{'':<22}" + "".join(f"{k:>18}" for k in ends))
    for c in CLASSES:
        print(f"{c:<22}" + "".join(f"{ends[k][c] / args.episodes:>18.3f}" for k in ends))
    if args.json:
        tmp = args.json + ".tmp"
        with open(tmp, "w") as f:
            json.dump({"run": os.path.relpath(os.path.abspath(args.run)), "episodes": args.episodes,
                       "seed": args.seed, **ends}, f, indent=1)
            f.write("\n")
        os.replace(tmp, args.json)


if __name__ == "__main__":
    main()
