#!/usr/bin/env python3
"""How walker-jump episodes of a policy end: success, a curb contact (and where the torso was
then), a fall before or after the curb, or the 1000-step limit (docs/learning_results.md).

    PYTHONPATH=build/python /usr/bin/python3 scripts/walker_jump_outcomes.py RUN_DIR \
        [--episodes 60] [--seed 100] [--deterministic] [--json]

Episodes are reset with seeds SEED*1000 + i; sampled actions draw from Rng(mix_seed(SEED, 0)),
as `skillbridge eval` does. The curb observation obs[26] is the curb's front face minus the
torso's x while the curb is within 5 m, and negative once the torso is past the front face.
"""
import argparse
import json
import sys

import skillbridge as sb

CURB_FRONT = 26  # obs index: front face - torso x (m); 5.1 when nothing is ahead


def outcome(policy, env, seed, deterministic, rng):
    obs, _ = env.reset(seed=seed)
    passed_front = False
    for step in range(1, 100000):
        action = policy.act(obs, deterministic=deterministic, rng=rng)
        obs, _, terminated, truncated, info = env.step(action)
        passed_front |= obs[CURB_FRONT] < 0
        if terminated or truncated:
            break
    if info["success"]:
        kind = "success"
    elif info["reward_terms"]["collision"] != 0:
        kind = "curb contact"
    elif truncated:
        kind = "step limit"
    else:
        kind = "fell after the curb" if passed_front else "fell before the curb"
    return {"kind": kind, "steps": step, "curb_front_minus_x": float(obs[CURB_FRONT])}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run", help="a walker-jump run or skill directory")
    ap.add_argument("--episodes", type=int, default=60)
    ap.add_argument("--seed", type=int, default=100)
    ap.add_argument("--deterministic", action="store_true", help="act with the Gaussian mean")
    ap.add_argument("--json", action="store_true", help="one JSON object per episode, then totals")
    args = ap.parse_args()
    if args.episodes <= 0:
        sys.exit(f"--episodes: value {args.episodes}: must be positive")
    policy = sb.load_policy(args.run)
    if policy.task != "walker-jump":
        sys.exit(f"{args.run}: task '{policy.task}': this script reads walker-jump's curb observation")
    env = policy.make_env()
    rng = sb.Rng(sb.mix_seed(args.seed, 0))
    episodes = [outcome(policy, env, args.seed * 1000 + i, args.deterministic, rng)
                for i in range(args.episodes)]
    totals = {}
    for e in episodes:
        totals.setdefault(e["kind"], []).append(e)
    if args.json:
        for e in episodes:
            print(json.dumps(e))
        print(json.dumps({k: len(v) for k, v in totals.items()}))
        return
    print(f"{args.run}: {args.episodes} episodes, seed {args.seed}, "
          f"{'mean' if args.deterministic else 'sampled'} actions")
    for kind, es in sorted(totals.items(), key=lambda kv: -len(kv[1])):
        line = f"  {kind:22s} {len(es):4d}  ({len(es) / args.episodes:.2f})"
        if kind == "curb contact":
            d = sorted(e["curb_front_minus_x"] for e in es)
            line += f"  torso {d[0]:+.2f} to {d[-1]:+.2f} m before the front face (median {d[len(d) // 2]:+.2f})"
        print(line)


if __name__ == "__main__":
    main()
