// Robust segment geometry: exact orientation sign, segment-segment intersection with a
// documented tolerance, distances, and segment-circle crossings.
//
// Exactness. orient2d() returns the exact sign of (b - a) x (c - a) for the given doubles:
// a floating-point filter (Shewchuk's error bound) answers almost every call, the rest is
// evaluated exactly with floating-point expansions (two-sum / two-product). The only
// assumption is no overflow or gradual underflow of the intermediate products (coordinates
// between about 1e-140 and 1e140 in magnitude, or zero).
//
// Tolerance rule. intersect_segments() first decides exactly whether the closed segments
// share a point. When they do not and tol > 0, they are reported as `touching` (with
// `within_tolerance` set) when their distance is <= tol, i.e. when an end point of one lies
// within tol of the other segment. tol = 0 gives the exact closed-segment answer.
#pragma once
#include <cstdint>

#include "core/vec2.hpp"

namespace demdfn {

// +1 when a, b, c turn counter-clockwise, -1 clockwise, 0 when exactly collinear.
int orient2d(Vec2 a, Vec2 b, Vec2 c);

enum class IntersectionKind : std::uint8_t {
  none,      // no common point (and farther apart than tol)
  crossing,  // the interiors cross at one point
  touching,  // one common point at an end of one segment (or within tol of it)
  overlap,   // collinear with a common sub-segment of positive length
};

const char* to_string(IntersectionKind kind);

struct SegmentIntersection {
  IntersectionKind kind = IntersectionKind::none;
  bool within_tolerance = false;  // touching only because of tol
  // crossing/touching: the common point (closest point for tolerance touches);
  // overlap: point and point2 are the ends of the common sub-segment.
  Vec2 point, point2;
  // Parameter of `point` along p (0 at p1, 1 at p2) and along q.
  double t = 0.0, u = 0.0;

  bool intersects() const { return kind != IntersectionKind::none; }
};

// Classifies closed segments p1p2 and q1q2 (zero-length segments are points).
SegmentIntersection intersect_segments(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2, double tol = 0.0);

// Same decision as intersect_segments(...).intersects(), without computing the point:
// the predicate used in the hot loops.
bool segments_intersect(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2, double tol = 0.0);

// Euclidean distance from point p to the closed segment ab.
double point_segment_distance(Vec2 p, Vec2 a, Vec2 b);
// Distance between closed segments (0 when they intersect).
double segment_distance(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2);

// Number of points where the closed segment ab crosses the circle (c, r), counting a point
// as inside when |p - c| < r strictly: 1 when exactly one end is inside, 2 when both ends are
// outside and the segment passes strictly inside, else 0. Summed along a polyline this
// counts its boundary crossings consistently at shared vertices.
int segment_circle_crossings(Vec2 a, Vec2 b, Vec2 c, double r);

// Parameters t in [0, 1] where a + t (b - a) lies on the circle; returns how many (0..2).
int segment_circle_parameters(Vec2 a, Vec2 b, Vec2 c, double r, double t[2]);

}  // namespace demdfn
