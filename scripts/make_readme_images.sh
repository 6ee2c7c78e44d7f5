#!/usr/bin/env bash
# The README's images, made with skillbridge itself (docs/images/):
#   walker_hurdle_switches.png  contact sheet of two walker-hurdle episodes with the meta-policy's
#                               primitive switches framed in blue. The episodes use the uniform
#                               random policy and the first curb is moved to 3.5 m, in sight from
#                               the start, so that walker-forward completes and hands over to
#                               walker-jump before the walker falls.
#   <task>_<method>_transitions.png  (only with an HRL run: HRL_RUN=DIR or the second argument)
#                               contact sheet of one episode of a trained `skillbridge train` run
#                               (e.g. walker-patrol, tp-dense), rendered through its composite
#                               controller: each thumbnail is labelled with who acts, transition
#                               segments are tinted and bordered orange with the proximity bar
#                               P(s), and every controller switch is framed in blue. Transitions
#                               deterministic (mean action, argmax termination) unless
#                               HRL_SAMPLED=1. HRL_SEED (1), HRL_FRAMES (8), HRL_MAX_STEPS (0:
#                               the task's limit) adjust it.
# Usage: scripts/make_readme_images.sh [path/to/skillbridge [HRL run dir]]
#        (default build/skillbridge; HRL_RUN=DIR works too; OUT_DIR (docs/images) is where the
#        images go; ONLY_HRL=1 makes only the HRL run's sheet)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin="${1:-$root/build/skillbridge}"
hrl_run="${2:-${HRL_RUN:-}}"
if [ ! -x "$bin" ]; then bash "$root/scripts/build.sh"; fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
out_dir="${OUT_DIR:-$root/docs/images}"
mkdir -p "$out_dir"

check_size() {
  local bytes
  bytes=$(stat -c %s "$1")
  echo "$1: $bytes bytes"
  if [ "$bytes" -ge 512000 ]; then
    echo "error: $1 is over 500 KB" >&2
    exit 1
  fi
}

if [ "${ONLY_HRL:-0}" != 1 ]; then
  sheet="$out_dir/walker_hurdle_switches.png"
  "$bin" render --task walker-hurdle --policy random --episodes 2 --seed 0 \
    --set first_curb_x=3.5 --width 640 --height 480 --fps 30 \
    --out "$tmp/walker_hurdle.mp4" --contact-sheet "$sheet" --sheet-frames 8
  check_size "$sheet"
fi

if [ -n "$hrl_run" ]; then
  config="$hrl_run/config.toml"
  if [ ! -f "$config" ] || ! grep -q '^kind = "hrl"' "$config"; then
    echo "error: $hrl_run is not an HRL run directory (no $config with kind = \"hrl\")" >&2
    exit 1
  fi
  task=$(sed -n 's/^task = "\(.*\)"$/\1/p' "$config")
  method=$(sed -n 's/^method = "\(.*\)"$/\1/p' "$config")
  sheet="$out_dir/${task}_${method}_transitions.png"
  "$bin" render --run "$hrl_run" --episodes 1 --seed "${HRL_SEED:-1}" \
    --max-steps "${HRL_MAX_STEPS:-0}" --width 640 --height 480 --fps 30 \
    --out "$tmp/hrl.mp4" --contact-sheet "$sheet" --sheet-frames "${HRL_FRAMES:-8}" \
    ${HRL_SAMPLED:+--sampled}
  check_size "$sheet"
else
  echo "no HRL run given (HRL_RUN=DIR or a second argument): transition contact sheet skipped"
fi
