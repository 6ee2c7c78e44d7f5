#!/usr/bin/env bash
# Training throughput on a task (default walker-forward): env steps per second over whole TRPO
# and PPO iterations (collection + GAE + normaliser + update) with W = 1 and W = 2, next to the
# raw single-thread env stepping rate of `skillbridge bench env`. Fresh runs from seed 1, the
# reference's 10000 steps per worker per iteration; each configuration is run REPEATS times and
# the median, min and max are printed of
#   - env steps/s over whole iterations: env steps / train_wall_s_total of train-skill --json
#     (the iterations' own wall time: no process start, network initialisation or checkpoint
#     writes), its ratio to the raw rate, and W = 2 / W = 1;
#   - CPU per env step (user + sys of the process, /usr/bin/time, all threads), start-up
#     removed by subtracting a 1-iteration run: (cpu(ITERS) - cpu(1)) / ((ITERS - 1) W steps),
#     and the learner overhead 1 - raw_cpu_per_step / train_cpu_per_step with raw_cpu_per_step
#     = 1 / raw rate (the raw bench is one thread, so on an idle core its wall time is its CPU).
# Every figure needs an idle machine (2 free cores for W = 2): under load the raw rate, a wall
# rate, understates the raw CPU rate, and the CPU overhead comes out too low (even negative).
# At W = 2 the CPU per step counts both threads (it shows the cost of the parallel update, not
# the speed-up).
#
#   scripts/bench_train.sh [task]      (env: SB, ITERS=3, REPEATS=3, STEPS_PER_WORKER=10000,
#                                       ALGOS="trpo ppo", OUT=bench_train.csv)
# Also printed: two W = 1 runs at once as separate processes, the machine's own ceiling for W = 2
# (the same work with no barrier between the workers and no shared update).
# Estimated at about 2.5 minutes on an idle 2-core machine with the defaults (20 short runs).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
SB=${SB:-$root/../build-skills/skillbridge}
task=${1:-walker-forward}
ITERS=${ITERS:-3}
REPEATS=${REPEATS:-3}
STEPS_PER_WORKER=${STEPS_PER_WORKER:-10000}
ALGOS=${ALGOS:-trpo ppo}
OUT=${OUT:-bench_train.csv}
[ "$ITERS" -ge 2 ] || { echo "ITERS must be >= 2 (a 1-iteration run is subtracted)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "needs /usr/bin/time (Debian package: time)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

echo "bench train: task $task, $ITERS iterations x $STEPS_PER_WORKER steps/worker, $REPEATS repeats"
echo "binary: $SB ($("$SB" --version))"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"

median_min_max() {
  python3 -c '
import statistics, sys
x = sorted(float(v) for v in sys.argv[1:])
print(f"{statistics.median(x):.6g} {x[0]:.6g} {x[-1]:.6g}")' "$@"
}
json_field() { python3 -c 'import json,sys; print(json.loads(sys.argv[1])[sys.argv[2]])' "$1" "$2"; }

# runs train-skill; prints "<env steps/s over iterations> <cpu seconds> <collection share of the
# iterations' wall time>"
train() {
  local algo=$1 w=$2 iters=$3 dir=$4 json cpu
  json=$(/usr/bin/time -o "$dir.time" -f "%U %S" "$SB" train-skill --task "$task" --algo "$algo" \
    --workers "$w" --seed 1 --run "$dir" \
    --set "steps_per_worker=$STEPS_PER_WORKER,max_iters=$iters" --json --quiet)
  cpu=$(awk '{print $1 + $2}' "$dir.time")
  python3 -c '
import json, sys
j = json.loads(sys.argv[1])
print(j["env_steps"] / j["train_wall_s_total"], sys.argv[2],
      j["collect_wall_s_this_call"] / j["iterations_wall_s_this_call"])' "$json" "$cpu"
}

raw=$("$SB" bench env --task "$task" --steps 5000 --repeats 5 --json)
raw_rate=$(json_field "$raw" env_steps_per_s)
raw_us=$(python3 -c "print(1e6 / $raw_rate)")
printf 'raw env stepping (bench env, 1 thread, smooth-noise actions): %.0f env steps/s, %.1f us/step\n' \
  "$raw_rate" "$raw_us"
# what two cores of this machine give two independent env processes: the ceiling for W = 2
"$SB" bench env --task "$task" --steps 5000 --repeats 5 --json >"$tmp/pair1.json" &
pair_pid=$!
"$SB" bench env --task "$task" --steps 5000 --repeats 5 --json >"$tmp/pair2.json"
wait "$pair_pid"
pair=$(python3 -c '
import json, sys
a, b = (json.load(open(f))["env_steps_per_s"] for f in sys.argv[2:])
print(f"{(a + b) / float(sys.argv[1]):.2f}")' "$raw_rate" "$tmp/pair1.json" "$tmp/pair2.json")
echo "two bench env processes at once: ${pair}x the single rate (the machine's own two-core scaling)"
echo "config,workers,median_steps_per_s,min,max,ratio_to_raw,cpu_us_per_step,cpu_overhead" >"$OUT"
printf 'raw,1,%.0f,,,1.00,%.1f,\n' "$raw_rate" "$raw_us" >>"$OUT"

declare -A median
for algo in $ALGOS; do
  for w in 1 2; do
    rates=() cpus=() shares=()
    for r in $(seq 1 "$REPEATS"); do
      read -r rate cpu share <<<"$(train "$algo" "$w" "$ITERS" "$tmp/$algo-w$w-$r")"
      rates+=("$rate")
      cpus+=("$cpu")
      shares+=("$share")
    done
    read -r _ cpu1 _ <<<"$(train "$algo" "$w" 1 "$tmp/$algo-w$w-one")"
    read -r med lo hi <<<"$(median_min_max "${rates[@]}")"
    read -r cpu_med _ _ <<<"$(median_min_max "${cpus[@]}")"
    read -r share_med _ _ <<<"$(median_min_max "${shares[@]}")"
    median[$algo-$w]=$med
    read -r ratio us overhead <<<"$(python3 -c "
us = 1e6 * ($cpu_med - $cpu1) / (($ITERS - 1) * $w * $STEPS_PER_WORKER)
over = f'{100 * (1 - $raw_us / us):.0f}' if us > 0 else 'n/a'  # too short to resolve
print(f'{$med / $raw_rate:.2f} {us:.1f} {over}')")"
    printf '%s W=%s: %.0f env steps/s over iterations (min %.0f, max %.0f), %sx the raw rate; CPU %s us/step (CPU learner overhead %s%%); collection %.0f%% of the wall time\n' \
      "$algo" "$w" "$med" "$lo" "$hi" "$ratio" "$us" "$overhead" "$(python3 -c "print(100 * $share_med)")"
    printf '%s,%s,%.0f,%.0f,%.0f,%s,%s,%s\n' "$algo" "$w" "$med" "$lo" "$hi" "$ratio" "$us" \
      "$overhead" >>"$OUT"
  done
  # the same work as two processes: two W = 1 runs at once (seeds 1 and 2), the ceiling for W = 2
  # on this machine (no barrier between the workers, no shared update)
  ( train "$algo" 1 "$ITERS" "$tmp/$algo-pair-a" >"$tmp/$algo-pair-a.out" ) &
  pair_job=$!
  train "$algo" 1 "$ITERS" "$tmp/$algo-pair-b" >"$tmp/$algo-pair-b.out"
  wait "$pair_job"
  pair_sum=$(awk '{s += $1} END {print s}' "$tmp/$algo-pair-a.out" "$tmp/$algo-pair-b.out")
  python3 -c "
m1, m2, raw, pair = ${median[$algo-1]}, ${median[$algo-2]}, $raw_rate, $pair_sum
print(f'$algo: wall-clock learner overhead at W=1 {100 * (1 - m1 / raw):.0f}% of the raw rate (target < 25%); W=2 / W=1 = {m2 / m1:.2f}x (target >= 1.8x); two W=1 processes at once: {pair / m1:.2f}x, so W=2 reaches {100 * m2 / pair:.0f}% of that ceiling')"
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "table: $OUT"
