// Deterministic placements and [[dfn]] entries: defaults, geometry of the double-crack
// arrangements, parsing of every kind, and located messages for bad entries.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "config/dfn_spec_file.hpp"
#include "core/error.hpp"
#include "dfn/dfn_spec.hpp"
#include "dfn/placements.hpp"
#include "dfn/segment_geometry.hpp"
#include "dfn_test_support.hpp"

namespace demdfn {
namespace {

const Domain kSample = Domain::rectangle(0, 0, 0.1, 0.1);

TEST(DfnPlacements, SingleCrackLengthDipCentre) {
  SingleCrackParams p;
  p.length = 0.03;
  p.dip_deg = 30;
  const FractureSet s = single_crack(p, kSample);
  ASSERT_EQ(s.size(), 1u);
  const Fracture& f = s.fractures[0];
  EXPECT_NEAR(f.length(), 0.03, 1e-15);
  EXPECT_NEAR(f.orientation_deg(), 30.0, 1e-9);
  EXPECT_NEAR(f.midpoint().x, 0.05, 1e-15);
  EXPECT_NEAR(f.midpoint().y, 0.05, 1e-15);
  p.length = -1;
  EXPECT_THROW(single_crack(p, kSample), Error);
}

TEST(DfnPlacements, CollinearCracksHaveTheTipGap) {
  DoubleCrackParams p;
  p.arrangement = DoubleArrangement::collinear;
  p.length = 0.02;
  p.dip_deg = 45;
  const FractureSet s = double_cracks(p, kSample);
  ASSERT_EQ(s.size(), 2u);
  const Vec2 tip1 = s.fractures[0].points[1], tip2 = s.fractures[1].points[0];
  EXPECT_NEAR(norm(tip2 - tip1), 0.2 * 0.02, 1e-15);  // default gap 0.2 L
  // on one line (up to rounding of the end points)
  EXPECT_LT(std::abs(cross(tip1 - s.fractures[0].points[0], s.fractures[1].points[1] - tip1)),
            1e-18);
  p.gap = 0.001;
  const FractureSet g = double_cracks(p, kSample);
  EXPECT_NEAR(norm(g.fractures[1].points[0] - g.fractures[0].points[1]), 0.001, 1e-15);
  EXPECT_EQ(g.fractures[1].id, 1);
}

TEST(DfnPlacements, StackedCracksAreParallelOffsetAlongTheNormal) {
  DoubleCrackParams p;
  p.arrangement = DoubleArrangement::stacked;
  p.length = 0.03;
  p.dip_deg = 0;
  const FractureSet s = double_cracks(p, kSample);
  EXPECT_NEAR(s.fractures[1].points[0].y - s.fractures[0].points[0].y, 0.2 * 0.03, 1e-15);
  EXPECT_NEAR(s.fractures[1].points[0].x, s.fractures[0].points[0].x, 1e-15);  // overlapping
  p.offset = 0.03;  // no overlap in projection: refused
  EXPECT_THROW(double_cracks(p, kSample), Error);
}

TEST(DfnPlacements, DistantCracksStayInsideTheSampleAndApart) {
  DoubleCrackParams p;
  p.arrangement = DoubleArrangement::distant;
  for (double L : {0.02, 0.03, 0.04, 0.05})
    for (double dip : {0.0, 15.0, 30.0, 45.0}) {
      p.length = L;
      p.dip_deg = dip;
      const FractureSet s = double_cracks(p, kSample);
      for (const auto& f : s.fractures)
        for (Vec2 q : f.points) EXPECT_TRUE(kSample.contains(q)) << L << " " << dip;
      const auto& a = s.fractures[0].points;
      const auto& b = s.fractures[1].points;
      EXPECT_GE(segment_distance(a[0], a[1], b[0], b[1]), 0.5 * 0.1 - 1e-12) << L << " " << dip;
    }
}

TEST(DfnSpec, ParsesEveryKind) {
  const DfnSpec single = parse_dfn_spec_string(
      "kind = \"single\"\nlength = 0.03\ndip = 15\ncentre = [0.04, 0.05]\nset = 2\n", "a.toml");
  EXPECT_EQ(single.kind, DfnSpec::Kind::single);
  EXPECT_EQ(single.single.length, 0.03);
  EXPECT_EQ(single.single.centre->x, 0.04);
  EXPECT_EQ(single.set, 2);
  const FractureSet s = build_fractures(single, kSample, 10);
  EXPECT_EQ(s.fractures[0].id, 10);
  EXPECT_EQ(s.fractures[0].set, 2);

  const DfnSpec dbl = parse_dfn_spec_string(
      "kind = \"double\"\narrangement = \"collinear\"\nlength = 0.02\ngap = 0.004\n", "a.toml");
  EXPECT_EQ(dbl.double_cracks.arrangement, DoubleArrangement::collinear);
  EXPECT_EQ(*dbl.double_cracks.gap, 0.004);
  EXPECT_EQ(build_fractures(dbl, kSample).size(), 2u);

  const DfnSpec b = parse_dfn_spec_string(R"(
kind = "baecher"
seed = 4
p21 = 50.0
length = { distribution = "lognormal", mean = 0.01, sd = 0.004 }
margin = 0.005
[[sets]]
weight = 2
orientation = { distribution = "von_mises", mean = 30, kappa = 10 }
[[sets]]
weight = 1
id = 7
orientation = { distribution = "uniform", min = 80, max = 100 }
length = 0.02
)",
                                          "b.toml");
  EXPECT_EQ(b.kind, DfnSpec::Kind::baecher);
  EXPECT_EQ(b.baecher.stop, BaecherParams::Stop::p21);
  EXPECT_EQ(b.baecher.seed, 4u);
  ASSERT_EQ(b.baecher.sets.size(), 2u);
  EXPECT_EQ(b.baecher.sets[1].id, 7);
  EXPECT_EQ(b.baecher.sets[1].length->value, 0.02);
  EXPECT_EQ(b.baecher.length.kind, LengthDistribution::Kind::lognormal);
  const FractureSet bs = build_fractures(b, kSample);
  double len = 0;
  for (const auto& f : bs.fractures) len += f.length();
  EXPECT_GE(len / kSample.area(), 50.0 - 1e-9);

  const DfnSpec list = parse_dfn_spec_string(
      "kind = \"list\"\nsegments = [[0, 0, 1, 1], [0.05, -1, 0.05, 1], [2, 2, 3, 3]]\nclip = "
      "true\n",
      "l.toml");
  const FractureSet ls = build_fractures(list, kSample);
  ASSERT_EQ(ls.size(), 2u);  // the third lies outside the sample
  EXPECT_NEAR(ls.fractures[0].length(), 0.1 * std::sqrt(2.0), 1e-15);  // clipped to the sample
  EXPECT_NEAR(ls.fractures[1].length(), 0.1, 1e-15);
}

TEST(DfnSpec, FileEntriesResolvePathsAndTransform) {
  std::filesystem::create_directories(test::output_dir() + "/spec");
  std::ofstream(test::output_dir() + "/spec/traces.txt") << "0 0 10 0\n0 0 0 5\n";
  const std::string path = test::output_dir() + "/spec/dfn.toml";
  std::ofstream(path) << "[domain]\nrectangle = [0, 0, 4, 4]\n\n[[dfn]]\nkind = \"file\"\n"
                         "path = \"traces.txt\"\nfit = [4, 4]\naperture = 1e-4\n\n"
                         "[[dfn]]\nkind = \"single\"\nlength = 1\n";
  const DfnSpecFile file = parse_dfn_spec_file(path);
  ASSERT_TRUE(file.domain.has_value());
  ASSERT_EQ(file.entries.size(), 2u);
  const FractureSet s = build_fractures(file.entries, *file.domain);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_DOUBLE_EQ(s.fractures[0].length(), 4.0);
  EXPECT_EQ(s.fractures[1].aperture, 1e-4);
  EXPECT_EQ(s.fractures[2].id, 2);  // ids continue across entries
}

// flip_y: auto (the default) mirrors a FracPaQ file (image coordinates, y down) and keeps a
// GeoJSON map (y up); yes and no force it; true and false as before.
TEST(DfnSpec, FileEntriesFlipImageLikeFilesByDefault) {
  const std::string dir = test::output_dir() + "/spec_flip";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/t.txt") << "0 0 10 0\n0 0 0 5\n";
  std::ofstream(dir + "/t.geojson")
      << R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},
        "geometry": {"type": "LineString", "coordinates": [[0, 0], [10, 0]]}},
        {"type": "Feature", "properties": {},
        "geometry": {"type": "LineString", "coordinates": [[0, 0], [0, 5]]}}]})";
  auto first_point = [&](const std::string& file, const std::string& flip) {
    const std::string toml = "kind = \"file\"\npath = \"" + file + "\"\n" +
                             (flip.empty() ? "" : "flip_y = " + flip + "\n");
    return build_fractures(parse_dfn_spec_string(toml, dir + "/cfg.toml"), kSample)
        .fractures[0]
        .points[0];
  };
  EXPECT_EQ(first_point("t.txt", ""), (Vec2{0, 5}));  // mirrored within its box [0, 5]
  EXPECT_EQ(first_point("t.txt", "\"auto\""), (Vec2{0, 5}));
  EXPECT_EQ(first_point("t.txt", "\"no\""), (Vec2{0, 0}));
  EXPECT_EQ(first_point("t.txt", "false"), (Vec2{0, 0}));
  EXPECT_EQ(first_point("t.geojson", ""), (Vec2{0, 0}));
  EXPECT_EQ(first_point("t.geojson", "\"yes\""), (Vec2{0, 5}));
  EXPECT_EQ(first_point("t.geojson", "true"), (Vec2{0, 5}));
  try {
    parse_dfn_spec_string("kind = \"file\"\npath = \"t.txt\"\nflip_y = \"up\"\n",
                          dir + "/cfg.toml");
    ADD_FAILURE() << "flip_y = \"up\" accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cfg.toml:3:10: dfn[0].flip_y: flip-y 'up'"),
              std::string::npos)
        << e.what();
  }
}

void expect_error(const std::string& toml, const std::string& fragment) {
  try {
    parse_dfn_spec_string(toml, "cfg.toml");
    ADD_FAILURE() << "accepted: " << toml;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
        << "message: " << e.what() << "\nexpected: " << fragment;
  }
}

TEST(DfnSpec, BadEntriesNameFileLineKeyAndRule) {
  expect_error("kind = \"single\"\nlength = 0.03\nlenght = 2\n",
               "cfg.toml:3:1: dfn[0].lenght: unknown key (did you mean 'length'?)");
  expect_error("kind = \"single\"\nlength = \"long\"\n",
               "cfg.toml:2:10: dfn[0].length: expected a number, got \"long\"");
  expect_error("kind = \"single\"\nlength = -1\n",
               "cfg.toml:2:10: dfn[0].length: expected a positive number (m), got -1");
  expect_error("kind = \"single\"\n", "cfg.toml:1:1: dfn[0].length: missing required key");
  expect_error("kind = \"triple\"\n",
               "cfg.toml:1:8: dfn[0].kind: expected one of \"single\", \"double\", \"baecher\", "
               "\"file\", \"list\", \"image\", got \"triple\"");
  expect_error("kind = \"double\"\narrangement = \"stacked\"\nlength = 1\ngap = 0.1\n",
               "cfg.toml:4:1: dfn[0].gap: applies to arrangement = \"collinear\" only");
  expect_error("kind = \"baecher\"\ncount = 5\np21 = 3\nlength = 1\n",
               "give exactly one of count, intensity, p20, p21 (found 2)");
  expect_error(
      "kind = \"baecher\"\ncount = 5\nlength = { distribution = \"uniform\", min = 2, max = 1 }\n",
      "max = 1 must be finite and >= min = 2");
  expect_error(
      "kind = \"baecher\"\ncount = 5\nlength = 1\norientation = { distribution = \"von_mises\", "
      "mean = 0 }\n",
      "dfn[0].orientation.kappa: missing required key");
  expect_error("kind = \"file\"\n", "dfn[0].path: missing required key");
  expect_error("kind = \"list\"\nsegments = [[0, 0, 1]]\n", "each segment is [x1, y1, x2, y2]");
  expect_error("kind = \"single\"\nlength = 1\ncentre = [1, 2, 3]\n",
               "dfn[0].centre: expected an array of 2 numbers");
  expect_error("kind = = 3", "cfg.toml:1:8: invalid TOML");
}

TEST(DfnSpec, SpecFilesNeedEntriesAndAValidDomain) {
  EXPECT_THROW(parse_dfn_spec_document("[domain]\nrectangle = [0, 0, 1, 1]\n", "s.toml"), Error);
  try {
    parse_dfn_spec_document(
        "[domain]\nrectangle = [0, 0, -1, 1]\n[[dfn]]\nkind = \"single\"\nlength = 1\n", "s.toml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.toml:2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("is empty"), std::string::npos) << e.what();
  }
  EXPECT_THROW(
      parse_dfn_spec_document("[domain]\ncircle = [0, 0, 1]\nsquare = 2\n[[dfn]]\n", "s.toml"),
      Error);
}

}  // namespace
}  // namespace demdfn
