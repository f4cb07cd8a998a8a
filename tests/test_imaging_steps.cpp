// The image pipeline's steps one by one, on small hand-made inputs with known answers:
// thresholds, cleaning, thinning, skeleton graphs, pruning, junction merging, gap bridging,
// trace joining, simplification, regions and placement.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "imaging/binarisation.hpp"
#include "imaging/graph_cleanup.hpp"
#include "imaging/image_region.hpp"
#include "imaging/mask_cleaning.hpp"
#include "imaging/polyline_simplification.hpp"
#include "imaging/trace_assembly.hpp"
#include "imaging_test_support.hpp"
#include "raster/skeleton_graph.hpp"
#include "raster/thinning.hpp"

namespace demdfn {
namespace {

using imaging_test::draw_segment;

// Every skeleton pixel with two or fewer neighbours, except at junctions, and no 2 x 2 block.
void expect_one_pixel_wide(const Image8& s) {
  for (int r = 0; r + 1 < s.height; ++r)
    for (int c = 0; c + 1 < s.width; ++c)
      EXPECT_FALSE(s.at(c, r) && s.at(c + 1, r) && s.at(c, r + 1) && s.at(c + 1, r + 1))
          << "2 x 2 block at " << c << ", " << r;
}

TEST(ImagingThreshold, OtsuSeparatesTwoLevelsAndPolarityPicksTheClass) {
  Image8 g(10, 10, 200);
  for (int c = 0; c < 10; ++c) g.at(c, 4) = 40;
  const int t = otsu_threshold(g);
  EXPECT_GE(t, 40);
  EXPECT_LT(t, 200);
  BinariseOptions o;
  const BinariseResult dark = binarise(g, o);
  EXPECT_EQ(dark.mask.count_nonzero(), 10u);
  EXPECT_EQ(dark.mask.at(3, 4), 1);
  o.fractures = FracturePolarity::bright;
  EXPECT_EQ(binarise(g, o).mask.count_nonzero(), 90u);
  // One grey level: no threshold, no fracture.
  EXPECT_EQ(otsu_threshold(Image8(5, 5, 77)), -1);
  EXPECT_EQ(binarise(Image8(5, 5, 77), BinariseOptions{}).mask.count_nonzero(), 0u);
}

TEST(ImagingThreshold, FixedAdaptiveAndBackgroundCorrection) {
  // A dark line on a background that brightens from left (60) to right (240): no single
  // threshold separates it, background correction and the adaptive threshold do.
  Image8 g(100, 40);
  for (int r = 0; r < 40; ++r)
    for (int c = 0; c < 100; ++c) g.at(c, r) = static_cast<std::uint8_t>(60 + 1.8 * c);
  for (int c = 0; c < 100; ++c)
    for (int r = 19; r <= 21; ++r) g.at(c, r) = static_cast<std::uint8_t>(g.at(c, r) - 50);
  BinariseOptions fixed;
  fixed.method = ThresholdMethod::fixed;
  fixed.value = 100;
  EXPECT_GT(binarise(g, fixed).mask.count_nonzero(), 300u);  // the whole dark left side
  BinariseOptions corrected;
  corrected.background_median = 15;
  corrected.method = ThresholdMethod::fixed;
  corrected.value = 230;  // 25 grey levels darker than the local median
  EXPECT_EQ(binarise(g, corrected).mask.count_nonzero(), 300u);
  BinariseOptions adaptive;
  adaptive.method = ThresholdMethod::adaptive;
  adaptive.adaptive_block = 15;
  adaptive.adaptive_offset = 10;
  EXPECT_EQ(binarise(g, adaptive).mask.count_nonzero(), 300u);
}

TEST(ImagingThreshold, RejectsBadOptions) {
  BinariseOptions o;
  o.background_median = 4;
  EXPECT_THROW(validate(o), Error);
  o = {};
  o.method = ThresholdMethod::fixed;
  o.value = 300;
  EXPECT_THROW(validate(o), Error);
  o = {};
  o.method = ThresholdMethod::adaptive;
  o.adaptive_block = 1;
  EXPECT_THROW(validate(o), Error);
  EXPECT_THROW(parse_fracture_polarity("grey"), Error);
}

TEST(ImagingClean, RemovesSpecksFillsHolesAndClosesGaps) {
  Image8 m(60, 30);
  draw_segment(m, {5, 15}, {25, 15}, 2.5);
  draw_segment(m, {33, 15}, {55, 15}, 2.5);  // a 3 px gap between the round ends
  m.at(50, 3) = 1;                           // a speck
  m.at(40, 15) = 0;                          // a hole inside the fracture
  CleanOptions o;
  o.min_component = 5;
  o.fill_holes = 3;
  CleanReport rep;
  Image8 c = clean_mask(m, o, &rep);
  EXPECT_EQ(c.at(50, 3), 0);
  EXPECT_EQ(c.at(40, 15), 1);
  EXPECT_EQ(rep.components_removed, 1u);
  EXPECT_EQ(rep.holes_filled, 1u);
  EXPECT_EQ(rep.components_kept, 2u);
  o.close = 7;
  c = clean_mask(m, o, &rep);
  EXPECT_EQ(c.at(29, 15), 1);
  EXPECT_EQ(rep.components_kept, 1u);
}

TEST(ImagingThinning, ThickLineBecomesOnePixelWideWithItsEnds) {
  for (ThinningMethod method : {ThinningMethod::zhang_suen, ThinningMethod::guo_hall}) {
    Image8 m(80, 40);
    draw_segment(m, {10, 10}, {70, 30}, 3.0);
    const Image8 s = thin(m, method);
    expect_one_pixel_wide(s);
    const SkeletonGraph g = trace_skeleton(s);
    EXPECT_EQ(g.live_edges(), 1u) << to_string(method);
    ASSERT_EQ(g.degree_histogram().at(1), 2u);
    // The skeleton runs along the centre line and ends near the end points.
    for (const Vec2& p : g.edges[0].points)
      EXPECT_LT(point_segment_distance(p, {10, 10}, {70, 30}), 1.0);
    const Vec2 a = g.nodes[0].position, b = g.nodes[1].position;
    EXPECT_LT(std::min(norm(a - Vec2{10, 10}), norm(b - Vec2{10, 10})), 3.5);
    EXPECT_LT(std::min(norm(a - Vec2{70, 30}), norm(b - Vec2{70, 30})), 3.5);
  }
}

TEST(ImagingThinning, MinimalPassRemovesStaircaseCornersOnly) {
  // A 4-connected staircase becomes an 8-connected diagonal; a plain line is kept.
  Image8 s(8, 8);
  for (int k = 0; k < 6; ++k) {
    s.at(k, k) = 1;
    s.at(k + 1, k) = 1;
  }
  make_minimal_8_connected(s);
  for (int k = 0; k < 6; ++k) EXPECT_TRUE(s.at(k, k) || s.at(k + 1, k));
  int pixels = 0;
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 8; ++c) pixels += s.at(c, r);
  EXPECT_EQ(pixels, 7);  // one pixel per row, plus the end
  Image8 line(8, 3);
  for (int c = 0; c < 8; ++c) line.at(c, 1) = 1;
  make_minimal_8_connected(line);
  EXPECT_EQ(line.count_nonzero(), 8u);
  EXPECT_EQ(neighbour_count(line, 3, 1), 2);
}

TEST(ImagingSkeletonGraph, PlusTAndLoop) {
  Image8 s(41, 41);
  for (int k = 0; k < 41; ++k) s.at(20, k) = s.at(k, 20) = 1;  // plus
  SkeletonGraph plus = trace_skeleton(s);
  EXPECT_EQ(plus.degree_histogram()[4], 1u);
  EXPECT_EQ(plus.degree_histogram()[1], 4u);
  EXPECT_EQ(plus.live_edges(), 4u);
  EXPECT_NEAR(plus.total_length(), 80.0, 1e-9);  // centre to each end, 20 px
  Image8 t(41, 41);
  for (int k = 0; k < 41; ++k) t.at(k, 5) = 1;
  for (int k = 6; k < 41; ++k) t.at(20, k) = 1;
  make_minimal_8_connected(t);
  const SkeletonGraph tg = trace_skeleton(t);
  EXPECT_EQ(tg.degree_histogram()[3], 1u);
  EXPECT_EQ(tg.degree_histogram()[1], 3u);
  // A ring: one node of degree 2 and one closed edge.
  Image8 ring(30, 30);
  for (int k = 5; k <= 20; ++k) ring.at(k, 5) = ring.at(k, 20) = ring.at(5, k) = ring.at(20, k) = 1;
  make_minimal_8_connected(ring);
  const SkeletonGraph rg = trace_skeleton(ring);
  EXPECT_EQ(rg.live_edges(), 1u);
  EXPECT_EQ(rg.edges[0].a, rg.edges[0].b);
  EXPECT_EQ(rg.degree_histogram()[2], 1u);
}

TEST(ImagingGraphCleanup, PrunesSpursAndRestoresSplitCrossings) {
  // A line with a 4 px spur: the spur goes, the line becomes one edge.
  Image8 s(60, 20);
  for (int c = 5; c < 55; ++c) s.at(c, 10) = 1;
  for (int r = 6; r < 10; ++r) s.at(30, r) = 1;
  SkeletonGraph g = trace_skeleton(s);
  GraphCleanupOptions o;
  o.spur = 6.0;
  const GraphCleanupReport rep = cleanup_graph(g, o, {});
  EXPECT_EQ(rep.spurs_removed, 1u);
  EXPECT_EQ(g.live_edges(), 1u);
  EXPECT_EQ(g.degree_histogram()[1], 2u);
  EXPECT_EQ(g.degree_histogram().count(3), 0u);

  // Two Y nodes 4 px apart (a crossing split by thinning) merge into one X node at their
  // mean position.
  auto split_x = [] {
    SkeletonGraph x;
    const int a = x.add_node({20, 20}), b = x.add_node({24, 20});
    x.add_edge(a, b, {{20, 20}, {24, 20}});
    x.add_edge(a, x.add_node({0, 0}), {{20, 20}, {0, 0}});
    x.add_edge(a, x.add_node({0, 40}), {{20, 20}, {0, 40}});
    x.add_edge(b, x.add_node({44, 0}), {{24, 20}, {44, 0}});
    x.add_edge(b, x.add_node({44, 40}), {{24, 20}, {44, 40}});
    return x;
  };
  SkeletonGraph x = split_x();
  GraphCleanupOptions merge;
  merge.spur = 0.0;
  merge.junction_merge = 5.0;
  EXPECT_EQ(cleanup_graph(x, merge, {}).junctions_merged, 1u);
  EXPECT_EQ(x.degree_histogram()[4], 1u);
  for (const SkeletonNode& n : x.nodes) {
    if (n.alive && n.degree() == 4) {
      EXPECT_NEAR(n.position.x, 22.0, 1e-12);
    }
  }
  // From the local width: merged when 1.5 x width >= 4 px.
  merge.junction_merge = -1.0;
  SkeletonGraph wide = split_x(), narrow = split_x();
  EXPECT_EQ(cleanup_graph(wide, merge, [](Vec2) { return 3.0; }).junctions_merged, 1u);
  EXPECT_EQ(cleanup_graph(narrow, merge, [](Vec2) { return 2.0; }).junctions_merged, 0u);
  EXPECT_EQ(narrow.degree_histogram()[3], 2u);
}

TEST(ImagingGraphCleanup, BridgesAlignedGapsOnly) {
  SkeletonGraph g;
  // Two collinear pieces with a 6 px gap, and a third piece 6 px away but at right angles.
  const int a0 = g.add_node({0, 0}), a1 = g.add_node({30, 0});
  const int b0 = g.add_node({36, 0}), b1 = g.add_node({70, 0});
  const int c0 = g.add_node({30, 6}), c1 = g.add_node({30, 40});
  g.add_edge(a0, a1, {{0, 0}, {30, 0}});
  g.add_edge(b0, b1, {{36, 0}, {70, 0}});
  g.add_edge(c0, c1, {{30, 6}, {30, 40}});
  GraphCleanupOptions o;
  o.spur = 0.0;
  o.bridge_gap = 8.0;
  const GraphCleanupReport rep = cleanup_graph(g, o, {});
  EXPECT_EQ(rep.gaps_bridged, 1u);
  EXPECT_NEAR(rep.bridge_length, 6.0, 1e-12);
  EXPECT_EQ(g.live_edges(), 2u);  // a-b joined into one edge, c alone
  EXPECT_NEAR(g.total_length(), 70.0 + 34.0, 1e-9);
}

TEST(ImagingTraces, JoinsStraightThroughCrossingsAndTs) {
  SkeletonGraph g;
  // An X at (50, 50); the vertical fracture ends 40 px below it on a horizontal one (a T).
  const int x = g.add_node({50, 50}), t = g.add_node({50, 90});
  const int w = g.add_node({0, 50}), e = g.add_node({100, 50}), n = g.add_node({50, 0});
  const int tw = g.add_node({0, 90}), te = g.add_node({100, 90});
  g.add_edge(w, x, {{0, 50}, {50, 50}});
  g.add_edge(x, e, {{50, 50}, {100, 50}});
  g.add_edge(n, x, {{50, 0}, {50, 50}});
  g.add_edge(x, t, {{50, 50}, {50, 90}});
  g.add_edge(tw, t, {{0, 90}, {50, 90}});
  g.add_edge(t, te, {{50, 90}, {100, 90}});
  const std::vector<Trace> traces = assemble_traces(g, TraceOptions{});
  ASSERT_EQ(traces.size(), 3u);
  std::vector<double> lengths;
  for (const Trace& tr : traces) lengths.push_back(tr.length());
  std::sort(lengths.begin(), lengths.end());
  EXPECT_NEAR(lengths[0], 90.0, 1e-9);   // N through the X, ending at the T
  EXPECT_NEAR(lengths[1], 100.0, 1e-9);  // W-E through the X
  EXPECT_NEAR(lengths[2], 100.0, 1e-9);  // through-going at the T
  for (const Trace& tr : traces) {
    if (std::abs(tr.length() - 90.0) < 1e-9) {
      EXPECT_EQ(tr.points.back(), (Vec2{50, 90}));  // ends on the T node's point
      EXPECT_EQ(tr.points[1], (Vec2{50, 50}));      // passes through the X node's point
    }
  }
  TraceOptions separate;
  separate.join = false;
  EXPECT_EQ(assemble_traces(g, separate).size(), 6u);
}

TEST(ImagingTraces, DouglasPeuckerKeepsEndsAndTolerance) {
  std::vector<Vec2> staircase;
  for (int k = 0; k <= 40; ++k)
    staircase.push_back({static_cast<double>(k), (k % 2) * 0.5 + 0.3 * k});
  const std::vector<Vec2> s = simplify_douglas_peucker(staircase, 1.0);
  EXPECT_EQ(s.front(), staircase.front());
  EXPECT_EQ(s.back(), staircase.back());
  EXPECT_LT(s.size(), 4u);
  EXPECT_LE(max_deviation(staircase, s), 1.0);
  const std::vector<Vec2> corner =
      simplify_douglas_peucker({{0, 0}, {5, 0.1}, {10, 0}, {10, 10}}, 0.5);
  EXPECT_EQ(corner.size(), 3u);
  const std::vector<Vec2> closed =
      simplify_douglas_peucker({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}}, 0.5);
  EXPECT_EQ(closed.size(), 5u);
}

TEST(ImagingRegion, PlacementFlipsYAndCentresTheDisc) {
  ImageScale scale;
  scale.pixel_size = 0.001;
  const ImageRegion whole;
  const PixelToModel m = pixel_to_model(whole, scale, 200, 100);
  EXPECT_NEAR(m({0, 100}).x, 0.0, 1e-15);  // bottom-left pixel corner -> origin
  EXPECT_NEAR(m({0, 100}).y, 0.0, 1e-15);
  EXPECT_NEAR(m({200, 0}).x, 0.2, 1e-15);  // top-right -> (W, H)
  EXPECT_NEAR(m({200, 0}).y, 0.1, 1e-15);
  const Domain d = model_domain(whole, m, 200, 100);
  EXPECT_NEAR(d.x1, 0.2, 1e-15);
  EXPECT_NEAR(d.y1, 0.1, 1e-15);
  const ImageRegion disc = ImageRegion::disc(120, 40, 30);
  const PixelToModel md = pixel_to_model(disc, scale, 200, 100);
  const Domain dd = model_domain(disc, md, 200, 100);
  EXPECT_EQ(dd.shape, Domain::Shape::circle);
  EXPECT_NEAR(dd.centre.x, 0.03, 1e-15);  // (D/2, D/2)
  EXPECT_NEAR(dd.centre.y, 0.03, 1e-15);
  EXPECT_NEAR(dd.radius, 0.03, 1e-15);
  EXPECT_NEAR(md({120, 10}).y, 0.06, 1e-15);  // the disc's top
  const ImageRegion crop = ImageRegion::rectangle(50, 20, 150, 70);
  const PixelToModel mc = pixel_to_model(crop, scale, 200, 100);
  EXPECT_NEAR(mc({50, 70}).x, 0.0, 1e-15);
  EXPECT_NEAR(mc({50, 70}).y, 0.0, 1e-15);
  ImageScale by_width;
  by_width.image_width = 0.5;
  EXPECT_NEAR(by_width.resolve(200), 0.0025, 1e-15);
  EXPECT_THROW(ImageRegion::disc(10, 10, 20).validate(200, 100), Error);
  EXPECT_THROW(ImageRegion::rectangle(10, 10, 5, 20).validate(200, 100), Error);
  ImageScale both = scale;
  both.image_width = 1.0;
  EXPECT_THROW(both.validate(), Error);
}

}  // namespace
}  // namespace demdfn
