#!/usr/bin/env bash
# Training throughput on a task (default walker-forward): env steps per second over whole TRPO
# and PPO iterations (collection + GAE + normaliser + update) with W = 1 and W = 2, next to the
# raw single-thread env stepping rate of `skillbridge bench env`. Fresh runs from seed 1, the
# reference's 10000 steps per worker per iteration.
#
# The host's speed can drift by a quarter from one minute to the next (a shared virtual
# machine), so the work runs in REPEATS rounds; each round measures, back to back, the raw rate
# and per algorithm a W = 1 run, a W = 2 run and two W = 1 runs at once (separate processes:
# the same work with no barrier between the workers and no shared update, the machine's own
# ceiling for W = 2), and the raw rate just before and just after each W = 1 run. Every ratio is
# taken within a round and the median over rounds printed:
#   - learner overhead at W = 1: 1 - rate(W = 1) / raw rate (the mean of the two around it),
#     with the default update threads
#     (PPO's W = 1 update splits into a policy and a value task on two threads) and with
#     update_threads = 1 (the whole run on one core);
#   - W = 2 / W = 1 for both W = 1 runs, and W = 2 / (two W = 1 processes on one core each);
#   - the share of the iterations' wall time spent collecting rollouts;
#   - env stepping alone on two threads of one process (bench env --threads 2), over the slowest
#     thread's time (what a synchronous W = 2 collection can reach) and as the sum of the two
#     threads' own rates (what two processes reach);
# rates are env steps / the iterations' own wall time (train_wall_s_total of train-skill --json:
# no process start, network initialisation or checkpoint writes). Once per configuration, the
# CPU per env step (user + sys, /usr/bin/time, all threads) with start-up removed by
# subtracting a 1-iteration run: (cpu(ITERS) - cpu(1)) / ((ITERS - 1) W steps); at W = 2 it
# counts both threads (the cost of the parallel update, not the speed-up).
# Every figure needs an otherwise idle machine (2 free cores for W = 2).
#
#   scripts/bench_train.sh [task]      (env: SB, ITERS=3, REPEATS=5, STEPS_PER_WORKER=10000,
#                                       ALGOS="trpo ppo", OUT=bench_train.csv, INIT)
# INIT=<checkpoint> warm-starts every run from a trained policy (train-skill --init-from), e.g.
# robots/walker2d/skills/walker-forward/latest.sbck: the regime most of a training run spends
# its time in (1000-step episodes, few resets) instead of the first iterations of a fresh run
# (episodes of ~27 steps, where resets dominate).
# Estimated at about 6 minutes on an idle 2-core machine with the defaults.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/bench_lib.sh"
SB=${SB:-$root/../build-skills/skillbridge}
task=${1:-walker-forward}
ITERS=${ITERS:-3}
REPEATS=${REPEATS:-5}
STEPS_PER_WORKER=${STEPS_PER_WORKER:-10000}
ALGOS=${ALGOS:-trpo ppo}
OUT=${OUT:-bench_train.csv}
INIT=${INIT:-}
init_args=()
[ -n "$INIT" ] && init_args=(--init-from "$INIT")
[ "$ITERS" -ge 2 ] || { echo "ITERS must be >= 2 (a 1-iteration run is subtracted)" >&2; exit 2; }
bench_start "bench train: task $task, $ITERS iterations x $STEPS_PER_WORKER steps/worker, $REPEATS rounds, ${INIT:+warm start from $INIT}${INIT:-fresh runs}"

raw_rate() {
  "$SB" bench env --task "$task" --steps 5000 --repeats 3 --json |
    python3 -c 'import json, sys; print(json.load(sys.stdin)["env_steps_per_s"])'
}

# env stepping alone on two threads of one process, as "<one thread> <two threads, slowest
# thread's time> <sum of the two threads' rates>": what a synchronous W = 2 can reach at best
threads_rate() {
  "$SB" bench env --task "$task" --steps 10000 --repeats 3 --threads 2 --json |
    python3 -c 'import json, sys; j = json.load(sys.stdin)
print(j["env_steps_per_s"], j["threaded_env_steps_per_s"], j["threaded_sum_of_thread_rates"])'
}

# train ALGO W ITERS SEED NAME [SETTINGS]: appends "<rate> <collection share> <cpu seconds>" to
# $tmp/NAME; SETTINGS are extra --set key=value pairs
train() {
  local algo=$1 w=$2 iters=$3 seed=$4 name=$5 extra=${6:+,$6} dir json
  dir=$tmp/run-$name-$RANDOM$RANDOM
  json=$(/usr/bin/time -o "$dir.time" -f "%U %S" "$SB" train-skill --task "$task" --algo "$algo" \
    --workers "$w" --seed "$seed" --run "$dir" \
    --set "steps_per_worker=$STEPS_PER_WORKER,max_iters=$iters$extra" "${init_args[@]}" --json --quiet)
  python3 -c '
import json, sys
j = json.loads(sys.argv[1])
cpu = sum(float(v) for v in open(sys.argv[2]).read().split())
print(j["env_steps"] / j["train_wall_s_total"],
      j["collect_wall_s_this_call"] / j["iterations_wall_s_this_call"], cpu)' "$json" "$dir.time" \
    >>"$tmp/$name"
  rm -rf "$dir" "$dir.time"
}

# bracketed NAME ARGS...: a train run with the raw rate measured just before and just after it
# (the host's speed drifts within a minute), "<before> <after>" appended to $tmp/raw-NAME
bracketed() {
  local name=$5 before
  before=$(raw_rate)
  train "$@"
  echo "$before $(raw_rate)" >>"$tmp/raw-$name"
}

for r in $(seq 1 "$REPEATS"); do
  threads_rate >>"$tmp/threads"
  for algo in $ALGOS; do
    bracketed "$algo" 1 "$ITERS" 1 "$algo-w1"
    # PPO's W = 1 update runs on two threads by default; the same run on one core, the unit the
    # scaling of the rollout workers is measured against
    bracketed "$algo" 1 "$ITERS" 1 "$algo-w1-1t" update_threads=1
    train "$algo" 2 "$ITERS" 1 "$algo-w2"
    train "$algo" 1 "$ITERS" 1 "$algo-pair-a" update_threads=1 &
    train "$algo" 1 "$ITERS" 2 "$algo-pair-b" update_threads=1
    wait
  done
  echo "round $r/$REPEATS done (load $(cut -d' ' -f1 /proc/loadavg))"
done
for algo in $ALGOS; do
  for w in 1 2; do train "$algo" "$w" 1 1 "$algo-w$w-one"; done
done

python3 - "$tmp" "$ALGOS" "$ITERS" "$STEPS_PER_WORKER" "$OUT" <<'EOF'
import os, statistics, sys
tmp, algos, iters, spw, out = sys.argv[1], sys.argv[2].split(), int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]

def rows(name):
    return [[float(v) for v in line.split()] for line in open(f"{tmp}/{name}")]

def med(xs):
    return statistics.median(xs)

def span(xs):
    return f"{min(xs):.2f}-{max(xs):.2f}"

raw_of = {name: [(r[0] + r[1]) / 2 for r in rows(f"raw-{name}")]
          for algo in algos for name in (f"{algo}-w1", f"{algo}-w1-1t")}
raw = [r for rs in raw_of.values() for r in rs]
print(f"raw env stepping (bench env, 1 thread, smooth-noise actions): median {med(raw):.0f} env steps/s "
      f"(rounds: {min(raw):.0f}-{max(raw):.0f})")
thr = rows("threads")
sync = [t[1] / t[0] for t in thr]
free = [t[2] / t[0] for t in thr]
print(f"env stepping on two threads of one process: {med(sync):.2f}x one thread with a barrier "
      f"(rounds {span(sync)}), {med(free):.2f}x as the sum of the threads' own rates "
      f"(rounds {span(free)})")
table = ["config,workers,median_steps_per_s,median_ratio,ratio_range,collection_share,cpu_us_per_step"]
table.append(f"raw,1,{med(raw):.0f},1.00,,,{1e6 / med(raw):.1f}")
for algo in algos:
    w1, w1t, w2 = rows(f"{algo}-w1"), rows(f"{algo}-w1-1t"), rows(f"{algo}-w2")
    pair = [a[0] + b[0] for a, b in zip(rows(f"{algo}-pair-a"), rows(f"{algo}-pair-b"))]
    cpu_us = {}
    for w, runs in ((1, w1), (2, w2)):
        one = rows(f"{algo}-w{w}-one")[0][2]
        cpu_us[w] = 1e6 * (med([r[2] for r in runs]) - one) / ((iters - 1) * w * spw)
    over = [1 - a[0] / x for a, x in zip(w1, raw_of[f"{algo}-w1"])]
    over1 = [1 - a[0] / x for a, x in zip(w1t, raw_of[f"{algo}-w1-1t"])]
    scale = [b[0] / a[0] for a, b in zip(w1, w2)]
    scale1 = [b[0] / a[0] for a, b in zip(w1t, w2)]
    ceiling = [p / a[0] for a, p in zip(w1t, pair)]
    of_ceiling = [b[0] / p for b, p in zip(w2, pair)]
    print(f"{algo} W=1: {med([r[0] for r in w1]):.0f} env steps/s; learner overhead {100 * med(over):.0f}% "
          f"of the raw rate (rounds {100 * min(over):.0f}-{100 * max(over):.0f}%; target < 25%); "
          f"collection {100 * med([r[1] for r in w1]):.0f}% of the wall time; CPU {cpu_us[1]:.1f} us/step")
    print(f"{algo} W=1, update_threads=1: {med([r[0] for r in w1t]):.0f} env steps/s; learner overhead "
          f"{100 * med(over1):.0f}% (rounds {100 * min(over1):.0f}-{100 * max(over1):.0f}%)")
    print(f"{algo} W=2: {med([r[0] for r in w2]):.0f} env steps/s; W=2 / W=1 = {med(scale):.2f}x "
          f"(rounds {span(scale)}; target >= 1.8x), / W=1 on one core = {med(scale1):.2f}x "
          f"(rounds {span(scale1)}); collection {100 * med([r[1] for r in w2]):.0f}%; "
          f"CPU {cpu_us[2]:.1f} us/step (both threads)")
    print(f"{algo} ceiling: two W=1 processes (update_threads=1) at once {med(ceiling):.2f}x one "
          f"(rounds {span(ceiling)}); W=2 reaches {100 * med(of_ceiling):.0f}% of it")
    table.append(f"{algo},1,{med([r[0] for r in w1]):.0f},{1 - med(over):.2f},{span([1 - o for o in over])},"
                 f"{med([r[1] for r in w1]):.2f},{cpu_us[1]:.1f}")
    table.append(f"{algo}-1t,1,{med([r[0] for r in w1t]):.0f},{1 - med(over1):.2f},"
                 f"{span([1 - o for o in over1])},{med([r[1] for r in w1t]):.2f},")
    table.append(f"{algo},2,{med([r[0] for r in w2]):.0f},{med(scale):.2f},{span(scale)},"
                 f"{med([r[1] for r in w2]):.2f},{cpu_us[2]:.1f}")
    table.append(f"{algo}-pair,2,{med(pair):.0f},{med(ceiling):.2f},{span(ceiling)},,")
with open(out + ".tmp", "w") as f:
    f.write("\n".join(table) + "\n")
os.replace(out + ".tmp", out)
EOF
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "table: $OUT (ratio: to the raw rate for W = 1, to W = 1 for W = 2 and to W = 1 on one core for the pair)"
