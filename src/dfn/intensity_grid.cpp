#include "dfn/intensity_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dfn/clip.hpp"

namespace demdfn {

IntensityGrid p21_grid(const FractureSet& traces, const Domain& area, int cells_across) {
  IntensityGrid g;
  const Box b = area.bounds();
  cells_across = std::max(cells_across, 1);
  g.cell = std::max(b.width(), b.height()) / cells_across;
  g.nx = std::max(1, static_cast<int>(std::ceil(b.width() / g.cell - 1e-9)));
  g.ny = std::max(1, static_cast<int>(std::ceil(b.height() / g.cell - 1e-9)));
  g.x0 = b.x0;
  g.y0 = b.y0;
  g.p21.assign(static_cast<std::size_t>(g.nx) * g.ny, std::numeric_limits<double>::quiet_NaN());
  // Traces cut to the area once; then each cell takes the length inside its square.
  const FractureSet inside = clip_to_domain(traces, area);
  constexpr int kSamples = 16;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double cx = g.x0 + i * g.cell, cy = g.y0 + j * g.cell;
      int hits = 0;
      for (int v = 0; v < kSamples; ++v)
        for (int u = 0; u < kSamples; ++u)
          hits += area.contains(
              {cx + (u + 0.5) * g.cell / kSamples, cy + (v + 0.5) * g.cell / kSamples});
      const double share = static_cast<double>(hits) / (kSamples * kSamples);
      if (share < 0.25) continue;
      const Domain square = Domain::rectangle(cx, cy, cx + g.cell, cy + g.cell);
      double length = 0.0;
      for (const Fracture& f : inside.fractures) {
        const Box fb = f.bounds();
        if (fb.x1 < cx || fb.x0 > cx + g.cell || fb.y1 < cy || fb.y0 > cy + g.cell) continue;
        length += length_inside(f, square);
      }
      g.p21[static_cast<std::size_t>(j) * g.nx + i] = length / (share * g.cell * g.cell);
    }
  return g;
}

}  // namespace demdfn
