// Length and orientation distributions of stochastic fracture sets, sampled with demdfn::Rng
// (never std:: distributions, whose streams differ between standard libraries).
//
// Lengths: constant; uniform on [min, max]; exponential with a mean; log-normal given by the
// mean and standard deviation of the length itself (sigma^2 = ln(1 + sd^2/mean^2),
// mu = ln(mean) - sigma^2/2); truncated power law with density ~ L^-exponent on [min, max].
// Exponential and log-normal may be truncated to [min, max] (max = 0: no upper bound) by
// rejection.
// Orientations (dip angles, degrees counter-clockwise from x): constant; uniform on
// [min, max]; von Mises with mean and concentration kappa applied to the line's direction
// angle (kappa -> 0: uniform, large kappa: about normal with sd = 1/sqrt(kappa) rad). Samples
// are returned as axial angles in [0, 180).
#pragma once
#include <string>

#include "core/rng.hpp"

namespace demdfn {

struct LengthDistribution {
  enum class Kind { constant, uniform, exponential, lognormal, power_law };
  Kind kind = Kind::constant;
  double value = 0.0;           // constant
  double min = 0.0, max = 0.0;  // uniform, power law; truncation of exponential / log-normal
  double mean = 0.0, sd = 0.0;  // exponential (mean), log-normal (mean and sd of L)
  double exponent = 2.0;        // power law: density ~ L^-exponent

  static LengthDistribution constant(double value);
  static LengthDistribution uniform(double min, double max);
  static LengthDistribution exponential(double mean, double min = 0.0, double max = 0.0);
  static LengthDistribution lognormal(double mean, double sd, double min = 0.0, double max = 0.0);
  static LengthDistribution power_law(double exponent, double min, double max);

  // Throws demdfn::Error (prefixed by `context`) naming the parameter and the rule.
  void validate(const std::string& context) const;
  double sample(Rng& rng) const;
  double expected() const;     // mean length (of the truncated distribution)
  double variance() const;     // variance of the length (numerical for truncated cases)
  double upper_bound() const;  // largest possible length (infinity when unbounded)
  double cdf(double x) const;  // P(L <= x), for goodness-of-fit tests
  std::string describe() const;

  bool operator==(const LengthDistribution&) const = default;
};
const char* to_string(LengthDistribution::Kind kind);
LengthDistribution::Kind parse_length_kind(const std::string& name);

struct OrientationDistribution {
  enum class Kind { constant, uniform, von_mises };
  Kind kind = Kind::uniform;
  double mean_deg = 0.0;                  // constant value, von Mises mean
  double min_deg = 0.0, max_deg = 180.0;  // uniform range (max - min <= 360)
  double kappa = 0.0;                     // von Mises concentration (>= 0)

  static OrientationDistribution constant(double dip_deg);
  static OrientationDistribution uniform(double min_deg = 0.0, double max_deg = 180.0);
  static OrientationDistribution von_mises(double mean_deg, double kappa);

  void validate(const std::string& context) const;
  double sample_deg(Rng& rng) const;  // axial, [0, 180)
  std::string describe() const;

  bool operator==(const OrientationDistribution&) const = default;
};
const char* to_string(OrientationDistribution::Kind kind);
OrientationDistribution::Kind parse_orientation_kind(const std::string& name);

// Von Mises variate on (-pi, pi] with mean 0 and concentration kappa >= 0
// (Best & Fisher 1979 rejection sampler; uniform for kappa < 1e-8).
double sample_von_mises(Rng& rng, double kappa);

}  // namespace demdfn
