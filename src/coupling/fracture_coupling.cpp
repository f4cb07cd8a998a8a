// DFN -> DEM coupling: links crossing fractures become joint pairs.
#include "coupling/fracture_coupling.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "core/cell_grid.hpp"
#include "core/error.hpp"
#include "dfn/segment_geometry.hpp"
#include "dfn/segment_index.hpp"
#include "solver/model.hpp"

namespace demdfn {
namespace {

// A fracture crossed by a link: its index, the lowest crossed segment of it, and that
// segment's index in the segment index.
struct Hit {
  std::uint32_t fracture;
  std::uint32_t segment;  // index in the polyline
  std::uint32_t global;   // index in the segment index
};

// Fractures crossed by the link pq, sorted by fracture, one hit per fracture.
inline void link_hits(const SegmentIndex& index, Vec2 p, Vec2 q, double tol,
                      std::vector<Hit>& hits) {
  hits.clear();
  const double xlo = std::min(p.x, q.x) - tol, xhi = std::max(p.x, q.x) + tol;
  const double ylo = std::min(p.y, q.y) - tol, yhi = std::max(p.y, q.y) + tol;
  index.for_each_candidate(p, q, tol, [&](std::uint32_t k) {
    const Vec2 a = index.a(k), b = index.b(k);
    // Inline bounding-box rejection: most candidates of a short link end here.
    if (std::max(a.x, b.x) < xlo || std::min(a.x, b.x) > xhi || std::max(a.y, b.y) < ylo ||
        std::min(a.y, b.y) > yhi)
      return;
    if (segments_intersect(p, q, a, b, tol))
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

// One (link, fracture) crossing, before the report record is filled in.
struct Crossing {
  std::int64_t bond;
  std::int32_t i, j;
  std::uint32_t fracture, segment, global;
};

// Crossings of n links given by link(k, l) (false: skip slot k): a count pass over all links
// and a detail pass over the crossed ones, both writing only to per-link slots; results are
// appended to `out` in link order.
template <class LinkAt>
void cross_links(std::size_t n_links, LinkAt link, const SegmentIndex& index,
                 const ParticleStore& ps, double tol, std::vector<Crossing>& out) {
  const auto n = static_cast<std::int64_t>(n_links);
  std::vector<std::uint16_t> count(n_links, 0);
  // Small inputs run on the calling thread: starting a team costs more than the work.
#pragma omp parallel if (n > 65536)
  {
    std::vector<Hit> hits;
#pragma omp for schedule(dynamic, 8192)
    for (std::int64_t k = 0; k < n; ++k) {
      Link l{};
      if (!link(static_cast<std::size_t>(k), l)) continue;
      link_hits(index, {ps.x[l.i], ps.y[l.i]}, {ps.x[l.j], ps.y[l.j]}, tol, hits);
      count[k] = static_cast<std::uint16_t>(std::min<std::size_t>(hits.size(), 0xffff));
    }
  }
  std::size_t crossed_links = 0, total = 0;
  for (std::size_t k = 0; k < n_links; ++k) {
    if (count[k] == 0xffff)
      throw Error("fracture coupling: a link crosses 65535 fractures or more");
    crossed_links += count[k] != 0;
    total += count[k];
  }
  std::vector<std::uint32_t> crossed;  // link slots (n_links < 2^32: checked by the caller)
  std::vector<std::size_t> offset;
  crossed.reserve(crossed_links);
  offset.reserve(crossed_links);
  std::size_t at = out.size();
  for (std::size_t k = 0; k < n_links; ++k)
    if (count[k]) {
      crossed.push_back(static_cast<std::uint32_t>(k));
      offset.push_back(at);
      at += count[k];
    }
  out.resize(out.size() + total);
  const auto nc = static_cast<std::int64_t>(crossed.size());
#pragma omp parallel if (nc > 4096)
  {
    std::vector<Hit> hits;
#pragma omp for schedule(dynamic, 256)
    for (std::int64_t c = 0; c < nc; ++c) {
      Link l{};
      link(crossed[c], l);
      link_hits(index, {ps.x[l.i], ps.y[l.i]}, {ps.x[l.j], ps.y[l.j]}, tol, hits);
      for (std::size_t h = 0; h < hits.size(); ++h)
        out[offset[c] + h] = {l.bond,           std::min(l.i, l.j), std::max(l.i, l.j),
                              hits[h].fracture, hits[h].segment,    hits[h].global};
    }
  }
}

// The report record of a crossing: normal of the crossed segment, crossing point, and the
// branch vector at insertion.
JointPair joint_pair(const Crossing& c, const SegmentIndex& index, const FractureSet& set,
                     const ParticleStore& ps, double tol) {
  JointPair jp;
  const Vec2 a = index.a(c.global), b = index.b(c.global);
  const Vec2 d = b - a;
  const double len = std::sqrt(dot(d, d));
  jp.i = c.i;
  jp.j = c.j;
  jp.bond = c.bond;
  jp.fracture = c.fracture;
  jp.fracture_id = set.fractures[c.fracture].id;
  jp.segment = c.segment;
  jp.normal = len > 0.0 ? Vec2{-d.y / len, d.x / len} : Vec2{0.0, 1.0};
  const Vec2 pi{ps.x[c.i], ps.y[c.i]}, pj{ps.x[c.j], ps.y[c.j]};
  jp.point = intersect_segments(pi, pj, a, b, tol).point;
  const Vec2 branch = pj - pi;
  const Vec2 t{jp.normal.y, -jp.normal.x};
  jp.normal_distance0 = dot(branch, jp.normal);
  jp.tangential_distance0 = dot(branch, t);
  jp.distance0 = std::sqrt(dot(branch, branch));
  return jp;
}

bool bonded_intact(const BondStore& bonds, std::int32_t a, std::int32_t b) {
  const auto& inc = bonds.incidence;
  for (std::uint32_t e = inc.offsets[a]; e < inc.offsets[a + 1]; ++e) {
    const std::uint32_t k = inc.entries[e] >> 1;
    if (bonds.state[k] == BondState::intact && (bonds.i[k] == b || bonds.j[k] == b)) return true;
  }
  return false;
}

void check_options(const CouplingOptions& options) {
  if (!(options.touch_tolerance >= 0.0) || !std::isfinite(options.touch_tolerance))
    throw Error(fmt::format("fracture coupling: touch_tolerance = {} must be >= 0",
                            options.touch_tolerance));
  if (!(options.crossing_tolerance >= 0.0) || !std::isfinite(options.crossing_tolerance))
    throw Error(fmt::format("fracture coupling: crossing_tolerance = {} must be >= 0",
                            options.crossing_tolerance));
  if (!(options.cell_size >= 0.0) || !std::isfinite(options.cell_size))
    throw Error(fmt::format("fracture coupling: cell_size = {} must be >= 0", options.cell_size));
}

// The lengths a coupling works with, from the disks and the options.
struct Reach {
  double tol;      // a link this close to a fracture crosses it, m
  double extra;    // an unbonded pair this far apart still touches, m
  double contact;  // the longest centre distance of a touching pair, m
};

// Checks the set, the options and the model's size; builds the bonds' incidence if missing.
Reach validate(Model& model, const FractureSet& fractures, const CouplingOptions& options) {
  fractures.validate("fracture coupling");
  check_options(options);
  const ParticleStore& ps = model.particles;
  BondStore& bonds = model.bonds;
  const std::size_t np = ps.size();
  if (bonds.size() >= 0xffffffffu || np >= 0x7fffffffu)
    throw Error("fracture coupling: more than 2^31 disks or 2^32 bonds are not supported");
  if (bonds.incidence.offsets.size() != np + 1) bonds.build_incidence(np);
  const double rmean = model.mean_radius();
  double rmax = 0.0;
  for (double r : ps.radius) rmax = std::max(rmax, r);
  return {options.crossing_tolerance * rmean, options.touch_tolerance * rmean,
          2.0 * rmax + options.touch_tolerance * rmean};
}

// Runs `step` and sets `seconds` to its wall time.
template <class Step>
void timed(double& seconds, Step&& step) {
  const double t0 = omp_get_wtime();
  step();
  seconds = omp_get_wtime() - t0;
}

// The length of the longest intact link, counting the links (and checking their disks).
double longest_intact_link(const BondStore& bonds, const ParticleStore& ps,
                           std::size_t& links_tested) {
  const std::size_t np = ps.size();
  double longest = 0.0;
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    if (bonds.state[k] != BondState::intact) continue;
    ++links_tested;
    const std::int32_t a = bonds.i[k], b = bonds.j[k];
    if (a < 0 || b < 0 || static_cast<std::size_t>(std::max(a, b)) >= np)
      throw Error(
          fmt::format("fracture coupling: bond {} joins disks {} and {} but the model has "
                      "{} disks",
                      k, a, b, np));
    const double dx = ps.x[b] - ps.x[a], dy = ps.y[b] - ps.y[a];
    longest = std::max(longest, dx * dx + dy * dy);
  }
  return std::sqrt(longest);
}

// The fractures' segment index, in cells of twice the longest intact link or touching pair
// (or options.cell_size); counts the intact links.
void index_fractures(SegmentIndex& index, const FractureSet& fractures, const Model& model,
                     const CouplingOptions& options, const Reach& reach,
                     std::size_t& links_tested) {
  const double longest = longest_intact_link(model.bonds, model.particles, links_tested);
  double cell = options.cell_size;
  if (!(cell > 0.0)) cell = 2.0 * std::max(longest, reach.contact);
  if (cell > 0.0)
    index.build(fractures, cell);
  else
    index.build(fractures);
}

// The crossings of the intact bonds (states as before the call), in bond order.
void cross_bonds(const BondStore& bonds, const SegmentIndex& index, const ParticleStore& ps,
                 double tol, std::vector<Crossing>& pairs) {
  cross_links(
      bonds.size(),
      [&](std::size_t k, Link& l) {
        if (bonds.state[k] != BondState::intact) return false;
        l = {bonds.i[k], bonds.j[k], static_cast<std::int64_t>(k)};
        return true;
      },
      index, ps, tol, pairs);
}

// The crossings of the unbonded pairs closer than r_i + r_j + extra, in pair order; returns
// how many pairs were tested.
std::size_t cross_touching(const ParticleStore& ps, const BondStore& bonds,
                           const SegmentIndex& index, double reach, double extra, double tol,
                           std::vector<Crossing>& pairs) {
  std::vector<Link> touching;
  CellGrid grid;
  grid.build(ps.x, ps.y, reach);
  const auto& r = ps.radius;
  grid.for_each_pair(
      ps.x, ps.y, [&](std::size_t a, std::size_t b) { return r[a] + r[b] + extra; },
      [&](std::size_t a, std::size_t b) {
        const auto ia = static_cast<std::int32_t>(a), ib = static_cast<std::int32_t>(b);
        if (!bonded_intact(bonds, ia, ib)) touching.push_back({ia, ib, -1});
      });
  cross_links(
      touching.size(),
      [&](std::size_t k, Link& l) {
        l = touching[k];
        return true;
      },
      index, ps, tol, pairs);
  return touching.size();
}

// Applies the crossings to the model, in link order: crossed bonds removed and the pairs
// made joint pairs (Model::add_joint_pairs), their disks marked joint.
void apply_crossings(Model& model, const std::vector<Crossing>& pairs, CouplingReport& rep) {
  ParticleStore& ps = model.particles;
  std::vector<std::int64_t> removed;
  std::vector<std::uint64_t> keys, contact_keys;
  keys.reserve(pairs.size());
  std::vector<std::uint8_t> mark(ps.size(), 0);
  for (const Crossing& c : pairs) {
    if (c.bond >= 0 && (removed.empty() || removed.back() != c.bond)) removed.push_back(c.bond);
    keys.push_back(Model::pair_key(c.i, c.j));
    if (c.bond < 0) contact_keys.push_back(keys.back());
    mark[c.i] = mark[c.j] = 1;
  }
  rep.removed_links = removed.size();
  std::sort(contact_keys.begin(), contact_keys.end());
  rep.joint_contact_pairs = static_cast<std::size_t>(
      std::unique(contact_keys.begin(), contact_keys.end()) - contact_keys.begin());
  rep.joint_pair_keys_added = model.add_joint_pairs(removed, std::move(keys));
  for (std::size_t p = 0; p < ps.size(); ++p)
    if (mark[p]) {
      ps.type[p] = ParticleType::joint;
      rep.joint_particles.push_back(static_cast<std::int32_t>(p));
    }
}

// The report's records, grouped by fracture (a stable counting sort: within a fracture, bonds
// in bond order, then touching pairs in pair order).
void group_by_fracture(const std::vector<Crossing>& pairs, const SegmentIndex& index,
                       const FractureSet& fractures, const ParticleStore& ps, double tol,
                       CouplingReport& rep) {
  rep.fractures.resize(fractures.size());
  for (std::size_t f = 0; f < fractures.size(); ++f)
    rep.fractures[f].id = fractures.fractures[f].id;
  for (const Crossing& c : pairs) ++rep.fractures[c.fracture].pair_count;
  std::size_t next = 0;
  for (auto& fc : rep.fractures) {
    fc.first_pair = next;
    next += fc.pair_count;
  }
  std::vector<std::uint32_t> order(pairs.size());  // report slot -> crossing
  {
    std::vector<std::size_t> cursor(fractures.size());
    for (std::size_t f = 0; f < fractures.size(); ++f) cursor[f] = rep.fractures[f].first_pair;
    for (std::size_t k = 0; k < pairs.size(); ++k)
      order[cursor[pairs[k].fracture]++] = static_cast<std::uint32_t>(k);
  }
  rep.joint_pairs.resize(pairs.size());
  const auto npairs = static_cast<std::int64_t>(pairs.size());
#pragma omp parallel for schedule(static) if (npairs > 16384)
  for (std::int64_t k = 0; k < npairs; ++k)
    rep.joint_pairs[k] = joint_pair(pairs[order[k]], index, fractures, ps, tol);
}

// The smooth-joint plane of each pair without one: the first fracture (in set order) that
// crosses it; a pair made joint by an earlier call keeps its plane.
void record_planes(Model& model, const CouplingReport& rep) {
  for (const JointPair& jp : rep.joint_pairs) {
    const std::size_t k = *model.joints.find(Model::pair_key(jp.i, jp.j));
    if (!model.joints.plane(k).recorded())
      model.joints.record_plane(
          k, joint_plane(jp, model.touch_distance(jp.i, jp.j, model.bond_between(jp.i, jp.j))));
  }
}

// Removed links, joint contacts and distinct disks per fracture, with a stamp per disk
// instead of sorting.
void count_per_fracture(CouplingReport& rep, std::size_t np) {
  std::vector<std::uint32_t> stamp(np, 0xffffffffu);
  for (std::size_t f = 0; f < rep.fractures.size(); ++f) {
    FractureCoupling& fc = rep.fractures[f];
    const auto tag = static_cast<std::uint32_t>(f);
    for (std::size_t k = fc.first_pair; k < fc.first_pair + fc.pair_count; ++k) {
      const JointPair& jp = rep.joint_pairs[k];
      if (jp.bond >= 0)
        ++fc.removed_links;
      else
        ++fc.joint_contacts;
      for (std::int32_t d : {jp.i, jp.j})
        if (stamp[d] != tag) {
          stamp[d] = tag;
          ++fc.joint_particles;
        }
    }
  }
}

}  // namespace

JointPlane joint_plane(const JointPair& pair, double touch_distance) {
  const double sigma = pair.normal_distance0 < 0.0 ? -1.0 : 1.0;
  const double gap0 = pair.distance0 - touch_distance;  // < 0: the disks overlapped
  return {sigma * pair.normal.x, sigma * pair.normal.y, std::abs(pair.normal_distance0) - gap0};
}

CouplingReport couple_fractures(Model& model, const FractureSet& fractures,
                                const CouplingOptions& options) {
  const Reach reach = validate(model, fractures, options);
  const ParticleStore& ps = model.particles;
  CouplingReport rep;
  SegmentIndex index;
  timed(rep.seconds_index,
        [&] { index_fractures(index, fractures, model, options, reach, rep.links_tested); });
  std::vector<Crossing> pairs;
  timed(rep.seconds_bonds, [&] { cross_bonds(model.bonds, index, ps, reach.tol, pairs); });
  timed(rep.seconds_contacts, [&] {
    if (options.include_contacts && ps.size() > 1 && reach.contact > 0.0)
      rep.contacts_tested =
          cross_touching(ps, model.bonds, index, reach.contact, reach.extra, reach.tol, pairs);
  });
  timed(rep.seconds_apply, [&] {
    apply_crossings(model, pairs, rep);
    group_by_fracture(pairs, index, fractures, ps, reach.tol, rep);
    record_planes(model, rep);
    count_per_fracture(rep, ps.size());
  });
  return rep;
}

}  // namespace demdfn
