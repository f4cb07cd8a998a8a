#include "dfn/trace_chaining.hpp"

#include <algorithm>
#include <map>
#include <vector>

#include "dfn/point_clusters.hpp"
#include "dfn/segment_geometry.hpp"
#include "dfn/segment_index.hpp"

namespace demdfn {

namespace {

// True when a trace other than a and b passes within tol of p.
bool third_trace_near(const SegmentIndex& index, Vec2 p, double tol, std::uint32_t a,
                      std::uint32_t b, std::vector<std::uint32_t>& cand) {
  index.query(p, p, tol, cand);
  for (std::uint32_t k : cand) {
    const std::uint32_t f = index.fracture(k);
    if (f != a && f != b && segments_intersect(p, p, index.a(k), index.b(k), tol)) return true;
  }
  return false;
}

}  // namespace

ChainResult chain_traces(const FractureSet& set, double tol, const std::optional<Domain>& area) {
  const auto& fr = set.fractures;
  const std::size_t n = fr.size();
  std::vector<Vec2> ends(2 * n);
  for (std::size_t k = 0; k < n; ++k) {
    ends[2 * k] = fr[k].points.front();
    ends[2 * k + 1] = fr[k].points.back();
  }
  const std::vector<std::size_t> cluster = cluster_points(ends, tol);
  std::map<std::size_t, std::vector<std::size_t>> members;
  for (std::size_t e = 0; e < ends.size(); ++e) members[cluster[e]].push_back(e);

  SegmentIndex index;
  index.build(set);
  std::vector<std::uint32_t> cand;
  std::vector<std::ptrdiff_t> partner(ends.size(), -1);
  for (const auto& [root, m] : members) {
    if (m.size() != 2) continue;
    const std::size_t ta = m[0] / 2, tb = m[1] / 2;
    if (ta == tb || fr[ta].set != fr[tb].set) continue;
    const Vec2 p = ends[m[0]];
    if (area && area->boundary_distance(p) <= tol) continue;
    if (third_trace_near(index, p, tol, static_cast<std::uint32_t>(ta),
                         static_cast<std::uint32_t>(tb), cand))
      continue;
    partner[m[0]] = static_cast<std::ptrdiff_t>(m[1]);
    partner[m[1]] = static_cast<std::ptrdiff_t>(m[0]);
  }

  ChainResult out;
  out.set.domain = set.domain;
  out.set.y_axis = set.y_axis;
  out.set.crs = set.crs;
  std::vector<bool> used(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    if (used[k]) continue;
    // Back from k's start to the chain's first piece (or once round a closed chain).
    std::size_t first = k, leave = 2 * k;
    for (std::size_t guard = 0; partner[leave] >= 0 && guard < n; ++guard) {
      const auto e = static_cast<std::size_t>(partner[leave]);
      if (e / 2 == k) break;
      first = e / 2;
      leave = e ^ 1;
    }
    Fracture chain = fr[k];
    chain.points.clear();
    std::size_t t = first, enter = leave;  // the chain's first point is end `enter` of t
    while (true) {
      used[t] = true;
      std::vector<Vec2> pts = fr[t].points;
      if (enter % 2 == 1) std::reverse(pts.begin(), pts.end());
      chain.points.insert(chain.points.end(), pts.begin() + (chain.points.empty() ? 0 : 1),
                          pts.end());
      const std::size_t exit = enter ^ 1;
      if (partner[exit] < 0) break;
      const auto next = static_cast<std::size_t>(partner[exit]);
      if (used[next / 2]) break;
      ++out.joins;
      t = next / 2;
      enter = next;
    }
    out.set.fractures.push_back(std::move(chain));
  }
  return out;
}

}  // namespace demdfn
