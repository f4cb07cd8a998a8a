// Fracture file formats: exact CSV and JSON round trips, GeoJSON, VTP, FracPaQ parsing rules
// (line endings, separators), located error messages, skip_invalid, and coordinate
// transforms.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "core/error.hpp"
#include "dfn/fracture_io.hpp"
#include "dfn/transform.hpp"
#include "dfn_test_support.hpp"

namespace demdfn {
namespace {

void expect_same(const FractureSet& a, const FractureSet& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    const Fracture &x = a.fractures[k], &y = b.fractures[k];
    EXPECT_EQ(x.id, y.id) << k;
    EXPECT_EQ(x.set, y.set) << k;
    EXPECT_EQ(x.aperture, y.aperture) << k;
    EXPECT_EQ(x.name, y.name) << k;
    ASSERT_EQ(x.points.size(), y.points.size()) << k;
    for (std::size_t p = 0; p < x.points.size(); ++p) {
      // bitwise equality (also tells -0.0 from 0.0)
      EXPECT_EQ(std::signbit(x.points[p].x), std::signbit(y.points[p].x));
      EXPECT_EQ(x.points[p].x, y.points[p].x) << k << " " << p;
      EXPECT_EQ(x.points[p].y, y.points[p].y) << k << " " << p;
    }
  }
}

FractureSet tricky_set(std::uint64_t seed, int n) {
  Rng rng(seed);
  FractureSet s;
  const double specials[] = {0.1,
                             1.0 / 3.0,
                             -0.0,
                             1e-300,
                             123456789.12345679,
                             -2.5e17,
                             std::numeric_limits<double>::denorm_min(),
                             5e-324 * 7};
  for (int k = 0; k < n; ++k) {
    Fracture f;
    f.id = k * 3 - 7;
    f.set = k % 4;
    const int pts = 2 + k % 3;
    for (int p = 0; p < pts; ++p) {
      const double u = rng.uniform(-1e3, 1e3) * std::pow(10.0, std::floor(rng.uniform(-8, 8)));
      f.points.push_back({u, k < 8 && p == 0 ? specials[k] : rng.normal()});
    }
    s.fractures.push_back(f);
  }
  return s;
}

ImportReport report;

FractureSet parse(std::string_view text, FractureFormat f, const ImportOptions& o = {}) {
  return parse_fractures(text, f, "test.txt", o, &report);
}

TEST(DfnIo, CsvRoundTripIsExact) {
  const FractureSet a = tricky_set(1, 300);
  const std::string csv = format_csv(a);
  const FractureSet b = parse(csv, FractureFormat::csv);
  EXPECT_TRUE(report.header);
  expect_same(a, b);
  EXPECT_EQ(format_csv(b), csv);  // text -> set -> text is the identity
}

TEST(DfnIo, CsvWithoutHeaderAndOptionalColumns) {
  const FractureSet four = parse("0,0,1,1\n2,2,3,3\n", FractureFormat::csv);
  ASSERT_EQ(four.size(), 2u);
  EXPECT_EQ(four.fractures[1].id, 1);
  EXPECT_EQ(four.fractures[1].set, 0);
  const FractureSet five = parse("0,0,1,1,4\n", FractureFormat::csv);
  EXPECT_EQ(five.fractures[0].set, 4);
  // Rows sharing an id continue a polyline.
  const FractureSet six = parse("0,0,1,0,2,10\n1,0,1,1,2,10\n5,5,6,6,1,11\n", FractureFormat::csv);
  ASSERT_EQ(six.size(), 2u);
  EXPECT_EQ(six.fractures[0].points.size(), 3u);
  EXPECT_EQ(six.fractures[0].id, 10);
  EXPECT_EQ(six.fractures[1].set, 1);
  // Named columns in any order, with apertures, comments and CRLF.
  const FractureSet named = parse(
      "# traces\r\nid, y1, x1, y2, x2, aperture\r\n3, 0, 1, 2, 3, 0.001\r\n\r\n4, 1, 1, 1, 9,\r\n",
      FractureFormat::csv);
  ASSERT_EQ(named.size(), 2u);
  EXPECT_EQ(named.fractures[0].points[0].x, 1.0);
  EXPECT_EQ(named.fractures[0].points[1].x, 3.0);
  EXPECT_EQ(named.fractures[0].aperture, 0.001);
  EXPECT_FALSE(named.fractures[1].aperture.has_value());
}

void expect_error(std::string_view text, FractureFormat f, const std::string& fragment) {
  try {
    parse(text, f);
    ADD_FAILURE() << "no error for: " << text;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
        << "message: " << e.what() << "\nexpected to contain: " << fragment;
  }
}

TEST(DfnIo, CsvErrorsNameLineColumnAndExpectation) {
  expect_error("0,0,1,1\n0,zero,1,1\n", FractureFormat::csv,
               "test.txt: line 2, column 3: expected a number for y1, found 'zero'");
  expect_error("0,0,1,1\n0,0,1\n", FractureFormat::csv, "line 2, column 6: expected 4 fields");
  expect_error("x1,y1,x2,y2,colour\n", FractureFormat::csv,
               "line 1, column 13: unknown column 'colour'");
  expect_error("x1,y1,x2\n", FractureFormat::csv, "the header has no y2 column");
  expect_error("0,0,1,1,0,1.5\n", FractureFormat::csv,
               "column 11: expected an integer fracture id");
  expect_error("0,0,1,0,0,7\n1,0,2,0,0,8\n2,0,3,0,0,7\n", FractureFormat::csv,
               "line 3, column 11: id 7 was already used by the fracture starting at line 1");
  expect_error("0,0,1,0,0,7\n1,1,2,0,0,7\n", FractureFormat::csv,
               "line 2, column 1: row continues fracture id 7 but starts at (1, 1)");
  expect_error("1,1,1,1\n", FractureFormat::csv, "segment has zero length");
  expect_error("1,2,3\n", FractureFormat::csv, "expected 4 to 6 fields");
}

TEST(DfnIo, CsvSkipInvalidCountsWhatItSkips) {
  ImportOptions o;
  o.skip_invalid = true;
  const FractureSet s = parse("0,0,1,1\nbad,0,1,1\n2,2,3,3\n4,4,4,4\n", FractureFormat::csv, o);
  EXPECT_EQ(s.size(), 2u);
  EXPECT_EQ(report.skipped, 2u);
  EXPECT_EQ(report.records, 4u);
  ASSERT_EQ(report.skipped_reasons.size(), 2u);
  EXPECT_NE(report.skipped_reasons[0].find("line 2, column 1"), std::string::npos);
}

TEST(DfnIo, CsvExportRefusesDuplicateIds) {
  FractureSet s = tricky_set(2, 3);
  s.fractures[2].id = s.fractures[0].id;
  EXPECT_THROW(format_csv(s), Error);
}

TEST(DfnIo, JsonRoundTripIsLossless) {
  FractureSet a = tricky_set(3, 200);
  a.fractures[0].aperture = 1e-4;
  a.fractures[1].name = "main \"fault\"";
  a.fractures[2].points.push_back(a.fractures[2].points.back());  // a repeated vertex is kept
  for (const Domain& d : {Domain::rectangle(-1, -2, 3, 4), Domain::circle({0.1, -0.2}, 7.5)}) {
    a.domain = d;
    const FractureSet b = parse(format_json(a), FractureFormat::json);
    expect_same(a, b);
    ASSERT_TRUE(b.domain.has_value());
    EXPECT_EQ(b.domain->shape, d.shape);
    EXPECT_EQ(b.domain->area(), d.area());
    EXPECT_EQ(format_json(b), format_json(a));
  }
}

TEST(DfnIo, JsonErrorsNameThePath) {
  expect_error(
      "{\"format\": \"demdfn-fractures\", \"version\": 1, \"fractures\": [{\"id\": 1, "
      "\"points\": [[0, 0], [1, \"a\"]]}]}",
      FractureFormat::json, "fractures[0].points[1][1]: expected a number");
  expect_error(
      "{\"format\": \"demdfn-fractures\", \"version\": 1, \"fractures\": [], \"extra\": 1}",
      FractureFormat::json, "(root).extra: unknown key");
  expect_error("{\n  \"format\": \"demdfn-fractures\",\n  \"version\": 1,,\n}",
               FractureFormat::json, "line 3, column 16: invalid JSON");
}

TEST(DfnIo, GeoJsonRoundTripWithArea) {
  FractureSet a = tricky_set(4, 50);
  a.fractures[3].aperture = 0.002;
  a.fractures[4].name = "f4";
  for (const Domain& d : {Domain::rectangle(-1, -2, 3, 4), Domain::circle({0.1, -0.2}, 7.5)}) {
    a.domain = d;
    const FractureSet b = parse(format_geojson(a), FractureFormat::geojson);
    expect_same(a, b);
    ASSERT_TRUE(b.domain.has_value());
    EXPECT_EQ(b.domain->shape, d.shape);
    EXPECT_EQ(b.domain->area(), d.area());
  }
}

TEST(DfnIo, GeoJsonMultiLineStringsAndPolygonAreas) {
  const std::string text = R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"set": 2},
     "geometry": {"type": "MultiLineString", "coordinates": [[[0, 0], [1, 1]], [[2, 2], [3, 3], [4, 2]]]}},
    {"type": "Feature", "id": 40, "properties": {},
     "geometry": {"type": "LineString", "coordinates": [[5, 5, 9], [6, 5, 9]]}},
    {"type": "Feature", "properties": {},
     "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [10, 0], [10, 8], [0, 8], [0, 0]]]}}]})";
  const FractureSet s = parse(text, FractureFormat::geojson);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.fractures[0].set, 2);
  EXPECT_EQ(s.fractures[1].points.size(), 3u);
  EXPECT_EQ(s.fractures[2].id, 40);
  EXPECT_EQ(s.fractures[0].id, 41);  // ids not given follow the largest given one
  EXPECT_EQ(s.fractures[1].id, 42);
  ASSERT_TRUE(s.domain.has_value());
  EXPECT_EQ(s.domain->area(), 80.0);
  // A .json file holding GeoJSON is read as GeoJSON.
  EXPECT_EQ(parse(text, FractureFormat::json).size(), 3u);
  expect_error(R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},
    "geometry": {"type": "Point", "coordinates": [0, 0]}}]})",
               FractureFormat::geojson,
               "features[0].geometry.type: unsupported geometry type 'Point'");
  // Any other outline is a polygon area.
  const FractureSet tri = parse(R"({"type": "FeatureCollection", "features": [{"type": "Feature",
    "properties": {}, "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [10, 0], [3, 8], [0, 0]]]}}]})",
                                FractureFormat::geojson);
  ASSERT_TRUE(tri.domain.has_value());
  EXPECT_EQ(tri.domain->shape, Domain::Shape::polygon);
  EXPECT_DOUBLE_EQ(tri.domain->area(), 40.0);
  expect_error(R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},
    "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [10, 0], [20, 0], [0, 0]]]}}]})",
               FractureFormat::geojson, "has no area");
}

TEST(DfnIo, FracPaqLineEndingsSeparatorsAndTrailingSeparators) {
  const char* variants[] = {"1 2 3 4\n5 6 7 8 9 10\n", "1\t2\t3\t4\t\r\n5\t6\t7\t8\t9\t10\t\r\n",
                            "1,2,3,4\r5, 6, 7, 8, 9, 10,\r", "\n  1  2   3 4  \n\n5 6\t7,8 9 10"};
  for (const char* v : variants) {
    const FractureSet s = parse(v, FractureFormat::fracpaq);
    ASSERT_EQ(s.size(), 2u) << v;
    EXPECT_EQ(s.fractures[0].points.size(), 2u);
    EXPECT_EQ(s.fractures[1].points.size(), 3u);
    EXPECT_EQ(s.fractures[1].points[2].y, 10.0);
    EXPECT_EQ(s.fractures[1].id, 1);
  }
}

TEST(DfnIo, FracPaqErrorsNameLineAndColumn) {
  expect_error("1 2 3 4\n1 2 3 4 5\n", FractureFormat::fracpaq,
               "test.txt: line 2, column 9: expected an even number of coordinates (x y pairs), "
               "found 5");
  expect_error("1 2 3 4\r\r7 8 9 1e\r", FractureFormat::fracpaq,
               "line 3, column 7: expected a number (y coordinate of point 2), found '1e'");
  expect_error("1 2\n", FractureFormat::fracpaq, "line 1, column 1: expected at least two points");
  expect_error("3 3 3 3\n", FractureFormat::fracpaq, "zero length");
  expect_error("1 2 nan 4\n", FractureFormat::fracpaq, "column 5: expected a number");
}

TEST(DfnIo, FracPaqSkipInvalidAndRepeatedVertices) {
  ImportOptions o;
  o.skip_invalid = true;
  const FractureSet s = parse("1 2 3 4\n1 2 3\n0 0 1 1 1 1 2 2\n", FractureFormat::fracpaq, o);
  EXPECT_EQ(s.size(), 2u);
  EXPECT_EQ(report.skipped, 1u);
  EXPECT_EQ(report.duplicate_points_removed, 1u);
  EXPECT_EQ(s.fractures[1].points.size(), 3u);
}

TEST(DfnIo, VtpHasOneLineCellPerFracture) {
  FractureSet s = tricky_set(5, 4);
  const std::string v = format_vtp(s);
  EXPECT_NE(v.find("NumberOfLines=\"4\""), std::string::npos);
  EXPECT_NE(v.find("NumberOfPoints=\"" + std::to_string(2 + 3 + 4 + 2) + "\""), std::string::npos);
  EXPECT_NE(v.find("Name=\"offsets\" format=\"ascii\">\n2\n5\n9\n11\n"), std::string::npos);
  EXPECT_NE(v.find("Name=\"set\""), std::string::npos);
  EXPECT_NE(v.find("Name=\"id\""), std::string::npos);
  EXPECT_THROW(parse(v, FractureFormat::vtp), Error);
}

TEST(DfnIo, FormatsFromExtensionsAndFiles) {
  EXPECT_EQ(format_from_path("a/b.CSV"), FractureFormat::csv);
  EXPECT_EQ(format_from_path("t.txt"), FractureFormat::fracpaq);
  EXPECT_EQ(format_from_path("x.geojson"), FractureFormat::geojson);
  EXPECT_EQ(format_from_path("x.json"), FractureFormat::json);
  EXPECT_EQ(format_from_path("x.vtp"), FractureFormat::vtp);
  EXPECT_THROW(format_from_path("dir.v2/file"), Error);
  std::filesystem::create_directories(test::output_dir());
  const std::string path = test::output_dir() + "/dfn_io_roundtrip.json";
  const FractureSet a = tricky_set(6, 10);
  write_fractures(a, path);
  expect_same(a, read_fractures(path));
  try {
    read_fractures(test::output_dir() + "/does-not-exist.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does-not-exist.csv: no such fracture file"),
              std::string::npos);
  }
}

TEST(DfnTransform, ScaleOffsetFitAndFlip) {
  FractureSet s = parse("0 0 10 0\n0 0 0 5\n", FractureFormat::fracpaq);
  CoordinateTransform t;
  t.scale = 2.0;
  t.offset = {1, -1};
  FractureSet a = transform_fractures(s, t);
  EXPECT_EQ(a.fractures[0].points[1].x, 21.0);
  EXPECT_EQ(a.fractures[1].points[1].y, 9.0);
  // Fit the 10 x 5 box into 4 x 4: scale 0.4, centred vertically (height 2 in 4).
  CoordinateTransform fit;
  fit.fit = std::array<double, 2>{4.0, 4.0};
  TransformReport rep;
  FractureSet b = transform_fractures(s, fit, &rep);
  EXPECT_DOUBLE_EQ(rep.scale, 0.4);
  EXPECT_DOUBLE_EQ(b.fractures[0].points[1].x, 4.0);
  EXPECT_DOUBLE_EQ(b.fractures[0].points[0].y, 1.0);
  EXPECT_DOUBLE_EQ(b.fractures[1].points[1].y, 3.0);
  ASSERT_TRUE(b.domain.has_value());
  EXPECT_EQ(b.domain->area(), 16.0);
  // Flip y within the box: y -> 5 - y.
  CoordinateTransform flip;
  flip.flip_y = true;
  FractureSet c = transform_fractures(s, flip);
  EXPECT_EQ(c.fractures[0].points[0].y, 5.0);
  EXPECT_EQ(c.fractures[1].points[1].y, 0.0);
  CoordinateTransform bad;
  bad.scale = -1;
  EXPECT_THROW(transform_fractures(s, bad), Error);
  bad.scale = 1;
  bad.fit = std::array<double, 2>{1.0, 1.0};
  EXPECT_THROW(transform_fractures(s, bad), Error);
}

}  // namespace
}  // namespace demdfn
