#!/usr/bin/python3
"""How often jaco-pick's reset disturbs the box, and a skill's success on those episodes
(docs/learning_results.md, session 18). The reset (tasks.md 7.1) places the box, then takes 10
random-action steps; "disturbed" means they left the box more than 2 mm from where it was placed
(read from the same seed's reset with task random_steps=0, which draws the same placement) or
turned it (normalised quaternion w below 0.999). scripts/jaco/pick_reset_mujoco.cc measures the
same rate in MuJoCo on the reference's jaco_pick.xml.

    PYTHONPATH=build/python scripts/jaco/pick_reset_disturbance.py [--run SKILL_DIR]
        [--episodes 300] [--seed 5000] [--sampled]
"""
import argparse

import numpy as np

import skillbridge

BOX = slice(9, 12)   # the box's position in the observation (qpos first: arm 0-8, box 9-15)
QUAT = slice(12, 16)


def disturbed(obs, placed):
    quat = np.asarray(obs[QUAT])
    return bool(np.linalg.norm(obs[BOX] - placed) > 0.002 or abs(quat[0]) / np.linalg.norm(quat) < 0.999)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run", help="a jaco-pick skill or run directory: also play its episodes")
    ap.add_argument("--episodes", type=int, default=300)
    ap.add_argument("--seed", type=int, default=5000, help="first episode seed")
    ap.add_argument("--sampled", action="store_true", help="sampled actions (default: the mean)")
    args = ap.parse_args()
    if args.episodes < 1:
        ap.error(f"--episodes: value {args.episodes}: must be positive")
    env = skillbridge.make("jaco-pick")
    still = skillbridge.make("jaco-pick", config={"random_steps": 0})
    policy = skillbridge.load_policy(args.run) if args.run else None
    counts = {True: [0, 0], False: [0, 0]}  # disturbed -> [episodes, successes]
    for i in range(args.episodes):
        seed = args.seed + i
        placed = still.reset(seed=seed)[0][BOX]
        hit = disturbed(env.reset(seed=seed)[0], placed)
        counts[hit][0] += 1
        if policy is not None:
            _, _, info = policy.play(env, seed, deterministic=not args.sampled)
            counts[hit][1] += bool(info["success"])
    n_dist = counts[True][0]
    print(f"jaco-pick, {args.episodes} resets (seeds {args.seed}..{args.seed + args.episodes - 1}): "
          f"box disturbed by the random-action steps in {n_dist} ({n_dist / args.episodes:.3f})")
    if policy is not None:
        mode = "sampled" if args.sampled else "mean action"
        for hit, name in ((False, "undisturbed"), (True, "disturbed")):
            n, s = counts[hit]
            rate = f"{s / n:.3f}" if n else "-"
            print(f"  {args.run} ({mode}), {name} box: {s} of {n} succeed ({rate})")


if __name__ == "__main__":
    main()
