#pragma once
// Which vector width the networks' kernels (rl/small_gemm.h, rl/fast_tanh.h) run at. Each
// kernel is compiled once per level and vectorised only across independent values, so every
// level gives the same bits; the widest level the CPU has is picked once, at run time.
namespace sb::rl {

enum class SimdLevel { kBaseline, kAvx2, kAvx512 };  // x86-64 SSE2, AVX2, AVX-512F

bool SimdLevelSupported(SimdLevel level);
const char* SimdLevelName(SimdLevel level);  // "baseline" | "avx2" | "avx512f"
// The widest level this CPU supports: what the kernels use.
SimdLevel ActiveSimdLevel();
// Throws (naming the level) unless the CPU supports it.
void RequireSimdLevel(SimdLevel level);

}  // namespace sb::rl
