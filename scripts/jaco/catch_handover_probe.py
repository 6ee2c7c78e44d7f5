#!/usr/bin/python3
"""What a transition between two catches of jaco-repetitive-catch has to do (docs/results.md):
the jaco-catch skill alone (mean actions) plays every catch, and after each success the arm is
put back to the episode's first joint state (qpos of the 9 arm joints, zero velocity) at a chosen
moment, as an ideal transition would leave it:

  none    never (no-tp);
  reset   at the success step, when the box is put back and held still for 49 steps;
  throw   on the step the box starts to fall again (the throw after the wait).

    PYTHONPATH=build/python scripts/jaco/catch_handover_probe.py [--skill DIR] [--episodes 10]

Episode i resets with seed i; the success count is the task's (catches, up to 5).
"""
import argparse

import numpy as np
import skillbridge

BOX_VZ = 16 + 9 + 2  # obs index of the box's vertical velocity
ARM = 9  # arm and finger joints lead qpos and qvel


def play(policy, env, seed, moment):
    obs, _ = env.reset(seed=seed)
    q0 = np.array(env.physics.qpos)
    successes, waiting = 0, False
    while True:
        obs, _, terminated, truncated, info = env.step(policy.act(obs, deterministic=True))
        put_back = False
        if info["success"]:
            successes += 1
            waiting = True
            put_back = moment == "reset"
        elif waiting and obs[BOX_VZ] < -0.5:
            waiting = False
            put_back = moment == "throw"
        if put_back:
            q, v = np.array(env.physics.qpos), np.array(env.physics.qvel)
            q[:ARM], v[:ARM] = q0[:ARM], 0.0
            env.physics.set_state(q, v)
        if terminated or truncated:
            return successes


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--skill", default="robots/jaco/skills/jaco-catch")
    ap.add_argument("--episodes", type=int, default=10)
    args = ap.parse_args()
    policy = skillbridge.load_policy(args.skill)
    env = skillbridge.make("jaco-repetitive-catch")
    for moment in ("none", "reset", "throw"):
        counts = [play(policy, env, seed, moment) for seed in range(args.episodes)]
        print(f"arm put back at {moment:5s}: success count {np.mean(counts):.2f} "
              f"+- {np.std(counts):.2f} over {args.episodes} episodes {counts}")


if __name__ == "__main__":
    main()
