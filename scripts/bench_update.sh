#!/usr/bin/env bash
# Wall and CPU time of one TRPO and one PPO update on walker-sized networks (17 inputs, 6 actions,
# 2 x 32 tanh) and batches of W x 10000 rows, W = 1 and 2, serially and on a pool of 2 threads
# (the same bits either way): the doctest bench case "bench: update*" of test_rl, which ctest
# skips. Needs an otherwise idle machine.
#   scripts/bench_update.sh            (env: BUILD=<build dir>, default <repo>/build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${BUILD:-$root/build}
bin=$BUILD/tests/test_rl
[ -x "$bin" ] || { echo "no test_rl at $bin (build first, or set BUILD=...)" >&2; exit 2; }
"$bin" -tc="bench: update*" -ns 2>&1 | grep "MESSAGE:" | sed "s/.*MESSAGE: //"
