#include "imaging/synthetic_textures.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "dfn/segment_geometry.hpp"
#include "imaging/synthetic_image.hpp"

namespace demdfn {

namespace {

// A straight crack through most of the picture, kept `margin` px inside it.
Fracture random_crack(Rng& rng, int w, int h, double margin, std::int64_t id) {
  const Vec2 c{rng.uniform(0.25 * w, 0.75 * w), rng.uniform(0.25 * h, 0.75 * h)};
  const double a = rng.uniform(0.0, std::numbers::pi);
  const double len = rng.uniform(0.5, 0.85) * std::min(w, h);
  const Vec2 d{std::cos(a), std::sin(a)};
  auto inside = [&](Vec2 p) {
    return Vec2{std::clamp(p.x, margin, w - margin), std::clamp(p.y, margin, h - margin)};
  };
  Fracture f;
  f.id = id;
  f.points = {inside(c - 0.5 * len * d), inside(c + 0.5 * len * d)};
  return f;
}

double distance_to(const FractureSet& s, Vec2 p) {
  double best = 1e300;
  for (const Fracture& f : s.fractures)
    for (std::size_t k = 0; k + 1 < f.points.size(); ++k)
      best = std::min(best, point_segment_distance(p, f.points[k], f.points[k + 1]));
  return best;
}

// Coverage in [0, 1] of the cracks, as render_fracture_image draws them (no blur, no noise).
cv::Mat coverage(const FractureSet& cracks, int w, int h, double width_min, double width_max,
                 std::uint64_t seed) {
  SyntheticImageOptions o;
  o.width = w;
  o.height = h;
  o.line_width_min = width_min;
  o.line_width_max = width_max;
  o.width_variation = 0.15;
  o.background = 255;
  o.fracture = 0;
  o.blur_sigma = 0;
  o.noise_sigma = 0;
  o.seed = seed;
  const Raster r = render_fracture_image(cracks, o);
  cv::Mat c(h, w, CV_32F);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) c.at<float>(y, x) = 1.0f - r.sample(x, y, 0) / 255.0f;
  return c;
}

Raster finish(cv::Mat grey, double blur, double noise, Rng& rng, const std::string& source) {
  if (blur > 0) cv::GaussianBlur(grey, grey, cv::Size(0, 0), blur, blur, cv::BORDER_REFLECT);
  Raster out;
  out.width = grey.cols;
  out.height = grey.rows;
  out.channels = 1;
  out.bit_depth = 8;
  out.source = source;
  out.samples.resize(out.pixel_count());
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x) {
      const double v = grey.at<float>(y, x) + noise * rng.normal();
      out.samples[static_cast<std::size_t>(y) * grey.cols + x] =
          static_cast<std::uint16_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  return out;
}

void check_size(int w, int h, const char* what) {
  if (w < 64 || h < 64 || w > 8000 || h > 8000)
    throw Error(fmt::format("synthetic {} {} x {} px: expected 64 to 8000 per side", what, w, h));
}

}  // namespace

TexturedImage render_micrograph(const MicrographOptions& o) {
  check_size(o.width, o.height, "micrograph");
  if (o.grains < 1) throw Error("synthetic micrograph: needs at least one grain");
  Rng rng(o.seed);
  const int w = o.width, h = o.height;
  TexturedImage t;
  for (int k = 0; k < o.cracks; ++k)
    t.cracks_px.fractures.push_back(random_crack(rng, w, h, 12, k));
  struct Grain {
    Vec2 seed;
    double grey;
  };
  std::vector<Grain> grains;
  for (int k = 0; k < o.grains; ++k) {
    Grain g{{rng.uniform(0.0, w), rng.uniform(0.0, h)},
            rng.uniform(o.grain_grey_min, o.grain_grey_max)};
    // Opaque grains only away from the cracks, which would vanish in them.
    if (rng.uniform() < o.dark_grain_fraction && distance_to(t.cracks_px, g.seed) > 25.0)
      g.grey = o.dark_grain_grey;
    grains.push_back(g);
  }
  cv::Mat owner(h, w, CV_32S);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Vec2 p{x + 0.5, y + 0.5};
      int best = 0;
      double bd = 1e300;
      for (int k = 0; k < o.grains; ++k) {
        const double d = dot(p - grains[k].seed, p - grains[k].seed);
        if (d < bd) {
          bd = d;
          best = k;
        }
      }
      owner.at<int>(y, x) = best;
    }
  cv::Mat grey(h, w, CV_32F);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int g = owner.at<int>(y, x);
      const bool edge = (x + 1 < w && owner.at<int>(y, x + 1) != g) ||
                        (y + 1 < h && owner.at<int>(y + 1, x) != g);
      grey.at<float>(y, x) =
          static_cast<float>(std::max(0.0, grains[g].grey - (edge ? o.boundary_darkening : 0.0)));
    }
  const cv::Mat c = coverage(t.cracks_px, w, h, o.crack_width, o.crack_width, rng.next_u64());
  grey = grey.mul(1.0f - c) + static_cast<float>(o.crack_grey) * c;
  t.image = finish(grey, o.blur_sigma, o.noise_sigma, rng, "synthetic micrograph");
  return t;
}

TexturedImage render_orthomosaic(const OrthomosaicOptions& o) {
  check_size(o.width, o.height, "orthomosaic");
  Rng rng(o.seed);
  const int w = o.width, h = o.height;
  // A pool in one quarter, a shadow band across another; fractures keep 12 px from both.
  const Vec2 pool{0.22 * w, 0.72 * h};
  const double ra = 0.14 * w, rb = 0.1 * h;
  const Vec2 s0{0.55 * w, 0.05 * h}, s1{0.95 * w, 0.35 * h};
  auto in_pool = [&](Vec2 p) {
    const double u = (p.x - pool.x) / ra, v = (p.y - pool.y) / rb;
    return u * u + v * v;
  };
  auto near_obstacle = [&](const Fracture& f) {
    for (int k = 0; k <= 100; ++k) {
      const Vec2 p = f.points[0] + (k / 100.0) * (f.points[1] - f.points[0]);
      if (in_pool(p) < 1.4 || point_segment_distance(p, s0, s1) < 28.0) return true;
    }
    return false;
  };
  TexturedImage t;
  for (int tries = 0; static_cast<int>(t.cracks_px.size()) < o.fractures && tries < 2000; ++tries) {
    Fracture f = random_crack(rng, w, h, 12, static_cast<std::int64_t>(t.cracks_px.size()));
    if (!near_obstacle(f)) t.cracks_px.fractures.push_back(f);
  }
  cv::Mat grey(h, w, CV_32F);
  const double p1 = rng.uniform(0, 6.3), p2 = rng.uniform(0, 6.3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Vec2 p{x + 0.5, y + 0.5};
      double v = o.rock_grey + o.illumination * (p.x / w - 0.5) +
                 8.0 * std::sin(p.x / 37.0 + p1) * std::cos(p.y / 53.0 + p2);
      const double q = in_pool(p);
      if (q < 1.0) v = o.water_grey + 10.0 * q;
      if (point_segment_distance(p, s0, s1) < 15.0) v = std::min(v, o.shadow_grey);
      grey.at<float>(y, x) = static_cast<float>(v);
    }
  // Vegetation: small dark specks.
  const int specks = static_cast<int>(0.0015 * w * h);
  for (int k = 0; k < specks; ++k)
    cv::circle(grey,
               cv::Point(static_cast<int>(rng.uniform(0, w)), static_cast<int>(rng.uniform(0, h))),
               static_cast<int>(rng.uniform(1.0, 3.5)), cv::Scalar(rng.uniform(60, 110)),
               cv::FILLED, cv::LINE_AA);
  const cv::Mat c =
      coverage(t.cracks_px, w, h, o.fracture_width_min, o.fracture_width_max, rng.next_u64());
  grey = grey.mul(1.0f - c) + 55.0f * c;
  t.image = finish(grey, o.blur_sigma, o.noise_sigma, rng, "synthetic orthomosaic");
  return t;
}

}  // namespace demdfn
