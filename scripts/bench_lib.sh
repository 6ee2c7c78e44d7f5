# Sourced by the benchmarks that time whole skillbridge runs with /usr/bin/time (bench_method.sh,
# bench_train.sh): what each checks before it starts, its scratch directory, and the header that
# names what was measured on what.

# bench_start TITLE: exits (status 2) without /usr/bin/time or an executable $SB; makes $tmp,
# removed on exit; prints TITLE, the binary with its version, the machine and its load.
bench_start() {
  [ -x /usr/bin/time ] || { echo "needs /usr/bin/time (Debian package: time)" >&2; exit 2; }
  [ -x "$SB" ] || { echo "no skillbridge binary at $SB (set SB=...)" >&2; exit 2; }
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  echo "$1"
  echo "binary: $SB ($("$SB" --version))"
  echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
  echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
}
