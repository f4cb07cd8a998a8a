// Component labelling by breadth-first flood fill over square (8) or hexagonal (6)
// neighbourhoods.
#include "raster/components.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace demdfn {

namespace {

// Flood fill over the cells that `neighbours(i, j, visit)` reports as adjacent.
template <class Neighbours>
Components flood_fill(const std::vector<std::uint8_t>& mask, int nx, int ny,
                      Neighbours neighbours) {
  if (nx < 0 || ny < 0 || mask.size() != static_cast<std::size_t>(nx) * ny)
    throw Error("components: mask size does not match the raster");
  Components c;
  c.label.assign(mask.size(), -1);
  std::vector<std::size_t> queue;
  for (std::size_t start = 0; start < mask.size(); ++start) {
    if (!mask[start] || c.label[start] >= 0) continue;
    const auto id = static_cast<std::int32_t>(c.cells.size());
    queue.assign(1, start);
    c.label[start] = id;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int i = static_cast<int>(queue[q] % nx), j = static_cast<int>(queue[q] / nx);
      neighbours(i, j, [&](int a, int b) {
        if (a < 0 || a >= nx || b < 0 || b >= ny) return;
        const std::size_t k = static_cast<std::size_t>(b) * nx + a;
        if (mask[k] && c.label[k] < 0) {
          c.label[k] = id;
          queue.push_back(k);
        }
      });
    }
    std::sort(queue.begin(), queue.end());
    c.cells.push_back(queue);
  }
  return c;
}

}  // namespace

Components label_components(const std::vector<std::uint8_t>& mask, int nx, int ny) {
  return flood_fill(mask, nx, ny, [](int i, int j, auto visit) {
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) visit(i + di, j + dj);
  });
}

Components label_components(const std::vector<std::uint8_t>& mask, const RasterGeometry& g) {
  if (!g.hexagonal()) return label_components(mask, g.nx, g.ny);
  // A shifted row's cell i touches cells i and i + 1 of the rows above and below (which are
  // not shifted); an unshifted row's cell i touches their cells i - 1 and i.
  return flood_fill(mask, g.nx, g.ny, [&g](int i, int j, auto visit) {
    const int lo = g.shifted(static_cast<std::size_t>(j)) ? i : i - 1;
    visit(i - 1, j);
    visit(i + 1, j);
    for (int b : {j - 1, j + 1}) {
      visit(lo, b);
      visit(lo + 1, b);
    }
  });
}

}  // namespace demdfn
