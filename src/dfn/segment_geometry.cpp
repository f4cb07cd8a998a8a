// Robust segment geometry: filtered exact orientation and the segment predicates built on it.
#include "dfn/segment_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace demdfn {
namespace {

// Error-free transformations (Dekker / Knuth / Shewchuk). They rely on IEEE double
// arithmetic with round-to-nearest and no contraction into fused multiply-adds (the default
// for ISO C++ mode in GCC and Clang; the build uses -std=c++20, not gnu++20).
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

inline void two_diff(double a, double b, double& x, double& y) {
  x = a - b;
  const double bv = a - x;
  const double av = x + bv;
  y = (a - av) + (bv - b);
}

inline void split(double a, double& hi, double& lo) {
  constexpr double splitter = 134217729.0;  // 2^27 + 1
  const double c = splitter * a;
  const double abig = c - a;
  hi = c - abig;
  lo = a - hi;
}

inline void two_prod(double a, double b, double& x, double& y) {
  x = a * b;
  double ahi, alo, bhi, blo;
  split(a, ahi, alo);
  split(b, bhi, blo);
  const double err1 = x - ahi * bhi;
  const double err2 = err1 - alo * bhi;
  const double err3 = err2 - ahi * blo;
  y = alo * blo - err3;
}

// Adds b to the non-overlapping expansion e[0..n) (increasing magnitude); result in e[0..n].
inline void grow_expansion(double* e, int n, double b) {
  double q = b;
  for (int k = 0; k < n; ++k) {
    double sum, err;
    two_sum(q, e[k], sum, err);
    e[k] = err;
    q = sum;
  }
  e[n] = q;
}

int sign_of(double v) {
  return (v > 0.0) - (v < 0.0);
}

int orient2d_exact(Vec2 a, Vec2 b, Vec2 c) {
  // det = (ax - cx)(by - cy) - (ay - cy)(bx - cx), every difference split exactly in two.
  double acx, acx_t, bcy, bcy_t, acy, acy_t, bcx, bcx_t;
  two_diff(a.x, c.x, acx, acx_t);
  two_diff(b.y, c.y, bcy, bcy_t);
  two_diff(a.y, c.y, acy, acy_t);
  two_diff(b.x, c.x, bcx, bcx_t);
  const double lhs[2] = {acx, acx_t}, rhs[2] = {bcy, bcy_t};
  const double lhs2[2] = {acy, acy_t}, rhs2[2] = {bcx, bcx_t};
  double e[17];
  int n = 0;
  for (int p = 0; p < 2; ++p)
    for (int q = 0; q < 2; ++q) {
      double x, y;
      two_prod(lhs[p], rhs[q], x, y);
      grow_expansion(e, n++, y);
      grow_expansion(e, n++, x);
      two_prod(lhs2[p], rhs2[q], x, y);
      grow_expansion(e, n++, -y);
      grow_expansion(e, n++, -x);
    }
  for (int k = n - 1; k >= 0; --k)
    if (e[k] != 0.0) return sign_of(e[k]);
  return 0;
}

bool on_box(Vec2 p, Vec2 a, Vec2 b) {
  return p.x >= std::min(a.x, b.x) && p.x <= std::max(a.x, b.x) && p.y >= std::min(a.y, b.y) &&
         p.y <= std::max(a.y, b.y);
}

double param_on(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double l2 = dot(d, d);
  if (!(l2 > 0.0)) return 0.0;
  return std::clamp(dot(p - a, d) / l2, 0.0, 1.0);
}

bool same_point(Vec2 a, Vec2 b) {
  return a.x == b.x && a.y == b.y;
}

// Exact test of a point against a closed segment (which may itself be a point).
bool point_on_segment(Vec2 p, Vec2 a, Vec2 b) {
  if (same_point(a, b)) return same_point(p, a);
  return orient2d(a, b, p) == 0 && on_box(p, a, b);
}

// Closest pair between two segments known not to intersect: one end point and its
// projection on the other segment.
SegmentIntersection nearest_pair(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2, double& dist) {
  SegmentIntersection r;
  dist = std::numeric_limits<double>::infinity();
  const Vec2 ends[4] = {q1, q2, p1, p2};
  for (int k = 0; k < 4; ++k) {
    const bool on_p = k < 2;  // end of q measured against p
    const Vec2 a = on_p ? p1 : q1, b = on_p ? p2 : q2;
    const double d = point_segment_distance(ends[k], a, b);
    if (d < dist) {
      dist = d;
      const double s = param_on(ends[k], a, b);
      r.point = ends[k];
      if (on_p) {
        r.t = s;
        r.u = (k == 0) ? 0.0 : 1.0;
      } else {
        r.u = s;
        r.t = (k == 2) ? 0.0 : 1.0;
      }
    }
  }
  return r;
}

}  // namespace

int orient2d(Vec2 a, Vec2 b, Vec2 c) {
  const double detleft = (a.x - c.x) * (b.y - c.y);
  const double detright = (a.y - c.y) * (b.x - c.x);
  const double det = detleft - detright;
  double detsum;
  if (detleft > 0.0) {
    if (detright <= 0.0) return sign_of(det);
    detsum = detleft + detright;
  } else if (detleft < 0.0) {
    if (detright >= 0.0) return sign_of(det);
    detsum = -detleft - detright;
  } else {
    return sign_of(det);
  }
  constexpr double eps = 0x1.0p-53;
  constexpr double errbound = (3.0 + 16.0 * eps) * eps;
  const double bound = errbound * detsum;
  if (det >= bound || -det >= bound) return sign_of(det);
  return orient2d_exact(a, b, c);
}

const char* to_string(IntersectionKind kind) {
  switch (kind) {
    case IntersectionKind::none:
      return "none";
    case IntersectionKind::crossing:
      return "crossing";
    case IntersectionKind::touching:
      return "touching";
    case IntersectionKind::overlap:
      return "overlap";
  }
  return "unknown";
}

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double l2 = dot(d, d);
  if (!(l2 > 0.0)) return std::sqrt(dot(p - a, p - a));
  const double s = std::clamp(dot(p - a, d) / l2, 0.0, 1.0);
  const Vec2 r = p - (a + s * d);
  return std::sqrt(dot(r, r));
}

namespace {

// Exact closed-segment decision; fills `r` (kind and point) when `full`.
bool exact_intersection(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2, bool full, SegmentIntersection* r) {
  const bool p_point = same_point(p1, p2), q_point = same_point(q1, q2);
  if (p_point || q_point) {
    bool hit;
    Vec2 at;
    if (p_point && q_point) {
      hit = same_point(p1, q1);
      at = p1;
    } else if (p_point) {
      hit = point_on_segment(p1, q1, q2);
      at = p1;
    } else {
      hit = point_on_segment(q1, p1, p2);
      at = q1;
    }
    if (hit && full) {
      r->kind = IntersectionKind::touching;
      r->point = at;
      r->t = param_on(at, p1, p2);
      r->u = param_on(at, q1, q2);
    }
    return hit;
  }
  const int o1 = orient2d(p1, p2, q1), o2 = orient2d(p1, p2, q2);
  if (o1 == o2 && o1 != 0) return false;
  const int o3 = orient2d(q1, q2, p1), o4 = orient2d(q1, q2, p2);
  if (o3 == o4 && o3 != 0) return false;

  if (o1 == 0 && o2 == 0) {
    // All four points on one line: compare along an axis the line is not perpendicular to.
    const bool use_x = p1.x != p2.x;
    auto key = [use_x](Vec2 v) { return use_x ? v.x : v.y; };
    const double pa = std::min(key(p1), key(p2)), pb = std::max(key(p1), key(p2));
    const double qa = std::min(key(q1), key(q2)), qb = std::max(key(q1), key(q2));
    const double lo = std::max(pa, qa), hi = std::min(pb, qb);
    if (lo > hi) return false;
    if (full) {
      auto point_at = [&](double k) {
        // the end point (of p or q) whose key equals k
        for (Vec2 v : {p1, p2, q1, q2})
          if (key(v) == k) return v;
        return p1;
      };
      r->point = point_at(lo);
      r->point2 = point_at(hi);
      r->kind = (lo == hi) ? IntersectionKind::touching : IntersectionKind::overlap;
      r->t = param_on(r->point, p1, p2);
      r->u = param_on(r->point, q1, q2);
    }
    return true;
  }
  // Not collinear and no side test separates them: they share exactly one point.
  if (full) {
    if (o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0) {
      r->kind = IntersectionKind::crossing;
      const Vec2 d = p2 - p1, e = q2 - q1;
      const double den = cross(d, e);
      const double t = std::clamp(cross(q1 - p1, e) / den, 0.0, 1.0);
      const double u = std::clamp(cross(q1 - p1, d) / den, 0.0, 1.0);
      r->point = p1 + t * d;
      r->t = t;
      r->u = u;
    } else {
      r->kind = IntersectionKind::touching;
      if (o1 == 0) {
        r->point = q1;
        r->u = 0.0;
        r->t = param_on(q1, p1, p2);
      } else if (o2 == 0) {
        r->point = q2;
        r->u = 1.0;
        r->t = param_on(q2, p1, p2);
      } else if (o3 == 0) {
        r->point = p1;
        r->t = 0.0;
        r->u = param_on(p1, q1, q2);
      } else {
        r->point = p2;
        r->t = 1.0;
        r->u = param_on(p2, q1, q2);
      }
    }
  }
  return true;
}

}  // namespace

SegmentIntersection intersect_segments(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2, double tol) {
  SegmentIntersection r;
  if (exact_intersection(p1, p2, q1, q2, true, &r)) return r;
  if (tol > 0.0) {
    double dist;
    SegmentIntersection near = nearest_pair(p1, p2, q1, q2, dist);
    if (dist <= tol) {
      near.kind = IntersectionKind::touching;
      near.within_tolerance = true;
      return near;
    }
  }
  return SegmentIntersection{};
}

namespace {

// True when segment cd certainly lies farther than tol from the line through ab: both ends
// strictly on one side with a margin. A cheap filter before the exact distance.
bool beyond_line(Vec2 a, Vec2 b, Vec2 c, Vec2 d, double tol) {
  const Vec2 e = b - a;
  const double c1 = cross(e, c - a), c2 = cross(e, d - a);
  if ((c1 > 0.0) != (c2 > 0.0) || c1 == 0.0 || c2 == 0.0) return false;
  // |cross| / |e| is the distance to the line; 1e-9 covers the rounding of the products.
  const double limit = tol * tol * dot(e, e) * (1.0 + 1e-9);
  return c1 * c1 > limit && c2 * c2 > limit;
}

}  // namespace

bool segments_intersect(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2, double tol) {
  // Bounding boxes (grown by tol) must overlap.
  if (std::max(p1.x, p2.x) + tol < std::min(q1.x, q2.x) ||
      std::max(q1.x, q2.x) + tol < std::min(p1.x, p2.x) ||
      std::max(p1.y, p2.y) + tol < std::min(q1.y, q2.y) ||
      std::max(q1.y, q2.y) + tol < std::min(p1.y, p2.y))
    return false;
  if (exact_intersection(p1, p2, q1, q2, false, nullptr)) return true;
  if (!(tol > 0.0)) return false;
  if (beyond_line(p1, p2, q1, q2, tol) || beyond_line(q1, q2, p1, p2, tol)) return false;
  return segment_distance(p1, p2, q1, q2) <= tol;
}

double segment_distance(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2) {
  if (exact_intersection(p1, p2, q1, q2, false, nullptr)) return 0.0;
  return std::min(std::min(point_segment_distance(q1, p1, p2), point_segment_distance(q2, p1, p2)),
                  std::min(point_segment_distance(p1, q1, q2), point_segment_distance(p2, q1, q2)));
}

int segment_circle_crossings(Vec2 a, Vec2 b, Vec2 c, double r) {
  const double r2 = r * r;
  const Vec2 da = a - c, db = b - c;
  const bool in_a = dot(da, da) < r2, in_b = dot(db, db) < r2;
  if (in_a != in_b) return 1;
  if (in_a) return 0;  // a disc is convex: both ends inside, the segment stays inside
  const double d = point_segment_distance(c, a, b);
  return d < r ? 2 : 0;
}

int segment_circle_parameters(Vec2 a, Vec2 b, Vec2 c, double r, double t[2]) {
  const Vec2 d = b - a, f = a - c;
  const double A = dot(d, d), B = 2.0 * dot(d, f), C = dot(f, f) - r * r;
  if (!(A > 0.0)) return 0;
  const double disc = B * B - 4.0 * A * C;
  if (disc < 0.0) return 0;
  const double s = std::sqrt(disc);
  // Numerically stable pair of roots.
  const double q = -0.5 * (B + (B >= 0.0 ? s : -s));
  double r1 = q / A, r2 = (q != 0.0) ? C / q : r1;
  if (r1 > r2) std::swap(r1, r2);
  int n = 0;
  if (r1 >= 0.0 && r1 <= 1.0) t[n++] = r1;
  if (r2 >= 0.0 && r2 <= 1.0 && (n == 0 || r2 != t[0])) t[n++] = r2;
  return n;
}

}  // namespace demdfn
