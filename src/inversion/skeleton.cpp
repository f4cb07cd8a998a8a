// Junction splitting and joining of collinear branches of a thinned map (raster/thinning.hpp).
#include "inversion/skeleton.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "raster/components.hpp"
#include "raster/thinning.hpp"

namespace demdfn {

namespace {

// Neighbours P2..P9 clockwise from north, as in Zhang and Suen (row j + 1 is north).
void neighbours(const std::vector<std::uint8_t>& m, int nx, int ny, int i, int j, int p[8]) {
  static const int di[8] = {0, 1, 1, 1, 0, -1, -1, -1};
  static const int dj[8] = {1, 1, 0, -1, -1, -1, 0, 1};
  for (int k = 0; k < 8; ++k) {
    const int a = i + di[k], b = j + dj[k];
    p[k] = (a >= 0 && a < nx && b >= 0 && b < ny) ? m[static_cast<std::size_t>(b) * nx + a] : 0;
  }
}

double axial_gap(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

}  // namespace

std::vector<std::uint8_t> thin_mask(const std::vector<std::uint8_t>& mask, int nx, int ny) {
  if (nx < 0 || ny < 0 || mask.size() != static_cast<std::size_t>(nx) * ny)
    throw Error("thinning: mask size does not match the raster");
  // Map rows run upwards (row j + 1 is north), image rows downwards: flip them so that the
  // thinning's north is the map's.
  Image8 image(nx, ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      image.at(i, ny - 1 - j) = mask[static_cast<std::size_t>(j) * nx + i] ? 1 : 0;
  const Image8 thin = thin_subiterations(image, ThinningMethod::zhang_suen);
  std::vector<std::uint8_t> out(mask.size());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) out[static_cast<std::size_t>(j) * nx + i] = thin.at(i, ny - 1 - j);
  return out;
}

std::vector<ExtractedCrack> skeleton_cracks(const std::vector<std::uint8_t>& cracked,
                                            const RasterGeometry& g,
                                            const SkeletonOptions& options) {
  const int nx = g.nx, ny = g.ny;
  const std::vector<std::uint8_t> skel = thin_mask(cracked, nx, ny);
  std::vector<std::uint8_t> junction(skel.size(), 0), branch(skel.size(), 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * nx + i;
      if (!skel[k]) continue;
      int p[8];
      neighbours(skel, nx, ny, i, j, p);
      int b = 0;
      for (int q = 0; q < 8; ++q) b += p[q];
      (b >= 3 ? junction : branch)[k] = 1;
    }
  const Components br = label_components(branch, nx, ny);
  const Components jn = label_components(junction, nx, ny);
  std::vector<ExtractedCrack> pieces;
  for (std::size_t b = 0; b < br.count(); ++b)
    pieces.push_back(describe_component(br.cells[b], g, b, options.length));

  // Union-find over branches: joined through a junction.
  std::vector<std::size_t> parent(br.count());
  for (std::size_t b = 0; b < parent.size(); ++b) parent[b] = b;
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<std::vector<std::size_t>> extra(br.count());  // junction cells per root
  for (std::size_t c = 0; c < jn.count(); ++c) {
    std::vector<std::size_t> adjacent;
    for (std::size_t k : jn.cells[c]) {
      const int i = static_cast<int>(k % nx), j = static_cast<int>(k / nx);
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if (a < 0 || a >= nx || b < 0 || b >= ny) continue;
          const std::int32_t l = br.label[static_cast<std::size_t>(b) * nx + a];
          if (l >= 0) adjacent.push_back(static_cast<std::size_t>(l));
        }
    }
    std::sort(adjacent.begin(), adjacent.end());
    adjacent.erase(std::unique(adjacent.begin(), adjacent.end()), adjacent.end());
    std::vector<std::uint8_t> used(adjacent.size(), 0);
    for (;;) {
      double best = options.join_angle_deg;
      std::size_t ba = 0, bb = 0;
      bool found = false;
      for (std::size_t x = 0; x < adjacent.size(); ++x)
        for (std::size_t y = x + 1; y < adjacent.size(); ++y) {
          if (used[x] || used[y]) continue;
          const double d = axial_gap(pieces[adjacent[x]].angle_deg, pieces[adjacent[y]].angle_deg);
          if (d < best) {
            best = d;
            ba = x;
            bb = y;
            found = true;
          }
        }
      if (!found) break;
      used[ba] = used[bb] = 1;
      parent[find(adjacent[bb])] = find(adjacent[ba]);
      extra[adjacent[ba]].insert(extra[adjacent[ba]].end(), jn.cells[c].begin(), jn.cells[c].end());
    }
  }
  std::vector<std::vector<std::size_t>> groups(br.count());
  for (std::size_t b = 0; b < br.count(); ++b) {
    const std::size_t r = find(b);
    groups[r].insert(groups[r].end(), br.cells[b].begin(), br.cells[b].end());
    groups[r].insert(groups[r].end(), extra[b].begin(), extra[b].end());
  }
  std::vector<ExtractedCrack> out;
  for (std::size_t r = 0; r < groups.size(); ++r) {
    auto& cells = groups[r];
    if (cells.empty()) continue;
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    if (cells.size() < options.min_cells) continue;
    out.push_back(describe_component(cells, g, out.size(), options.length));
  }
  return out;
}

}  // namespace demdfn
