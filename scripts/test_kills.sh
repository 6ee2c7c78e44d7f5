#!/usr/bin/env bash
# Kills a training run with SIGKILL at random points, resumes it each time, and checks that the
# result equals an uninterrupted run's bit for bit (docs/reliability.md, "Kills").
#
#   scripts/test_kills.sh [KILLS]        (default 20 kills per run)
#
# For a `train-skill` run (walker-forward, TRPO) and a `train` run (walker-patrol, tp-dense),
# both with 2 workers, 1000 steps per worker and a checkpoint every iteration:
#   1. an uninterrupted reference run, timed;
#   2. the same run started, killed with `kill -9` after a random delay (a seeded schedule,
#      uniform over [0.05 s, S + 2 T / KILLS], T the run's time and S a resume's start-up), resumed with --resume, killed again, ... KILLS times;
#   3. a last --resume to the end; then latest.sbck is compared record by record
#      (scripts/checkpoint_diff.py, all records but the wall-clock) and progress.csv column by
#      column (all but wall_s and steps_per_s).
# Prints one line per kill and a verdict per run; exits non-zero if any run differs.
# Environment: SB (binary; default build/skillbridge), KILL_SEED (schedule seed; 1), STEPS (30000).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
SB=${SB:-$root/build/skillbridge}
kills=${1:-20}
steps=${STEPS:-30000}
RANDOM=${KILL_SEED:-1}
work=$(mktemp -d /tmp/sb-kills.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$root" || exit 1  # the skills are found relative to the repository
[[ -x $SB ]] || { echo "test_kills.sh: no skillbridge binary at $SB (set SB=...)" >&2; exit 1; }

skill_cmd=(train-skill --task walker-forward --algo trpo --steps "$steps" --workers 2 --seed 1
  --set steps_per_worker=1000 --checkpoint-every 1 --quiet)
hrl_cmd=(train --task walker-patrol --method tp-dense --steps "$steps" --workers 2 --seed 1
  --set steps_per_worker=1000 --checkpoint-every 1 --quiet)

# progress.csv without its wall-clock columns
strip_wall() {
  /usr/bin/python3 -c '
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
keep = [i for i, c in enumerate(rows[0]) if c not in ("wall_s", "steps_per_s")]
for r in rows: print(",".join(r[i] for i in keep))' "$1"
}

# check NAME CMD...: reference, killed-and-resumed, comparison
check() {
  local name=$1
  shift
  local ref=$work/$name-ref run=$work/$name-killed
  local t0 t1
  t0=$(date +%s.%N)
  "$SB" "$@" --run "$ref" >/dev/null 2>"$work/$name-ref.err" ||
    { echo "$name: the reference run failed: $(tail -n 3 "$work/$name-ref.err")"; return 1; }
  t1=$(date +%s.%N)
  local total
  total=$(/usr/bin/python3 -c "print(f'{$t1 - $t0:.2f}')")
  # a resume's start-up (loading, replaying the episodes in progress): a --resume of the
  # finished reference run, which trains nothing
  t0=$(date +%s.%N)
  "$SB" "$@" --run "$ref" --resume >/dev/null 2>&1
  t1=$(date +%s.%N)
  local startup
  startup=$(/usr/bin/python3 -c "print(f'{$t1 - $t0:.2f}')")
  echo "$name: uninterrupted run: $total s, $(($(wc -l <"$ref/progress.csv") - 1)) iterations; a resume's start-up: $startup s"
  local done_kills=0 finished_early=0 attempt=0
  while ((done_kills < kills)); do
    local resume=()
    [[ -f $run/config.toml ]] && resume=(--resume)  # also when killed before a checkpoint
    local delay
    delay=$(/usr/bin/python3 -c "print(f'{0.05 + ($RANDOM / 32767) * ($startup + 2 * $total / $kills - 0.05):.3f}')")
    "$SB" "$@" --run "$run" "${resume[@]}" >/dev/null 2>>"$work/$name-killed.err" &
    local pid=$!
    sleep "$delay"
    attempt=$((attempt + 1))
    if kill -9 "$pid" 2>/dev/null; then
      wait "$pid" 2>/dev/null
      done_kills=$((done_kills + 1))
      local at=-
      [[ -f $run/progress.csv ]] && at=$(($(wc -l <"$run/progress.csv") - 1))
      echo "  kill $done_kills after $delay s (progress.csv at $at iterations)"
    else
      wait "$pid"
      local rc=$?
      if [[ $rc -ne 0 ]]; then
        echo "$name: a resume exited with $rc before its kill: $(tail -n 3 "$work/$name-killed.err")"
        return 1
      fi
      finished_early=1
      echo "  the run finished before kill $((done_kills + 1)) (after $delay s)"
      break
    fi
  done
  "$SB" "$@" --run "$run" --resume >/dev/null 2>>"$work/$name-killed.err" ||
    { echo "$name: the final resume failed: $(tail -n 3 "$work/$name-killed.err")"; return 1; }
  local stray
  stray=$(find "$run" -name '*.tmp*' | wc -l)
  local ok=0
  echo -n "$name: after $done_kills kills: checkpoint: "
  /usr/bin/python3 "$root/scripts/checkpoint_diff.py" "$ref/latest.sbck" "$run/latest.sbck" || ok=1
  if diff <(strip_wall "$ref/progress.csv") <(strip_wall "$run/progress.csv") >"$work/$name.diff"; then
    echo "$name: progress.csv identical ($(($(wc -l <"$run/progress.csv") - 1)) rows, all columns but wall_s and steps_per_s)"
  else
    echo "$name: progress.csv DIFFERS:"
    head -n 10 "$work/$name.diff"
    ok=1
  fi
  echo "$name: leftover temporary files in the run directory: $stray"
  ((finished_early)) && echo "$name: note: only $done_kills of $kills kills landed before the run ended"
  ((ok == 0)) && echo "$name: PASS" || echo "$name: FAIL"
  return $ok
}

status=0
check train-skill "${skill_cmd[@]}" || status=1
check train "${hrl_cmd[@]}" || status=1
exit $status
