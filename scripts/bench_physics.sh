#!/usr/bin/env bash
# Physics throughput: Bullet walker substeps/s next to MuJoCo 2.2.2 (Euler and RK4) on the same
# URDF, one thread. Prints the table, then writes JSON lines to out/bench/physics.jsonl.
# With --callgrind, also counts instructions per substep under valgrind (independent of machine
# load, so two runs agree to the instruction).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin="$root/build/skillbridge"
[ -x "$bin" ] || bash "$root/scripts/build.sh"
mkdir -p "$root/out/bench"
"$bin" bench physics --substeps 20000 --repeats 7
"$bin" bench physics --substeps 20000 --repeats 7 --json > "$root/out/bench/physics.jsonl"
echo "wrote out/bench/physics.jsonl"
if [ "${1:-}" = "--callgrind" ]; then
  command -v valgrind >/dev/null || { echo "valgrind not installed (apt-get install valgrind)" >&2; exit 1; }
  count() {  # instructions for one engine over N timed substeps (plus the fixed warm-up)
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" bench physics --engine "$1" --substeps "$2" --repeats 1 2>&1 \
      | sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
  }
  echo "instructions per substep (difference of 8000 and 2000 timed substeps, so set-up cancels):"
  for engine in bullet mujoco-euler mujoco-rk4; do
    a=$(count $engine 2000); b=$(count $engine 8000)
    echo "  $engine: $(( (b - a) / 6000 ))"
  done
fi
