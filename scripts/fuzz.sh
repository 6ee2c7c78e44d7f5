#!/usr/bin/env bash
# Fuzzes the readers of untrusted files: libFuzzer (clang from Debian) with ASan and UBSan over
# the URDF loader, the checkpoint readers (skill and HRL), the initiation-set reader, the config
# (TOML subset and --set) parser and replay's action CSV; tests/fuzz/sweep_fuzz.py (Python's own
# random, coverage-guided) over the sweep file parser, which libFuzzer cannot drive.
# Usage: scripts/fuzz.sh [--runs N] [SECONDS] [harness...]
#   SECONDS per harness (default 60), or --runs N: N executions per harness, the seeds and the
#   regression inputs first (CI's bounded pass). A harness is the NAME of tests/fuzz/NAME_fuzz.*;
#   an unknown name is refused.
# Builds into build-fuzz/, seeds each harness from tests/fuzz/corpus/<harness> and
# tests/fuzz/regressions/<harness>_* (the URDF harness also from robots/ and tests/data/robots,
# the sweep harness from scripts/sweeps), keeps the grown corpus in build-fuzz/corpus/<harness>
# and any crash, hang or OOM input in build-fuzz/artifacts/. The sweep harness reads the task
# list from $SB or build/skillbridge. Prints one line per harness: executions, corpus size,
# crashes. Exits 1 if any harness failed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=0
if [ "${1:-}" = "--runs" ]; then
  runs=${2:?--runs needs a count}
  shift 2
fi
seconds=60
# SECONDS is a number; a name there is the first harness (`fuzz.sh --runs N sweep` once ran all six)
if [[ ${1:-} =~ ^[0-9]+$ ]]; then
  seconds=$1
  shift
fi
[[ $runs =~ ^[1-9][0-9]*$ || $runs == 0 ]] || { echo "fuzz: --runs $runs: not a count" >&2; exit 2; }
all=(urdf checkpoint initiation_set config action_csv sweep)
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=("${all[@]}")
for h in "${harnesses[@]}"; do
  [[ " ${all[*]} " == *" $h "* ]] || { echo "fuzz: unknown harness '$h' (the harnesses: ${all[*]})" >&2; exit 2; }
done

# clang and its runtimes (libFuzzer, the sanitizers) come from scripts/setup.sh's list
for p in clang libclang-rt-14-dev; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    echo "fuzz: Debian package $p (clang, libFuzzer) is missing: run scripts/setup.sh as root" >&2
    exit 1
  fi
done
sb=${SB:-$root/build/skillbridge}
for h in "${harnesses[@]}"; do
  if [ "$h" = sweep ] && [ ! -x "$sb" ]; then
    echo "fuzz: the sweep harness needs the skillbridge binary ($sb): scripts/build.sh" >&2
    exit 1
  fi
done

build=$root/build-fuzz
sanitize="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
# the libraries are instrumented for coverage (fuzzer-no-link); the harnesses link libFuzzer
nice -n 5 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link $sanitize" >/dev/null
nice -n 5 cmake --build "$build" -j"$(nproc)" --target sb_app
libs=("$build"/libsb_app.a "$build"/libsb_tasks.a "$build"/libsb_hrl.a "$build"/libsb_rl.a
      "$build"/libsb_render.a "$build"/libsb_env.a "$build"/libsb_physics.a "$build"/libsb_common.a)
cflags="-std=c++20 -O1 $sanitize -I$root -I$root/src -I$root/tests -I$build/generated
        $(pkg-config --cflags eigen3 bullet-float64 urdfdom tinyxml)"
ldflags="$(pkg-config --libs bullet-float64 urdfdom tinyxml osmesa) -lassimp -lconsole_bridge
         -lpthread"
compile() {  # compile OUT SOURCE [extra flags]
  local out=$1 src=$2
  shift 2
  # shellcheck disable=SC2086
  nice -n 5 clang++ $cflags "$@" "$src" "${libs[@]}" $ldflags -o "$out"
}

seeds=$root/tests/fuzz/corpus
# the binary seeds are written by the code that writes the real files (tests/fuzz/make_fuzz_seeds)
if [ ! -s "$seeds/checkpoint/skill_walker_forward.sbck" ]; then
  compile "$build/make_fuzz_seeds" "$root/tests/fuzz/make_fuzz_seeds.cc"
  "$build/make_fuzz_seeds" "$seeds"
fi

# URDF seeds: the hand-written ones in tests/fuzz/corpus/urdf, plus the robots and the test robots
# as they are now (Jaco's mesh names pointed at a small OBJ, so an execution reads no 50 KB mesh);
# their meshes are copied where relative mesh paths (meshes/<file>) resolve
mesh_dir=$build/fuzz_meshes
rm -rf "$build/seeds"
mkdir -p "$mesh_dir/meshes" "$build/seeds/urdf"
cp "$root"/tests/data/robots/arm6/meshes/* "$root"/tests/data/robots/quad/meshes/* "$mesh_dir/meshes/"
export SB_FUZZ_MESH_DIR=$mesh_dir
cp "$root"/robots/walker2d/walker2d.urdf "$root"/tests/data/robots/*/*.urdf "$build/seeds/urdf/"
sed 's|meshes/jaco_link_[a-z0-9_]*\.obj|meshes/calf.obj|g' "$root/robots/jaco/jaco.urdf" \
  >"$build/seeds/urdf/jaco.urdf"
for h in urdf checkpoint initiation_set config action_csv; do
  mkdir -p "$build/seeds/$h"
  cp "$seeds/$h"/* "$build/seeds/$h/"
  # inputs that once failed: each must pass again
  for f in "$root/tests/fuzz/regressions/${h}"_*; do
    if [ -e "$f" ]; then cp "$f" "$build/seeds/$h/"; fi
  done
done

mkdir -p "$build/artifacts"
failed=0
summary=()
budget=$([ "$runs" -gt 0 ] && echo "$runs runs" || echo "$seconds s")
for h in "${harnesses[@]}"; do
  log=$build/fuzz_$h.log
  status=0
  if [ "$h" = sweep ]; then
    start=$(date +%s)
    bound=$([ "$runs" -gt 0 ] && echo "--runs $runs" || echo "--seconds $seconds")
    mkdir -p "$build/artifacts/sweep"
    # shellcheck disable=SC2086
    nice -n 5 /usr/bin/python3 "$root/tests/fuzz/sweep_fuzz.py" $bound --sb "$sb" \
      --out "$build/artifacts/sweep" >"$log" 2>&1 || status=$?
    execs=$(grep -o '[0-9]* executions' "$log" | grep -o '^[0-9]*' || echo 0)
    units=$(grep -o 'corpus [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo 0)
    artifacts=$(find "$build/artifacts/sweep" -type f 2>/dev/null | wc -l)
  else
    compile "$build/fuzz_$h" "$root/tests/fuzz/${h}_fuzz.cc" -fsanitize=fuzzer
    start=$(date +%s)
    corpus=$build/corpus/$h
    mkdir -p "$corpus"
    bound=$([ "$runs" -gt 0 ] && echo "-runs=$runs" || echo "-max_total_time=$seconds")
    # -timeout: an input taking over 10 s is reported as a hang; -rss_limit_mb: over 2 GB as OOM
    nice -n 5 "$build/fuzz_$h" "$corpus" "$build/seeds/$h" "$bound" -timeout=10 \
      -rss_limit_mb=2048 -max_len=262144 -print_final_stats=1 \
      -artifact_prefix="$build/artifacts/${h}-" >"$log" 2>&1 || status=$?
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
    units=$(find "$corpus" -type f | wc -l)
    artifacts=$(find "$build/artifacts" -maxdepth 1 -type f -name "${h}-*" | wc -l)
  fi
  took=$(($(date +%s) - start))
  line="$h: ${execs} executions in ${took} s (bound ${budget}), corpus ${units} inputs, exit ${status}, artifacts ${artifacts}"
  echo "fuzz: $line"
  summary+=("$line")
  if [ "$status" -ne 0 ] || [ "$artifacts" -ne 0 ]; then
    failed=1
    echo "fuzz: $h failed; see $log and $build/artifacts" >&2
    tail -n 30 "$log" >&2
  fi
done
printf '%s\n' "${summary[@]}" >"$build/fuzz_summary.txt"
exit $failed
