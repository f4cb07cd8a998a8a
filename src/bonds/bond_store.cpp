#include "bonds/bond_store.hpp"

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
  ++ends_version_;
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

void BondStore::build_incidence(std::size_t particle_count) {
  ++ends_version_;
  incidence.build(particle_count, i, j);
}

}  // namespace demdfn
