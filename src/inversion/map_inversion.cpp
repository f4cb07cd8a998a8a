#include "inversion/map_inversion.hpp"

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "inversion/crack_ends.hpp"

namespace demdfn {

RasterGeometry raster_of(const WindowLayout& l) {
  return {l.nx, l.ny, l.x0, l.y0, l.spacing, l.row_spacing, l.row_shift, l.shifted_parity};
}

namespace {

DeficitField deficit_field(const CoordinationMap& map, double matrix_value,
                           const std::vector<std::uint8_t>& usable, const RasterGeometry& raster,
                           double particle_radius) {
  DeficitField f;
  f.raster = raster;
  f.radius = map.layout.radius;
  f.band_half_width = std::sqrt(3.0) * particle_radius;
  f.deficit.assign(map.windows.size(), 0.0);
  for (std::size_t k = 0; k < map.windows.size(); ++k)
    if (usable[k] && map.windows[k].defined)
      f.deficit[k] =
          static_cast<double>(map.windows[k].members()) * (matrix_value - map.windows[k].value);
  return f;
}

}  // namespace

MapInversion invert_map(const CoordinationMap& map, const FractureSet& truth,
                        const InversionOptions& options, const WindowMeasurer* measurer) {
  MapInversion inv;
  inv.raster = raster_of(map.layout);
  const std::vector<std::uint8_t> usable = map.usable(options.include_cut_windows);
  inv.binary = binarise(map.values(), usable, options.threshold);
  const LengthEstimator cells_estimator = options.length == LengthEstimator::deficit_profile
                                              ? LengthEstimator::centres_plus_spacing
                                              : options.length;
  std::vector<ExtractedCrack> cracks;
  if (options.skeleton) {
    if (inv.raster.hexagonal())
      throw Error(
          "crack extraction: the skeleton needs a square window layout, not a hexagonal one");
    SkeletonOptions so = options.skeleton_options;
    so.length = cells_estimator;
    cracks = skeleton_cracks(inv.binary.cracked, inv.raster, so);
  } else {
    cracks = extract_cracks(inv.binary.cracked, inv.raster, options.min_cells, cells_estimator);
  }
  const double m = inv.binary.matrix_value;
  if (options.length == LengthEstimator::deficit_profile && std::isfinite(m)) {
    if (!measurer)
      throw Error("crack extraction: the deficit-profile estimator needs the model's windows");
    const WindowLayout& layout = map.layout;
    const DeficitProbe probe = [measurer, &layout, m](Vec2 centre) {
      // Outside the usable part of the sample the boundary's own deficit would count.
      if (!layout.inside(centre)) return 0.0;
      const WindowMeasurement w = measurer->measure_value({centre, layout.radius});
      return w.defined ? static_cast<double>(w.members()) * (m - w.value) : 0.0;
    };
    estimate_ends_from_deficits(
        cracks, deficit_field(map, m, usable, inv.raster, options.particle_radius), probe);
  }
  inv.result = match_cracks(std::move(cracks), inv.raster, truth, options.match);
  return inv;
}

}  // namespace demdfn
