// GIS trace maps: fractopo's KB7 outcrop map (../shared/data/fractopo, EPSG:3067) against
// fractopo's published topology, the same map as GeoJSON, Shapefile and GeoPackage (made by
// GDAL's ogr2ogr, not by demdfn) giving the same statistics, CRS handling (geographic
// refused, feet converted), features without a geometry, MultiPolygon areas with holes,
// GeoPackage / Shapefile export read back, and bad GIS files refused with a message.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cli_support.hpp"
#include "core/error.hpp"
#include "dfn/fracture_io.hpp"
#include "dfn/network_export.hpp"
#include "dfn/placements.hpp"
#include "dfn/statistics.hpp"
#include "dfn/statistics_report.hpp"
#include "dfn/topology.hpp"
#include "dfn_test_support.hpp"

namespace demdfn {
namespace {

namespace fs = std::filesystem;
using testing::test_dir;
using testing::write_file;

std::string kb7(const std::string& what) {
  return test::shared_dir() + "/data/fractopo/KB7_" + what + ".geojson";
}

#define REQUIRE_KB7()             \
  if (!fs::exists(kb7("traces"))) \
  GTEST_SKIP() << "shared data not found at " << kb7("traces") << " (../shared/data/fractopo)"

bool have_ogr2ogr() {
  return std::system("ogr2ogr --version > /dev/null 2>&1") == 0;
}

#define REQUIRE_OGR2OGR() \
  if (!have_ogr2ogr()) GTEST_SKIP() << "ogr2ogr (Debian gdal-bin) is not installed"

void ogr2ogr(const std::string& args) {
  const std::string cmd = "ogr2ogr " + args + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

Domain area_of(const std::string& path) {
  const FractureSet a = read_fractures(path);
  if (!a.domain) throw Error(path + ": no area");
  return *a.domain;
}

// fractopo's Network of its KB7 sample cut to traces 0-49 (KB7_tulkinta_50, the first 50
// features of KB7_traces.geojson) in the KB7 area with snap_threshold 0.001 m, as its
// regression data records it (tests/analysis/test_network/
// test_network_traces5_area5_KB7_Z_coords_True_True_0_001_False_False_False_.yml).
TEST(DfnGis, Kb7FirstFiftyTracesMatchFractopo) {
  REQUIRE_KB7();
  FractureSet traces = read_fractures(kb7("traces"));
  ASSERT_EQ(traces.size(), 240u);
  traces.fractures.resize(50);
  TopologyOptions o;
  o.tolerance = 0.001;
  o.area = area_of(kb7("area"));
  EXPECT_NEAR(o.area->area(), 534.68, 0.005);  // fractopo: Area 534.68
  const Topology t = build_topology(traces, o);
  EXPECT_EQ(t.i_nodes, 59u);
  EXPECT_EQ(t.y_nodes, 25u);
  EXPECT_EQ(t.x_nodes, 8u);
  EXPECT_EQ(t.e_nodes, 16u);
  EXPECT_EQ(t.branch_counts[static_cast<std::size_t>(BranchType::CC)], 33u);
  EXPECT_EQ(t.branch_counts[static_cast<std::size_t>(BranchType::CI)], 33u);
  EXPECT_EQ(t.branch_counts[static_cast<std::size_t>(BranchType::II)], 10u);
  EXPECT_EQ(t.branch_counts[static_cast<std::size_t>(BranchType::CE)], 8u);
  EXPECT_EQ(t.branch_counts[static_cast<std::size_t>(BranchType::IE)], 6u);
  EXPECT_EQ(t.branch_counts[static_cast<std::size_t>(BranchType::EE)], 1u);
  EXPECT_EQ(t.branches.size(), 91u);          // Number of Branches (Real)
  EXPECT_EQ(t.traces.size(), 50u);            // Number of Traces (Real)
  EXPECT_DOUBLE_EQ(t.traces_from_nodes, 42);  // Number of Traces
  EXPECT_DOUBLE_EQ(t.branches_from_nodes, 83);
  EXPECT_NEAR(t.connections_per_line, 1.57, 0.005);
  EXPECT_NEAR(t.connections_per_branch, 1.29, 0.005);
  // Lengths, rounded to 0.01 as fractopo gives them.
  StatisticsOptions so;
  so.area = o.area;
  so.node_tolerance = 0.001;
  const DfnStatistics st = compute_statistics(traces, so);
  EXPECT_NEAR(st.p21, 0.12, 0.005);
  EXPECT_NEAR(st.p20_nodes, 0.08, 0.005);
  EXPECT_NEAR(st.b20, 91 / 534.68, 1e-4);
  EXPECT_NEAR(st.trace_length.mean, 1.26, 0.005);
  EXPECT_NEAR(st.trace_length.min, 0.06, 0.005);
  EXPECT_NEAR(st.trace_length.max, 5.70, 0.005);
  EXPECT_NEAR(st.branch_length.min, 0.02, 0.005);
  EXPECT_NEAR(st.branch_length.max, 4.11, 0.005);
  // fractopo's "Branch Mean Length" is the traces' total over N_B = 83.
  EXPECT_NEAR(st.length_in_area / t.branches_from_nodes, 0.76, 0.005);
}

TEST(DfnGis, Kb7ReadsItsCrsAndAreaPolygon) {
  REQUIRE_KB7();
  ImportReport rep;
  const FractureSet t = read_fractures(kb7("traces"), {}, {}, &rep);
  ASSERT_TRUE(t.crs.has_value());
  EXPECT_EQ(t.crs->authority, "EPSG:3067");
  EXPECT_EQ(t.crs->to_metre, 1.0);
  EXPECT_EQ(t.y_axis, YAxis::up);
  ASSERT_TRUE(rep.crs.has_value());
  const Domain a = area_of(kb7("area"));
  EXPECT_EQ(a.shape, Domain::Shape::polygon);
  // The file's own Shape_Area attribute: 534.684834 m^2.
  EXPECT_NEAR(a.area(), 534.684834, 1e-3);
}

// The same map and area as GeoJSON (demdfn's reader), Shapefile and GeoPackage (GDAL's):
// the same bits in, so the same statistics and topology out.
TEST(DfnGis, ShapefileGeoPackageAndGeoJsonGiveTheSameStatistics) {
  REQUIRE_KB7();
  REQUIRE_OGR2OGR();
  const fs::path dir = test_dir("gis_formats");
  const std::string shp = (dir / "kb7.shp").string(), gpkg = (dir / "kb7.gpkg").string();
  const std::string area_shp = (dir / "kb7_area_only.shp").string();
  const std::string area_gpkg = (dir / "kb7_area.gpkg").string();
  ogr2ogr("-f 'ESRI Shapefile' " + shp + " " + kb7("traces"));
  ogr2ogr("-f GPKG " + gpkg + " " + kb7("traces"));
  ogr2ogr("-f 'ESRI Shapefile' " + area_shp + " " + kb7("area"));
  ogr2ogr("-f GPKG " + area_gpkg + " " + kb7("area"));
  std::vector<std::string> reports;
  for (const auto& [traces, area] : std::vector<std::pair<std::string, std::string>>{
           {kb7("traces"), kb7("area")}, {shp, area_shp}, {gpkg, area_gpkg}}) {
    const FractureSet t = read_fractures(traces);
    ASSERT_EQ(t.size(), 240u) << traces;
    ASSERT_TRUE(t.crs.has_value()) << traces;
    EXPECT_EQ(t.crs->authority, "EPSG:3067") << traces;
    StatisticsOptions o;
    o.area = area_of(area);
    reports.push_back(statistics_json(compute_statistics(t, o), {}));
  }
  EXPECT_EQ(reports[0], reports[1]);
  EXPECT_EQ(reports[0], reports[2]);
  EXPECT_NE(reports[0].find("\"e_nodes\""), std::string::npos);
}

TEST(DfnGis, GeographicCrsIsRefusedWithAdviceToReproject) {
  const fs::path dir = test_dir("gis_geographic");
  const std::string text = R"({"type": "FeatureCollection",
    "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:OGC:1.3:CRS84"}},
    "features": [{"type": "Feature", "properties": {},
      "geometry": {"type": "LineString", "coordinates": [[19.9, 60.1], [19.91, 60.11]]}}]})";
  const std::string geojson = write_file(dir / "lonlat.geojson", text).string();
  try {
    read_fractures(geojson);
    ADD_FAILURE() << "a geographic CRS was accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("geographic"), std::string::npos) << m;
    EXPECT_NE(m.find("reproject"), std::string::npos) << m;
    EXPECT_NE(m.find("lonlat.geojson"), std::string::npos) << m;
  }
  if (!have_ogr2ogr()) return;
  const std::string gpkg = (dir / "lonlat.gpkg").string();
  ogr2ogr("-f GPKG " + gpkg + " " + geojson);
  EXPECT_THROW(read_fractures(gpkg), Error);
}

TEST(DfnGis, FeetAreConvertedToMetres) {
  const fs::path dir = test_dir("gis_feet");
  // EPSG:2263, NAD83 / New York Long Island, in US survey feet (1200/3937 m).
  const std::string text = R"({"type": "FeatureCollection",
    "crs": {"type": "name", "properties": {"name": "EPSG:2263"}},
    "features": [{"type": "Feature", "properties": {},
      "geometry": {"type": "LineString", "coordinates": [[1000000, 200000], [1000010, 200000]]}}]})";
  const std::string geojson = write_file(dir / "feet.geojson", text).string();
  const double ft = 1200.0 / 3937.0;
  const FractureSet s = read_fractures(geojson);
  ASSERT_TRUE(s.crs.has_value());
  EXPECT_NEAR(s.crs->to_metre, ft, 1e-12);
  EXPECT_NEAR(s.total_length(), 10.0 * ft, 1e-9);
  EXPECT_NEAR(s.fractures[0].points[0].x, 1e6 * ft, 1e-6);
  if (!have_ogr2ogr()) return;
  const std::string gpkg = (dir / "feet.gpkg").string();
  ogr2ogr("-f GPKG " + gpkg + " " + geojson);
  EXPECT_NEAR(read_fractures(gpkg).total_length(), 10.0 * ft, 1e-9);
  // Written back, the file is in feet again and reads as the same metres.
  const std::string out = (dir / "out.gpkg").string();
  write_fractures(s, out);
  EXPECT_NEAR(read_fractures(out).fractures[0].points[0].x, 1e6 * ft, 1e-6);
}

TEST(DfnGis, FeaturesWithoutGeometryAreSkippedAndCounted) {
  const fs::path dir = test_dir("gis_null");
  // RFC 7946 section 3.2: a Feature's geometry may be null.
  const std::string text = R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"id": 1}, "geometry": null},
    {"type": "Feature", "properties": {"id": 2},
     "geometry": {"type": "LineString", "coordinates": [[0, 0], [1, 1]]}},
    {"type": "Feature", "properties": {"id": 3}, "geometry": {"type": "LineString", "coordinates": []}},
    {"type": "Feature", "properties": {"id": 4},
     "geometry": {"type": "LineString", "coordinates": [[0, 1], [1, 0]]}}]})";
  const std::string geojson = write_file(dir / "nulls.geojson", text).string();
  ImportReport rep;
  const FractureSet s = read_fractures(geojson, {}, {}, &rep);
  EXPECT_EQ(s.size(), 2u);
  EXPECT_EQ(rep.null_geometries, 2u);
  EXPECT_EQ(rep.skipped, 0u);
  EXPECT_EQ(rep.records, 4u);
  if (!have_ogr2ogr()) return;
  const std::string gpkg = (dir / "nulls.gpkg").string();
  // GDAL takes a GeoJSON without "crs" to be WGS 84 (RFC 7946): assign a projected one.
  ogr2ogr("-f GPKG -a_srs EPSG:3067 " + gpkg + " " + geojson);
  ImportReport orep;
  EXPECT_EQ(read_fractures(gpkg, {}, {}, &orep).size(), 2u);
  EXPECT_EQ(orep.null_geometries, 2u);
}

TEST(DfnGis, MultiPolygonAreaWithAHole) {
  // Two squares, the first with a 2 x 2 hole: area 16 - 4 + 4. A trace through the hole is
  // cut into two pieces, each ending on the hole's boundary (E).
  const std::string text = R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {}, "geometry": {"type": "MultiPolygon", "coordinates": [
      [[[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]], [[1, 1], [1, 3], [3, 3], [3, 1], [1, 1]]],
      [[[10, 0], [12, 0], [12, 2], [10, 2], [10, 0]]]]}},
    {"type": "Feature", "properties": {},
     "geometry": {"type": "LineString", "coordinates": [[0.5, 2], [3.5, 2]]}}]})";
  const FractureSet s = parse_fractures(text, FractureFormat::geojson, "mp.geojson");
  ASSERT_TRUE(s.domain.has_value());
  EXPECT_EQ(s.domain->shape, Domain::Shape::polygon);
  EXPECT_DOUBLE_EQ(s.domain->area(), 16.0);
  EXPECT_FALSE(s.domain->contains({2, 2}));
  EXPECT_TRUE(s.domain->contains({11, 1}));
  TopologyOptions o;
  o.tolerance = 0.0;
  o.area = s.domain;
  const Topology t = build_topology(s, o);
  EXPECT_EQ(t.traces.size(), 2u);
  EXPECT_EQ(t.e_nodes, 2u);
  EXPECT_EQ(t.i_nodes, 2u);
  EXPECT_NEAR(t.traces.total_length(), 1.0, 1e-12);
}

TEST(DfnGis, GeoPackageAndShapefileExportReadBack) {
  REQUIRE_KB7();
  const fs::path dir = test_dir("gis_export");
  FractureSet s = read_fractures(kb7("traces"));
  s.domain = area_of(kb7("area"));
  s.fractures[0].aperture = 1e-3;
  s.fractures[1].name = "main";
  for (const std::string name : {"kb7.gpkg", "kb7.shp"}) {
    const std::string path = (dir / name).string();
    write_fractures(s, path);
    FractureSet back = read_fractures(path);
    if (name == std::string("kb7.shp")) back.domain = area_of((dir / "kb7_area.shp").string());
    ASSERT_EQ(back.size(), s.size()) << name;
    ASSERT_TRUE(back.crs.has_value()) << name;
    EXPECT_EQ(back.crs->authority, "EPSG:3067") << name;
    for (std::size_t k = 0; k < s.size(); ++k) {
      EXPECT_EQ(back.fractures[k].id, s.fractures[k].id);
      EXPECT_EQ(back.fractures[k].points, s.fractures[k].points) << name << " " << k;
    }
    EXPECT_EQ(back.fractures[0].aperture, 1e-3);
    EXPECT_EQ(back.fractures[1].name, "main");
    ASSERT_TRUE(back.domain.has_value());
    EXPECT_NEAR(back.domain->area(), s.domain->area(), 1e-9);
  }
}

// A set without a CRS (a model, a FracPaQ map) exported to GeoPackage or Shapefile reads back
// without one: GeoPackage's reserved "Undefined geographic SRS" (srs_id 0), which GDAL gives
// such a layer, names no CRS and is not refused as geographic.
TEST(DfnGis, ExportWithoutCrsReadsBackWithoutCrs) {
  const fs::path dir = test_dir("gis_export_no_crs");
  const FractureSet s = explicit_segments({{0, 0, 10, 5}, {2, 8, 9, 1}});
  for (const std::string name : {"plain.gpkg", "plain.shp"}) {
    const std::string path = (dir / name).string();
    fs::remove(path);
    write_fractures(s, path);
    const FractureSet back = read_fractures(path);
    EXPECT_FALSE(back.crs.has_value()) << name;
    ASSERT_EQ(back.size(), 2u) << name;
    EXPECT_EQ(back.fractures[1].points, s.fractures[1].points) << name;
  }
}

TEST(DfnGis, NetworkExportHasTracesBranchesAndNodes) {
  REQUIRE_KB7();
  const fs::path dir = test_dir("gis_network");
  TopologyOptions o;
  o.tolerance = 0.001;
  o.area = area_of(kb7("area"));
  const Topology t = build_topology(read_fractures(kb7("traces")), o);
  const std::string gpkg = (dir / "kb7_network.gpkg").string();
  ASSERT_EQ(write_network(t, gpkg).size(), 1u);
  ImportOptions branches;
  branches.layer = "branches";
  EXPECT_EQ(read_fractures(gpkg, {}, branches).size(), t.branches.size());
  ImportOptions traces;
  traces.layer = "traces";
  EXPECT_EQ(read_fractures(gpkg, {}, traces).size(), t.traces.size());
  // Points are no traces: reading the nodes layer is an error that names it.
  ImportOptions nodes;
  nodes.layer = "nodes";
  try {
    read_fractures(gpkg, {}, nodes);
    ADD_FAILURE() << "points read as traces";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("layer nodes"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Point"), std::string::npos) << e.what();
  }
  ImportOptions missing;
  missing.layer = "faults";
  try {
    read_fractures(gpkg, {}, missing);
    ADD_FAILURE() << "a missing layer was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the layers are: traces, branches, nodes, area"),
              std::string::npos)
        << e.what();
  }
  // The GeoJSON folder: one file per layer, read back by demdfn's own reader.
  const auto files = write_network(t, (dir / "kb7_network").string());
  ASSERT_EQ(files.size(), 4u);
  const FractureSet b = read_fractures((dir / "kb7_network" / "branches.geojson").string());
  EXPECT_EQ(b.size(), t.branches.size());
  ASSERT_TRUE(b.crs.has_value());
  EXPECT_EQ(b.crs->authority, "EPSG:3067");
}

TEST(DfnGis, BadGisFilesAreRefusedWithTheirName) {
  const fs::path dir = test_dir("gis_bad");
  const std::string junk = write_file(dir / "junk.gpkg", "not a geopackage at all").string();
  const std::string empty = write_file(dir / "empty.shp", "").string();
  for (const std::string& path : {junk, empty, (dir / "absent.gpkg").string()}) {
    try {
      read_fractures(path);
      ADD_FAILURE() << path << " was read";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(read_fractures(junk, FractureFormat::ogr), Error);
  // Writing into a folder that does not exist names the path too.
  EXPECT_THROW(write_fractures(FractureSet{}, (dir / "no" / "such" / "x.gpkg").string()), Error);
}

TEST(DfnGis, TracesAndAreaInDifferentCrsAreRefused) {
  REQUIRE_KB7();
  const fs::path dir = test_dir("gis_crs_mismatch");
  const std::string area = write_file(dir / "area.geojson", R"({"type": "FeatureCollection",
    "crs": {"type": "name", "properties": {"name": "EPSG:3857"}},
    "features": [{"type": "Feature", "properties": {}, "geometry": {"type": "Polygon",
      "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 0]]]}}]})")
                               .string();
  const auto r = testing::run_demdfn("dfn stats " + kb7("traces") + " --area-file " + area);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("reproject"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace demdfn
