#!/usr/bin/env bash
# The method's speed against a primitive's (issue 14, "Speed of the method"): env steps per
# second of `train` (transition policies and proximity predictors, default walker-patrol tp-dense)
# and of `train-skill` (one primitive of the same robot, default walker-forward with its shipped
# configuration), both with the same W, fresh runs from seed 1, and their ratio (target >= 0.8).
#
# The host's speed drifts from minute to minute (a shared virtual machine), so the work runs in
# ROUNDS rounds of one `train-skill` run and one `train` run back to back, in alternating order,
# and every ratio is taken within a round; the median over rounds is printed. Rates are env steps
# over the iterations' own wall time (progress.csv's cumulative wall_s: no process start,
# skill loading or checkpoint writes), over all ITERS iterations and over iterations 2..ITERS
# (the steady state: in a fresh `train` run the first iteration's predictors may have no failure
# states to train on yet). CPU per env step (user + sys of the process, all threads, start-up
# included, /usr/bin/time) is printed beside them: on a loaded machine it moves less than the
# wall clock, and the ratio of CPU per step is what a free machine's wall-clock ratio would show
# when both runs keep W cores busy.
#
#   scripts/bench_method.sh    (env: SB=build/skillbridge, ROUNDS=3, ITERS=3, WORKERS=2,
#                               STEPS_PER_WORKER=10000, TASK=walker-patrol, METHOD=tp-dense,
#                               SKILL=walker-forward, METHOD_SET="": more comma-separated
#                               key=value settings for `train`, e.g. proximity.steps=157;
#                               SKILL_SET="": the same for `train-skill`, e.g. the shipped
#                               jaco-catch's base, network.base_controller=stateless-catch)
# On a free machine the default run takes about a minute (docs/benchmarks.md, "Session 27":
# 0.60 x at the reference's 785 predictor steps, 0.88-0.89 x with METHOD_SET=proximity.steps=157).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/bench_lib.sh"
SB=${SB:-$root/build/skillbridge}
ROUNDS=${ROUNDS:-3}
ITERS=${ITERS:-3}
WORKERS=${WORKERS:-2}
STEPS_PER_WORKER=${STEPS_PER_WORKER:-10000}
TASK=${TASK:-walker-patrol}
METHOD=${METHOD:-tp-dense}
SKILL=${SKILL:-walker-forward}
METHOD_SET=${METHOD_SET:-}
SKILL_SET=${SKILL_SET:-}
[ "$ITERS" -ge 2 ] || { echo "ITERS must be >= 2 (iterations 2..ITERS are the steady state)" >&2; exit 2; }
bench_start "bench method: train $TASK $METHOD${METHOD_SET:+ ($METHOD_SET)} vs train-skill $SKILL${SKILL_SET:+ ($SKILL_SET)}, W = $WORKERS, $ITERS iterations x $STEPS_PER_WORKER steps/worker, $ROUNDS rounds"

# measure NAME COMMAND...: runs the command with --run DIR --json appended, then appends
# "<rate all iterations> <rate iterations 2..> <cpu us per env step> <env steps per iteration>
# <collection s per iteration> <update s per iteration>" to $tmp/NAME (the phases from the
# command's --json summary: train-skill reports its iterations' and its rollouts' wall time,
# train its rollouts' and its updates')
measure() {
  local name=$1 dir
  shift
  dir=$tmp/run-$name-$RANDOM$RANDOM
  /usr/bin/time -o "$dir.time" -f "%U %S" "$@" --run "$dir" --quiet --json >"$dir.json"
  /usr/bin/python3 - "$dir/progress.csv" "$dir.time" "$dir.json" >>"$tmp/$name" <<'EOF'
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
steps = [float(r["env_steps"]) for r in rows]
wall = [float(r["wall_s"]) for r in rows]
cpu = sum(float(v) for v in open(sys.argv[2]).read().split())
summary = json.loads(open(sys.argv[3]).read().strip().splitlines()[-1])
nan = float("nan")  # a binary from before these fields
collect = summary.get("collect_wall_s_this_call", nan)
update = summary.get("update_wall_s_this_call", summary.get("iterations_wall_s_this_call", nan) - collect)
n = len(rows)
print(steps[-1] / wall[-1], (steps[-1] - steps[0]) / (wall[-1] - wall[0]), 1e6 * cpu / steps[-1],
      steps[-1] / n, collect / n, update / n)
EOF
  rm -rf "$dir" "$dir.time" "$dir.json"
}

skill() {
  measure skill "$SB" train-skill --task "$SKILL" --workers "$WORKERS" --seed 1 \
    --set "steps_per_worker=$STEPS_PER_WORKER,max_iters=$ITERS${SKILL_SET:+,$SKILL_SET}"
}
method() {
  measure method "$SB" train --task "$TASK" --method "$METHOD" --workers "$WORKERS" --seed 1 \
    --steps $((ITERS * WORKERS * STEPS_PER_WORKER)) --max-iterations "$ITERS" \
    --set "steps_per_worker=$STEPS_PER_WORKER${METHOD_SET:+,$METHOD_SET}"
}

for r in $(seq 1 "$ROUNDS"); do
  if ((r % 2 == 1)); then skill && method; else method && skill; fi
  echo "round $r/$ROUNDS done (load $(cut -d' ' -f1 /proc/loadavg))"
done

/usr/bin/python3 - "$tmp" <<'EOF'
import statistics, sys
tmp = sys.argv[1]
rows = {n: [[float(v) for v in line.split()] for line in open(f"{tmp}/{n}")] for n in ("skill", "method")}
med = statistics.median
def span(xs):
    return f"{min(xs):.2f}-{max(xs):.2f}"
for col, what in ((0, "all iterations"), (1, "iterations 2..")):
    s = [r[col] for r in rows["skill"]]
    m = [r[col] for r in rows["method"]]
    ratio = [b / a for a, b in zip(s, m)]
    print(f"{what}: train-skill {med(s):.0f} env steps/s, train {med(m):.0f}; "
          f"train / train-skill = {med(ratio):.2f} (rounds {span(ratio)}; target >= 0.80)")
s = [r[2] for r in rows["skill"]]
m = [r[2] for r in rows["method"]]
ratio = [a / b for a, b in zip(s, m)]
print(f"CPU per env step (all threads, start-up included): train-skill {med(s):.1f} us, "
      f"train {med(m):.1f} us; train-skill / train = {med(ratio):.2f} (rounds {span(ratio)})")
# where an iteration's wall time goes, and what train's rollout alone allows: its env steps per
# second of collection against train-skill's per second of whole iteration
for name in ("skill", "method"):
    r = rows[name]
    print(f"per iteration, {'train-skill' if name == 'skill' else 'train'}: "
          f"{med([x[3] for x in r]):.0f} env steps, {med([x[4] for x in r]):.3f} s collecting + "
          f"{med([x[5] for x in r]):.3f} s updating")
bound = [(m[3] / m[4]) / (s[3] / (s[4] + s[5])) for s, m in zip(rows["skill"], rows["method"])]
print(f"train's collection alone / train-skill's whole iteration = {med(bound):.2f} "
      f"(rounds {span(bound)}): the ratio train would reach if its updates took no time")
EOF
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
