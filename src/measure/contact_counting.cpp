#include "measure/contact_counting.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/cell_grid.hpp"
#include "core/error.hpp"
#include "core/pair_key.hpp"

namespace demdfn {

namespace {

struct NamedRule {
  const char* name;
  CountRule rule;
};

constexpr NamedRule kPresets[] = {
    {"paper", CountRule::paper()},
    {"bonds-only", CountRule::bonds_only()},
    {"touching-only", CountRule::touching_only()},
    {"with-joints", CountRule::with_joints()},
    {"with-walls", CountRule::with_walls()},
};

std::uint64_t key_of(std::int32_t a, std::int32_t b) {
  return pair_key(a, b);
}

// Sorted keys of the pairs joined by at least one intact bond.
std::vector<std::uint64_t> intact_bond_keys(const BondStore& bonds) {
  std::vector<std::uint64_t> keys;
  keys.reserve(bonds.size());
  for (std::size_t k = 0; k < bonds.size(); ++k)
    if (bonds.state[k] == BondState::intact) keys.push_back(key_of(bonds.i[k], bonds.j[k]));
  std::sort(keys.begin(), keys.end());
  return keys;
}

bool contains(const std::vector<std::uint64_t>& sorted, std::uint64_t key) {
  return std::binary_search(sorted.begin(), sorted.end(), key);
}

}  // namespace

std::string to_string(const CountRule& rule) {
  for (const NamedRule& p : kPresets)
    if (p.rule == rule) return p.name;
  std::string s;
  auto append = [&s](bool on, const char* what) {
    if (!on) return;
    if (!s.empty()) s += '+';
    s += what;
  };
  append(rule.intact_bonds, "bonds");
  append(rule.touching_contacts, "touching");
  append(rule.joint_contacts, "joints");
  append(rule.walls, "walls");
  return s.empty() ? "none" : s;
}

std::optional<CountRule> count_rule_from_name(std::string_view name) {
  for (const NamedRule& p : kPresets)
    if (name == p.name) return p.rule;
  return std::nullopt;
}

const std::vector<std::string>& count_rule_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const NamedRule& p : kPresets) v.emplace_back(p.name);
    return v;
  }();
  return names;
}

std::vector<TouchingPair> touching_pairs(const StateView& model) {
  const ParticleStore& P = model.particles;
  const std::size_t n = P.size();
  std::vector<TouchingPair> out;
  if (n < 2) return out;
  double rmax = 0.0;
  for (double r : P.radius) rmax = std::max(rmax, r);
  if (!(rmax > 0.0)) return out;

  const std::vector<std::uint64_t> bonded = intact_bond_keys(model.bonds);
  std::vector<std::uint64_t> joints(model.joint_pairs.begin(), model.joint_pairs.end());
  if (!std::is_sorted(joints.begin(), joints.end())) std::sort(joints.begin(), joints.end());

  CellGrid grid;
  grid.build(P.x, P.y, 2.0 * rmax);
  const auto& r = P.radius;
  // Candidates within r_a + r_b (an upper bound of the touch distance); a pair touches when
  // its centre distance is below BondStore::touch_distance, the rule of the contact force law.
  grid.for_each_pair(
      P.x, P.y, [&](std::size_t a, std::size_t b) { return r[a] + r[b]; },
      [&](std::size_t a, std::size_t b) {
        const auto ia = static_cast<std::int32_t>(a), ib = static_cast<std::int32_t>(b);
        const std::uint64_t key = key_of(ia, ib);
        if (contains(bonded, key)) return;
        const double dx = P.x[b] - P.x[a], dy = P.y[b] - P.y[a];
        const double touch =
            model.bonds.touch_distance(r[a] + r[b], model.bonds.bond_between(ia, ib));
        const double overlap = touch - std::sqrt(dx * dx + dy * dy);
        if (!(overlap > 0.0)) return;
        out.push_back(
            {ia, ib, contains(joints, key) ? ContactKind::joint : ContactKind::regular, overlap});
      });
  return out;
}

std::vector<TouchingWall> touching_walls(const StateView& model) {
  const ParticleStore& P = model.particles;
  std::vector<TouchingWall> out;
  for (std::size_t w = 0; w < model.walls.size(); ++w) {
    const Wall& wall = model.walls[w];
    for (std::size_t p = 0; p < P.size(); ++p) {
      const Vec2 q{P.x[p], P.y[p]};
      const double d = norm(q - closest_point_on_segment(wall.p1, wall.p2, q));
      const double overlap = P.radius[p] - d;
      if (overlap > 0.0)
        out.push_back({static_cast<std::int32_t>(w), static_cast<std::int32_t>(p), overlap});
    }
  }
  return out;
}

std::vector<std::int32_t> contact_counts(const StateView& model, const CountRule& rule) {
  const std::size_t n = model.particles.size();
  std::vector<std::int32_t> m(n, 0);
  if (rule.intact_bonds) {
    const BondStore& B = model.bonds;
    for (std::size_t k = 0; k < B.size(); ++k) {
      if (B.state[k] != BondState::intact) continue;
      if (B.i[k] < 0 || B.j[k] < 0 || static_cast<std::size_t>(B.i[k]) >= n ||
          static_cast<std::size_t>(B.j[k]) >= n)
        throw Error(
            fmt::format("contact counts: bond {} joins particles {} and {}, but the "
                        "model has {} particles",
                        k, B.i[k], B.j[k], n));
      ++m[B.i[k]];
      ++m[B.j[k]];
    }
  }
  if (rule.touching_contacts || rule.joint_contacts) {
    for (const TouchingPair& c : touching_pairs(model)) {
      const bool counted =
          c.kind == ContactKind::joint ? rule.joint_contacts : rule.touching_contacts;
      if (!counted) continue;
      ++m[c.i];
      ++m[c.j];
    }
  }
  if (rule.walls)
    for (const TouchingWall& c : touching_walls(model)) ++m[c.particle];
  return m;
}

}  // namespace demdfn
