#!/usr/bin/python3
"""How often jaco-pick's reset disturbs the box, and a skill's success on those episodes
(docs/learning_results.md, session 18). The reset (tasks.md 7.1) places the box, then takes 10
random-action steps; "disturbed" means they left the box more than 2 mm from where it was placed
(read from the same seed's reset with task random_steps=0, which draws the same placement) or
turned it (normalised quaternion w below 0.999). scripts/jaco/pick_reset_mujoco.cc measures the
same rate in MuJoCo on the reference's jaco_pick.xml.

    PYTHONPATH=build/python scripts/jaco/pick_reset_disturbance.py [--run SKILL_DIR]
        [--episodes 300] [--seed 5000] [--sampled] [--trace]

--trace (with --run): for each disturbed episode that fails, the box at steps 10, 40, 80, 120 and
199 of the skill's episode: height, the world direction of its own z axis, speed.
"""
import argparse

import numpy as np

import skillbridge

BOX = slice(9, 12)   # the box's position in the observation (qpos first: arm 0-8, box 9-15)
QUAT = slice(12, 16)
BOX_VEL = slice(25, 28)  # the box's linear velocity
TRACE_STEPS = (10, 40, 80, 120, 199)


def disturbed(obs, placed):
    quat = np.asarray(obs[QUAT])
    return bool(np.linalg.norm(obs[BOX] - placed) > 0.002 or abs(quat[0]) / np.linalg.norm(quat) < 0.999)


def box_axis_z(quat):
    """The world direction of the box's own z axis (its third rotation column)."""
    w, x, y, z = np.asarray(quat) / np.linalg.norm(quat)
    return np.array([2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)])


def traced_play(policy, env, seed, deterministic):
    """One episode; returns (success, {step: (height, axis z, speed)})."""
    obs, _ = env.reset(seed=seed)
    seen, step = {}, 0
    while True:
        obs, _, terminated, truncated, info = env.step(policy.act(obs, deterministic=deterministic))
        step += 1
        if step in TRACE_STEPS:
            seen[step] = (obs[11], box_axis_z(obs[QUAT]), np.linalg.norm(obs[BOX_VEL]))
        if terminated or truncated:
            return bool(info["success"]), seen


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run", help="a jaco-pick skill or run directory: also play its episodes")
    ap.add_argument("--episodes", type=int, default=300)
    ap.add_argument("--seed", type=int, default=5000, help="first episode seed")
    ap.add_argument("--sampled", action="store_true", help="sampled actions (default: the mean)")
    ap.add_argument("--trace", action="store_true",
                    help="with --run: the box through each failed disturbed episode")
    args = ap.parse_args()
    if args.trace and not args.run:
        ap.error("--trace goes with --run")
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
        if policy is not None and args.trace and hit:
            ok, seen = traced_play(policy, env, seed, not args.sampled)
            counts[hit][1] += ok
            if not ok:
                print(f"seed {seed}: " + " | ".join(
                    f"t{t} z {h:.3f} axis ({a[0]:+.2f}, {a[1]:+.2f}, {a[2]:+.2f}) v {v:.2f}"
                    for t, (h, a, v) in sorted(seen.items())))
        elif policy is not None:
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
