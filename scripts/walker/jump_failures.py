#!/usr/bin/python3
"""How a walker-jump policy's episodes end (docs/learning_results.md, session 6): per sampled
episode, success, or the curb contact that ended it (body, point, normal), or a fall.

    PYTHONPATH=build/python scripts/walker/jump_failures.py RUN_DIR [--curb-height 0.05] [--episodes 14]
"""
import argparse

import numpy as np
import skillbridge


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run")
    ap.add_argument("--curb-height", type=float, default=None, help="task.curb_height (half-height)")
    ap.add_argument("--episodes", type=int, default=14)
    ap.add_argument("--seed", type=int, default=2000, help="first episode seed")
    args = ap.parse_args()
    policy = skillbridge.load_policy(args.run)
    config = {} if args.curb_height is None else {"curb_height": args.curb_height}
    env = skillbridge.make("walker-jump", config=config)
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


if __name__ == "__main__":
    main()
