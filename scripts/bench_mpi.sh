#!/usr/bin/env bash
# Training over MPI ranks against threads (docs/distributed.md): env steps per second over whole
# iterations for 1 process x 2 threads and for `mpirun -np 2` x 1 thread each, the same task,
# seed and steps (the two runs compute the same numbers bit for bit), and the seconds per
# iteration the 2-rank run spends in communication (the gather of the batch, train-skill --json's
# comm_wall_s_this_call). Rates are env steps / the iterations' own wall time
# (iterations_wall_s_this_call: no process start, MPI start-up or network initialisation).
# The work runs in REPEATS rounds, threads then ranks back to back in each; the median over
# rounds of each rate and of their ratio is printed. Needs 2 free cores.
#
# MODE=hrl benchmarks `train` instead (transition policies, default task walker-patrol, METHOD
# tp-dense, the shipped skills): the rate is env steps / the run's iteration wall time from its
# progress.csv, and the communication is the gathers of the segments, the predictor batches and
# the updates' results.
#
#   scripts/bench_mpi.sh [task]    (env: SB, MODE=skill|hrl, ALGO=trpo, METHOD=tp-dense, ITERS=3,
#                                   REPEATS=3, STEPS_PER_WORKER=5000)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
SB=${SB:-$root/build/skillbridge}
MODE=${MODE:-skill}
[[ $MODE == skill || $MODE == hrl ]] || { echo "bench_mpi.sh: MODE=$MODE: skill or hrl" >&2; exit 1; }
task=${1:-$([[ $MODE == hrl ]] && echo walker-patrol || echo walker-forward)}
ALGO=${ALGO:-trpo}
METHOD=${METHOD:-tp-dense}
ITERS=${ITERS:-3}
REPEATS=${REPEATS:-3}
STEPS_PER_WORKER=${STEPS_PER_WORKER:-5000}
[[ -x $SB ]] || { echo "bench_mpi.sh: no skillbridge binary at $SB (set SB=...)" >&2; exit 1; }
command -v mpirun >/dev/null || { echo "bench_mpi.sh: no mpirun (scripts/setup.sh)" >&2; exit 1; }
mpi=(mpirun -np 2 --oversubscribe)
[[ $(id -u) -eq 0 ]] && mpi+=(--allow-run-as-root)
work=$(mktemp -d /tmp/sb-bench-mpi.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$root"
if [[ $MODE == hrl ]]; then
  args=(train --task "$task" --method "$METHOD" --seed 1 --quiet --json
    --steps $((2 * STEPS_PER_WORKER * ITERS)) --set "steps_per_worker=$STEPS_PER_WORKER"
    --checkpoint-every 1000)
  what=$METHOD
else
  args=(train-skill --task "$task" --algo "$ALGO" --seed 1 --quiet --json
    --set "steps_per_worker=$STEPS_PER_WORKER,max_iters=$ITERS" --checkpoint-every 1000)
  what=$ALGO
fi

echo "bench_mpi: $task, $what, $ITERS iterations of 2 x $STEPS_PER_WORKER steps, $REPEATS rounds"
echo "round,threads_steps_per_s,ranks_steps_per_s,ratio,comm_s_per_iteration"
for ((r = 1; r <= REPEATS; r++)); do
  "$SB" "${args[@]}" --workers 2 --run "$work/t$r" >"$work/t$r.json"
  "${mpi[@]}" "$SB" "${args[@]}" --workers 1 --run "$work/m$r" >"$work/m$r.json"
  /usr/bin/python3 - "$work/t$r.json" "$work/m$r.json" "$r" "$work/t$r" "$work/m$r" <<'PY'
import csv, json, sys
t, m = (json.loads(open(p).read().strip().splitlines()[-1]) for p in sys.argv[1:3])
def rate(j, run):
    if "iterations_wall_s_this_call" in j:  # train-skill
        return j["env_steps_this_call"] / j["iterations_wall_s_this_call"]
    last = list(csv.DictReader(open(run + "/progress.csv")))[-1]  # train: a fresh run
    return float(last["env_steps"]) / float(last["wall_s"])
rate_t, rate_m = rate(t, sys.argv[4]), rate(m, sys.argv[5])
comm = m["comm_wall_s_this_call"] / m["iterations_this_call"]
print(f"{sys.argv[3]},{rate_t:.0f},{rate_m:.0f},{rate_m / rate_t:.3f},{comm:.4f}")
PY
done | tee "$work/rounds.csv"
/usr/bin/python3 - "$work/rounds.csv" <<'PY'
import statistics, sys
rows = [l.split(",") for l in open(sys.argv[1]).read().split()]
med = lambda k: statistics.median(float(r[k]) for r in rows)
print(f"median: 1 process x 2 threads {med(1):.0f} steps/s, 2 ranks x 1 thread {med(2):.0f} "
      f"steps/s, ratio {med(3):.3f} (target >= 0.9); communication {med(4) * 1000:.1f} ms per "
      "iteration")
PY
