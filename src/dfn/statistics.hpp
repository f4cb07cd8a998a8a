// Statistics of a fracture set inside an area: count, P20, P21, length and orientation
// distributions (summary and histograms) and the topology (dfn/topology.hpp).
//   fractures_in_area: fractures with a part of positive length inside the area;
//   P20 = (fractures whose midpoint, halfway along the polyline, lies inside) / area
//         (a midpoint rule counts each fracture once however the area cuts it);
//   P20 from nodes = (N_I + N_Y) / 2 / area (fractopo's areal frequency);
//   P21 = (length of all fractures inside the area) / area;
//   B20 = branches / area, B21 = length of the branches / area (= P21 but for traces the
//         topology dropped as shorter than twice its tolerance).
// `length` and the orientations are those of the whole fractures that reach into the area;
// `trace_length` that of the network's traces (cut to the area, as fractopo's), and
// `branch_length` that of its branches.
// Orientation is the axial angle of the chord first -> last point in [0, 180); besides the
// plain mean/sd/min/max of those angles, the axial circular mean and circular standard
// deviation (doubled-angle method, Mardia) are given, which do not jump at 0/180.
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dfn/fracture.hpp"
#include "dfn/length_fits.hpp"
#include "dfn/topology.hpp"

namespace demdfn {

struct SummaryStats {
  std::size_t count = 0;
  double mean = 0.0, sd = 0.0, min = 0.0, max = 0.0, median = 0.0;  // sd: sample (n - 1)
};
SummaryStats summarise(std::vector<double> values);

struct Histogram {
  std::vector<double> edges;        // bins + 1 edges
  std::vector<std::size_t> counts;  // per bin
  std::vector<double> weights;      // per bin, summed weight (length for orientation roses)
};
// Equal bins on [lo, hi]; values outside are clamped into the end bins.
Histogram histogram(const std::vector<double>& values, const std::vector<double>& weights,
                    double lo, double hi, std::size_t bins);

struct StatisticsOptions {
  std::optional<Domain> area;  // default: the set's domain, else its bounding box
  std::size_t length_bins = 20;
  std::size_t orientation_bins = 18;  // over [0, 180)
  double node_tolerance = -1.0;       // topology tolerance; negative: its default (topology.hpp)
  bool chain = false;                 // topology: join traces meeting end to end
  bool topology = true;
};

struct DfnStatistics {
  Domain area;
  std::string area_source;  // "given", "domain" or "bounding box"
  std::size_t fractures_total = 0;
  std::size_t segments_total = 0;
  std::size_t fractures_in_area = 0;
  std::size_t midpoints_in_area = 0;
  double length_in_area = 0.0;
  double p20 = 0.0, p21 = 0.0;
  double p20_nodes = 0.0, b20 = 0.0, b21 = 0.0;
  SummaryStats length;
  SummaryStats trace_length;  // the network's traces, cut to the area
  SummaryStats branch_length;
  // Power-law, lognormal and exponential fits of those (dfn/length_fits.hpp); none for too
  // few lengths.
  std::optional<LengthFits> trace_length_fit, branch_length_fit;
  SummaryStats orientation;                // degrees in [0, 180)
  double orientation_circular_mean = 0.0;  // degrees in [0, 180)
  double orientation_circular_sd = 0.0;    // degrees
  double orientation_resultant = 0.0;      // mean resultant length of the doubled angles, [0, 1]
  Histogram length_histogram;
  Histogram orientation_histogram;  // counts and length-weighted
  Topology topology;
};

DfnStatistics compute_statistics(const FractureSet& set, const StatisticsOptions& options = {});

}  // namespace demdfn
