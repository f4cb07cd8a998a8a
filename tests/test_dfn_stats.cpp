// Fracture-set statistics on hand-made networks (topology: test_dfn_topology.cpp).
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "dfn/placements.hpp"
#include "dfn/statistics.hpp"
#include "dfn/statistics_report.hpp"
#include "dfn/topology.hpp"

namespace demdfn {
namespace {

TEST(DfnStatistics, CountsIntensitiesAndDistributions) {
  // Inside [0, 10]^2: a 4-long horizontal trace, a 2-long vertical one, one at 45 degrees of
  // length sqrt(2), and one mostly outside (8 long, 3 inside, midpoint outside).
  FractureSet s = explicit_segments({{1, 1, 5, 1}, {2, 3, 2, 5}, {6, 6, 7, 7}, {7, 9, 15, 9}});
  s.domain = Domain::rectangle(0, 0, 10, 10);
  const DfnStatistics st = compute_statistics(s);
  EXPECT_EQ(st.area_source, "domain");
  EXPECT_EQ(st.fractures_total, 4u);
  EXPECT_EQ(st.fractures_in_area, 4u);
  EXPECT_EQ(st.midpoints_in_area, 3u);
  EXPECT_DOUBLE_EQ(st.p20, 0.03);
  EXPECT_NEAR(st.p21, (4 + 2 + std::sqrt(2.0) + 3) / 100.0, 1e-15);
  EXPECT_EQ(st.length.count, 4u);
  EXPECT_DOUBLE_EQ(st.length.max, 8.0);
  EXPECT_NEAR(st.length.min, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(st.length.mean, (4 + 2 + std::sqrt(2.0) + 8) / 4.0, 1e-14);
  EXPECT_DOUBLE_EQ(st.orientation.min, 0.0);
  EXPECT_DOUBLE_EQ(st.orientation.max, 90.0);
  EXPECT_NEAR(st.orientation.mean, (0 + 90 + 45 + 0) / 4.0, 1e-12);
  // Histograms: lengths and a length-weighted rose.
  std::size_t total = 0;
  for (std::size_t c : st.length_histogram.counts) total += c;
  EXPECT_EQ(total, 4u);
  EXPECT_EQ(st.orientation_histogram.counts.size(), 18u);
  EXPECT_EQ(st.orientation_histogram.counts[0], 2u);
  EXPECT_DOUBLE_EQ(st.orientation_histogram.weights[0], 12.0);
  EXPECT_EQ(st.orientation_histogram.counts[9], 1u);
  // A smaller given area.
  StatisticsOptions o;
  o.area = Domain::rectangle(0, 0, 5, 5);
  const DfnStatistics sub = compute_statistics(s, o);
  EXPECT_EQ(sub.area_source, "given");
  EXPECT_EQ(sub.fractures_in_area, 2u);
  EXPECT_DOUBLE_EQ(sub.p21, 6.0 / 25.0);
}

TEST(DfnStatistics, AxialCircularMeanDoesNotJumpAtZero) {
  FractureSet s = explicit_segments({{0, 0, 10, 0.5}, {0, 0.5, 10, 0}});  // +2.9 and 177.1 deg
  const DfnStatistics st = compute_statistics(s, {Domain::rectangle(-1, -1, 11, 2)});
  EXPECT_NEAR(st.orientation.mean, 90.0, 1e-9);  // the plain mean is misleading here
  EXPECT_EQ(st.orientation_circular_mean, 0.0);
  EXPECT_NEAR(st.orientation_resultant, std::cos(2 * std::atan(0.05)), 1e-12);
}

TEST(DfnStatistics, JsonReportHasTheHeadlineNumbers) {
  FractureSet s = explicit_segments({{1, 1, 5, 1}, {3, 0, 3, 4}});
  s.domain = Domain::rectangle(0, 0, 10, 10);
  const DfnStatistics st = compute_statistics(s);
  const std::string j = statistics_json(st, {});
  EXPECT_NE(j.find("\"p21\": 0.08"), std::string::npos) << j;
  EXPECT_NE(j.find("\"x_nodes\": 1"), std::string::npos);
  EXPECT_NE(statistics_text(st, {}).find("X 1"), std::string::npos);
}

TEST(DfnStatistics, NoAreaAndNoExtentIsAnError) {
  FractureSet s = explicit_segments({{1, 1, 5, 1}});  // bounding box of zero height
  EXPECT_THROW(compute_statistics(s), Error);
}

}  // namespace
}  // namespace demdfn
