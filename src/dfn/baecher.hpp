// Baecher model in 2D: straight fractures with Poisson-distributed centres, lengths and
// orientations from per-set distributions, truncated at the domain.
//
// Centres are uniform in the generation region: the domain grown by `margin` (margin > 0
// lets fractures centred outside reach in, which removes the boundary deficit of the
// intensity). A fracture that misses the domain is discarded. Stopping rules:
//   count   - exactly `count` fractures kept;
//   poisson - N ~ Poisson(intensity * area of the generation region) centres drawn;
//   p20     - fractures added until kept / domain area >= target;
//   p21     - fractures added until (length inside the domain) / domain area >= target
//             (the last fracture is kept: the overshoot is below one fracture length / area).
// Every draw comes from one demdfn::Rng stream in a fixed order (centre x, y, set, length,
// dip), so a seed gives the same set on every machine and for every thread count.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dfn/distributions.hpp"
#include "dfn/fracture.hpp"

namespace demdfn {

struct OrientationSet {
  double weight = 1.0;  // relative proportion of the fractures in this set
  OrientationDistribution orientation;
  std::optional<LengthDistribution> length;  // default: BaecherParams::length
  std::optional<std::int32_t> id;            // set id; default: index in `sets`

  bool operator==(const OrientationSet&) const = default;
};

struct BaecherParams {
  enum class Stop { count, poisson, p20, p21 };
  Stop stop = Stop::poisson;
  std::uint64_t count = 0;  // Stop::count
  double intensity = 0.0;   // Stop::poisson: centres per unit area
  double target = 0.0;      // Stop::p20 (1/m^2) or Stop::p21 (1/m)
  LengthDistribution length = LengthDistribution::constant(1.0);
  std::vector<OrientationSet> sets;  // empty: one set with uniform orientation
  bool truncate = true;              // clip fractures at the domain boundary
  double margin = 0.0;               // generation region = domain grown by margin
  std::uint64_t seed = 1;
  std::uint64_t max_fractures = 50'000'000;  // guard for the target rules

  // Throws demdfn::Error naming the parameter and the rule it breaks.
  void validate(const std::string& context) const;

  bool operator==(const BaecherParams&) const = default;
};
const char* to_string(BaecherParams::Stop stop);

struct BaecherReport {
  std::uint64_t drawn = 0;          // centres drawn
  std::uint64_t kept = 0;           // fractures in the result
  std::uint64_t missed_domain = 0;  // drawn but entirely outside the domain
  double p20 = 0.0;                 // kept / domain area
  double p21 = 0.0;                 // length inside the domain / domain area
};

// Generates the set in `domain` (the result's domain). Ids are 0, 1, ... in generation order.
FractureSet generate_baecher(const BaecherParams& params, const Domain& domain,
                             BaecherReport* report = nullptr);

}  // namespace demdfn
