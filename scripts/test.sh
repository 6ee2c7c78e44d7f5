#!/usr/bin/env bash
# Installs dependencies, builds, and runs the whole test suite (doctest binaries under ctest),
# then CI's bounded reliability pass (docs/reliability.md, "CI"): every fuzz harness over its
# seeds, its regression inputs and SB_CI_FUZZ_RUNS mutations (default 2000), and the
# ASan + UBSan build of the test areas SB_CI_SANITIZE_AREAS (default physics|env).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build"
cd "$root/build"
ctest --output-on-failure -j"$(nproc)"
SB="$root/build/skillbridge" bash "$root/scripts/fuzz.sh" --runs "${SB_CI_FUZZ_RUNS:-2000}"
bash "$root/scripts/test_sanitizers.sh" -L "${SB_CI_SANITIZE_AREAS:-physics|env}" -j"$(nproc)"
