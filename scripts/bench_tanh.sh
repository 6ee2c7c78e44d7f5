#!/usr/bin/env bash
# The networks' tanh kernel (src/rl/fast_tanh.cc) against the form it replaced,
# 1 - 2 / (exp(2x) + 1) on Eigen's vectorised exp: microseconds per 32 x 64 block (one hidden
# layer of a 64-row minibatch), median of 5 repeats of 20000 blocks, and the largest relative
# error of each against long double tanh on 1e6 values from 1e-9 to 30. Compiles a standalone
# program with the project's release flags (-O2, x86-64 baseline); needs only g++ and Eigen.
#
#   scripts/bench_tanh.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/bench.cc" <<'CC'
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>
#include "rl/fast_tanh.h"
template <class F> double MicrosPerCall(F f) {
  std::vector<double> t;
  for (int r = 0; r < 5; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 20000; ++i) f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 20000 * 1e6);
  }
  std::sort(t.begin(), t.end());
  return t[2];
}
int main() {
  Eigen::MatrixXd x = 3.0 * Eigen::MatrixXd::Random(32, 64), y(32, 64);
  const double old_us = MicrosPerCall([&] { y.array() = 1.0 - 2.0 / ((2.0 * x.array()).exp() + 1.0); });
  const double new_us = MicrosPerCall([&] { y = x; sb::rl::TanhInPlace(y.data(), y.size()); });
  std::mt19937_64 g(1);
  double old_rel = 0, new_rel = 0;
  for (int i = 0; i < 1000000; ++i) {
    const double v = std::ldexp(std::uniform_real_distribution<double>(-1, 1)(g),
                                std::uniform_int_distribution<int>(-30, 5)(g));
    const long double ref = std::tanh(static_cast<long double>(v));
    if (ref == 0) continue;
    double w = v;
    sb::rl::TanhInPlace(&w, 1);
    const double o = 1.0 - 2.0 / (std::exp(2.0 * v) + 1.0);
    new_rel = std::max(new_rel, static_cast<double>(std::fabs((w - ref) / ref)));
    old_rel = std::max(old_rel, static_cast<double>(std::fabs((o - ref) / ref)));
  }
  std::printf("exp form:    %.2f us per 32 x 64 block, max relative error %.3g\n", old_us, old_rel);
  std::printf("fast_tanh:   %.2f us per 32 x 64 block, max relative error %.3g\n", new_us, new_rel);
  std::printf("speed-up:    %.2fx\n", old_us / new_us);
}
CC
g++ -std=c++20 -O2 -DNDEBUG -ffp-contract=off -I/usr/include/eigen3 -I"$root/src" \
  "$tmp/bench.cc" "$root/src/rl/fast_tanh.cc" "$root/src/rl/simd_level.cc" -o "$tmp/bench"
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
"$tmp/bench"
