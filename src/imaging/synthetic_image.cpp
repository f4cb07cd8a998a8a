// Rendering of synthetic fracture images and the shipped examples (see synthetic_image.hpp).
#include "imaging/synthetic_image.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "dfn/clip.hpp"
#include "dfn/fracture_io.hpp"
#include "imaging/image_reader.hpp"

namespace demdfn {

Raster render_fracture_image(const FractureSet& traces, const SyntheticImageOptions& o) {
  if (o.width <= 0 || o.height <= 0 || o.width > 20000 || o.height > 20000)
    throw Error(
        fmt::format("synthetic image {} x {} px: expected 1 to 20000 per side", o.width, o.height));
  if (!(o.line_width_min > 0.0) || !(o.line_width_max >= o.line_width_min))
    throw Error(fmt::format("synthetic image line widths [{}, {}] px: expected 0 < min <= max",
                            o.line_width_min, o.line_width_max));
  traces.validate("synthetic image");
  Rng rng(o.seed);
  const int w = o.width, h = o.height;
  cv::Mat cover(h, w, CV_32F, cv::Scalar(0.0f));
  for (const Fracture& f : traces.fractures) {
    const double w0 = rng.uniform(o.line_width_min, o.line_width_max);
    const double phase = rng.uniform(0.0, 2.0 * std::numbers::pi);
    auto width_at = [&](double s) {
      return w0 * (1.0 + o.width_variation *
                             std::sin(2.0 * std::numbers::pi * s / o.variation_period + phase));
    };
    const double wmax = w0 * (1.0 + std::abs(o.width_variation));
    double s0 = 0.0;  // arc length at the segment's start
    for (std::size_t k = 0; k + 1 < f.points.size(); ++k) {
      const Vec2 a = f.points[k], b = f.points[k + 1];
      const Vec2 d = b - a;
      const double len = norm(d);
      const double reach = wmax / 2.0 + 1.0;
      const int c0 = std::max(0, static_cast<int>(std::floor(std::min(a.x, b.x) - reach)));
      const int c1 = std::min(w - 1, static_cast<int>(std::ceil(std::max(a.x, b.x) + reach)));
      const int r0 = std::max(0, static_cast<int>(std::floor(std::min(a.y, b.y) - reach)));
      const int r1 = std::min(h - 1, static_cast<int>(std::ceil(std::max(a.y, b.y) + reach)));
      for (int r = r0; r <= r1; ++r)
        for (int c = c0; c <= c1; ++c) {
          const Vec2 p{c + 0.5, r + 0.5};
          double t = len > 0.0 ? dot(p - a, d) / (len * len) : 0.0;
          t = std::clamp(t, 0.0, 1.0);
          const double dist = norm(p - (a + t * d));
          const double half = width_at(s0 + t * len) / 2.0;
          const float cov = static_cast<float>(std::clamp(half - dist + 0.5, 0.0, 1.0));
          float& cell = cover.at<float>(r, c);
          cell = std::max(cell, cov);
        }
      s0 += len;
    }
  }
  cv::Mat grey(h, w, CV_32F);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const double bg = o.background + o.illumination * ((c + 0.5) / w - 0.5);
      grey.at<float>(r, c) =
          static_cast<float>(bg + (o.fracture - bg) * static_cast<double>(cover.at<float>(r, c)));
    }
  if (o.blur_sigma > 0.0) cv::GaussianBlur(grey, grey, cv::Size(0, 0), o.blur_sigma);
  Raster out;
  out.width = w;
  out.height = h;
  out.channels = 1;
  out.bit_depth = 8;
  out.source = fmt::format("synthetic {} x {} px, seed {}", w, h, o.seed);
  out.samples.resize(static_cast<std::size_t>(w) * h);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      double v = grey.at<float>(r, c);
      if (o.noise_sigma > 0.0) v += o.noise_sigma * rng.normal();
      out.samples[static_cast<std::size_t>(r) * w + c] =
          static_cast<std::uint16_t>(std::clamp(std::round(v), 0.0, 255.0));
    }
  return out;
}

namespace {

Fracture polyline(std::int64_t id, std::initializer_list<Vec2> pts, std::int32_t set = 0) {
  Fracture f;
  f.id = id;
  f.set = set;
  f.points = pts;
  return f;
}

// Point at parameter t along the segment ab.
Vec2 along(Vec2 a, Vec2 b, double t) {
  return a + t * (b - a);
}

}  // namespace

ExampleImage example_crossed_fractures() {
  ExampleImage ex;
  ex.name = "case1_crossed";
  ex.description =
      "Case 1 (uniaxial compression): crossed fractures with X and T junctions, a bent trace and "
      "an isolated one; 500 x 500 px at 0.2 mm per pixel (100 mm x 100 mm)";
  // Three long fractures crossing pairwise (X nodes at 81, 44 and 55 degrees), two abutting
  // ones (T nodes), a bent trace and an isolated one; crossings at least 60 px apart.
  const Vec2 a1{40, 90}, a2{465, 385};
  const Vec2 c1{30, 360}, c2{475, 290};
  auto& fs = ex.truth_px.fractures;
  fs.push_back(polyline(1, {a1, a2}));
  fs.push_back(polyline(2, {{90, 470}, {300, 35}}));
  fs.push_back(polyline(3, {c1, c2}));
  fs.push_back(polyline(4, {{445, 480}, along(a1, a2, 0.90)}));  // abuts A
  fs.push_back(polyline(5, {{75, 170}, along(c1, c2, 0.10)}));   // abuts C
  fs.push_back(polyline(6, {{330, 45}, {380, 100}, {460, 115}}));
  fs.push_back(polyline(7, {{230, 470}, {320, 415}}));
  ex.truth_px.domain = Domain::rectangle(0, 0, 500, 500);
  ex.render.width = 500;
  ex.render.height = 500;
  ex.render.seed = 2021;
  ex.region = ImageRegion{};  // the whole image
  ex.pixel_size = 2e-4;
  return ex;
}

ExampleImage example_disc_map() {
  ExampleImage ex;
  ex.name = "case2_disc";
  ex.description =
      "Case 2 (Brazilian disc): a map of two crossing fracture sets and abutting traces, kept "
      "inside a disc of radius 250 px centred in a 560 x 560 px image; 0.2 mm per pixel (disc "
      "diameter 100 mm)";
  auto& fs = ex.truth_px.fractures;
  std::int64_t id = 1;
  // Set 1: three long fractures dipping about 60 degrees (image y down), crossing the disc.
  fs.push_back(polyline(id++, {{60, 470}, {330, 20}}, 1));
  fs.push_back(polyline(id++, {{200, 545}, {480, 70}}, 1));
  fs.push_back(polyline(id++, {{330, 540}, {545, 190}}, 1));
  // Set 2: two long fractures at about 150 degrees crossing set 1.
  fs.push_back(polyline(id++, {{15, 170}, {545, 420}}, 2));
  fs.push_back(polyline(id++, {{20, 350}, {300, 500}}, 2));
  // Shorter traces abutting set-1 fractures (T nodes) and one isolated trace.
  const Vec2 on1 = along({200, 545}, {480, 70}, 0.62);
  fs.push_back(polyline(id++, {{430, 330}, on1}, 2));
  const Vec2 on2 = along({60, 470}, {330, 20}, 0.40);
  fs.push_back(polyline(id++, {{120, 250}, on2}, 2));
  fs.push_back(polyline(id++, {{275, 150}, {335, 185}, along({200, 545}, {480, 70}, 0.70)}, 3));
  ex.truth_px.domain = Domain::rectangle(0, 0, 560, 560);
  ex.render.width = 560;
  ex.render.height = 560;
  ex.render.seed = 13;
  ex.render.illumination = 40.0;
  ex.region = ImageRegion::disc(280, 280, 250);
  ex.pixel_size = 2e-4;
  return ex;
}

FractureSet example_truth_model(const ExampleImage& ex) {
  const int w = ex.render.width, h = ex.render.height;
  ImageScale scale;
  scale.pixel_size = ex.pixel_size;
  const PixelToModel map = pixel_to_model(ex.region, scale, w, h);
  const Domain px = ex.region.pixel_domain(w, h);
  FractureSet out;
  out.domain = model_domain(ex.region, map, w, h);
  std::int64_t next = 1000;
  for (const Fracture& f : ex.truth_px.fractures)
    for (Fracture piece : clip_fracture(f, px, next)) {
      for (Vec2& p : piece.points) p = map(p);
      out.fractures.push_back(std::move(piece));
    }
  return out;
}

std::vector<std::string> write_example_images(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(fmt::format("{}: cannot create the directory ({})", dir, ec.message()));
  std::vector<std::string> written;
  for (const ExampleImage& ex : {example_crossed_fractures(), example_disc_map()}) {
    const std::string stem = (std::filesystem::path(dir) / ex.name).string();
    write_png(render_fracture_image(ex.truth_px, ex.render), stem + ".png");
    write_fractures(ex.truth_px, stem + "_truth_px.csv");
    write_fractures(example_truth_model(ex), stem + "_truth.json");
    for (const char* suffix : {".png", "_truth_px.csv", "_truth.json"})
      written.push_back(ex.name + suffix);
  }
  return written;
}

}  // namespace demdfn
