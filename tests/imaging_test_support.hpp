// Helpers shared by the imaging tests: polyline distances (Hausdorff), drawing small masks,
// the test output folder and the shared FracPaQ data.
#pragma once
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/vec2.hpp"
#include "dfn/segment_geometry.hpp"
#include "raster/image.hpp"

namespace demdfn::imaging_test {

using Polyline = std::vector<Vec2>;

// Points along the polyline, at most `step` apart, vertices included.
inline std::vector<Vec2> sample(const Polyline& p, double step = 0.5) {
  std::vector<Vec2> out;
  for (std::size_t k = 0; k + 1 < p.size(); ++k) {
    const double l = norm(p[k + 1] - p[k]);
    const int n = std::max(1, static_cast<int>(std::ceil(l / step)));
    for (int i = 0; i < n; ++i)
      out.push_back(p[k] + (static_cast<double>(i) / n) * (p[k + 1] - p[k]));
  }
  if (!p.empty()) out.push_back(p.back());
  return out;
}

inline double distance_to(Vec2 q, const Polyline& p) {
  double d = p.size() == 1 ? norm(q - p[0]) : 1e300;
  for (std::size_t k = 0; k + 1 < p.size(); ++k)
    d = std::min(d, point_segment_distance(q, p[k], p[k + 1]));
  return d;
}

inline double distance_to(Vec2 q, const std::vector<Polyline>& set) {
  double d = 1e300;
  for (const Polyline& p : set) d = std::min(d, distance_to(q, p));
  return d;
}

// Largest distance from a point of `a` to `b` (directed Hausdorff distance).
template <class Target>
double directed_hausdorff(const Polyline& a, const Target& b) {
  double worst = 0.0;
  for (const Vec2& q : sample(a)) worst = std::max(worst, distance_to(q, b));
  return worst;
}

inline double hausdorff(const Polyline& a, const Polyline& b) {
  return std::max(directed_hausdorff(a, b), directed_hausdorff(b, a));
}

inline double length(const Polyline& p) {
  double l = 0.0;
  for (std::size_t k = 1; k < p.size(); ++k) l += norm(p[k] - p[k - 1]);
  return l;
}

// Draws a thick segment into a mask (pixel centres within half_width of the segment).
inline void draw_segment(Image8& m, Vec2 a, Vec2 b, double half_width) {
  for (int r = 0; r < m.height; ++r)
    for (int c = 0; c < m.width; ++c)
      if (point_segment_distance({c + 0.5, r + 0.5}, a, b) <= half_width) m.at(c, r) = 1;
}

// DEMDFN_TEST_OUTPUT/imaging/<name>, created.
inline std::string output_dir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(DEMDFN_TEST_OUTPUT) / "imaging" / name;
  std::filesystem::create_directories(p);
  return p.string();
}

// ../shared/data/fracpaq/<file> beside the source tree, or "" when it is not there.
inline std::string fracpaq_file(const std::string& file) {
  const std::filesystem::path p =
      std::filesystem::path(DEMDFN_SOURCE_DIR) / ".." / "shared" / "data" / "fracpaq" / file;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

}  // namespace demdfn::imaging_test
