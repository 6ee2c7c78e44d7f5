#!/usr/bin/env bash
# The main job: installs dependencies, builds, and shows the paper's method on one complex task.
#
#   bash scripts/main_job.sh
#
# From the shipped Walker2d skills (robots/walker2d/skills: forward, jump, crawl) it trains
# transition policies with proximity rewards (tp-dense) for walker-obstacle-course (curbs to
# jump and ceilings to crawl under: each hand-over is a change of gait), evaluates them against
# the skills chained without transition policies (no-tp), renders a video of a trained episode
# (transitions tinted, with the proximity bar), plots the learning curve, and prints a summary.
# Under 10 minutes on a 2-core machine after the build (docs/results.md, "The main job").
# MAIN_TASK=jaco-repetitive-catch runs the Jaco task of sessions 11-16 instead.
#
# Idempotent: a second run resumes or reuses what is there. Environment: MAIN_TASK
# (walker-obstacle-course), MAIN_STEPS (transition-policy training budget, env steps; 6000000 for
# a Walker2d task, 2000000 for a Jaco one, whose env steps cost about four times as much),
# MAIN_RUN (output directory; runs/main_job). The worker count is fixed at 2, so the numbers repeat bit
# for bit on any machine (a run's bits depend on its seed and worker count).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build"
bin="$root/build/skillbridge"
task=${MAIN_TASK:-walker-obstacle-course}
default_steps=6000000
[[ $task == jaco-* ]] && default_steps=2000000
steps=${MAIN_STEPS:-$default_steps}
out=${MAIN_RUN:-runs/main_job}
cd "$root"  # skills and run directories are named relative to the repository
mkdir -p "$out"
started=$(date +%s)

# One line per training iteration, with the time left at the current rate.
progress() {
  awk -v total="$steps" '/^it / {
      n = 0; rate = 0
      for (i = 1; i < NF; ++i) { if ($i == "steps") n = $(i + 1); if ($(i + 1) == "steps/s)") rate = substr($i, 2) }
      eta = (rate > 0) ? (total - n) / rate : 0
      printf "  %s  ETA %dm%02ds\n", $0, eta / 60, eta % 60; fflush() }'
}

# Writes `skillbridge eval` JSON for a run atomically into RUN/eval.json.
evaluate() {
  "$bin" eval --run "$1" --episodes 50 --seed 1000 --json >"$1/eval.json.tmp"
  mv "$1/eval.json.tmp" "$1/eval.json"
}

# The paper's Tables 1 and 2 for the task, trained for up to 3001 iterations of 40 000 steps.
paper_line() {
  case $task in
    jaco-repetitive-catch) echo "(the paper, Table 1: tp-dense 4.97 ± 0.33, without TP 1.00 ± 0.00)" ;;
    jaco-repetitive-pick) echo "(the paper, Table 1: tp-dense 4.84 ± 0.63, without TP 0.99 ± 0.08)" ;;
    jaco-serve) echo "(the paper, Table 1: tp-dense 0.92 ± 0.27, without TP 0.11 ± 0.32)" ;;
    walker-patrol) echo "(the paper, Table 2: tp-dense 3.33 ± 1.38, without TP 1.02 ± 0.14)" ;;
    walker-hurdle) echo "(the paper, Table 2: tp-dense 3.14 ± 1.69, without TP 0.49 ± 0.75)" ;;
    walker-obstacle-course) echo "(the paper, Table 2: tp-dense 1.90 ± 1.45, without TP 0.72 ± 0.72)" ;;
    *) echo "(the paper's numbers: docs/results.md)" ;;
  esac
}

field() { /usr/bin/python3 -c 'import json,sys; print(format(json.load(open(sys.argv[1]))[sys.argv[2]], sys.argv[3]))' "$@"; }

robot=walker2d
[[ $task == jaco-* ]] && robot=jaco
echo "== $task: the primitives in robots/$robot/skills ($(ls "robots/$robot/skills" | tr '\n' ' ')) =="
echo "== 1/5 training transition policies (tp-dense) for $steps env steps, 2 workers =="
resume=()
[[ -f $out/tp-dense/latest.sbck ]] && resume=(--resume)
"$bin" train --task "$task" --method tp-dense --steps "$steps" --workers 2 --seed 1 \
  --run "$out/tp-dense" "${resume[@]}" 2> >(progress >&2) >/dev/null
wait  # the progress filter
echo "== 2/5 the same skills chained without transition policies (no-tp: nothing to train) =="
[[ -f $out/no-tp/config.toml ]] ||
  "$bin" train --task "$task" --method no-tp --steps 0 --workers 2 --seed 1 --run "$out/no-tp" \
    --quiet >/dev/null 2>&1
echo "== 3/5 evaluating both: 50 episodes each (seed 1000) =="
evaluate "$out/tp-dense"
evaluate "$out/no-tp"
echo "== 4/5 a video of a trained episode: transitions tinted, with the proximity bar P(s) =="
"$bin" render --run "$out/tp-dense" --episodes 1 --seed 1000 --sampled --out "$out/transitions.mp4" \
  --contact-sheet "$out/transitions.png" >/dev/null
echo "== 5/5 the learning curve =="
/usr/bin/python3 scripts/plot_learning_curve.py "$out/tp-dense" --out "$out/learning_curve" \
  --baseline "$out/no-tp/eval.json" --title "$task: transition policies (tp-dense), seed 1"

elapsed=$(($(date +%s) - started))
cat <<EOF

== summary: $task, success count per episode (50 evaluation episodes, mean ± std) ==
  with transition policies (tp-dense, $(tail -n 1 "$out/tp-dense/progress.csv" | cut -d, -f2) env steps): $(field "$out/tp-dense/eval.json" mean_successes .2f) ± $(field "$out/tp-dense/eval.json" std_successes .2f)
  without transition policies (no-tp):               $(field "$out/no-tp/eval.json" mean_successes .2f) ± $(field "$out/no-tp/eval.json" std_successes .2f)
  $(paper_line)
  video:          $out/transitions.mp4 (contact sheet $out/transitions.png)
  learning curve: $out/learning_curve.png (and .svg)
  run:            $out/tp-dense (skillbridge eval --run $out/tp-dense; render --run ...)
  took $((elapsed / 60)) min $((elapsed % 60)) s after the build
EOF
