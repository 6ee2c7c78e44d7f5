#!/usr/bin/env bash
# Training throughput on a task (default walker-forward): env steps per second over whole TRPO
# and PPO iterations (collection + GAE + normaliser + update) with W = 1 and W = 2, next to the
# raw single-thread env stepping rate of `skillbridge bench env`. Fresh runs from seed 1, the
# reference's 10000 steps per worker per iteration; each configuration is run REPEATS times and
# the median, min and max of env_steps_per_s (train-skill --json: steps / wall time of the call,
# network initialisation and checkpoint writes included) are printed.
#
#   scripts/bench_train.sh [task]      (env: SB, ITERS=3, REPEATS=3, STEPS_PER_WORKER=10000,
#                                       ALGOS="trpo ppo", OUT=bench_train.csv)
# Prints the load average before and after: the figures are only comparable on a quiet machine.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
SB=${SB:-$root/../build-skills/skillbridge}
task=${1:-walker-forward}
ITERS=${ITERS:-3}
REPEATS=${REPEATS:-3}
STEPS_PER_WORKER=${STEPS_PER_WORKER:-10000}
ALGOS=${ALGOS:-trpo ppo}
OUT=${OUT:-bench_train.csv}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

echo "bench train: task $task, $ITERS iterations x $STEPS_PER_WORKER steps/worker, $REPEATS repeats"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"

median_min_max() {
  python3 -c '
import statistics, sys
x = sorted(float(v) for v in sys.argv[1:])
print(f"{statistics.median(x):.0f} {x[0]:.0f} {x[-1]:.0f}")' "$@"
}

raw=$("$SB" bench env --task "$task" --steps 5000 --repeats 5 --json)
raw_rate=$(python3 -c 'import json,sys; print(round(json.loads(sys.argv[1])["env_steps_per_s"]))' "$raw")
echo "raw env stepping (bench env, 1 thread, smooth-noise actions): $raw_rate env steps/s"
echo "config,workers,median_steps_per_s,min,max,ratio_to_raw" >"$OUT"
echo "raw,1,$raw_rate,,,1.00" >>"$OUT"

declare -A median
for algo in $ALGOS; do
  for w in 1 2; do
    rates=()
    for r in $(seq 1 "$REPEATS"); do
      dir=$tmp/$algo-w$w-$r
      json=$("$SB" train-skill --task "$task" --algo "$algo" --workers "$w" --seed 1 \
        --run "$dir" --set "steps_per_worker=$STEPS_PER_WORKER,max_iters=$ITERS" --json --quiet)
      rates+=("$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["env_steps_per_s"])' "$json")")
    done
    read -r med lo hi <<<"$(median_min_max "${rates[@]}")"
    median[$algo-$w]=$med
    ratio=$(python3 -c "print(f'{$med / $raw_rate:.2f}')")
    echo "$algo W=$w: $med env steps/s (min $lo, max $hi), ${ratio}x the raw env rate"
    echo "$algo,$w,$med,$lo,$hi,$ratio" >>"$OUT"
  done
  python3 -c "
m1, m2, raw = ${median[$algo-1]}, ${median[$algo-2]}, $raw_rate
print(f'$algo: learner overhead at W=1 {100 * (1 - m1 / raw):.0f}% of the raw rate; W=2 / W=1 = {m2 / m1:.2f}x')"
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "table: $OUT"
