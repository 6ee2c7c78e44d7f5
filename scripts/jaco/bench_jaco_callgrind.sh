#!/usr/bin/env bash
# Instructions per env step of a Jaco task's scene under valgrind's callgrind, which do not
# depend on the machine's load: the task env (Bullet), the Bullet scene alone and the MuJoCo
# 2.2.2 scene of `skillbridge bench env` (src/cli/bench_jaco_mujoco.h). Two runs of N1 and N2
# timed steps; the difference of each scene's inclusive count (its TimeRepeat<Scene>) divided by
# N2 - N1 cancels the set-up and the warm-up.
#   scripts/jaco/bench_jaco_callgrind.sh [BUILD_DIR] [TASK] [N1] [N2]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
task=${2:-jaco-pick}
n1=${3:-300}
n2=${4:-1200}
bin="$build/skillbridge"
[ -x "$bin" ] || { echo "no $bin (build the skillbridge target)" >&2; exit 1; }
command -v valgrind >/dev/null || { echo "valgrind not installed" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for n in "$n1" "$n2"; do
  valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.$n" \
    "$bin" bench env --task "$task" --steps "$n" --repeats 1 >/dev/null 2>"$tmp/log.$n"
done
# the inclusive instructions of TimeRepeat<Scene> in one profile
count() {
  callgrind_annotate --inclusive=yes "$tmp/cg.$1" 2>/dev/null |
    grep "TimeRepeat<sb::cli::(anonymous namespace)::$2>" | head -1 | awk '{gsub(",", "", $1); print $1}'
}
echo "instructions per env step (4 substeps), task $task, difference of $n1 and $n2 timed steps:"
for scene in EnvScene BulletScene MujocoScene; do
  a=$(count "$n1" "$scene")
  b=$(count "$n2" "$scene")
  echo "  $scene: $(( (b - a) / (n2 - n1) ))"
done
