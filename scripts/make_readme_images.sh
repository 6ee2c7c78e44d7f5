#!/usr/bin/env bash
# The README's images, made with skillbridge itself (docs/images/):
#   walker_hurdle_switches.png  contact sheet of two walker-hurdle episodes with the meta-policy's
#                               primitive switches framed in blue.
# No trained skills exist yet, so the episodes use the uniform random policy and the first curb
# is moved to 3.5 m, in sight from the start, so that walker-forward completes and hands over to
# walker-jump before the walker falls.
# Usage: scripts/make_readme_images.sh [path/to/skillbridge]   (default build/skillbridge)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin="${1:-$root/build/skillbridge}"
if [ ! -x "$bin" ]; then bash "$root/scripts/build.sh"; fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$root/docs/images"
sheet="$root/docs/images/walker_hurdle_switches.png"
"$bin" render --task walker-hurdle --policy random --episodes 2 --seed 0 \
  --set first_curb_x=3.5 --width 640 --height 480 --fps 30 \
  --out "$tmp/walker_hurdle.mp4" --contact-sheet "$sheet" --sheet-frames 8
bytes=$(stat -c %s "$sheet")
echo "$sheet: $bytes bytes"
if [ "$bytes" -ge 512000 ]; then
  echo "error: $sheet is over 500 KB" >&2
  exit 1
fi
