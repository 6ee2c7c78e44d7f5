#!/usr/bin/env bash
# Builds skillbridge with AddressSanitizer and UndefinedBehaviorSanitizer (GCC, as the main build)
# into build-asan/ and runs the test suite there; any report fails the test that caused it.
# Usage: scripts/test_sanitizers.sh [ctest arguments, e.g. -L 'physics|env' (areas), -j2]
# With -L naming areas only (a|b|c), only those areas' test binaries are built (CI's subset);
# otherwise everything is.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-asan
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
nice -n 5 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
targets=()
args=("$@")
for ((i = 0; i < ${#args[@]}; ++i)); do
  if [ "${args[i]}" = -L ] && [ $((i + 1)) -lt ${#args[@]} ]; then
    IFS='|' read -ra areas <<<"${args[i + 1]}"
    for a in "${areas[@]}"; do
      if [[ $a =~ ^[a-z]+$ ]] && compgen -G "$root/tests/$a/*_test.cc" >/dev/null; then
        targets+=("test_$a")
      else
        targets=()  # not a plain list of areas: build everything
        break 2
      fi
    done
  fi
done
if [ ${#targets[@]} -gt 0 ]; then
  nice -n 5 cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"
else
  nice -n 5 cmake --build "$build" -j"$(nproc)"
fi
# halt on the first report of either sanitizer, so ctest sees a failure, with a stack
export ASAN_OPTIONS=abort_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# why: Debian's libOSMesa keeps a few allocations of OSMesaMakeCurrent until exit (47, 4.7 KB in
# test_render); a leak anywhere else still fails
printf 'leak:libOSMesa.so\n' >"$build/lsan_suppressions.txt"
export LSAN_OPTIONS=suppressions=$build/lsan_suppressions.txt
cd "$build"
nice -n 5 ctest --output-on-failure "$@"
