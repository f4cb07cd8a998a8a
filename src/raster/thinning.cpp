// Zhang-Suen and Guo-Hall thinning and the minimal-skeleton pass (see thinning.hpp).
#include "raster/thinning.hpp"

#include <fmt/core.h>

#include <array>
#include <vector>

#include "core/error.hpp"

namespace demdfn {

const char* to_string(ThinningMethod method) {
  return method == ThinningMethod::zhang_suen ? "zhang-suen" : "guo-hall";
}

ThinningMethod parse_thinning_method(const std::string& name) {
  if (name == "zhang-suen") return ThinningMethod::zhang_suen;
  if (name == "guo-hall") return ThinningMethod::guo_hall;
  throw Error(fmt::format("thinning '{}': expected zhang-suen or guo-hall", name));
}

namespace {

// A copy of the mask with a one-pixel background border, so neighbours need no bounds checks.
struct Padded {
  int w = 0, h = 0;  // padded size
  std::vector<std::uint8_t> px;

  explicit Padded(const Image8& m)
      : w(m.width + 2), h(m.height + 2), px(static_cast<std::size_t>(w) * h, 0) {
    for (int r = 0; r < m.height; ++r)
      for (int c = 0; c < m.width; ++c) px[index(c + 1, r + 1)] = m.at(c, r) != 0;
  }
  std::size_t index(int c, int r) const { return static_cast<std::size_t>(r) * w + c; }
  // Neighbours P2..P9 of Zhang & Suen: N, NE, E, SE, S, SW, W, NW.
  std::array<int, 8> ring(std::size_t i) const {
    const std::size_t W = static_cast<std::size_t>(w);
    return {px[i - W], px[i - W + 1], px[i + 1], px[i + W + 1],
            px[i + W], px[i + W - 1], px[i - 1], px[i - W - 1]};
  }
  Image8 unpadded() const {
    Image8 out(w - 2, h - 2);
    for (int r = 0; r < h - 2; ++r)
      for (int c = 0; c < w - 2; ++c) out.at(c, r) = px[index(c + 1, r + 1)];
    return out;
  }
};

bool zhang_suen_deletes(const std::array<int, 8>& p, int pass) {
  const int p2 = p[0], p3 = p[1], p4 = p[2], p5 = p[3], p6 = p[4], p7 = p[5], p8 = p[6], p9 = p[7];
  const int b = p2 + p3 + p4 + p5 + p6 + p7 + p8 + p9;
  if (b < 2 || b > 6) return false;
  int a = 0;
  for (int k = 0; k < 8; ++k) a += p[k] == 0 && p[(k + 1) % 8] == 1;
  if (a != 1) return false;
  if (pass == 0) return p2 * p4 * p6 == 0 && p4 * p6 * p8 == 0;
  return p2 * p4 * p8 == 0 && p2 * p6 * p8 == 0;
}

bool guo_hall_deletes(const std::array<int, 8>& p, int pass) {
  const int p2 = p[0], p3 = p[1], p4 = p[2], p5 = p[3], p6 = p[4], p7 = p[5], p8 = p[6], p9 = p[7];
  const int c =
      (!p2 && (p3 || p4)) + (!p4 && (p5 || p6)) + (!p6 && (p7 || p8)) + (!p8 && (p9 || p2));
  const int n1 = (p9 || p2) + (p3 || p4) + (p5 || p6) + (p7 || p8);
  const int n2 = (p2 || p3) + (p4 || p5) + (p6 || p7) + (p8 || p9);
  const int n = n1 < n2 ? n1 : n2;
  const int m = pass == 0 ? ((p6 || p7 || !p9) && p8) : ((p2 || p3 || !p5) && p4);
  return c == 1 && n >= 2 && n <= 3 && m == 0;
}

// Yokoi connectivity number for 8-connectivity, with neighbours x1..x8 = E, NE, N, NW, W,
// SW, S, SE: sum over k = 1, 3, 5, 7 of (1 - x_k) - (1 - x_k)(1 - x_{k+1})(1 - x_{k+2}).
// A foreground pixel whose number is 1 is simple: removing it changes no topology.
int yokoi8(const std::array<int, 8>& zs) {
  // zs is N, NE, E, SE, S, SW, W, NW; reorder to E, NE, N, NW, W, SW, S, SE.
  const std::array<int, 8> x = {zs[2], zs[1], zs[0], zs[7], zs[6], zs[5], zs[4], zs[3]};
  int n = 0;
  for (int k = 0; k < 8; k += 2) {
    const int a = 1 - x[k], b = 1 - x[(k + 1) % 8], c = 1 - x[(k + 2) % 8];
    n += a - a * b * c;
  }
  return n;
}

void minimal_pass(Padded& p) {
  std::vector<std::size_t> fg;
  for (std::size_t i = 0; i < p.px.size(); ++i)
    if (p.px[i]) fg.push_back(i);
  bool changed = true;
  while (changed) {
    changed = false;
    std::vector<std::size_t> still;
    still.reserve(fg.size());
    for (std::size_t i : fg) {
      const auto ring = p.ring(i);
      int count = 0;
      for (int v : ring) count += v;
      // The corner of a staircase: two 4-neighbours at right angles (N-E, E-S, S-W, W-N),
      // which touch each other diagonally. The tip of a line whose last two pixels are
      // side by side is not one, so lines are not eaten from their ends.
      const int n4 = ring[0], e4 = ring[2], s4 = ring[4], w4 = ring[6];
      const bool corner = (n4 && e4) || (e4 && s4) || (s4 && w4) || (w4 && n4);
      if (count >= 2 && corner && yokoi8(ring) == 1) {
        p.px[i] = 0;  // sequential: later pixels see this removal
        changed = true;
      } else {
        still.push_back(i);
      }
    }
    fg.swap(still);
  }
}

}  // namespace

namespace {

// The two sub-iterations, repeated until nothing changes; each deletes in parallel (every
// test sees the image of before the sub-iteration).
void subiterations(Padded& p, ThinningMethod method) {
  std::vector<std::size_t> fg;
  for (std::size_t i = 0; i < p.px.size(); ++i)
    if (p.px[i]) fg.push_back(i);
  std::vector<std::size_t> remove;
  bool changed = true;
  while (changed) {
    changed = false;
    for (int pass = 0; pass < 2; ++pass) {
      remove.clear();
      for (std::size_t i : fg) {
        const auto ring = p.ring(i);
        const bool del = method == ThinningMethod::zhang_suen ? zhang_suen_deletes(ring, pass)
                                                              : guo_hall_deletes(ring, pass);
        if (del) remove.push_back(i);
      }
      for (std::size_t i : remove) p.px[i] = 0;  // parallel: all tests saw the same image
      if (!remove.empty()) {
        changed = true;
        std::vector<std::size_t> still;
        still.reserve(fg.size());
        for (std::size_t i : fg)
          if (p.px[i]) still.push_back(i);
        fg.swap(still);
      }
    }
  }
}

}  // namespace

Image8 thin(const Image8& mask, ThinningMethod method) {
  Padded p(mask);
  subiterations(p, method);
  minimal_pass(p);
  return p.unpadded();
}

Image8 thin_subiterations(const Image8& mask, ThinningMethod method) {
  Padded p(mask);
  subiterations(p, method);
  return p.unpadded();
}

void make_minimal_8_connected(Image8& skeleton) {
  Padded p(skeleton);
  minimal_pass(p);
  skeleton = p.unpadded();
}

int neighbour_count(const Image8& image, int c, int r) {
  int n = 0;
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc)
      if ((dr != 0 || dc != 0) && image.get(c + dc, r + dr) != 0) ++n;
  return n;
}

}  // namespace demdfn
