// Round trips through the whole image pipeline on synthetic images with ground truth: a known
// DFN is rendered (varying widths, blur, noise), extracted again and compared: total length,
// every true fracture matched by one trace (Hausdorff distance), no spurious traces, X and Y
// junctions at the right places, clipping at a disc. The stage pictures are kept in
// DEMDFN_TEST_OUTPUT/imaging/ for inspection.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "dfn/clip.hpp"
#include "dfn/fracture_io.hpp"
#include "dfn/topology.hpp"
#include "imaging/image_outputs.hpp"
#include "imaging/image_pipeline.hpp"
#include "imaging/image_reader.hpp"
#include "imaging/synthetic_image.hpp"
#include "imaging_test_support.hpp"

namespace demdfn {
namespace {

using imaging_test::directed_hausdorff;
using imaging_test::hausdorff;
using imaging_test::Polyline;

struct RoundTrip {
  ExampleImage example;
  Raster image;
  ImageDfnResult result;
  std::vector<Polyline> truth;  // clipped to the region, pixel coordinates
  double truth_length = 0.0, extracted_length = 0.0;
};

RoundTrip round_trip(const ExampleImage& ex, ImagePipelineOptions o, const std::string& name) {
  RoundTrip rt;
  rt.example = ex;
  rt.image = render_fracture_image(ex.truth_px, ex.render);
  o.region = ex.region;
  o.scale.pixel_size = ex.pixel_size;
  rt.result = extract_fractures(rt.image, o);
  write_image_dfn_outputs(rt.image, rt.result, o, imaging_test::output_dir(name));
  const Domain px = ex.region.pixel_domain(ex.render.width, ex.render.height);
  std::int64_t next = 1000;
  for (const Fracture& f : ex.truth_px.fractures)
    for (const Fracture& piece : clip_fracture(f, px, next)) {
      rt.truth.push_back(piece.points);
      rt.truth_length += piece.length();
    }
  for (const Polyline& t : rt.result.traces_px) rt.extracted_length += imaging_test::length(t);
  return rt;
}

// Every true fracture matched by one trace within `tol` px, every trace within `tol` px of
// the truth, the same number of each, total length within 5 %.
void expect_matches_truth(const RoundTrip& rt, double tol) {
  const auto& traces = rt.result.traces_px;
  EXPECT_EQ(traces.size(), rt.truth.size());
  EXPECT_NEAR(rt.extracted_length / rt.truth_length, 1.0, 0.05)
      << "extracted " << rt.extracted_length << " px, true " << rt.truth_length << " px";
  for (std::size_t i = 0; i < rt.truth.size(); ++i) {
    double best = 1e300;
    for (const Polyline& t : traces) best = std::min(best, hausdorff(rt.truth[i], t));
    EXPECT_LE(best, tol) << "true fracture " << i << " (length "
                         << imaging_test::length(rt.truth[i]) << " px) has no trace within " << tol
                         << " px";
  }
  for (std::size_t k = 0; k < traces.size(); ++k)
    EXPECT_LE(directed_hausdorff(traces[k], rt.truth), tol)
        << "trace " << k << " (length " << imaging_test::length(traces[k]) << " px) is spurious";
}

// Nodes of degree 4 at the true X nodes and of degree 3 at the true Y nodes, within `tol` px,
// and no other junction.
void expect_junctions(const RoundTrip& rt, double tol) {
  FractureSet truth;
  for (const Polyline& p : rt.truth) {
    Fracture f;
    f.points = p;
    truth.fractures.push_back(f);
  }
  const Topology topo = build_topology(truth, {1e-6, std::nullopt, false});
  std::size_t x = 0, y = 0;
  for (const TopologyNode& n : topo.nodes) {
    if (n.type == NodeType::I) continue;
    const int want = n.type == NodeType::X ? 4 : 3;
    (n.type == NodeType::X ? x : y)++;
    double best = 1e300;
    for (const ImageNodeInfo& m : rt.result.report.nodes)
      if (m.degree == want) best = std::min(best, norm(m.pixel - n.position));
    EXPECT_LE(best, tol) << to_string(n.type) << " node at (" << n.position.x << ", "
                         << n.position.y << ") has no node of degree " << want << " within " << tol
                         << " px";
  }
  const auto& by_degree = rt.result.report.nodes_by_degree;
  auto count = [&](int d) { return by_degree.count(d) ? by_degree.at(d) : std::size_t{0}; };
  EXPECT_EQ(count(4), x);
  EXPECT_EQ(count(3), y);
  EXPECT_EQ(count(5) + count(6), 0u);
}

TEST(ImagingRoundTrip, CrossedFracturesCase1) {
  const RoundTrip rt = round_trip(example_crossed_fractures(), {}, "case1_crossed");
  expect_matches_truth(rt, 2.0);
  // In model units: 0.2 mm per pixel, a 100 mm x 100 mm sample at the origin.
  const FractureSet& dfn = rt.result.dfn;
  EXPECT_NEAR(dfn.total_length(), rt.extracted_length * 2e-4, 1e-9);
  ASSERT_TRUE(dfn.domain.has_value());
  EXPECT_NEAR(dfn.domain->x1, 0.1, 1e-12);
  EXPECT_NEAR(dfn.domain->y1, 0.1, 1e-12);
  const Box b = dfn.bounds();
  EXPECT_GE(b.x0, 0.0);
  EXPECT_LE(b.y1, 0.1);
  EXPECT_EQ(rt.result.report.unit, "m");
}

TEST(ImagingRoundTrip, CrossedFracturesKeepXAndYJunctions) {
  const RoundTrip rt = round_trip(example_crossed_fractures(), {}, "case1_junctions");
  expect_junctions(rt, 2.0);
  // The DFN's own topology (dfn/topology.hpp) sees the same X and Y nodes: crossing traces
  // share the X node as a vertex, abutting ones end on the through-going trace's vertex.
  const Topology topo = build_topology(rt.result.dfn, {1e-9, std::nullopt, false});
  EXPECT_EQ(topo.x_nodes, 3u);
  EXPECT_EQ(topo.y_nodes, 2u);
  EXPECT_EQ(topo.i_nodes, 12u);
}

TEST(ImagingRoundTrip, GuoHallThinningGivesTheSameNetwork) {
  ImagePipelineOptions o;
  o.thinning = ThinningMethod::guo_hall;
  const RoundTrip rt = round_trip(example_crossed_fractures(), o, "case1_guo_hall");
  expect_matches_truth(rt, 2.0);
  expect_junctions(rt, 2.0);
}

TEST(ImagingRoundTrip, DiscMapCase2IsClippedAtTheCircle) {
  ImagePipelineOptions o;
  o.binarise.background_median = 31;  // the example has uneven lighting
  const RoundTrip rt = round_trip(example_disc_map(), o, "case2_disc");
  expect_matches_truth(rt, 2.0);
  expect_junctions(rt, 2.0);
  // Traces leaving the disc end exactly on its circle; the DFN is a disc of D = 100 mm
  // centred at (D/2, D/2).
  const ImageRegion& disc = rt.example.region;
  auto ends_on_circle = [&](const std::vector<Polyline>& set) {
    std::size_t n = 0;
    for (const Polyline& t : set)
      for (const Vec2& p : {t.front(), t.back()}) {
        const double r = std::hypot(p.x - disc.cx, p.y - disc.cy);
        EXPECT_LE(r, disc.r + 1e-9);
        n += std::abs(r - disc.r) < 1e-9;
      }
    return n;
  };
  EXPECT_EQ(ends_on_circle(rt.result.traces_px), ends_on_circle(rt.truth));
  EXPECT_EQ(ends_on_circle(rt.truth), 9u);  // four fractures cross the disc, one leaves it
  const FractureSet& dfn = rt.result.dfn;
  ASSERT_TRUE(dfn.domain.has_value());
  EXPECT_EQ(dfn.domain->shape, Domain::Shape::circle);
  EXPECT_NEAR(dfn.domain->centre.x, 0.05, 1e-12);
  EXPECT_NEAR(dfn.domain->centre.y, 0.05, 1e-12);
  EXPECT_NEAR(dfn.domain->radius, 0.05, 1e-12);
  for (const Fracture& f : dfn.fractures)
    for (const Vec2& p : f.points) EXPECT_LE(norm(p - dfn.domain->centre), 0.05 + 1e-12);
  // The report accounts for the length cut off outside the disc.
  EXPECT_GT(rt.result.report.length_outside_px, 100.0);
}

TEST(ImagingRoundTrip, NoisierImageWithWiderLines) {
  ExampleImage ex = example_crossed_fractures();
  ex.render.noise_sigma = 20.0;
  ex.render.blur_sigma = 1.5;
  ex.render.line_width_min = 4.0;
  ex.render.line_width_max = 7.0;
  ex.render.seed = 99;
  ImagePipelineOptions o;
  o.binarise.smooth = 1.0;
  o.clean.min_component = 30;
  const RoundTrip rt = round_trip(ex, o, "case1_noisy");
  expect_matches_truth(rt, 2.0);
  expect_junctions(rt, 2.5);
}

TEST(ImagingRoundTrip, ExampleImagesAreReproducible) {
  const ExampleImage ex = example_disc_map();
  const Raster a = render_fracture_image(ex.truth_px, ex.render);
  const Raster b = render_fracture_image(ex.truth_px, ex.render);
  EXPECT_EQ(a.samples, b.samples);
  SyntheticImageOptions other = ex.render;
  other.seed += 1;
  EXPECT_NE(render_fracture_image(ex.truth_px, other).samples, a.samples);
  const std::vector<std::string> files = write_example_images(imaging_test::output_dir("examples"));
  EXPECT_EQ(files.size(), 6u);
}

// The example images shipped in examples/images/ are what the generator makes today. With
// DEMDFN_WRITE_EXAMPLES=DIR set, the test (re)writes them into DIR instead
// (scripts/make-example-images.sh).
TEST(ImagingExamples, ShippedImagesMatchTheGenerator) {
  if (const char* dir = std::getenv("DEMDFN_WRITE_EXAMPLES")) {
    write_example_images(dir);
    GTEST_SKIP() << "wrote the example images to " << dir;
  }
  const std::filesystem::path shipped =
      std::filesystem::path(DEMDFN_SOURCE_DIR) / "examples" / "images";
  for (const ExampleImage& ex : {example_crossed_fractures(), example_disc_map()}) {
    const std::filesystem::path png = shipped / (ex.name + ".png");
    ASSERT_TRUE(std::filesystem::exists(png)) << png;
    const Raster file = read_image(png.string());
    const Raster made = render_fracture_image(ex.truth_px, ex.render);
    EXPECT_EQ(file.samples, made.samples)
        << png << " differs from the generator: run scripts/make-example-images.sh";
    const FractureSet truth = read_fractures((shipped / (ex.name + "_truth_px.csv")).string());
    ASSERT_EQ(truth.size(), ex.truth_px.size());
    EXPECT_NEAR(truth.total_length(), ex.truth_px.total_length(), 1e-6);
  }
}

}  // namespace
}  // namespace demdfn
