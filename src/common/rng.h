#pragma once
// Explicit, portable randomness. std:: distributions are implementation-defined, so every
// draw here is computed from raw engine bits; a given seed gives the same numbers everywhere.
#include <cmath>
#include <cstdint>

namespace sb {

// SplitMix64 finaliser: mixes (seed, stream) pairs into well-spread engine seeds.
constexpr uint64_t MixSeed(uint64_t seed, uint64_t stream = 0) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// xoshiro256** (Blackman and Vigna): fast, 256-bit state, copyable for checkpoints.
class Rng {
 public:
  explicit Rng(uint64_t seed = 0) { Seed(seed); }

  void Seed(uint64_t seed) {
    for (int i = 0; i < 4; ++i) state_[i] = MixSeed(seed, static_cast<uint64_t>(i));
  }

  uint64_t NextU64() {
    const uint64_t result = Rotl(state_[1] * 5, 7) * 9;
    const uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = Rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Uniform integer in [0, n) (Lemire's nearly-divisionless method without rejection bias).
  uint64_t UniformInt(uint64_t n) {
    while (true) {
      const uint64_t x = NextU64();
      const __uint128_t m = static_cast<__uint128_t>(x) * n;
      const uint64_t low = static_cast<uint64_t>(m);
      if (low >= n || low >= (0 - n) % n) return static_cast<uint64_t>(m >> 64);
    }
  }
  // Standard normal by Box-Muller (both values used alternately).
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = Uniform();
    while (u1 <= 0.0) u1 = Uniform();
    const double u2 = Uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * M_PI * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * M_PI * u2);
  }

  struct State {
    uint64_t s[4];
    double spare;
    bool has_spare;
  };
  State GetState() const {
    return {{state_[0], state_[1], state_[2], state_[3]}, spare_, has_spare_};
  }
  void SetState(const State& st) {
    for (int i = 0; i < 4; ++i) state_[i] = st.s[i];
    spare_ = st.spare;
    has_spare_ = st.has_spare;
  }

 private:
  static constexpr uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t state_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace sb
