// DFN -> DEM coupling: links crossing fractures become joint pairs.
#include "coupling/fracture_coupling.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "contact/cell_grid.hpp"
#include "core/error.hpp"
#include "dfn/segment_geometry.hpp"
#include "dfn/segment_index.hpp"
#include "solver/model.hpp"

namespace demdfn {
namespace {

// Fractures crossed by the link pq, as (fracture, lowest crossed segment) sorted by fracture.
// `scratch` holds candidate segment indices.
struct Hit {
  std::uint32_t fracture;
  std::uint32_t segment;   // index in the polyline
  std::uint32_t global;    // index in the segment index
};

inline void link_hits(const SegmentIndex& index, Vec2 p, Vec2 q, double tol,
                      std::vector<Hit>& hits) {
  hits.clear();
  index.for_each_candidate(p, q, tol, [&](std::uint32_t k) {
    if (segments_intersect(p, q, index.a(k), index.b(k), tol))
      hits.push_back({index.fracture(k), index.segment(k), k});
  });
  if (hits.size() > 1) {
    std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) {
      return a.fracture != b.fracture ? a.fracture < b.fracture : a.segment < b.segment;
    });
    hits.erase(std::unique(hits.begin(), hits.end(),
                           [](const Hit& a, const Hit& b) { return a.fracture == b.fracture; }),
               hits.end());
  }
}

struct Link {
  std::int32_t i, j;
  std::int64_t bond;
};

// Crossings of a list of links: count pass over all links, detail pass over the crossed ones.
// Both passes write only to per-link slots.
std::vector<JointPair> cross_links(const std::vector<Link>& links, const SegmentIndex& index,
                                   const FractureSet& set, const ParticleStore& ps, double tol) {
  const auto n = static_cast<std::int64_t>(links.size());
  std::vector<std::uint32_t> count(links.size(), 0);
  // Small inputs run on the calling thread: starting a team costs more than the work.
#pragma omp parallel if (n > 8192)
  {
    std::vector<Hit> hits;
#pragma omp for schedule(dynamic, 4096)
    for (std::int64_t k = 0; k < n; ++k) {
      const Link& l = links[k];
      link_hits(index, {ps.x[l.i], ps.y[l.i]}, {ps.x[l.j], ps.y[l.j]}, tol, hits);
      count[k] = static_cast<std::uint32_t>(hits.size());
    }
  }
  std::vector<std::size_t> crossed, offset;
  std::size_t total = 0;
  for (std::size_t k = 0; k < links.size(); ++k)
    if (count[k]) {
      crossed.push_back(k);
      offset.push_back(total);
      total += count[k];
    }
  std::vector<JointPair> out(total);
  const auto nc = static_cast<std::int64_t>(crossed.size());
#pragma omp parallel if (nc > 256)
  {
    std::vector<Hit> hits;
#pragma omp for schedule(dynamic, 64)
    for (std::int64_t c = 0; c < nc; ++c) {
      const Link& l = links[crossed[c]];
      const Vec2 p{ps.x[l.i], ps.y[l.i]}, q{ps.x[l.j], ps.y[l.j]};
      link_hits(index, p, q, tol, hits);
      for (std::size_t h = 0; h < hits.size(); ++h) {
        JointPair& jp = out[offset[c] + h];
        const Vec2 a = index.a(hits[h].global), b = index.b(hits[h].global);
        const Vec2 d = b - a;
        const double len = norm(d);
        jp.i = std::min(l.i, l.j);
        jp.j = std::max(l.i, l.j);
        jp.bond = l.bond;
        jp.fracture = hits[h].fracture;
        jp.fracture_id = set.fractures[hits[h].fracture].id;
        jp.segment = hits[h].segment;
        jp.normal = len > 0.0 ? Vec2{-d.y / len, d.x / len} : Vec2{0.0, 1.0};
        jp.point = intersect_segments(p, q, a, b, tol).point;
        const Vec2 pi{ps.x[jp.i], ps.y[jp.i]}, pj{ps.x[jp.j], ps.y[jp.j]};
        const Vec2 branch = pj - pi;
        const Vec2 t{jp.normal.y, -jp.normal.x};
        jp.normal_distance0 = dot(branch, jp.normal);
        jp.tangential_distance0 = dot(branch, t);
        jp.distance0 = norm(branch);
      }
    }
  }
  return out;
}

bool bonded_intact(const BondStore& bonds, std::int32_t a, std::int32_t b) {
  const auto& inc = bonds.incidence;
  for (std::uint32_t e = inc.offsets[a]; e < inc.offsets[a + 1]; ++e) {
    const std::uint32_t k = inc.entries[e] >> 1;
    if (bonds.state[k] == BondState::intact && (bonds.i[k] == b || bonds.j[k] == b)) return true;
  }
  return false;
}

}  // namespace

CouplingReport couple_fractures(Model& model, const FractureSet& fractures,
                                const CouplingOptions& options) {
  fractures.validate("fracture coupling");
  if (!(options.touch_tolerance >= 0.0) || !std::isfinite(options.touch_tolerance))
    throw Error(fmt::format("fracture coupling: touch_tolerance = {} must be >= 0",
                            options.touch_tolerance));
  if (!(options.crossing_tolerance >= 0.0) || !std::isfinite(options.crossing_tolerance))
    throw Error(fmt::format("fracture coupling: crossing_tolerance = {} must be >= 0",
                            options.crossing_tolerance));
  if (!(options.cell_size >= 0.0) || !std::isfinite(options.cell_size))
    throw Error(fmt::format("fracture coupling: cell_size = {} must be >= 0", options.cell_size));

  ParticleStore& ps = model.particles;
  BondStore& bonds = model.bonds;
  const std::size_t np = ps.size();
  if (bonds.incidence.offsets.size() != np + 1) bonds.build_incidence(np);
  const double rmean = model.mean_radius();
  double rmax = 0.0;
  for (double r : ps.radius) rmax = std::max(rmax, r);
  const double tol = options.crossing_tolerance * rmean;

  CouplingReport rep;
  double t0 = omp_get_wtime();

  // Intact bonds, and the longest link (sets the index cell).
  std::vector<Link> links;
  links.reserve(bonds.size());
  double longest = 0.0;
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    if (bonds.state[k] != BondState::intact) continue;
    const std::int32_t a = bonds.i[k], b = bonds.j[k];
    links.push_back({a, b, static_cast<std::int64_t>(k)});
    longest = std::max(longest, std::hypot(ps.x[b] - ps.x[a], ps.y[b] - ps.y[a]));
  }
  rep.links_tested = links.size();
  const double contact_reach = 2.0 * rmax + options.touch_tolerance * rmean;
  double cell = options.cell_size;
  if (!(cell > 0.0)) cell = 2.0 * std::max(longest, contact_reach);
  SegmentIndex index;
  if (cell > 0.0) index.build(fractures, cell);
  else index.build(fractures);
  rep.seconds_index = omp_get_wtime() - t0;

  t0 = omp_get_wtime();
  std::vector<JointPair> pairs = cross_links(links, index, fractures, ps, tol);
  rep.seconds_bonds = omp_get_wtime() - t0;

  // Touching unbonded pairs (bond states as before this call).
  t0 = omp_get_wtime();
  if (options.include_contacts && np > 1 && contact_reach > 0.0) {
    std::vector<Link> touching;
    CellGrid grid;
    grid.build(ps.x, ps.y, contact_reach);
    const double extra = options.touch_tolerance * rmean;
    const auto& r = ps.radius;
    grid.for_each_pair(
        ps.x, ps.y, [&](std::size_t a, std::size_t b) { return r[a] + r[b] + extra; },
        [&](std::size_t a, std::size_t b) {
          const auto ia = static_cast<std::int32_t>(a), ib = static_cast<std::int32_t>(b);
          if (!bonded_intact(bonds, ia, ib)) touching.push_back({ia, ib, -1});
        });
    rep.contacts_tested = touching.size();
    std::vector<JointPair> more = cross_links(touching, index, fractures, ps, tol);
    pairs.insert(pairs.end(), more.begin(), more.end());
  }
  rep.seconds_contacts = omp_get_wtime() - t0;

  // Apply to the model, in link order.
  t0 = omp_get_wtime();
  std::vector<std::uint64_t> keys;
  keys.reserve(pairs.size());
  std::vector<std::int32_t> particles;
  std::int64_t last_bond = -1;
  for (const JointPair& jp : pairs) {
    if (jp.bond >= 0 && jp.bond != last_bond) {
      bonds.state[jp.bond] = BondState::removed;
      ++rep.removed_links;
      last_bond = jp.bond;
    }
    keys.push_back(Model::pair_key(jp.i, jp.j));
    particles.push_back(jp.i);
    particles.push_back(jp.j);
  }
  std::size_t contact_keys = 0;
  {
    std::vector<std::uint64_t> ck;
    for (const JointPair& jp : pairs)
      if (jp.bond < 0) ck.push_back(Model::pair_key(jp.i, jp.j));
    std::sort(ck.begin(), ck.end());
    contact_keys = static_cast<std::size_t>(std::unique(ck.begin(), ck.end()) - ck.begin());
  }
  rep.joint_contact_pairs = contact_keys;
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  auto& jp_keys = model.joint_pairs;
  if (!std::is_sorted(jp_keys.begin(), jp_keys.end())) std::sort(jp_keys.begin(), jp_keys.end());
  const std::size_t before = static_cast<std::size_t>(
      std::unique(jp_keys.begin(), jp_keys.end()) - jp_keys.begin());
  jp_keys.resize(before);
  std::vector<std::uint64_t> merged;
  merged.reserve(jp_keys.size() + keys.size());
  std::set_union(jp_keys.begin(), jp_keys.end(), keys.begin(), keys.end(),
                 std::back_inserter(merged));
  rep.joint_pair_keys_added = merged.size() - before;
  jp_keys = std::move(merged);
  std::sort(particles.begin(), particles.end());
  particles.erase(std::unique(particles.begin(), particles.end()), particles.end());
  for (std::int32_t p : particles) ps.type[p] = ParticleType::joint;
  rep.joint_particles = std::move(particles);
  if (!pairs.empty()) model.request_rebuild();

  // Report, grouped by fracture.
  std::stable_sort(pairs.begin(), pairs.end(), [](const JointPair& a, const JointPair& b) {
    if (a.fracture != b.fracture) return a.fracture < b.fracture;
    if (a.i != b.i) return a.i < b.i;
    if (a.j != b.j) return a.j < b.j;
    return a.bond > b.bond;  // a bond before the same pair found as a contact (cannot happen)
  });
  rep.fractures.resize(fractures.size());
  for (std::size_t f = 0; f < fractures.size(); ++f) rep.fractures[f].id = fractures.fractures[f].id;
  std::vector<std::int32_t> disks;
  for (std::size_t k = 0; k < pairs.size();) {
    const std::uint32_t f = pairs[k].fracture;
    FractureCoupling& fc = rep.fractures[f];
    fc.first_pair = k;
    disks.clear();
    while (k < pairs.size() && pairs[k].fracture == f) {
      if (pairs[k].bond >= 0) ++fc.removed_links;
      else ++fc.joint_contacts;
      disks.push_back(pairs[k].i);
      disks.push_back(pairs[k].j);
      ++k;
    }
    fc.pair_count = k - fc.first_pair;
    std::sort(disks.begin(), disks.end());
    fc.joint_particles = static_cast<std::size_t>(std::unique(disks.begin(), disks.end()) - disks.begin());
  }
  // Fractures with no joint pair point at an empty range at the position they would take.
  std::size_t next = 0;
  for (auto& fc : rep.fractures) {
    if (fc.pair_count == 0) fc.first_pair = next;
    next = fc.first_pair + fc.pair_count;
  }
  rep.joint_pairs = std::move(pairs);
  rep.seconds_apply = omp_get_wtime() - t0;
  return rep;
}

}  // namespace demdfn
