// Deterministic random numbers. std:: distributions differ between standard libraries,
// so every variate used by demdfn is derived here from a splitmix64/xoshiro256** stream.
#pragma once
#include <cmath>
#include <cstdint>
#include <numbers>

namespace demdfn {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    std::uint64_t z = seed;
    for (auto& s : state_) s = splitmix(z);
  }

  std::uint64_t next_u64() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform in (0, 1]: safe for logarithms.
  double uniform_open0() { return 1.0 - uniform(); }

  // Standard normal by Box-Muller (one variate per call; the pair's second is discarded
  // to keep the stream position independent of call history).
  double normal() {
    const double u1 = uniform_open0();
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  double normal(double mean, double sd) { return mean + sd * normal(); }

  double exponential(double mean) { return -mean * std::log(uniform_open0()); }

  // Weibull with shape k and scale lambda.
  double weibull(double shape, double scale) {
    return scale * std::pow(-std::log(uniform_open0()), 1.0 / shape);
  }

  // Poisson count by inversion (fine for the modest means used by fracture generators)
  // and by a normal approximation above 500.
  std::uint64_t poisson(double mean) {
    if (mean <= 0.0) return 0;
    if (mean > 500.0) {
      const double v = std::round(normal(mean, std::sqrt(mean)));
      return v < 0.0 ? 0 : static_cast<std::uint64_t>(v);
    }
    const double limit = std::exp(-mean);
    double p = uniform_open0();
    std::uint64_t k = 0;
    while (p > limit) {
      p *= uniform_open0();
      ++k;
    }
    return k;
  }

 private:
  static std::uint64_t splitmix(std::uint64_t& z) {
    z += 0x9e3779b97f4a7c15ULL;
    std::uint64_t r = z;
    r = (r ^ (r >> 30)) * 0xbf58476d1ce4e5b9ULL;
    r = (r ^ (r >> 27)) * 0x94d049bb133111ebULL;
    return r ^ (r >> 31);
  }
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  std::uint64_t state_[4];
};

}  // namespace demdfn
