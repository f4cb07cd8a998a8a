// Segment geometry: exact orientation and intersection against integer (__int128) oracles,
// degenerate cases, tolerance rule, circle crossings, clipping and the segment index.
#include <gtest/gtest.h>

#include <cmath>

#include "dfn/clip.hpp"
#include "dfn/segment_geometry.hpp"
#include "dfn/segment_index.hpp"
#include "dfn_test_support.hpp"

namespace demdfn {
namespace {

using test::ISeg;

Vec2 v(double x, double y) {
  return {x, y};
}
Vec2 vi(std::int64_t x, std::int64_t y) {
  return {static_cast<double>(x), static_cast<double>(y)};
}

TEST(DfnOrient, NearlyCollinearPointsAgreeWithExactDyadicOracle) {
  // Classic failure case of the naive determinant (Kettner et al. 2008): points within a few
  // ulps of the line y = x. All coordinates are multiples of 2^-53, so scaled by 2^53 they
  // are integers and __int128 gives the exact answer.
  const double ulp = std::ldexp(1.0, -53);
  const double scale = std::ldexp(1.0, 53);
  int disagreements_naive = 0;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const Vec2 a{0.5 + i * ulp, 0.5 + j * ulp}, b{12.0, 12.0}, c{24.0, 24.0};
      const int exact = test::orient_i128(
          static_cast<std::int64_t>(a.x * scale), static_cast<std::int64_t>(a.y * scale),
          static_cast<std::int64_t>(b.x * scale), static_cast<std::int64_t>(b.y * scale),
          static_cast<std::int64_t>(c.x * scale), static_cast<std::int64_t>(c.y * scale));
      ASSERT_EQ(orient2d(a, b, c), exact) << i << " " << j;
      const double naive = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
      disagreements_naive += ((naive > 0) - (naive < 0)) != exact;
    }
  EXPECT_GT(disagreements_naive, 0) << "the case is meant to defeat the naive determinant";
}

TEST(DfnIntersect, RandomSmallIntegerSegmentsMatchOracle) {
  // Tiny coordinate range: many collinear, touching and overlapping configurations.
  Rng rng(7);
  for (int trial = 0; trial < 200000; ++trial) {
    auto c = [&] { return static_cast<std::int64_t>(std::floor(rng.uniform(-4, 5))); };
    const ISeg p{c(), c(), c(), c()}, q{c(), c(), c(), c()};
    const bool expect = test::intersect_i(p, q);
    const Vec2 p1 = vi(p.x1, p.y1), p2 = vi(p.x2, p.y2), q1 = vi(q.x1, q.y1), q2 = vi(q.x2, q.y2);
    ASSERT_EQ(segments_intersect(p1, p2, q1, q2), expect) << trial;
    ASSERT_EQ(intersect_segments(p1, p2, q1, q2).intersects(), expect) << trial;
  }
}

TEST(DfnIntersect, LargeNearlyParallelIntegerSegmentsMatchOracle) {
  // Coordinates near 2^40 on almost the same line: the products exceed 2^53, so the
  // floating-point filter fails and the exact expansion path decides.
  Rng rng(11);
  const double big = std::ldexp(1.0, 40);
  int exact_cases = 0;
  for (int trial = 0; trial < 100000; ++trial) {
    const auto dx = static_cast<std::int64_t>(std::floor(rng.uniform(1, big)));
    const auto dy = static_cast<std::int64_t>(std::floor(rng.uniform(1, big)));
    auto jit = [&] { return static_cast<std::int64_t>(std::floor(rng.uniform(-2, 3))); };
    // p from 0 to (dx, dy); q from about a third to about two thirds of it, perturbed by
    // a few units normal to the line: crossing, touching, parallel or disjoint.
    const ISeg p{0, 0, dx, dy};
    const ISeg q{dx / 3 + jit(), dy / 3 + jit(), 2 * (dx / 3) + jit(), 2 * (dy / 3) + jit()};
    const bool expect = test::intersect_i(p, q);
    exact_cases += expect;
    ASSERT_EQ(segments_intersect(vi(p.x1, p.y1), vi(p.x2, p.y2), vi(q.x1, q.y1), vi(q.x2, q.y2)),
              expect)
        << trial;
  }
  EXPECT_GT(exact_cases, 1000);
  EXPECT_LT(exact_cases, 99000);
}

TEST(DfnIntersect, ProperCrossingGivesPointAndParameters) {
  const auto r = intersect_segments(v(0, 0), v(2, 2), v(0, 2), v(2, 0));
  EXPECT_EQ(r.kind, IntersectionKind::crossing);
  EXPECT_DOUBLE_EQ(r.point.x, 1.0);
  EXPECT_DOUBLE_EQ(r.point.y, 1.0);
  EXPECT_DOUBLE_EQ(r.t, 0.5);
  EXPECT_DOUBLE_EQ(r.u, 0.5);
}

TEST(DfnIntersect, ParallelDisjointIsNone) {
  EXPECT_EQ(intersect_segments(v(0, 0), v(4, 0), v(0, 1), v(4, 1)).kind, IntersectionKind::none);
  EXPECT_FALSE(segments_intersect(v(0, 0), v(4, 0), v(0, 1e-12), v(4, 1e-12)));
}

TEST(DfnIntersect, CollinearOverlapGivesCommonPart) {
  const auto r = intersect_segments(v(0, 0), v(4, 0), v(6, 0), v(2, 0));
  ASSERT_EQ(r.kind, IntersectionKind::overlap);
  EXPECT_EQ(std::min(r.point.x, r.point2.x), 2.0);
  EXPECT_EQ(std::max(r.point.x, r.point2.x), 4.0);
  // vertical collinear overlap
  EXPECT_EQ(intersect_segments(v(1, 0), v(1, 3), v(1, 2), v(1, 5)).kind, IntersectionKind::overlap);
}

TEST(DfnIntersect, CollinearEndToEndIsTouchingAndGapIsNone) {
  const auto r = intersect_segments(v(0, 0), v(2, 1), v(2, 1), v(6, 3));
  EXPECT_EQ(r.kind, IntersectionKind::touching);
  EXPECT_EQ(r.point.x, 2.0);
  EXPECT_EQ(intersect_segments(v(0, 0), v(2, 1), v(4, 2), v(6, 3)).kind, IntersectionKind::none);
}

TEST(DfnIntersect, EndPointOnInteriorIsTouching) {
  const auto r = intersect_segments(v(0, 0), v(4, 0), v(2, 0), v(2, 3));  // T junction
  EXPECT_EQ(r.kind, IntersectionKind::touching);
  EXPECT_FALSE(r.within_tolerance);
  EXPECT_EQ(r.point.x, 2.0);
  EXPECT_EQ(r.point.y, 0.0);
  EXPECT_DOUBLE_EQ(r.t, 0.5);
  EXPECT_DOUBLE_EQ(r.u, 0.0);
  // shared end point, non-collinear
  EXPECT_EQ(intersect_segments(v(0, 0), v(1, 0), v(1, 0), v(1, 1)).kind,
            IntersectionKind::touching);
}

TEST(DfnIntersect, NearlyParallelCrossingIsFound) {
  // Two segments crossing at a very small angle.
  const auto r = intersect_segments(v(0, 0), v(1, 1e-15), v(0, 1e-16), v(1, 0));
  EXPECT_EQ(r.kind, IntersectionKind::crossing);
  EXPECT_NEAR(r.point.x, 1.0 / 11.0, 1e-9);
}

TEST(DfnIntersect, ToleranceRuleCountsNearEndPoints) {
  // End point 0.5e-6 below the other segment: touching only with tol >= 0.5e-6.
  const Vec2 a = v(0, 0), b = v(2, 0), c = v(1, 0.5e-6), d = v(1, 3);
  EXPECT_FALSE(segments_intersect(a, b, c, d, 0.0));
  EXPECT_FALSE(segments_intersect(a, b, c, d, 0.4e-6));
  EXPECT_TRUE(segments_intersect(a, b, c, d, 0.6e-6));
  const auto r = intersect_segments(a, b, c, d, 0.6e-6);
  EXPECT_EQ(r.kind, IntersectionKind::touching);
  EXPECT_TRUE(r.within_tolerance);
  EXPECT_NEAR(segment_distance(a, b, c, d), 0.5e-6, 1e-15);
}

TEST(DfnIntersect, DegenerateSegmentsArePoints) {
  EXPECT_TRUE(segments_intersect(v(1, 1), v(1, 1), v(0, 0), v(2, 2)));
  EXPECT_FALSE(segments_intersect(v(1, 1.5), v(1, 1.5), v(0, 0), v(2, 2)));
  EXPECT_TRUE(segments_intersect(v(1, 1), v(1, 1), v(1, 1), v(1, 1)));
  EXPECT_EQ(intersect_segments(v(0, 0), v(2, 2), v(3, 3), v(3, 3)).kind, IntersectionKind::none);
}

TEST(DfnCircle, CrossingsCountBoundaryPassages) {
  const Vec2 c{0, 0};
  EXPECT_EQ(segment_circle_crossings(v(-2, 0), v(2, 0), c, 1.0), 2);
  EXPECT_EQ(segment_circle_crossings(v(0, 0), v(2, 0), c, 1.0), 1);
  EXPECT_EQ(segment_circle_crossings(v(-0.5, 0), v(0.5, 0), c, 1.0), 0);
  EXPECT_EQ(segment_circle_crossings(v(-2, 1.5), v(2, 1.5), c, 1.0), 0);
  EXPECT_EQ(segment_circle_crossings(v(-2, 3), v(-1.5, 3), c, 1.0), 0);
  double t[2];
  ASSERT_EQ(segment_circle_parameters(v(-2, 0), v(2, 0), c, 1.0, t), 2);
  EXPECT_DOUBLE_EQ(t[0], 0.25);
  EXPECT_DOUBLE_EQ(t[1], 0.75);
}

TEST(DfnClip, RectangleAndCircleTruncation) {
  const Domain rect = Domain::rectangle(0, 0, 10, 10);
  std::int64_t next = 100;
  Fracture f;
  f.id = 3;
  f.points = {v(-5, 5), v(15, 5)};
  auto pieces = clip_fracture(f, rect, next);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].id, 3);
  EXPECT_DOUBLE_EQ(pieces[0].length(), 10.0);
  EXPECT_DOUBLE_EQ(length_inside(f, Domain::circle({5, 5}, 2)), 4.0);
  // A polyline leaving and re-entering gives two pieces, the second with a new id.
  Fracture z;
  z.id = 1;
  z.points = {v(2, 5), v(5, 15), v(8, 5)};
  pieces = clip_fracture(z, rect, next);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0].id, 1);
  EXPECT_EQ(pieces[1].id, 100);
  EXPECT_NEAR(pieces[0].points.back().y, 10.0, 1e-12);
  // Entirely outside: nothing.
  Fracture out;
  out.points = {v(20, 20), v(30, 30)};
  EXPECT_TRUE(clip_fracture(out, rect, next).empty());
}

TEST(DfnSegmentIndex, CandidatesContainEveryTrueIntersection) {
  Rng rng(5);
  FractureSet set;
  for (int k = 0; k < 300; ++k) {
    Fracture f;
    f.id = k;
    Vec2 p{rng.uniform(0, 100), rng.uniform(0, 100)};
    f.points.push_back(p);
    const int n = 1 + static_cast<int>(rng.uniform() * 3);
    for (int s = 0; s < n; ++s) {
      p = p + Vec2{rng.uniform(-20, 20), rng.uniform(-20, 20)};
      f.points.push_back(p);
    }
    set.fractures.push_back(f);
  }
  // Exact axis-parallel segments on cell boundaries too.
  Fracture h;
  h.points = {v(0, 50), v(100, 50)};
  set.fractures.push_back(h);
  for (double cell : {0.0, 0.7, 5.0, 40.0}) {
    SegmentIndex index;
    index.build(set, cell);
    ASSERT_EQ(index.size(), set.segment_count());
    std::vector<std::uint32_t> cand;
    for (int q = 0; q < 3000; ++q) {
      const Vec2 a{rng.uniform(-5, 105), rng.uniform(-5, 105)};
      const Vec2 b = a + Vec2{rng.uniform(-2, 2), rng.uniform(-2, 2)};
      index.query(a, b, 0.0, cand);
      for (std::size_t k = 0; k < index.size(); ++k) {
        if (!segments_intersect(a, b, index.a(k), index.b(k))) continue;
        ASSERT_TRUE(std::binary_search(cand.begin(), cand.end(), k))
            << "cell " << cell << " query " << q << " segment " << k;
      }
    }
  }
}

}  // namespace
}  // namespace demdfn
