// `demdfn dfn ...` end to end: generate, import, stats, export, and bad values giving a clear
// message and a non-zero exit.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dfn/fracture_io.hpp"
#include "dfn_test_support.hpp"

namespace demdfn {
namespace {

namespace fs = std::filesystem;

// One folder per test: ctest runs tests in parallel processes.
std::string dir() {
  const std::string d = test::output_dir() + "/dfn_cli/" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(d);
  return d;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `demdfn ARGS` (stdout and stderr to files); returns the exit code.
int demdfn(const std::string& args, std::string* out = nullptr, std::string* err = nullptr) {
  const std::string o = dir() + "/stdout.txt", e = dir() + "/stderr.txt";
  const std::string cmd =
      std::string("\"") + DEMDFN_BINARY + "\" " + args + " >\"" + o + "\" 2>\"" + e + "\"";
  const int status = std::system(cmd.c_str());
  if (out) *out = slurp(o);
  if (err) *err = slurp(e);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(DfnCli, GenerateFromOptionsAndFromASpecFile) {
  const std::string csv = dir() + "/single.csv";
  std::string out;
  ASSERT_EQ(
      demdfn("dfn generate --kind single --length 0.03 --dip 30 --domain 0 0 0.1 0.1 --out " + csv,
             &out),
      0);
  EXPECT_NE(out.find("wrote 1 fractures"), std::string::npos) << out;
  EXPECT_NEAR(read_fractures(csv).fractures[0].length(), 0.03, 1e-15);

  const std::string spec = dir() + "/spec.toml";
  std::ofstream(spec)
      << "[domain]\nrectangle = [0, 0, 0.1, 0.1]\n\n[[dfn]]\nkind = \"baecher\"\n"
         "count = 40\nlength = { distribution = \"uniform\", min = 0.005, max = 0.02 }\n"
         "orientation = { distribution = \"von_mises\", mean = 45, kappa = 8 }\n"
         "\n[[dfn]]\nkind = \"double\"\narrangement = \"stacked\"\nlength = 0.03\n";
  const std::string json = dir() + "/gen.json";
  ASSERT_EQ(demdfn("dfn generate " + spec + " --seed 5 --out " + json, &out), 0) << out;
  const FractureSet s = read_fractures(json);
  EXPECT_EQ(s.size(), 42u);
  ASSERT_TRUE(s.domain.has_value());
  // Same seed, same file; another seed, another file.
  const std::string again = dir() + "/gen2.json", other = dir() + "/gen3.json";
  ASSERT_EQ(demdfn("dfn generate " + spec + " --seed 5 --out " + again), 0);
  ASSERT_EQ(demdfn("dfn generate " + spec + " --seed 6 --out " + other), 0);
  EXPECT_EQ(slurp(json), slurp(again));
  EXPECT_NE(slurp(json), slurp(other));
  // Baecher from options, written as GeoJSON and VTP.
  ASSERT_EQ(
      demdfn("dfn generate --kind baecher --p21 30 --length-dist exponential --length-mean 0.01 "
             "--domain-circle 0.05 0.05 0.05 --out " +
             dir() + "/b.geojson"),
      0);
  EXPECT_EQ(read_fractures(dir() + "/b.geojson").domain->shape, Domain::Shape::circle);
  ASSERT_EQ(demdfn("dfn export " + dir() + "/b.geojson --out " + dir() + "/b.vtp"), 0);
  EXPECT_NE(slurp(dir() + "/b.vtp").find("<PolyData>"), std::string::npos);
}

TEST(DfnCli, ImportWithFitAndStatsWithMauldonCircles) {
  const std::string traces = dir() + "/traces.txt";
  std::ofstream(traces) << "0 0 100 0\r\n50 -50 50 50\r\n";
  const std::string json = dir() + "/traces.json";
  std::string out, err;
  ASSERT_EQ(
      demdfn("dfn import " + traces + " --fit 0.1 0.1 --flip-y yes --out " + json, &out, &err), 0)
      << err;
  EXPECT_NE(out.find("2 records -> 2 fractures"), std::string::npos) << out;
  const FractureSet s = read_fractures(json);
  EXPECT_NEAR(s.fractures[0].length(), 0.1, 1e-15);
  const std::string stats = dir() + "/stats.json";
  ASSERT_EQ(demdfn("dfn stats " + json +
                       " --circle 0.05 0.05 0.02 --circle 0.03 0.05 0.01 --json " + stats,
                   &out, &err),
            0)
      << err;
  EXPECT_NE(out.find("X 1"), std::string::npos) << out;
  const std::string j = slurp(stats);
  EXPECT_NE(j.find("\"mauldon\""), std::string::npos);
  EXPECT_NE(j.find("\"intersections\": 4"), std::string::npos)
      << j;  // both traces cross the first circle
}

TEST(DfnCli, ImportFlipsOnlyImageLikeFilesByDefault) {
  // FracPaQ files hold image coordinates (y down): auto mirrors them; GeoJSON maps stay.
  const std::string txt = dir() + "/t.txt", geo = dir() + "/t.geojson";
  std::ofstream(txt) << "0 0 10 0\n0 0 0 5\n";
  std::string out, err;
  ASSERT_EQ(demdfn("dfn import " + txt + " --out " + geo, &out, &err), 0) << err;
  EXPECT_NE(out.find("y axis: down in the file (image pixel coordinates); --flip-y auto: mirrored"),
            std::string::npos)
      << out;
  const FractureSet flipped = read_fractures(geo);
  EXPECT_EQ(flipped.fractures[0].points[0], (Vec2{0, 5}));  // y -> 0 + 5 - y
  const std::string again = dir() + "/again.geojson";
  ASSERT_EQ(demdfn("dfn import " + geo + " --out " + again, &out, &err), 0) << err;
  EXPECT_NE(out.find("--flip-y auto: kept as it is"), std::string::npos) << out;
  EXPECT_EQ(read_fractures(again).fractures[0].points[0], (Vec2{0, 5}));
  ASSERT_EQ(demdfn("dfn import " + txt + " --flip-y no --out " + again, &out, &err), 0) << err;
  EXPECT_EQ(read_fractures(again).fractures[0].points[0], (Vec2{0, 0}));
  EXPECT_EQ(demdfn("dfn import " + txt + " --flip-y sideways --out " + again, &out, &err), 1);
  EXPECT_NE(err.find("flip-y 'sideways': expected auto"), std::string::npos) << err;
}

TEST(DfnCli, SkipInvalidListsEverySkippedRecordWithItsReason) {
  // 150 good rows, three malformed ones and one whose x lost its decimal point.
  std::string csv;
  for (int k = 0; k < 150; ++k) csv += fmt::format("{},{},{},{}\n", k, k % 7, k + 0.5, k % 5);
  csv += "1,2,three,4\n5,5,5,5\n1,2,3\n";
  csv += "14000,3,14.5,3\n";  // line 154
  const std::string in = dir() + "/in.csv", out_csv = dir() + "/out.csv";
  std::ofstream(in) << csv;
  std::string out, err;
  EXPECT_EQ(demdfn("dfn import " + in + " --out " + out_csv, &out, &err), 1);
  EXPECT_NE(err.find("line 151, column 5: expected a number for x2"), std::string::npos) << err;
  ASSERT_EQ(demdfn("dfn import " + in + " --skip-invalid --out " + out_csv, &out, &err), 0) << err;
  EXPECT_NE(out.find("4 skipped"), std::string::npos) << out;
  const std::string report = slurp(out_csv + ".skipped.txt");
  EXPECT_NE(report.find("4 records skipped"), std::string::npos) << report;
  for (const char* line : {"line 151, column 5", "line 152, column 1: segment has zero length",
                           "line 153, column 6: expected 4 fields",
                           "line 154: coordinates far outside the map's extent"})
    EXPECT_NE(report.find(line), std::string::npos) << line << "\n" << report;
  EXPECT_EQ(read_fractures(out_csv).size(), 150u);
  // Without --skip-invalid the far-away row is kept but flagged.
  const std::string in2 = dir() + "/in2.csv";
  std::ofstream(in2) << csv.substr(0, csv.find("1,2,three")) << "14000,3,14.5,3\n";
  ASSERT_EQ(demdfn("dfn import " + in2 + " --out " + out_csv, &out, &err), 0) << err;
  EXPECT_NE(out.find("warning: "), std::string::npos) << out;
  EXPECT_NE(out.find("line 151: coordinates far outside"), std::string::npos) << out;
  EXPECT_EQ(read_fractures(out_csv).size(), 151u);
}

TEST(DfnCli, StatsOfTheCrossingCaseAndOfAGisMapWithItsArea) {
  const std::string csv = dir() + "/crossing.csv";
  std::ofstream(csv) << "-1,0,1,0\n-0.94,-0.34,0.19,0.068\n";
  std::string out, err;
  for (const char* tol : {"0", "0.05", "0.1", "0.2"}) {
    ASSERT_EQ(demdfn("dfn stats " + csv + " --tolerance " + tol, &out, &err), 0) << err;
    const bool y = std::string(tol) >= "0.1";
    EXPECT_NE(out.find(y ? "Y 1  X 0" : "Y 0  X 1"), std::string::npos) << tol << "\n" << out;
  }
  const std::string traces = test::shared_dir() + "/data/fractopo/KB7_traces.geojson";
  if (!fs::exists(traces)) GTEST_SKIP() << traces << " not found (../shared/data/fractopo)";
  const std::string area = test::shared_dir() + "/data/fractopo/KB7_area.geojson";
  const std::string json = dir() + "/kb7.json";
  ASSERT_EQ(demdfn("dfn stats " + traces + " --area-file " + area + " --json " + json, &out, &err),
            0)
      << err;
  EXPECT_NE(out.find("CRS: EPSG:3067"), std::string::npos) << out;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_GT(j["topology"]["e_nodes"].get<int>(), 0);
  EXPECT_EQ(j["area"]["shape"], "polygon");
  EXPECT_NEAR(j["area"]["area"].get<double>(), 534.68, 0.01);
}

TEST(DfnCli, BadValuesGiveAClearMessageAndNonZeroExit) {
  std::string err;
  const std::string traces = dir() + "/bad.txt";
  std::ofstream(traces) << "0 0 1 1\n0 0 1\n";
  EXPECT_EQ(demdfn("dfn import " + traces + " --out " + dir() + "/x.csv", nullptr, &err), 1);
  EXPECT_NE(err.find("line 2, column 5: expected an even number of coordinates"), std::string::npos)
      << err;
  EXPECT_EQ(
      demdfn("dfn import " + traces + " --skip-invalid --out " + dir() + "/x.csv", nullptr, &err),
      0)
      << err;
  EXPECT_NE(demdfn("dfn stats " + traces + " --skip-invalid", nullptr, &err), 0);  // unknown option
  EXPECT_EQ(demdfn("dfn generate --kind single --domain 0 0 1 1 --out " + dir() + "/y.csv", nullptr,
                   &err),
            1);
  EXPECT_NE(err.find("--kind single needs --length"), std::string::npos) << err;
  EXPECT_EQ(
      demdfn("dfn generate --kind single --length 1 --out " + dir() + "/y.csv", nullptr, &err), 1);
  EXPECT_NE(err.find("no domain"), std::string::npos) << err;
  EXPECT_EQ(
      demdfn("dfn generate --kind single --length 1 --domain 0 0 1 1 --out " + dir() + "/y.xyz",
             nullptr, &err),
      1);
  EXPECT_NE(err.find("cannot tell the fracture format"), std::string::npos) << err;
  EXPECT_EQ(
      demdfn("dfn generate --kind baecher --count 3 --length-dist weird --domain 0 0 1 1 --out " +
                 dir() + "/y.csv",
             nullptr, &err),
      1);
  EXPECT_NE(err.find("unknown length distribution 'weird'"), std::string::npos) << err;
  const std::string ok = dir() + "/ok.csv";
  std::ofstream(ok) << "0,0,1,1\n";
  EXPECT_EQ(demdfn("dfn stats " + ok + " --circle 0.5 0.5 2", nullptr, &err), 1);
  EXPECT_NE(err.find("not inside the mapped area"), std::string::npos) << err;
  EXPECT_EQ(demdfn("dfn stats " + ok + " --area 0 0 -1 1", nullptr, &err), 1);
  EXPECT_NE(err.find("--area"), std::string::npos) << err;
  EXPECT_EQ(
      demdfn("dfn export " + dir() + "/missing.csv --out " + dir() + "/z.json", nullptr, &err), 1);
  EXPECT_NE(err.find("missing.csv: no such fracture file"), std::string::npos) << err;
}

}  // namespace
}  // namespace demdfn
