#!/usr/bin/env bash
# Speed of the Python bindings (docs/python.md, docs/benchmarks.md): single-env step from Python
# against the same loop in C++ for walker-forward and jaco-pick (target: binding overhead under
# 10 %), and the vectorised env on 2 threads against `skillbridge bench env --threads 2` (target:
# at least 0.9 x). Prints figures only; needs a quiet machine for stable numbers.
#   scripts/bench_python.sh [--tasks a,b] [--steps N] [--repeats R] [--vec-envs 2,8,32]
#   (env: BUILD=<build dir>)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${BUILD:-$root/build}
[ -f "$BUILD/python/skillbridge/__init__.py" ] && [ -x "$BUILD/skillbridge" ] ||
  { echo "no Python module or skillbridge in $BUILD (build first, or set BUILD=...)" >&2; exit 2; }
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
PYTHONPATH="$BUILD/python" /usr/bin/python3 "$root/python/tools/bench_python.py" \
  --exe "$BUILD/skillbridge" "$@"
