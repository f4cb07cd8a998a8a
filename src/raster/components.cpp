// 8-connected component labelling by breadth-first flood fill.
#include "raster/components.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace demdfn {

Components label_components(const std::vector<std::uint8_t>& mask, int nx, int ny) {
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
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if (a < 0 || a >= nx || b < 0 || b >= ny) continue;
          const std::size_t k = static_cast<std::size_t>(b) * nx + a;
          if (mask[k] && c.label[k] < 0) {
            c.label[k] = id;
            queue.push_back(k);
          }
        }
    }
    std::sort(queue.begin(), queue.end());
    c.cells.push_back(queue);
  }
  return c;
}

}  // namespace demdfn
