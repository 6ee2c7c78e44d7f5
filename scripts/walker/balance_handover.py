#!/usr/bin/python3
"""How well walker-balance takes over from a running walker (docs/learning_results.md, session 19).

From running states: each episode runs the forward (or backward) skill's mean action for a
random 30-199 steps from its task's reset without pushes, moves that state to x = 0 in a
walker-balance env without pushes, and counts whether the balance skill's mean action then
holds 100 steps (walker-patrol's balance completion, tasks.md 4.6):

    PYTHONPATH=build/python scripts/walker/balance_handover.py [--library robots/walker2d/skills]
        [--episodes 60] [--seed 2000]

With --run, the hand-overs of a trained walker-patrol run instead: at each switch to balance, the
x velocity, whether balance then completed (the controller moved on) or the episode ended, and
the proximity P(s) that the run's predictor gave the transition's last state (for methods with
predictors):

    PYTHONPATH=build/python scripts/walker/balance_handover.py --run RUN_DIR [--skills LIBRARY]
        [--episodes 60] [--seed 1000]
"""
import argparse
import sys

import numpy as np

import skillbridge

BALANCE_STEPS = 100  # walker-patrol's balance completion
SPEED = 8            # obs[8]: qvel[0], the root's x velocity (clipped at 10)


def from_running(args):
    lib = args.library.rstrip("/")
    try:
        balance = skillbridge.load_policy(f"{lib}/walker-balance")
        runners = {d: skillbridge.load_policy(f"{lib}/walker-{d}") for d in ("forward", "backward")}
    except skillbridge.InputError as e:
        sys.exit(f"balance_handover.py: {e}")
    still = {"prob_apply_force": 0.0}
    target = skillbridge.make("walker-balance", config=still)
    rng = np.random.default_rng(args.seed)
    for direction, runner in runners.items():
        env = skillbridge.make(f"walker-{direction}", config=still)
        held, started, speeds = 0, 0, []
        for i in range(args.episodes):
            obs, _ = env.reset(seed=args.seed + i)
            fell = False
            for _ in range(int(rng.integers(30, 200))):
                obs, _, terminated, truncated, _ = env.step(runner.act(obs, deterministic=True))
                if terminated or truncated:
                    fell = True
                    break
            if fell:
                continue  # the runner fell first: not a hand-over
            qpos, qvel = np.array(env.physics.qpos), np.array(env.physics.qvel)
            qpos[0] = 0.0
            target.reset(seed=args.seed + i)
            target.physics.set_state(qpos, qvel)
            # one step without action gives the balance skill a full observation (qacc too)
            obs, _, terminated, _, _ = target.step(np.zeros(target.action_space.shape))
            steps = 0
            while not terminated and steps < BALANCE_STEPS:
                obs, _, terminated, _, _ = target.step(balance.act(obs, deterministic=True))
                steps += 1
            started += 1
            held += not terminated
            speeds.append(qvel[0])
        rate = f"{held / started:.2f}" if started else "-"
        print(f"{lib}/walker-balance from walker-{direction}'s running states: holds "
              f"{BALANCE_STEPS} steps in {held} of {started} ({rate}); x velocity at the hand-over "
              f"{np.mean(speeds):+.2f} m/s on average")


def from_run(args):
    try:
        run = skillbridge.load_run(args.run, skills=args.skills) if args.skills else \
            skillbridge.load_run(args.run)
    except skillbridge.InputError as e:
        sys.exit(f"balance_handover.py: {e}")
    # [x velocity, completed, P(s) of the transition's last state, after transition steps]
    handovers = []
    for i in range(args.episodes):
        run.reset(seed=args.seed + i)
        # a transition reports its target as the controller, with in_transition set; the
        # hand-over is the first step of balance itself
        previous, current, last_p = None, None, np.nan
        while True:
            obs, _, terminated, truncated, info = run.step()
            key = (info["controller"], info["in_transition"])
            if key == ("walker-balance", False) and previous != key:
                current = [obs[SPEED], False, last_p, previous == ("walker-balance", True)]
                handovers.append(current)
            elif previous == ("walker-balance", False) and key != previous and current:
                current[1], current = True, None
            last_p = info["proximity"] if key == ("walker-balance", True) else np.nan
            previous = key
            if terminated or truncated:
                break
    if not handovers:
        print(f"{args.run}: no hand-over to walker-balance in {args.episodes} episodes")
        return
    v = np.array([h[0] for h in handovers])
    done = np.array([h[1] for h in handovers])
    prox = np.array([h[2] for h in handovers], dtype=float)
    stepped = np.array([h[3] for h in handovers])
    print(f"{args.run}: {len(v)} hand-overs to walker-balance in {args.episodes} episodes; "
          f"balance completed {done.mean():.2f}")
    print(f"  {stepped.sum()} of them after transition steps (the others switched straight from "
          f"the previous skill: the transition policy terminated at its first decision)")
    for name, moving in (("forward", v > 0), ("backward", v <= 0)):
        cells = []
        for what, m in (("zero-step", moving & ~stepped), ("after transition steps", moving & stepped)):
            rate = f", completed {done[m].mean():.2f}" if m.any() else ""
            cells.append(f"{what} {m.sum()}{rate}")
        print(f"  moving {name} at the hand-over: " + "; ".join(cells))

    def mean_p(mask):
        p = prox[mask & np.isfinite(prox)]
        return f"{p.mean():.2f}" if p.size else "-"

    for lo, hi in ((-99, -3), (-3, -2), (-2, 0), (0, 2), (2, 3), (3, 99)):
        m = (v >= lo) & (v < hi)
        if m.any():
            line = f"  x velocity in [{lo}, {hi}) m/s: {m.sum():4d}, completed {done[m].mean():.2f}"
            if np.isfinite(prox).any():
                line += f"; P(s) before it: {mean_p(m & done)} completed, {mean_p(m & ~done)} not"
            print(line)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--library", default="robots/walker2d/skills",
                    help="skill library with walker-forward, -backward and -balance")
    ap.add_argument("--run", help="a trained walker-patrol run: read its hand-overs instead")
    ap.add_argument("--skills", help="with --run: another library for its primitives")
    ap.add_argument("--episodes", type=int, default=60)
    ap.add_argument("--seed", type=int, help="first episode seed (default 2000; 1000 with --run)")
    args = ap.parse_args()
    if args.episodes < 1:
        ap.error(f"--episodes: value {args.episodes}: must be positive")
    if args.skills and not args.run:
        ap.error("--skills goes with --run (use --library otherwise)")
    if args.run:
        args.seed = 1000 if args.seed is None else args.seed
        from_run(args)
    else:
        args.seed = 2000 if args.seed is None else args.seed
        from_running(args)


if __name__ == "__main__":
    main()
