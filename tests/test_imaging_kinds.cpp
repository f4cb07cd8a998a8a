// The image presets on the kinds of picture they are named for: generated thin-section
// micrographs and drone orthomosaics with known cracks (imaging/synthetic_textures.hpp), and
// FracPaQ's small Macduff outcrop photograph (263 x 258 px) beside its binary map
// (../shared/data/fracpaq; skipped when absent). Checked: each known crack is found along most
// of its length, the traces lie on cracks (not on grain boundaries, dark grains, water or
// shadows), no node has more than four traces (no "spiders"), and the presets scale with the
// image. The stage pictures are written to DEMDFN_TEST_OUTPUT/imaging/kinds_*/ to look at.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "imaging/image_outputs.hpp"
#include "imaging/image_pipeline.hpp"
#include "imaging/image_reader.hpp"
#include "imaging/pipeline_presets.hpp"
#include "imaging/synthetic_textures.hpp"
#include "imaging_test_support.hpp"

namespace demdfn {
namespace {

using imaging_test::distance_to;
using imaging_test::length;
using imaging_test::Polyline;
using imaging_test::sample;

std::vector<Polyline> polylines(const FractureSet& s) {
  std::vector<Polyline> out;
  for (const Fracture& f : s.fractures) out.push_back(f.points);
  return out;
}

// Fraction of `a`'s length within `tol` px of `b`.
double fraction_near(const std::vector<Polyline>& a, const std::vector<Polyline>& b, double tol) {
  std::size_t near = 0, all = 0;
  for (const Polyline& p : a)
    for (const Vec2& q : sample(p, 1.0)) {
      near += distance_to(q, b) <= tol;
      ++all;
    }
  return all ? static_cast<double>(near) / static_cast<double>(all) : 0.0;
}

int largest_degree(const ImageReport& r) {
  return r.nodes_by_degree.empty() ? 0 : r.nodes_by_degree.rbegin()->first;
}

// The crossing points of the straight known cracks.
std::vector<Vec2> crossings(const FractureSet& cracks) {
  std::vector<Vec2> out;
  for (std::size_t a = 0; a < cracks.size(); ++a)
    for (std::size_t b = a + 1; b < cracks.size(); ++b) {
      const Vec2 p = cracks.fractures[a].points[0], r = cracks.fractures[a].points[1] - p;
      const Vec2 q = cracks.fractures[b].points[0], u = cracks.fractures[b].points[1] - q;
      const double den = r.x * u.y - r.y * u.x;
      if (std::abs(den) < 1e-12) continue;
      const double t = ((q.x - p.x) * u.y - (q.y - p.y) * u.x) / den;
      const double v = ((q.x - p.x) * r.y - (q.y - p.y) * r.x) / den;
      if (t > 0 && t < 1 && v > 0 && v < 1) out.push_back(p + t * r);
    }
  return out;
}

// Fraction of the known crossings with a junction (degree >= 3) of the result within `tol`.
double crossings_found(const ImageDfnResult& r, const FractureSet& cracks, double tol) {
  const std::vector<Vec2> truth = crossings(cracks);
  std::size_t found = 0;
  for (const Vec2& c : truth)
    for (const ImageNodeInfo& n : r.report.nodes)
      if (n.degree >= 3 && norm(n.pixel - c) <= tol) {
        ++found;
        break;
      }
  return truth.empty() ? 1.0 : static_cast<double>(found) / static_cast<double>(truth.size());
}

struct Scores {
  double recall = 0;     // of the known cracks' length, found within tol
  double precision = 0;  // of the traces' length, on a known crack within tol
  std::size_t traces = 0;
  int degree = 0;
};

Scores score(const ImageDfnResult& r, const FractureSet& cracks, double tol) {
  Scores s;
  const std::vector<Polyline> truth = polylines(cracks);
  s.recall = fraction_near(truth, r.traces_px, tol);
  s.precision = fraction_near(r.traces_px, truth, tol);
  s.traces = r.traces_px.size();
  s.degree = largest_degree(r.report);
  for (const auto& [k, v] :
       std::vector<std::pair<std::string, double>>{{"recall", s.recall},
                                                   {"precision", s.precision},
                                                   {"traces", static_cast<double>(s.traces)},
                                                   {"largest_degree", s.degree}})
    ::testing::Test::RecordProperty(k, std::to_string(v));
  std::printf("recall %.3f precision %.3f traces %zu largest degree %d\n", s.recall, s.precision,
              s.traces, s.degree);
  return s;
}

ImageDfnResult run(const Raster& image, const ImagePipelineOptions& o, const std::string& name) {
  ImageDfnResult r = extract_fractures(image, o);
  write_image_dfn_outputs(image, r, o, imaging_test::output_dir(name));
  return r;
}

// A micrograph of 220 grains (grey 120..230, boundaries 35 levels darker, 6 % opaque grains)
// crossed by 8 cracks 1.6 px wide at 600 px, blurred and noisy: the same view drawn at 400,
// 600 and 900 px (crack width and blur scaled), three seeds. The default settings (Otsu on
// the grey) follow the grain boundaries and dark grains; the thin-section preset, scaled to
// the image, finds the cracks. Bounds: the cracks' pixels are within a width of the drawn
// line, the skeleton within another px and a half, so 3 px at 600 px (scaled, not below 3);
// measured: 94-99 % of the cracks found, 88-98 % of the traces on them (defaults: 16-19 %).
// A crossing may break both its cracks or split into two Y nodes, so 8 cracks with C
// crossings give 8 to 8 + 2 C traces; at least 60 % of the crossings have a junction (67-100
// % measured; the rest are cut by the line filter's edge term, bridged or closed again).
TEST(ImagingKinds, ThinSectionPresetFindsCracksNotGrainBoundaries) {
  for (const auto& [side, seed] :
       std::vector<std::pair<int, std::uint64_t>>{{600, 1}, {400, 2}, {900, 3}}) {
    SCOPED_TRACE(std::to_string(side) + " px, seed " + std::to_string(seed));
    const double z = side / 600.0;
    MicrographOptions mo;
    mo.width = mo.height = side;
    mo.crack_width *= z;
    mo.blur_sigma *= z;
    mo.seed = seed;
    const TexturedImage t = render_micrograph(mo);
    const double tol = std::max(3.0, 3.0 * z);
    const ImageDfnResult preset = run(t.image, preset_options(ImageKind::thin_section, side, side),
                                      "kinds_micrograph_" + std::to_string(side));
    const Scores p = score(preset, t.cracks_px, tol);
    EXPECT_GE(p.recall, 0.85);
    EXPECT_GE(p.precision, 0.85);
    EXPECT_LE(p.degree, 4);
    // A crossing may break both its cracks, or split into two Y nodes: up to two pieces more.
    const std::size_t n_crossings = crossings(t.cracks_px).size();
    EXPECT_GE(p.traces, 8u);
    EXPECT_LE(p.traces, 8u + 2 * n_crossings);
    const double x_found = crossings_found(preset, t.cracks_px, 2 * tol);
    std::printf("%zu crossings, %.3f with a junction\n", n_crossings, x_found);
    EXPECT_GE(x_found, 0.6);
    EXPECT_LE(p.traces, 9u + 2 * crossings(t.cracks_px).size());
    const ImageDfnResult plain =
        run(t.image, ImagePipelineOptions{}, "kinds_micrograph_default_" + std::to_string(side));
    const Scores d = score(plain, t.cracks_px, tol);
    EXPECT_LT(d.precision, 0.6) << "the defaults were expected to follow the grain boundaries";
    EXPECT_GT(p.precision, d.precision + 0.3);
  }
}

// An orthomosaic (640 x 480 and 1280 x 960 px) of unevenly lit rock with a pool of water, a
// shadow band, vegetation specks and 9 fractures 2 to 3.5 px wide (at 640 px). The drone
// preset's line filter ignores what is wide (water, shadow: edges only, suppressed) or round
// (specks): its traces lie on fractures (measured 99.8-100 %), while the defaults trace a line
// through the pool and one along the shadow (87 % on fractures).
TEST(ImagingKinds, DronePresetTracesFracturesNotWater) {
  for (const int scale : {1, 2}) {
    SCOPED_TRACE("scale " + std::to_string(scale));
    OrthomosaicOptions oo;
    oo.width = 640 * scale;
    oo.height = 480 * scale;
    oo.fracture_width_min *= scale;
    oo.fracture_width_max *= scale;
    oo.seed = 5;
    TexturedImage t = render_orthomosaic(oo);
    const ImageDfnResult preset =
        run(t.image, preset_options(ImageKind::drone_orthomosaic, oo.width, oo.height),
            "kinds_orthomosaic_" + std::to_string(scale));
    const Scores p = score(preset, t.cracks_px, 3.0 * scale);
    EXPECT_GE(p.recall, 0.9);
    EXPECT_GE(p.precision, 0.95);
    EXPECT_LE(p.degree, 4);
    const double x_found = crossings_found(preset, t.cracks_px, 6.0 * scale);
    std::printf("%zu crossings, %.3f with a junction\n", crossings(t.cracks_px).size(), x_found);
    EXPECT_GE(x_found, 0.6);
    EXPECT_LE(p.traces, 9u + 2 * crossings(t.cracks_px).size());
    const ImageDfnResult plain =
        run(t.image, ImagePipelineOptions{}, "kinds_orthomosaic_default_" + std::to_string(scale));
    const Scores d = score(plain, t.cracks_px, 3.0 * scale);
    // The defaults trace a line through the pool and one along the shadow band.
    EXPECT_LT(d.precision, 0.92) << "the defaults were expected to trace the water and shadow";
  }
}

// Lengths scale with the shorter side, areas with its square, kernels stay odd; at 512 px
// the presets are the settings tuned on the Orkney photograph.
TEST(ImagingKinds, PresetsScaleWithTheImage) {
  const ImagePipelineOptions a = preset_options(ImageKind::outcrop_photo, 512, 700);
  const ImagePipelineOptions b = preset_options(ImageKind::outcrop_photo, 2048, 1024);
  EXPECT_EQ(a.binarise.background_median, 41);
  EXPECT_EQ(b.binarise.background_median, 83);  // 82, made odd
  EXPECT_DOUBLE_EQ(b.binarise.smooth, 2 * a.binarise.smooth);
  EXPECT_DOUBLE_EQ(b.graph.spur, 2 * a.graph.spur);
  EXPECT_DOUBLE_EQ(b.min_length, 2 * a.min_length);
  EXPECT_EQ(b.clean.min_component, 4 * a.clean.min_component);
  for (const ImageKind k : {ImageKind::outcrop_photo, ImageKind::drone_orthomosaic,
                            ImageKind::thin_section, ImageKind::binary_map})
    for (const int side : {64, 263, 512, 1000, 4000}) {
      const ImagePipelineOptions o = preset_options(k, side, side);
      EXPECT_NO_THROW(o.validate()) << to_string(k) << " at " << side << " px";
      EXPECT_TRUE(o.binarise.background_median == 0 || o.binarise.background_median % 2 == 1);
      EXPECT_EQ(parse_image_kind(to_string(k)), k);
    }
  EXPECT_THROW(parse_image_kind("selfie"), Error);
}

// FracPaQ's Macduff photograph (263 x 258 px) and its binary map (256 x 256 px, the same view
// resampled). The outcrop preset, tuned at 512 px, found 2 traces here before it scaled; the
// thin-section preset's line filter follows the thin dark cracks of this photograph. The long
// traces found must lie on the binary map's fracture pixels (scaled to the photograph).
TEST(ImagingKinds, MacduffPhotographAgainstItsBinaryMap) {
  const std::string jpg = imaging_test::fracpaq_file("MacduffColourCropped.jpg");
  const std::string tif = imaging_test::fracpaq_file("MacduffBinary.tif");
  if (jpg.empty() || tif.empty())
    GTEST_SKIP() << "../shared/data/fracpaq/Macduff* is not available";
  const Raster photo = read_image(jpg);
  const Raster map = read_image(tif);
  std::vector<Polyline> map_pixels;
  const double sx = static_cast<double>(photo.width) / map.width;
  const double sy = static_cast<double>(photo.height) / map.height;
  const ImageDfnResult bin = run(map, preset_options(ImageKind::binary_map, map.width, map.height),
                                 "kinds_macduff_binary");
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x)
      if (map.sample(x, y, 0) == 0)  // black after WhiteIsZero is read: fracture
        map_pixels.push_back({{(x + 0.5) * sx, (y + 0.5) * sy}});
  for (const ImageKind k : {ImageKind::outcrop_photo, ImageKind::thin_section}) {
    SCOPED_TRACE(to_string(k));
    const ImageDfnResult r = run(photo, preset_options(k, photo.width, photo.height),
                                 std::string("kinds_macduff_") + to_string(k));
    std::vector<Polyline> long_traces;
    for (const Polyline& p : r.traces_px)
      if (length(p) >= 30.0) long_traces.push_back(p);
    const double on_map = fraction_near(long_traces, map_pixels, 3.0);
    ::testing::Test::RecordProperty(std::string(to_string(k)) + "_on_map", std::to_string(on_map));
    ::testing::Test::RecordProperty(std::string(to_string(k)) + "_traces",
                                    std::to_string(r.traces_px.size()));
    std::printf("%s: %zu traces, %zu >= 30 px, %.3f on the map, largest degree %d\n", to_string(k),
                r.traces_px.size(), long_traces.size(), on_map, largest_degree(r.report));
    EXPECT_GE(long_traces.size(), 5u);
    EXPECT_GE(on_map, 0.7);
    EXPECT_LE(largest_degree(r.report), 4);
  }
}

}  // namespace
}  // namespace demdfn
