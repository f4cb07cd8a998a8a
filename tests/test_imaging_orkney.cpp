// The image pipeline on real data: FracPaQ's Orkney outcrop photograph (Orkney1a.jpg) and the
// binary fracture map made from it (Orkney1aBinary.tif, WhiteIsZero), read from
// ../shared/data/fracpaq beside the source tree (the tests skip when it is absent). Checked:
// the fracture pixels are the foreground, the DFN's total length is accounted for by the
// skeleton, and the main fractures seen in the photograph are found. The stage pictures are
// written to DEMDFN_TEST_OUTPUT/imaging/orkney_*/ for inspection.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "imaging/image_outputs.hpp"
#include "imaging/image_pipeline.hpp"
#include "imaging/image_reader.hpp"
#include "imaging/pipeline_presets.hpp"
#include "imaging_test_support.hpp"

namespace demdfn {
namespace {

using imaging_test::distance_to;
using imaging_test::length;
using imaging_test::Polyline;
using imaging_test::sample;

// The main fractures of the photograph, traced by eye on it (pixel coordinates, y down): the
// long NW-SE fracture across the upper half, the NE-SW one on the left, the two legs of the
// inverted V in the lower middle, the NW-SE one on the right and the short one that meets it
// from the north-east.
const std::vector<Polyline> kMainFractures = {
    {{185, 12}, {268, 135}, {392, 300}},
    {{95, 175}, {22, 315}},
    {{270, 272}, {202, 472}},
    {{268, 305}, {340, 415}, {405, 500}},
    {{390, 125}, {430, 180}, {510, 285}},
    {{430, 180}, {455, 118}},
};

struct Extraction {
  Raster image;
  ImageDfnResult result;
};

Extraction run(const std::string& path, const ImagePipelineOptions& o, const std::string& name) {
  Extraction r;
  r.image = read_image(path);
  r.result = extract_fractures(r.image, o);
  write_image_dfn_outputs(r.image, r.result, o, imaging_test::output_dir(name));
  return r;
}

// The DFN's total length against the skeleton's: what the skeleton had, less the spurs, the
// short traces dropped and the parts outside the region, plus the bridged gaps and end
// extensions. Douglas-Peucker replaces pixel paths by chords, which are never longer and, for
// a digital straight line at angle t to the pixel grid, shorter by the factor
// 1 / (cos t + (sqrt 2 - 1) sin t) (down to 0.92; 0.95 on average over directions); rough
// natural traces lose a little more, and merged junctions drop the few pixels between them.
// So the DFN must be 90 % to 101 % of the accounted skeleton length.
void expect_length_accounted(const ImageReport& r) {
  const double accounted = r.skeleton_length_px - r.graph.spur_length + r.graph.bridge_length +
                           r.refinement.end_extension - r.length_too_short_px - r.length_outside_px;
  const double ratio = r.total_length_px / accounted;
  EXPECT_GE(ratio, 0.90) << "DFN " << r.total_length_px << " px, accounted skeleton " << accounted;
  EXPECT_LE(ratio, 1.01) << "DFN " << r.total_length_px << " px, accounted skeleton " << accounted;
  ::testing::Test::RecordProperty("total_length_px", std::to_string(r.total_length_px));
  ::testing::Test::RecordProperty("skeleton_length_px", std::to_string(r.skeleton_length_px));
  ::testing::Test::RecordProperty("accounted_ratio", std::to_string(ratio));
}

// Fraction of the main fracture's length within `tol` px of a trace at least `min_trace` long.
double coverage(const Polyline& main, const std::vector<Polyline>& traces, double tol,
                double min_trace) {
  std::vector<Polyline> long_traces;
  for (const Polyline& t : traces)
    if (length(t) >= min_trace) long_traces.push_back(t);
  const std::vector<Vec2> pts = sample(main, 1.0);
  std::size_t near = 0;
  for (const Vec2& p : pts) near += distance_to(p, long_traces) <= tol;
  return static_cast<double>(near) / static_cast<double>(pts.size());
}

// Fraction of a trace's length within `tol` px of the target polylines.
double on_target(const Polyline& trace, const std::vector<Polyline>& target, double tol) {
  const std::vector<Vec2> pts = sample(trace, 1.0);
  std::size_t near = 0;
  for (const Vec2& p : pts) near += distance_to(p, target) <= tol;
  return static_cast<double>(near) / static_cast<double>(pts.size());
}

std::vector<Polyline> longest(std::vector<Polyline> traces, std::size_t n) {
  std::sort(traces.begin(), traces.end(),
            [](const Polyline& a, const Polyline& b) { return length(a) > length(b); });
  traces.resize(std::min(n, traces.size()));
  return traces;
}

void expect_main_fractures_found(const std::vector<Polyline>& traces, double min_coverage) {
  for (std::size_t i = 0; i < kMainFractures.size(); ++i) {
    const double c = coverage(kMainFractures[i], traces, 6.0, 30.0);
    EXPECT_GE(c, min_coverage) << "main fracture " << i << " covered over " << c;
    ::testing::Test::RecordProperty("main_fracture_" + std::to_string(i) + "_coverage",
                                    std::to_string(c));
  }
  // The five longest traces follow main fractures.
  for (const Polyline& t : longest(traces, 5))
    EXPECT_GE(on_target(t, kMainFractures, 8.0), 0.8)
        << "a long trace (" << length(t) << " px) from (" << t.front().x << ", " << t.front().y
        << ") is not on a main fracture";
}

TEST(ImagingOrkney, BinaryMap) {
  const std::string tif = imaging_test::fracpaq_file("Orkney1aBinary.tif");
  if (tif.empty()) GTEST_SKIP() << "../shared/data/fracpaq/Orkney1aBinary.tif is not available";
  const Extraction r = run(tif, preset_options(ImageKind::binary_map), "orkney_binary");
  const ImageReport& rep = r.result.report;
  // WhiteIsZero read correctly: the fracture pixels (5.5 %) are the foreground.
  EXPECT_TRUE(rep.white_is_zero);
  EXPECT_NEAR(rep.foreground_fraction, 0.0551, 0.0005);
  expect_length_accounted(rep);
  expect_main_fractures_found(r.result.traces_px, 0.8);
}

TEST(ImagingOrkney, Photograph) {
  const std::string jpg = imaging_test::fracpaq_file("Orkney1a.jpg");
  const std::string tif = imaging_test::fracpaq_file("Orkney1aBinary.tif");
  if (jpg.empty() || tif.empty())
    GTEST_SKIP() << "../shared/data/fracpaq/Orkney1a* is not available";
  const Extraction r = run(jpg, preset_options(ImageKind::outcrop_photo), "orkney_photo");
  const ImageReport& rep = r.result.report;
  EXPECT_EQ(rep.channels, 3);
  EXPECT_GT(rep.cleaned_fraction, 0.03);
  EXPECT_LT(rep.cleaned_fraction, 0.08);
  expect_length_accounted(rep);
  expect_main_fractures_found(r.result.traces_px, 0.7);
  // FracPaQ's own binary map of the same photograph: the longest traces found in the
  // photograph lie on its fracture pixels.
  const Raster reference = read_image(tif);
  std::vector<Polyline> reference_pixels;
  for (int y = 0; y < reference.height; ++y)
    for (int x = 0; x < reference.width; ++x)
      if (reference.sample(x, y, 0) == 0) reference_pixels.push_back({{x + 0.5, y + 0.5}});
  for (const Polyline& t : longest(r.result.traces_px, 5))
    EXPECT_GE(on_target(t, reference_pixels, 4.0), 0.8) << "trace of " << length(t) << " px";
}

}  // namespace
}  // namespace demdfn
