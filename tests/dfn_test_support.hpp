// Test helpers for the DFN and coupling tests: particle sets built by hand (no packing
// generator needed), bonds between near neighbours, and an exact integer orientation test
// used by the brute-force oracles.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/cell_grid.hpp"
#include "core/rng.hpp"
#include "solver/model.hpp"

namespace demdfn::test {

struct Disk {
  double x, y, r;
};

// Hexagonal rows: spacing s along x, rows `row` apart, odd rows shifted by s/2.
inline std::vector<Disk> hex_disks(int nx, int ny, double s, double row, double r) {
  std::vector<Disk> d;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) d.push_back({i * s + (j % 2 ? 0.5 * s : 0.0), j * row, r});
  return d;
}

inline std::vector<Disk> square_disks(int nx, int ny, double s, double r) {
  std::vector<Disk> d;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) d.push_back({i * s, j * s, r});
  return d;
}

// Disks of random integer radii in [rmin, rmax] on a jittered grid of integer positions.
inline std::vector<Disk> polydisperse_disks(int nx, int ny, int pitch, int rmin, int rmax,
                                            int jitter, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Disk> d;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double jx = std::floor(rng.uniform(-jitter, jitter + 1));
      const double jy = std::floor(rng.uniform(-jitter, jitter + 1));
      const double r = std::floor(rng.uniform(rmin, rmax + 1));
      d.push_back({i * pitch + jx, j * pitch + jy, r});
    }
  return d;
}

// Model with the disks and a bond between every pair whose gap is below `bond_gap`
// (kn = ks = kb = 1, area etc. = 1), incidence built. Bonds are in (a, b) order, a < b.
inline Model make_model(const std::vector<Disk>& disks, double bond_gap) {
  Model m;
  double rmax = 0.0;
  for (const Disk& d : disks) {
    m.particles.add(d.x, d.y, d.r, 1.0, 1.0);
    rmax = std::max(rmax, d.r);
  }
  const std::size_t n = disks.size();
  CellGrid grid;
  const double reach = 2.0 * rmax + std::max(bond_gap, 0.0);
  grid.build(m.particles.x, m.particles.y, reach);
  grid.for_each_pair(
      m.particles.x, m.particles.y, [&](std::size_t, std::size_t) { return reach; },
      [&](std::size_t a, std::size_t b) {
        const double dx = disks[b].x - disks[a].x, dy = disks[b].y - disks[a].y;
        const double d = std::sqrt(dx * dx + dy * dy);
        if (d - disks[a].r - disks[b].r < bond_gap)
          m.bonds.add(static_cast<std::int32_t>(a), static_cast<std::int32_t>(b), d, 1, 1, 1, 1, 1,
                      1, 1, 1);
      });
  m.bonds.build_incidence(n);
  return m;
}

__extension__ typedef __int128 int128;

// Exact sign of (b - a) x (c - a) for integer-valued coordinates below 2^60.
inline int orient_i128(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by,
                       std::int64_t cx, std::int64_t cy) {
  const int128 v =
      static_cast<int128>(bx - ax) * (cy - ay) - static_cast<int128>(by - ay) * (cx - ax);
  return (v > 0) - (v < 0);
}

struct ISeg {
  std::int64_t x1, y1, x2, y2;
};

inline bool on_segment_i(std::int64_t px, std::int64_t py, const ISeg& s) {
  return std::min(s.x1, s.x2) <= px && px <= std::max(s.x1, s.x2) && std::min(s.y1, s.y2) <= py &&
         py <= std::max(s.y1, s.y2);
}

// Closed-segment intersection, exact, by the textbook case analysis.
inline bool intersect_i(const ISeg& p, const ISeg& q) {
  const int d1 = orient_i128(q.x1, q.y1, q.x2, q.y2, p.x1, p.y1);
  const int d2 = orient_i128(q.x1, q.y1, q.x2, q.y2, p.x2, p.y2);
  const int d3 = orient_i128(p.x1, p.y1, p.x2, p.y2, q.x1, q.y1);
  const int d4 = orient_i128(p.x1, p.y1, p.x2, p.y2, q.x2, q.y2);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  if (d1 == 0 && on_segment_i(p.x1, p.y1, q)) return true;
  if (d2 == 0 && on_segment_i(p.x2, p.y2, q)) return true;
  if (d3 == 0 && on_segment_i(q.x1, q.y1, p)) return true;
  if (d4 == 0 && on_segment_i(q.x2, q.y2, p)) return true;
  return false;
}

inline std::string shared_dir() {
  return std::string(DEMDFN_SOURCE_DIR) + "/../shared";
}
inline std::string output_dir() {
  return std::string(DEMDFN_TEST_OUTPUT);
}

}  // namespace demdfn::test
