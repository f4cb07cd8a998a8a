#include "bonds/bond_store.hpp"

#include <atomic>

namespace demdfn {

const char* to_string(BondState state) {
  switch (state) {
    case BondState::intact:
      return "intact";
    case BondState::broken_tension:
      return "broken_tension";
    case BondState::broken_shear:
      return "broken_shear";
    case BondState::removed:
      return "removed";
  }
  return "unknown";
}

std::size_t BondStore::intact_count() const {
  std::size_t n = 0;
  for (BondState s : state) n += (s == BondState::intact);
  return n;
}

void BondStore::add(std::int32_t a, std::int32_t b, double rest, double kn_link, double ks_link,
                    double kb_link, double area_value, double radius_value,
                    double second_moment_value, double sigma_c, double c) {
  renew_ends_version();
  i.push_back(a);
  j.push_back(b);
  rest_length.push_back(rest);
  kn.push_back(kn_link);
  ks.push_back(ks_link);
  kb.push_back(kb_link);
  area.push_back(area_value);
  bond_radius.push_back(radius_value);
  second_moment.push_back(second_moment_value);
  tensile_strength.push_back(sigma_c);
  cohesion.push_back(c);
  fn.push_back(0.0);
  fs.push_back(0.0);
  moment.push_back(0.0);
  state.push_back(BondState::intact);
  tension_limit.push_back(sigma_c * area_value);
  moment_factor.push_back(radius_value * area_value / second_moment_value);
  shear_limit.push_back(c * area_value);
  force.emplace_back();
}

void BondStore::renew_ends_version() {
  // One counter for every store: two stores never share a version unless one is a copy of
  // the other (and then they hold the same bonds).
  static std::atomic<std::uint64_t> versions{0};
  ends_version_ = versions.fetch_add(1, std::memory_order_relaxed) + 1;
}

void BondStore::build_incidence(std::size_t particle_count) {
  renew_ends_version();
  incidence.build(particle_count, i, j);
}

}  // namespace demdfn
