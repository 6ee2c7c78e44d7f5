#!/usr/bin/env bash
# Builds skillbridge with AddressSanitizer and UndefinedBehaviorSanitizer (GCC, as the main build)
# into build-asan/ and runs the test suite there; any report fails the test that caused it.
# Usage: scripts/test_sanitizers.sh [ctest arguments, e.g. -L physics (an area), -j2]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-asan
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
nice -n 5 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
nice -n 5 cmake --build "$build" -j2
# halt on the first report of either sanitizer, so ctest sees a failure, with a stack
export ASAN_OPTIONS=abort_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# why: Debian's libOSMesa keeps a few allocations of OSMesaMakeCurrent until exit (47, 4.7 KB in
# test_render); a leak anywhere else still fails
printf 'leak:libOSMesa.so\n' >"$build/lsan_suppressions.txt"
export LSAN_OPTIONS=suppressions=$build/lsan_suppressions.txt
cd "$build"
nice -n 5 ctest --output-on-failure "$@"
