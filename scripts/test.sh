#!/usr/bin/env bash
# Installs dependencies, builds, and runs the whole test suite (doctest binaries under ctest),
# then CI's bounded reliability pass (docs/reliability.md, "CI"): every fuzz harness over its
# seeds, its regression inputs and SB_CI_FUZZ_RUNS mutations (default 2000), and the
# ASan + UBSan build of the test areas SB_CI_SANITIZE_AREAS (default physics|env).
# Each stage's wall time is printed as it ends, so a CI log shows where the time goes.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
stage() {  # stage NAME COMMAND...: runs it and prints its wall time
  local name=$1 start=$SECONDS
  shift
  "$@"
  echo "test.sh: $name took $((SECONDS - start)) s"
}
stage "set-up" bash "$root/scripts/setup.sh"
stage "build" bash "$root/scripts/build.sh" "$root/build"
cd "$root/build"
stage "ctest" ctest --output-on-failure -j"$(nproc)"
SB="$root/build/skillbridge" stage "fuzz pass" \
  bash "$root/scripts/fuzz.sh" --runs "${SB_CI_FUZZ_RUNS:-2000}"
stage "sanitizer pass" \
  bash "$root/scripts/test_sanitizers.sh" -L "${SB_CI_SANITIZE_AREAS:-physics|env}" -j"$(nproc)"
echo "test.sh: all stages passed in $SECONDS s"
