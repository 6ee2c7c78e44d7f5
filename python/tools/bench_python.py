"""The Python binding's speed (run by scripts/bench_python.sh, which sets PYTHONPATH):

1. single env: the loop of `skillbridge bench env` stepped from Python, against the same loop
   in C++ inside the module (_core._time_cpp_loop) on the same actions and seeds, so both run
   the very same episodes; interleaved repeats, medians. Binding overhead = Python / C++ - 1.
2. the `skillbridge bench env --json` figure of the same task, for reference;
3. make_vec(task, num_envs, 2 threads) stepped from Python against `skillbridge bench env
   --threads 2` (2 envs, one per thread, the slowest thread's time).
"""
import argparse
import json
import statistics
import subprocess
import time

import numpy as np

import skillbridge


def smooth_noise(count, dim, seed):
    """AR(1) noise in [-1, 1]: never constant, so contacts and resets vary as in training."""
    rng = np.random.default_rng(seed)
    x = np.zeros(dim)
    out = np.empty((count, dim))
    for i in range(count):
        x = 0.9 * x + 0.3 * rng.standard_normal(dim)
        out[i] = np.clip(x, -1.0, 1.0)
    return out


def time_python(task, actions, warmup, seed):
    env = skillbridge.make(task)
    rows = list(actions)  # one array per step, split before timing
    step, reset = env.step, env.reset
    reset(seed=seed)
    for a in rows[:warmup]:
        _, _, terminated, truncated, _ = step(a)
        if terminated or truncated:
            seed += 1
            reset(seed=seed)
    start = time.perf_counter()
    for a in rows[warmup:]:
        _, _, terminated, truncated, _ = step(a)
        if terminated or truncated:
            seed += 1
            reset(seed=seed)
    return time.perf_counter() - start


def time_vec(task, num_envs, threads, steps, warmup, seed):
    vec = skillbridge.make_vec(task, num_envs=num_envs, num_threads=threads)
    acts = smooth_noise(steps + warmup, num_envs * vec.spec.act_dim, seed)
    batches = [a.reshape(num_envs, vec.spec.act_dim) for a in acts]
    vec.reset(seed=seed)
    for b in batches[:warmup]:
        vec.step(b)
    start = time.perf_counter()
    for b in batches[warmup:]:
        vec.step(b)
    return num_envs * steps / (time.perf_counter() - start)


def cli_json(exe, *args):
    out = subprocess.run([exe, "bench", "env", "--json", *map(str, args)], check=True,
                         capture_output=True, text=True)
    return json.loads(out.stdout)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--exe", required=True)
    p.add_argument("--tasks", default="walker-forward,jaco-pick")
    p.add_argument("--steps", type=int, default=5000)
    p.add_argument("--warmup", type=int, default=200)
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--vec-envs", default="2,8,32",
                   help="sub-env counts of the vectorised runs, comma-separated")
    a = p.parse_args()
    print(f"bench python: {a.steps} timed env steps x {a.repeats} interleaved repeats, "
          f"skillbridge {skillbridge.__version__} ({skillbridge.build_flavor}), "
          f"gymnasium {'yes' if skillbridge.HAVE_GYMNASIUM else 'no'}")
    for task in a.tasks.split(","):
        dim = skillbridge.task_spec(task).act_dim
        py_t, cpp_t = [], []
        for r in range(a.repeats):
            actions = smooth_noise(a.warmup + a.steps, dim, 1 + r)
            seed = 1000 + 100 * r
            cpp_t.append(skillbridge._core._time_cpp_loop(task, actions, a.warmup, seed))
            py_t.append(time_python(task, actions, a.warmup, seed))
        py, cpp = statistics.median(py_t), statistics.median(cpp_t)
        us = 1e6 / a.steps
        print(f"{task}: single env")
        print(f"  C++ loop in the module     {a.steps / cpp:8.0f} env steps/s  ({cpp * us:.1f} us/step)")
        print(f"  Python loop, same actions  {a.steps / py:8.0f} env steps/s  ({py * us:.1f} us/step)")
        print(f"  binding overhead           {100 * (py / cpp - 1):8.1f} %  "
              f"(+{(py - cpp) * us:.2f} us/step; target < 10 %)")
        one = cli_json(a.exe, "--task", task, "--steps", a.steps, "--repeats", a.repeats)
        print(f"  skillbridge bench env      {one['env_steps_per_s']:8.0f} env steps/s  "
              f"(its own smooth-noise actions; Python / it = {a.steps / py / one['env_steps_per_s']:.2f})")
        two = cli_json(a.exe, "--task", task, "--steps", a.steps, "--repeats", a.repeats,
                       "--threads", 2)
        ref = two["threaded_env_steps_per_s"]
        print(f"{task}: vectorised, 2 threads (bench env --threads 2: {ref:.0f} env steps/s)")
        for n in (int(v) for v in a.vec_envs.split(",")):
            rates = [time_vec(task, n, 2, 2 * a.steps // n, a.warmup, 7 + r)
                     for r in range(a.repeats)]
            rate = statistics.median(rates)
            print(f"  make_vec({n} envs, 2 threads) {rate:8.0f} env steps/s  = {rate / ref:.2f} x "
                  f"bench env --threads 2 (target >= 0.9)")


if __name__ == "__main__":
    main()
