#include "rl/simd_level.h"

#include "common/enum_names.h"
#include "common/error.h"

namespace sb::rl {

namespace {

SimdLevel Detect() {
#if defined(__x86_64__)
  if (__builtin_cpu_supports("avx512f")) return SimdLevel::kAvx512;
  if (__builtin_cpu_supports("avx2")) return SimdLevel::kAvx2;
#endif
  return SimdLevel::kBaseline;
}

}  // namespace

SimdLevel ActiveSimdLevel() {
  static const SimdLevel active = Detect();  // the CPU does not change under a process
  return active;
}

bool SimdLevelSupported(SimdLevel level) {
  return static_cast<int>(level) <= static_cast<int>(ActiveSimdLevel());
}

constexpr EnumName<SimdLevel> kSimdLevelNames[] = {{SimdLevel::kBaseline, "baseline"},
                                                   {SimdLevel::kAvx2, "avx2"},
                                                   {SimdLevel::kAvx512, "avx512f"}};

const char* SimdLevelName(SimdLevel level) { return NameOf(kSimdLevelNames, level); }

void RequireSimdLevel(SimdLevel level) {
  SB_CHECK(SimdLevelSupported(level), "this CPU lacks " << SimdLevelName(level));
}

}  // namespace sb::rl
