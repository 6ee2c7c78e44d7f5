#!/usr/bin/env bash
# libFuzzer (clang from Debian) with ASan and UBSan over the readers of untrusted files: the URDF
# loader, the checkpoint readers (skill and HRL), the initiation-set reader and the config
# (TOML subset and --set) parser. Usage: scripts/fuzz.sh [seconds per harness, default 60]
# [harness...] where a harness is the NAME of tests/fuzz/NAME_fuzz.cc.
# Builds into build-fuzz/, seeds each harness from tests/fuzz/corpus/<harness> (the URDF harness
# also from robots/ and tests/data/robots), keeps the grown
# corpus in build-fuzz/corpus/<harness> and any crash, hang or OOM input in build-fuzz/artifacts/.
# Prints one line per harness: executions, corpus size, crashes. Exits 1 if any harness failed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=(urdf checkpoint initiation_set config)

# clang and its runtimes (libFuzzer, the sanitizers): only this script needs them
packages=(clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "fuzz: must run as root to install ${missing[*]}" >&2
    exit 1
  fi
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build=$root/build-fuzz
sanitize="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
# the libraries are instrumented for coverage (fuzzer-no-link); the harnesses link libFuzzer
nice -n 5 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link $sanitize" >/dev/null
nice -n 5 cmake --build "$build" -j2 --target sb_app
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
mkdir -p "$mesh_dir/meshes" "$build/seeds/urdf"
cp "$root"/tests/data/robots/arm6/meshes/* "$root"/tests/data/robots/quad/meshes/* "$mesh_dir/meshes/"
export SB_FUZZ_MESH_DIR=$mesh_dir
cp "$seeds"/urdf/* "$root"/robots/walker2d/walker2d.urdf "$root"/tests/data/robots/*/*.urdf \
  "$build/seeds/urdf/"
sed 's|meshes/jaco_link_[a-z0-9_]*\.obj|meshes/calf.obj|g' "$root/robots/jaco/jaco.urdf" \
  >"$build/seeds/urdf/jaco.urdf"
for h in checkpoint initiation_set config; do
  mkdir -p "$build/seeds/$h"
  cp "$seeds/$h"/* "$build/seeds/$h/"
done

mkdir -p "$build/artifacts"
failed=0
summary=()
for h in "${harnesses[@]}"; do
  compile "$build/fuzz_$h" "$root/tests/fuzz/${h}_fuzz.cc" -fsanitize=fuzzer
  corpus=$build/corpus/$h
  mkdir -p "$corpus"
  log=$build/fuzz_$h.log
  status=0
  # -timeout: an input taking over 10 s is reported as a hang; -rss_limit_mb: over 2 GB as OOM
  nice -n 5 "$build/fuzz_$h" "$corpus" "$build/seeds/$h" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len=262144 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/${h}-" >"$log" 2>&1 || status=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  units=$(ls "$corpus" | wc -l)
  artifacts=$(ls "$build/artifacts" | grep -c "^${h}-" || true)
  line="$h: ${execs} executions in ${seconds} s, corpus ${units} inputs, exit ${status}, artifacts ${artifacts}"
  echo "fuzz: $line"
  summary+=("$line")
  if [ "$status" -ne 0 ] || [ "$artifacts" -ne 0 ]; then
    failed=1
    echo "fuzz: $h failed; see $log and $build/artifacts" >&2
  fi
done
printf '%s\n' "${summary[@]}" >"$build/fuzz_summary.txt"
exit $failed
