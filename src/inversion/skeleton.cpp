// Zhang-Suen thinning, junction splitting and joining of collinear branches.
#include "inversion/skeleton.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "inversion/components.hpp"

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
  std::vector<std::uint8_t> m(mask.size());
  for (std::size_t k = 0; k < mask.size(); ++k) m[k] = mask[k] ? 1 : 0;
  std::vector<std::size_t> remove;
  for (bool changed = true; changed;) {
    changed = false;
    for (int pass = 0; pass < 2; ++pass) {
      remove.clear();
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const std::size_t k = static_cast<std::size_t>(j) * nx + i;
          if (!m[k]) continue;
          int p[8];
          neighbours(m, nx, ny, i, j, p);
          int b = 0, a = 0;
          for (int q = 0; q < 8; ++q) {
            b += p[q];
            a += (!p[q] && p[(q + 1) % 8]);
          }
          if (b < 2 || b > 6 || a != 1) continue;
          // p[0] = P2 (N), p[2] = P4 (E), p[4] = P6 (S), p[6] = P8 (W)
          const bool c1 = pass == 0 ? !(p[0] && p[2] && p[4]) : !(p[0] && p[2] && p[6]);
          const bool c2 = pass == 0 ? !(p[2] && p[4] && p[6]) : !(p[0] && p[4] && p[6]);
          if (c1 && c2) remove.push_back(k);
        }
      for (std::size_t k : remove) m[k] = 0;
      changed = changed || !remove.empty();
    }
  }
  return m;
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
