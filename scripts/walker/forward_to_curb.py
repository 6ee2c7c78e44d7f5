#!/usr/bin/python3
"""Where walker-forward's mean action takes the walker on walker-jump's reset (docs/learning_results.md,
session 26): per episode, the env step at which the curb's front face is first within 3, 2 and 1 m,
the step the episode ends at (a curb contact, as forward does not jump) and the torso's forward
speed there. It sets the step bounds of skill starts that hand walker-jump a running walker
before the curb (start.min_steps, start.max_steps).

    PYTHONPATH=build/python /usr/bin/python3 scripts/walker/forward_to_curb.py [--episodes 20] [--seed 0]
"""
import argparse

import numpy as np
import skillbridge

CURB_FRONT = 26  # walker-jump's observation: the curb front's distance ahead (tasks.md 4.4)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--skill", default="robots/walker2d/skills/walker-forward")
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0, help="first reset seed")
    args = ap.parse_args()
    policy = skillbridge.load_policy(args.skill)
    env = skillbridge.make("walker-jump")
    reads = policy.spec.obs_dim  # 26: joint and acc, the groups before the curb
    print(f"{'seed':>5} {'<3 m':>6} {'<2 m':>6} {'<1 m':>6} {'ends':>6} {'speed m/s':>10}")
    rows = []
    for seed in range(args.seed, args.seed + args.episodes):
        obs, _ = env.reset(seed=seed)
        ahead, t = [], 0
        while True:
            # forward reads the head of walker-jump's observation: everything but the curb
            obs, _, terminated, truncated, _ = env.step(policy.act(obs[:reads], deterministic=True))
            t += 1
            ahead.append(obs[CURB_FRONT])
            if terminated or truncated:
                break
        ahead = np.array(ahead)
        first = [int(np.argmax(ahead < d)) + 1 if (ahead < d).any() else -1 for d in (3, 2, 1)]
        speed = float(env.physics.qvel[0])
        rows.append(first + [t])
        print(f"{seed:>5} " + " ".join(f"{v:>6}" for v in first + [t]) + f" {speed:>10.2f}")
    r = np.array(rows)
    print("range: " + ", ".join(f"{name} {r[:, i].min()}-{r[:, i].max()}"
                                for i, name in enumerate(("<3 m", "<2 m", "<1 m", "ends"))))


if __name__ == "__main__":
    main()
