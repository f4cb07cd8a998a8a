// Fracture-set statistics: counts, intensities, distributions, topology.
#include "dfn/statistics.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "dfn/clip.hpp"

namespace demdfn {

SummaryStats summarise(std::vector<double> v) {
  SummaryStats s;
  s.count = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  const std::size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(n);
  double ss = 0.0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = n > 1 ? std::sqrt(ss / static_cast<double>(n - 1)) : 0.0;
  return s;
}

Histogram histogram(const std::vector<double>& values, const std::vector<double>& weights,
                    double lo, double hi, std::size_t bins) {
  Histogram h;
  if (bins == 0) return h;
  if (!(hi > lo)) hi = lo + 1.0;
  for (std::size_t k = 0; k <= bins; ++k)
    h.edges.push_back(lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(bins));
  h.counts.assign(bins, 0);
  h.weights.assign(bins, 0.0);
  for (std::size_t k = 0; k < values.size(); ++k) {
    const double x = (values[k] - lo) / (hi - lo) * static_cast<double>(bins);
    const auto b = static_cast<std::size_t>(std::clamp(x, 0.0, static_cast<double>(bins) - 0.5));
    ++h.counts[b];
    h.weights[b] += weights.empty() ? 1.0 : weights[k];
  }
  return h;
}

DfnStatistics compute_statistics(const FractureSet& set, const StatisticsOptions& options) {
  DfnStatistics st;
  if (options.area) {
    st.area = *options.area;
    st.area_source = "given";
  } else if (set.domain) {
    st.area = *set.domain;
    st.area_source = "domain";
  } else {
    const Box b = set.bounds();
    if (b.empty() || !(b.width() > 0.0) || !(b.height() > 0.0))
      throw Error(
          "fracture statistics: the set has no domain and its bounding box has no area; "
          "give an area");
    st.area = Domain::rectangle(b.x0, b.y0, b.x1, b.y1);
    st.area_source = "bounding box";
  }
  st.fractures_total = set.size();
  st.segments_total = set.segment_count();
  std::vector<double> lengths, angles;
  const double area = st.area.area();
  for (const auto& f : set.fractures) {
    const double inside = length_inside(f, st.area);
    if (!(inside > 0.0)) continue;
    ++st.fractures_in_area;
    st.length_in_area += inside;
    if (st.area.contains(f.midpoint())) ++st.midpoints_in_area;
    lengths.push_back(f.length());
    angles.push_back(f.orientation_deg());
  }
  st.p20 = static_cast<double>(st.midpoints_in_area) / area;
  st.p21 = st.length_in_area / area;
  st.length = summarise(lengths);
  st.orientation = summarise(angles);
  // Axial circular statistics on doubled angles.
  double c = 0.0, s = 0.0;
  for (double a : angles) {
    const double t = 2.0 * a * std::numbers::pi / 180.0;
    c += std::cos(t);
    s += std::sin(t);
  }
  if (!angles.empty()) {
    const double n = static_cast<double>(angles.size());
    const double R = std::hypot(c, s) / n;
    st.orientation_resultant = R;
    st.orientation_circular_mean = axial_deg(0.5 * std::atan2(s, c) * 180.0 / std::numbers::pi);
    // Rounding of the sums leaves values like 3e-16 or 180 - 3e-14 for a mean of zero.
    if (st.orientation_circular_mean < 1e-9 || st.orientation_circular_mean > 180.0 - 1e-9)
      st.orientation_circular_mean = 0.0;
    // Circular sd of the doubled angle sqrt(-2 ln R), halved back to axial degrees.
    st.orientation_circular_sd =
        R > 0.0 ? 0.5 * std::sqrt(-2.0 * std::log(R)) * 180.0 / std::numbers::pi : 90.0;
  }
  st.length_histogram = histogram(lengths, {}, lengths.empty() ? 0.0 : st.length.min,
                                  lengths.empty() ? 1.0 : st.length.max, options.length_bins);
  st.orientation_histogram = histogram(angles, lengths, 0.0, 180.0, options.orientation_bins);
  if (options.topology) {
    TopologyOptions t;
    t.tolerance = options.node_tolerance;
    t.chain = options.chain;
    // A bounding box is no mapped boundary: its traces are whole, and none end on it as E.
    if (st.area_source != "bounding box") t.area = st.area;
    st.topology = build_topology(set, t);
    const Topology& topo = st.topology;
    st.p20_nodes = topo.traces_from_nodes / area;
    st.b20 = static_cast<double>(topo.branches.size()) / area;
    std::vector<double> tl, bl;
    for (const Fracture& f : topo.traces.fractures) tl.push_back(f.length());
    double branch_sum = 0.0;
    for (const TopologyBranch& b : topo.branches) {
      bl.push_back(b.length);
      branch_sum += b.length;
    }
    st.b21 = branch_sum / area;
    st.trace_length = summarise(tl);
    st.branch_length = summarise(bl);
    st.trace_length_fit = fit_lengths(tl);
    st.branch_length_fit = fit_lengths(bl);
  }
  return st;
}

}  // namespace demdfn
