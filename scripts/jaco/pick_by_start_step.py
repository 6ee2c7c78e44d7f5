#!/usr/bin/python3
"""Success of a jaco-pick (or jaco-catch) policy by where its episodes start along the scripted
demonstration (docs/learning_results.md, sessions 6-7): for each start step k, episodes with
demo_start_prob=1 and demo_start_min_steps = demo_start_max_steps = k, sampled actions.

    PYTHONPATH=build/python scripts/jaco/pick_by_start_step.py RUN_DIR [--task jaco-catch]
        [--steps 0,60,...] [--episodes 12]
"""
import argparse

import skillbridge


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run")
    ap.add_argument("--task", default="jaco-pick", choices=["jaco-pick", "jaco-catch"])
    ap.add_argument("--steps", default="0,60,90,110,130,150,170,190")
    ap.add_argument("--episodes", type=int, default=12)
    ap.add_argument("--seed", type=int, default=500, help="first episode seed")
    args = ap.parse_args()
    policy = skillbridge.load_policy(args.run)
    for k in (int(v) for v in args.steps.split(",")):
        env = skillbridge.make(args.task, config={"demo_start_prob": 1.0,
                                                    "demo_start_min_steps": k,
                                                    "demo_start_max_steps": k})
        successes = 0
        for episode in range(args.episodes):
            _, _, info = policy.play(env, args.seed + episode, deterministic=False)
            successes += bool(info["success"])
        print(f"start after {k:3d} scripted steps: {successes} of {args.episodes} succeed", flush=True)


if __name__ == "__main__":
    main()
