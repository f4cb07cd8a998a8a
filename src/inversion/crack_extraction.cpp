// Crack extraction: principal-axis length, orientation, centroid and area per component.
#include "inversion/crack_extraction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace demdfn {

const char* to_string(LengthEstimator estimator) {
  switch (estimator) {
    case LengthEstimator::centres_plus_spacing:
      return "extent";
    case LengthEstimator::centres:
      return "centres";
    case LengthEstimator::deficit_profile:
      return "deficit-profile";
  }
  return "?";
}

std::optional<LengthEstimator> length_estimator_from_name(std::string_view name) {
  for (LengthEstimator e : {LengthEstimator::centres_plus_spacing, LengthEstimator::centres,
                            LengthEstimator::deficit_profile})
    if (name == to_string(e)) return e;
  return std::nullopt;
}

ExtractedCrack describe_component(const std::vector<std::size_t>& cells,
                                  const RasterGeometry& raster, std::size_t index,
                                  LengthEstimator estimator) {
  ExtractedCrack c;
  c.index = index;
  c.cells = cells;
  const double n = static_cast<double>(cells.size());
  c.area = n * raster.cell_area();
  if (cells.empty()) return c;
  double mx = 0.0, my = 0.0;
  for (std::size_t k : cells) {
    mx += raster.cx(k);
    my += raster.cy(k);
  }
  mx /= n;
  my /= n;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t k : cells) {
    const double dx = raster.cx(k) - mx, dy = raster.cy(k) - my;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  // Principal direction of the 2x2 covariance: angle 0.5 atan2(2 sxy, sxx - syy).
  const double spread = sxx + syy;
  const double a = spread > 1e-24 * raster.spacing * raster.spacing
                       ? 0.5 * std::atan2(2.0 * sxy, sxx - syy)
                       : 0.0;
  const Vec2 u{std::cos(a), std::sin(a)};
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k : cells) {
    const double t = (raster.cx(k) - mx) * u.x + (raster.cy(k) - my) * u.y;
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  const double end = estimator == LengthEstimator::centres ? 0.0 : raster.spacing;  // extent
  c.length = hi - lo + end;
  double deg = a * 180.0 / std::numbers::pi;
  if (deg < 0.0) deg += 180.0;
  if (deg >= 180.0) deg -= 180.0;
  c.angle_deg = deg;
  c.centroid = {mx, my};
  c.end_a = c.centroid + (lo - 0.5 * end) * u;
  c.end_b = c.centroid + (hi + 0.5 * end) * u;
  return c;
}

std::vector<ExtractedCrack> extract_cracks(const std::vector<std::uint8_t>& cracked,
                                           const RasterGeometry& raster, std::size_t min_cells,
                                           LengthEstimator estimator) {
  const Components comp = label_components(cracked, raster);
  std::vector<ExtractedCrack> out;
  for (std::size_t k = 0; k < comp.count(); ++k)
    if (comp.cells[k].size() >= min_cells)
      out.push_back(describe_component(comp.cells[k], raster, k, estimator));
  return out;
}

}  // namespace demdfn
