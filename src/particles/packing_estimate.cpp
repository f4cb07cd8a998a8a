#include "particles/packing_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace demdfn {

namespace {
// Target solid fraction of a dense random 2D packing of moderately polydisperse disks.
constexpr double kSolidFraction = 0.83;
}  // namespace

double sample_area(const SampleParams& s) {
  return s.shape == SampleParams::Shape::disc ? 0.25 * std::numbers::pi * s.diameter * s.diameter
                                              : s.width * s.height;
}

namespace {

double polydisperse_count_real(double area, double mean_radius, double ratio) {
  const double r_min = 2.0 * mean_radius / (1.0 + ratio);
  const double r_max = ratio * r_min;
  const double mean_r2 = (r_min * r_min + r_min * r_max + r_max * r_max) / 3.0;
  return std::max(1.0, std::floor(kSolidFraction * area / (std::numbers::pi * mean_r2)));
}

}  // namespace

std::size_t polydisperse_count(double area, double mean_radius, double ratio) {
  return static_cast<std::size_t>(polydisperse_count_real(area, mean_radius, ratio));
}

PackingEstimate estimate_packing(const SampleParams& sample, const PackingParams& packing) {
  const double area = sample_area(sample);
  const double r = packing.radius;
  switch (packing.kind) {
    case PackingParams::Kind::hexagonal:
      return {area / (2.0 * std::sqrt(3.0) * r * r), 3.0};
    case PackingParams::Kind::square:
      return {area / (4.0 * r * r), 2.0};
    case PackingParams::Kind::polydisperse:
      return {polydisperse_count_real(area, r, packing.radius_ratio), 2.5};
  }
  return {};
}

}  // namespace demdfn
