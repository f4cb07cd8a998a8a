#include "inversion/map_inversion.hpp"

#include <utility>
#include <vector>

namespace demdfn {

MapInversion invert_map(const CoordinationMap& map, const FractureSet& truth,
                        const InversionOptions& options) {
  MapInversion inv;
  const WindowLayout& l = map.layout;
  inv.raster = {l.nx, l.ny, l.x0, l.y0, l.spacing};
  inv.binary = binarise(map.values(), map.usable(options.include_cut_windows), options.threshold);
  std::vector<ExtractedCrack> cracks;
  if (options.skeleton) {
    SkeletonOptions so = options.skeleton_options;
    so.length = options.length;
    cracks = skeleton_cracks(inv.binary.cracked, inv.raster, so);
  } else {
    cracks = extract_cracks(inv.binary.cracked, inv.raster, options.min_cells, options.length);
  }
  inv.result = match_cracks(std::move(cracks), inv.raster, truth, options.match);
  return inv;
}

}  // namespace demdfn
