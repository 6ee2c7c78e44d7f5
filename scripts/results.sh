#!/usr/bin/env bash
# Trains and evaluates every method on one complex task, in the background and resumably, then
# writes the table and learning curves of docs/results.md (scripts/results_report.py).
#
#   scripts/results.sh start [TASK]    start the driver unless it runs (default walker-patrol)
#   scripts/results.sh status [TASK]   one line per method: iteration, env steps, state
#   scripts/results.sh stop [TASK]     SIGTERM to the training process (it checkpoints) and driver
#   scripts/results.sh report [TASK]   table + plot from what exists so far
#
# Idempotent: `start` resumes every method's run from its checkpoint, skips evaluated ones.
# Each method trains for STEPS env steps (the same budget for all, documented in the report),
# in chunks of CHUNK iterations, then `skillbridge eval --episodes 50` (the paper's tables:
# success count mean and std over 50 episodes) writes eval.json next to the run.
#
# Environment: SB (skillbridge binary, default ../build/skillbridge; pin a copy so a rebuild
# cannot change a run under way), RESULTS_DIR (default <repo>/runs/results), STEPS (8000000),
# WORKERS (2), SEED (1), CHUNK (25), METHODS (default "tp-dense no-tp tp-sparse tp-task trpo ppo"),
# SKILLS (default robots/<robot>/skills), DRIVER (a name, default main: drivers with different
# names and disjoint METHODS run side by side; results do not depend on it).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
SB=${SB:-$root/../build/skillbridge}
RESULTS_DIR=${RESULTS_DIR:-$root/runs/results}
STEPS=${STEPS:-8000000}
WORKERS=${WORKERS:-2}
SEED=${SEED:-1}
CHUNK=${CHUNK:-25}
METHODS=${METHODS:-tp-dense no-tp tp-sparse tp-task trpo ppo}
# Debian's python3 has python3-matplotlib (scripts/setup.sh); a python3 earlier in PATH may not
PYTHON=${PYTHON:-$([[ -x /usr/bin/python3 ]] && echo /usr/bin/python3 || echo python3)}
EVAL_EPISODES=50
EVAL_SEED=1000

cmd=${1:-start}
task=${2:-walker-patrol}
robot=walker2d
[[ $task == jaco-* ]] && robot=jaco
SKILLS=${SKILLS:-$root/robots/$robot/skills}
task_dir=$RESULTS_DIR/$task
# DRIVER names a driver, so that two can run side by side on disjoint METHODS
DRIVER=${DRIVER:-main}
driver_pid_file=$task_dir/driver-$DRIVER.pid
driver_log=$task_dir/driver-$DRIVER.log

alive() { [[ -f $1 ]] && kill -0 "$(cat "$1")" 2>/dev/null; }
log() { echo "$(date '+%F %T') $*"; }

train_method() {
  local method=$1 dir=$task_dir/$1
  [[ -f $dir/eval.json ]] && return 0
  mkdir -p "$dir"
  if [[ $method != no-tp ]]; then
    while true; do
      local resume=()
      [[ -f $dir/latest.sbck ]] && resume=(--resume)
      "$SB" train --task "$task" --method "$method" --skills "$SKILLS" --steps "$STEPS" \
        --workers "$WORKERS" --seed "$SEED" --run "$dir" --max-iterations "$CHUNK" --json \
        --quiet "${resume[@]}" >>"$dir/chunks.jsonl" 2>>"$dir/train.log" &
      local child=$!
      echo "$child" >"$dir/pid"
      wait "$child"
      local rc=$?
      rm -f "$dir/pid"
      [[ -f $task_dir/STOP ]] && return 1
      if [[ $rc -ne 0 ]]; then
        log "$method: train exited with $rc (see $dir/train.log)"
        return 2
      fi
      local ran
      ran=$(python3 -c 'import json,sys; d=json.loads(sys.argv[1]); print(d.get("iterations_this_call", 0), d["env_steps"])' "$(tail -n 1 "$dir/chunks.jsonl")")
      log "$method: $ran (iterations this call, env steps)"
      [[ ${ran%% *} -eq 0 ]] && break
    done
  else
    # no-tp learns nothing: the run directory only records the configuration for `eval`
    "$SB" train --task "$task" --method no-tp --skills "$SKILLS" --steps 0 --workers "$WORKERS" \
      --seed "$SEED" --run "$dir" --quiet >>"$dir/train.log" 2>&1 || {
      log "$method: train exited with $? (see $dir/train.log)"
      return 2
    }
  fi
  "$SB" eval --run "$dir" --episodes "$EVAL_EPISODES" --seed "$EVAL_SEED" --json \
    >"$dir/eval.json.tmp" 2>>"$dir/train.log" && mv "$dir/eval.json.tmp" "$dir/eval.json" || {
    log "$method: eval failed (see $dir/train.log)"
    return 2
  }
  log "$method: $(cat "$dir/eval.json")"
}

driver() {
  trap 'for m in $METHODS; do [[ -f $task_dir/$m/pid ]] && kill -TERM "$(cat "$task_dir/$m/pid")"; done' TERM INT
  log "driver $$ started (SB=$SB, task $task, STEPS=$STEPS, W=$WORKERS, seed $SEED)"
  for method in $METHODS; do
    train_method "$method"
    [[ $? -eq 1 ]] && { log "driver stops at $method"; break; }
  done
  "$PYTHON" "$root/scripts/results_report.py" "$task_dir" && log "report written"
  log "driver $$ finished"
  rm -f "$driver_pid_file"
}

mkdir -p "$task_dir"
case $cmd in
  start)
    if alive "$driver_pid_file"; then
      echo "driver already running (pid $(cat "$driver_pid_file"))"
      exit 0
    fi
    [[ -x $SB ]] || { echo "results.sh: no skillbridge binary at $SB (set SB=...)" >&2; exit 1; }
    rm -f "$task_dir/STOP"
    METHODS=$METHODS DRIVER=$DRIVER nohup setsid bash "$0" --driver "$task" >>"$driver_log" 2>&1 </dev/null &
    echo $! >"$driver_pid_file"
    echo "driver started (pid $!), log $driver_log"
    ;;
  --driver) driver ;;
  status)
    for method in $METHODS; do
      dir=$task_dir/$method state=pending it=""
      [[ -f $dir/config.toml ]] && state=started
      alive "$dir/pid" && state="running (pid $(cat "$dir/pid"))"
      [[ -f $dir/eval.json ]] && state="evaluated: $(python3 -c 'import json,sys; e=json.load(open(sys.argv[1])); print("%.2f +- %.2f" % (e["mean_successes"], e.get("std_successes", float("nan"))))' "$dir/eval.json")"
      [[ -f $dir/progress.csv ]] && it=$(tail -n 1 "$dir/progress.csv" | cut -d, -f1,2 | tr , ' ')
      echo "$method [iteration env_steps: $it] $state"
    done
    alive "$driver_pid_file" && echo "driver: pid $(cat "$driver_pid_file")" || echo "driver: not running"
    ;;
  stop)
    touch "$task_dir/STOP"
    for method in $METHODS; do
      alive "$task_dir/$method/pid" && kill -TERM "$(cat "$task_dir/$method/pid")"
    done
    echo "stop requested"
    ;;
  report) "$PYTHON" "$root/scripts/results_report.py" "$task_dir" ;;
  *) echo "usage: $0 start|status|stop|report [TASK]" >&2; exit 2 ;;
esac
