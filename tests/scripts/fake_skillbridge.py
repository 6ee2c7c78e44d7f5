#!/usr/bin/python3
"""A stand-in for the skillbridge binary in the sweep and driver tests: `tasks --json`, `train`,
`train-skill`, `eval`, `collect`.

It writes what a run directory needs (config.toml, progress.csv, latest.sbck), appends each
call's argv as JSON to $FAKE_SB_LOG, and behaves per environment:
  FAKE_SB_FAIL=task/method   train of that cell exits 1 with a message
  FAKE_SB_WAIT=FILE          train writes FILE (started), then waits for SIGTERM, checkpoints
                             half its budget and reports stopped_by_signal
  FAKE_SB_SLEEP=SECONDS      train takes that long (so that two sweep processes overlap)
  FAKE_SB_RATES=S:R,...      eval with --seed S reports success_rate R (default 0.5)
train refuses --set keys that start with "bogus", and proximity.* keys of the flat methods.
train-skill does 2 M env steps per iteration, up to --steps, --max-iterations per call.
"""
import json
import os
import signal
import sys
import time

TASKS = [
    {"name": "walker-forward", "robot": "walker2d", "complex": False, "primitives": [],
     "version": 3},
    {"name": "walker-balance", "robot": "walker2d", "complex": False, "primitives": [],
     "version": 3},
    {"name": "walker-patrol", "robot": "walker2d", "complex": True,
     "primitives": ["walker-forward", "walker-backward", "walker-balance"]},
    # a complex task whose primitive is never trained
    {"name": "fake-untrained", "robot": "walker2d", "complex": True,
     "primitives": ["walker-forward", "fake-missing-skill"]},
    {"name": "jaco-serve", "robot": "jaco", "complex": True, "primitives": ["jaco-toss"]},
    {"name": "walker-jump", "robot": "walker2d", "complex": False, "primitives": [], "version": 3},
    {"name": "jaco-toss", "robot": "jaco", "complex": False, "primitives": [], "version": 2},
    {"name": "jaco-catch", "robot": "jaco", "complex": False, "primitives": [], "version": 2},
    # the rest of the driver's LIBRARY tasks, so that a whole library can be installed
    {"name": "walker-backward", "robot": "walker2d", "complex": False, "primitives": [], "version": 3},
    {"name": "walker-crawl", "robot": "walker2d", "complex": False, "primitives": [], "version": 3},
    {"name": "jaco-pick", "robot": "jaco", "complex": False, "primitives": [], "version": 2},
    {"name": "jaco-hit", "robot": "jaco", "complex": False, "primitives": [], "version": 2},
]
SKILL_STEPS_PER_ITERATION = 2000000


def arg(argv, name, default=None):
    return argv[argv.index(name) + 1] if name in argv else default


def write_progress(run, steps_done, budget, seed):
    rows = []
    it, s = 0, 0
    while s < steps_done:
        it += 1
        s = min(budget, s + max(1, budget // 4))
        rows.append(f"{it},{s},{it * 0.5},{2 * s},{4},{(seed % 3) + it * 0.1},0.5,"
                    f"{it * 0.2},{it % 2}")
    with open(os.path.join(run, "progress.csv"), "w") as f:
        f.write("iteration,env_steps,wall_s,steps_per_s,episodes,mean_successes,std_successes,"
                "walker-forward/transition_length,walker-forward/proximity_reward\n")
        f.write("\n".join(rows) + ("\n" if rows else ""))
    return s


def train_skill(argv):
    """A primitive's run in chunks, as scripts/train_primitives.sh drives it."""
    run, budget = arg(argv, "--run"), int(arg(argv, "--steps"))
    chunk = int(arg(argv, "--max-iterations", "1000000"))
    progress = os.path.join(run, "progress.csv")
    if "--resume" in argv and os.path.exists(progress):
        with open(progress) as f:
            it = len(f.readlines()) - 1
    else:
        os.makedirs(run, exist_ok=True)
        with open(os.path.join(run, "config.toml"), "w") as f:
            f.write(f'kind = "skill"\ntask = "{arg(argv, "--task")}"\n')
            # the trainer's task settings beside its task line (which TOML itself refuses)
            settings = arg(argv, "--set") if "--set" in argv else ""
            for kv in filter(None, settings.split(",")):
                if kv.startswith("task."):
                    key, value = kv.split("=", 1)
                    f.write(f'{key} = "{value}"\n')
            if "--init-from" in argv:
                f.write(f'init_from = "{arg(argv, "--init-from")}"\n')
            if "--init-logstd" in argv:
                f.write(f'init_logstd = {arg(argv, "--init-logstd")}\n')
        with open(progress, "w") as f:
            f.write("iteration,env_steps,wall_s,steps_per_s,episodes,mean_return,success_rate\n")
        it = 0
    ran = 0
    with open(progress, "a") as f:
        while ran < chunk and it * SKILL_STEPS_PER_ITERATION < budget:
            it, ran = it + 1, ran + 1
            f.write(f"{it},{it * SKILL_STEPS_PER_ITERATION},{it * 10.0},1,1,1,0.5\n")
    open(os.path.join(run, "latest.sbck"), "w").write("fake")
    print(json.dumps({"iterations_this_call": ran, "env_steps": it * SKILL_STEPS_PER_ITERATION,
                      "stopped_by_signal": False}))
    return 0


def main():
    argv = sys.argv[1:]
    if os.environ.get("FAKE_SB_LOG"):
        with open(os.environ["FAKE_SB_LOG"], "a") as f:
            f.write(json.dumps(argv) + "\n")
    if argv[:2] == ["tasks", "--json"]:
        print(json.dumps(TASKS))
        return 0
    if argv[0] == "train":
        task, method = arg(argv, "--task"), arg(argv, "--method")
        for i, a in enumerate(argv[:-1]):  # as the binary refuses an unknown --set key
            for item in argv[i + 1].split(",") if a == "--set" else []:
                key = item.split("=", 1)[0]
                if key.startswith("bogus") or (key.startswith("proximity.") and
                                               method in ("ppo", "trpo")):
                    print(f"skillbridge: error: --set: field '{key}': unknown setting",
                          file=sys.stderr)
                    return 1
                if key == "proximity.steps" and item.split("=", 1)[1].startswith("-"):
                    # the binary's range check (HrlConfig::Validate), which names no --set
                    print(f"skillbridge: error: config: field '{key}': value "
                          f"'{item.split('=', 1)[1]}': must be >= 0", file=sys.stderr)
                    return 1
        if os.environ.get("FAKE_SB_FAIL") == f"{task}/{method}":
            print(f"skillbridge: error: fake failure of {task}/{method}", file=sys.stderr)
            return 1
        run = arg(argv, "--run")
        budget = int(arg(argv, "--steps", "0"))
        seed = int(arg(argv, "--seed", "1"))
        resume = "--resume" in argv
        if os.path.exists(os.path.join(run, "config.toml")) and not resume:
            print(f"skillbridge: error: {run}: already holds a run", file=sys.stderr)
            return 1
        os.makedirs(run, exist_ok=True)
        with open(os.path.join(run, "config.toml"), "w") as f:
            f.write(f'kind = "hrl"\ntask = "{task}"\nmethod = "{method}"\n')
        time.sleep(float(os.environ.get("FAKE_SB_SLEEP", "0")))
        stopped = False
        done = budget if method != "no-tp" else 0
        wait_file = os.environ.get("FAKE_SB_WAIT")
        if wait_file and method != "no-tp" and not resume:
            got = []
            signal.signal(signal.SIGTERM, lambda *a: got.append(1))
            open(wait_file, "w").close()
            while not got:
                time.sleep(0.05)
            stopped, done = True, budget // 2
        steps = write_progress(run, done, budget, seed) if method != "no-tp" else 0
        open(os.path.join(run, "latest.sbck"), "w").write("fake")
        print(json.dumps({"env_steps": steps, "stopped_by_signal": stopped, "task": task,
                          "method": method}))
        return 0
    if argv[0] == "train-skill":
        return train_skill(argv)
    if argv[0] == "eval":
        run = arg(argv, "--run")
        n = int(arg(argv, "--episodes", "50"))
        seed = int(arg(argv, "--seed", "1"))
        assert os.path.exists(os.path.join(run, "latest.sbck"))
        rates = dict(kv.split(":") for kv in os.environ.get("FAKE_SB_RATES", "").split(",") if kv)
        rate = float(rates.get(str(seed), 0.5))
        print(json.dumps({"episodes": n, "mean_successes": 1.5, "std_successes": 0.5,
                          "seed": seed, "transitions": [], "success_rate": rate,
                          "deterministic": "--deterministic" in argv}))
        return 0
    if argv[0] == "collect":
        if "--out" in argv and os.environ.get("FAKE_SB_FAIL_COLLECT"):
            print("skillbridge: error: fake collect failure", file=sys.stderr)
            return 1
        print(json.dumps({"episodes": int(arg(argv, "--episodes", "1")), "states": 10}))
        return 0
    print(f"fake skillbridge: unknown command {argv}", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
