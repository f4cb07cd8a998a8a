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
  EXPECT_NE(err.find("--length-dist: expected one of \"constant\""), std::string::npos) << err;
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

// The options of `dfn generate --kind ...` are read as the [[dfn]] entry they describe, by the
// spec reader itself: a bad combination is refused by the same rule either way, the command
// line naming the options where the spec file names the keys.
TEST(DfnCli, OptionsAndSpecFilesRefuseTheSameCombinationsByOneRule) {
  struct Case {
    std::string options;      // after --kind
    std::string entry;        // the same entry in a spec file
    std::string option_rule;  // the program's message for the options
    std::string key_rule;     // and for the spec file: "KEY: RULE"
  };
  const std::vector<Case> cases = {
      {"double --arrangement stacked --length 0.1 --gap 0.01",
       "kind = \"double\"\narrangement = \"stacked\"\nlength = 0.1\ngap = 0.01\n",
       "--gap: applies to --arrangement collinear only",
       "dfn[0].gap: applies to arrangement = \"collinear\" only"},
      {"double --arrangement collinear --length 0.1 --along-separation 0.3",
       "kind = \"double\"\narrangement = \"collinear\"\nlength = 0.1\nalong_separation = 0.3\n",
       "--along-separation: applies to --arrangement distant only",
       "dfn[0].along_separation: applies to arrangement = \"distant\" only"},
      {"double --length 0.1", "kind = \"double\"\nlength = 0.1\n",
       "--kind double needs --arrangement: distant, collinear or stacked",
       "dfn[0].arrangement: missing required key (distant, collinear or stacked)"},
      {"baecher --count 3 --p20 5 --length 0.1",
       "kind = \"baecher\"\ncount = 3\np20 = 5.0\nlength = 0.1\n",
       "--kind baecher: give exactly one of --count, --intensity, --p20, --p21 (found 2)",
       "dfn[0]: give exactly one of count, intensity, p20, p21 (found 2)"},
      {"single --length 0.1 --intensity 4", "kind = \"single\"\nlength = 0.1\nintensity = 4.0\n",
       "--intensity: applies to --kind baecher only",
       "dfn[0].intensity: applies to kind = \"baecher\" only"},
      {"baecher --count 3 --length-dist power_law --length-min 0.01 --length-max 0.1",
       "kind = \"baecher\"\ncount = 3\n"
       "length = { distribution = \"power_law\", min = 0.01, max = 0.1 }\n",
       "--length-dist power_law needs --length-exponent: a in density ~ L^-a",
       "dfn[0].length.exponent: missing required key (a in density ~ L^-a)"},
      {"baecher --count 3 --length-dist exponential --length-mean 0.01 --length-sd 0.002",
       "kind = \"baecher\"\ncount = 3\n"
       "length = { distribution = \"exponential\", mean = 0.01, sd = 0.002 }\n",
       "--length-sd: applies to --length-dist lognormal only",
       "dfn[0].length.sd: applies to distribution = \"lognormal\" only"},
      {"baecher --count 3 --length-dist uniform --length-min 0.05 --length-max 0.01",
       "kind = \"baecher\"\ncount = 3\n"
       "length = { distribution = \"uniform\", min = 0.05, max = 0.01 }\n",
       "--length-dist uniform: length: uniform length distribution: --length-max 0.01 must be "
       "finite and >= --length-min 0.05",
       "dfn[0].length: length: uniform length distribution: max = 0.01 must be finite and >= "
       "min = 0.05"},
      {"baecher --count 3 --length 0.1 --orientation von_mises --dip 30",
       "kind = \"baecher\"\ncount = 3\nlength = 0.1\n"
       "orientation = { distribution = \"von_mises\", mean = 30.0 }\n",
       "--orientation von_mises needs --kappa: concentration, >= 0",
       "dfn[0].orientation.kappa: missing required key (concentration, >= 0)"},
      {"baecher --count 3 --length 0.1 --orientation uniform --kappa 2",
       "kind = \"baecher\"\ncount = 3\nlength = 0.1\n"
       "orientation = { distribution = \"uniform\", kappa = 2.0 }\n",
       "--kappa: applies to --orientation von_mises only",
       "dfn[0].orientation.kappa: applies to distribution = \"von_mises\" only"},
      {"single --length 0.1 --seed 4", "kind = \"single\"\nlength = 0.1\nseed = 4\n",
       "--seed: applies to --kind baecher only", "dfn[0].seed: applies to kind = \"baecher\" only"},
  };
  const std::string out = " --domain 0 0 1 1 --out " + dir() + "/never.csv";
  for (const Case& c : cases) {
    std::string err;
    EXPECT_EQ(demdfn("dfn generate --kind " + c.options + out, nullptr, &err), 1) << c.options;
    EXPECT_NE(err.find("demdfn: error: "), std::string::npos) << err;
    EXPECT_NE(err.find(c.option_rule), std::string::npos) << c.options << "\n" << err;
    const std::string spec = dir() + "/spec.toml";
    std::ofstream(spec) << "[[dfn]]\n" << c.entry;
    EXPECT_EQ(demdfn("dfn generate " + spec + out, nullptr, &err), 1) << c.entry;
    EXPECT_NE(err.find(spec + ":"), std::string::npos) << err;
    EXPECT_NE(err.find(c.key_rule), std::string::npos) << c.entry << "\n" << err;
  }
}

// Good options and the spec file of the same entry make the same file, bit for bit: the
// options keep every default of the entry (gap, spacing, offset, separations, orientation,
// seed).
TEST(DfnCli, OptionsAndTheSpecFileOfTheSameEntryWriteTheSameFractures) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"single --length 0.03 --dip 30 --set 4",
       "kind = \"single\"\nlength = 0.03\ndip = 30\nset = 4\n"},
      {"double --arrangement collinear --length 0.02",
       "kind = \"double\"\narrangement = \"collinear\"\nlength = 0.02\n"},
      {"double --arrangement stacked --length 0.02 --offset 0.005 --centre 0.04 0.05",
       "kind = \"double\"\narrangement = \"stacked\"\nlength = 0.02\noffset = 0.005\n"
       "centre = [0.04, 0.05]\n"},
      {"double --arrangement distant --length 0.02",
       "kind = \"double\"\narrangement = \"distant\"\nlength = 0.02\n"},
      {"baecher --count 30 --length 0.01", "kind = \"baecher\"\ncount = 30\nlength = 0.01\n"},
      {"baecher --p21 40 --length-dist lognormal --length-mean 0.01 --length-sd 0.004 "
       "--length-max 0.05 --orientation von_mises --dip 60 --kappa 4 --seed 9 --no-truncate "
       "--margin 0.01",
       "kind = \"baecher\"\np21 = 40\nseed = 9\ntruncate = false\nmargin = 0.01\n"
       "length = { distribution = \"lognormal\", mean = 0.01, sd = 0.004, max = 0.05 }\n"
       "orientation = { distribution = \"von_mises\", mean = 60, kappa = 4 }\n"},
      {"baecher --intensity 3000 --length-dist uniform --length-min 0.005 --length-max 0.02 "
       "--orientation uniform --dip-min 20 --dip-max 70",
       "kind = \"baecher\"\nintensity = 3000\n"
       "length = { distribution = \"uniform\", min = 0.005, max = 0.02 }\n"
       "orientation = { distribution = \"uniform\", min = 20, max = 70 }\n"},
  };
  int k = 0;
  for (const auto& [options, entry] : cases) {
    const std::string a = fmt::format("{}/options{}.json", dir(), k);
    const std::string b = fmt::format("{}/spec{}.json", dir(), k);
    const std::string spec = fmt::format("{}/spec{}.toml", dir(), k++);
    std::ofstream(spec) << "[domain]\nrectangle = [0, 0, 0.1, 0.1]\n\n[[dfn]]\n" << entry;
    std::string err;
    ASSERT_EQ(demdfn("dfn generate --kind " + options + " --domain 0 0 0.1 0.1 --out " + a, nullptr,
                     &err),
              0)
        << options << "\n"
        << err;
    ASSERT_EQ(demdfn("dfn generate " + spec + " --out " + b, nullptr, &err), 0) << entry << err;
    EXPECT_GT(read_fractures(a).size(), 0u) << options;
    EXPECT_EQ(slurp(a), slurp(b)) << options;
  }
}

// The number domains of the options are the [[dfn]] descriptors' (config/dfn_sections.cpp):
// a bad value is refused by the same rule through an option and through a spec file, the
// message naming the option or the key and what was expected; a value on the edge of its
// domain is taken by both alike. Each case's "{}" is where the value goes.
TEST(DfnCli, OptionsAndSpecFilesRefuseBadNumbersByTheDescriptorsDomains) {
  struct Case {
    std::string options;   // after --kind
    std::string entry;     // the same entry in a spec file
    std::string option;    // named in the message for the options
    std::string key;       // and for the spec file
    std::string expected;  // the domain, as both say it
    std::vector<std::string> bad;
  };
  const std::vector<Case> cases = {
      {"double --arrangement distant --length 0.01 --normal-separation {}",
       "kind = \"double\"\narrangement = \"distant\"\nlength = 0.01\nnormal_separation = {}\n",
       "--normal-separation",
       "dfn[0].normal_separation",
       "expected a number >= 0 (m)",
       {"-0.001", "-1e300"}},
      {"double --arrangement distant --length 0.01 --along-separation {}",
       "kind = \"double\"\narrangement = \"distant\"\nlength = 0.01\nalong_separation = {}\n",
       "--along-separation",
       "dfn[0].along_separation",
       "expected a number >= 0 (m)",
       {"-0.25", "-1e300"}},
      {"baecher --count 3 --length-dist lognormal --length-mean 0.01 --length-sd {}",
       "kind = \"baecher\"\ncount = 3\n"
       "length = { distribution = \"lognormal\", mean = 0.01, sd = {} }\n",
       "--length-sd",
       "dfn[0].length.sd",
       "expected a positive number (m)",
       {"0", "-0.004", "-1e300"}},
      {"baecher --count 3 --length-dist exponential --length-mean 0.01 --length-max {}",
       "kind = \"baecher\"\ncount = 3\n"
       "length = { distribution = \"exponential\", mean = 0.01, max = {} }\n",
       "--length-max",
       "dfn[0].length.max",
       "expected a number >= 0 (m)",
       {"-0.05", "-1e300"}},
      {"baecher --count 3 --length-dist exponential --length-mean {}",
       "kind = \"baecher\"\ncount = 3\nlength = { distribution = \"exponential\", mean = {} }\n",
       "--length-mean",
       "dfn[0].length.mean",
       "expected a positive number (m)",
       {"0", "-0.01"}},
      {"single --length {}",
       "kind = \"single\"\nlength = {}\n",
       "--length",
       "dfn[0].length",
       "expected a positive number (m)",
       {"0", "-0.1", "-1e300"}},
      {"baecher --count 3 --length {}",
       "kind = \"baecher\"\ncount = 3\nlength = {}\n",
       "--length",
       "dfn[0].length",
       "expected a positive number (m)",
       {"0", "-0.1"}},
      {"double --arrangement collinear --length 0.01 --gap {}",
       "kind = \"double\"\narrangement = \"collinear\"\nlength = 0.01\ngap = {}\n",
       "--gap",
       "dfn[0].gap",
       "expected a number >= 0 (m)",
       {"-0.002", "-1e300"}},
      {"double --arrangement stacked --length 0.01 --spacing {}",
       "kind = \"double\"\narrangement = \"stacked\"\nlength = 0.01\nspacing = {}\n",
       "--spacing",
       "dfn[0].spacing",
       "expected a positive number (m)",
       {"0", "-0.002"}},
      {"baecher --count 3 --length 0.01 --orientation von_mises --dip 30 --kappa {}",
       "kind = \"baecher\"\ncount = 3\nlength = 0.01\n"
       "orientation = { distribution = \"von_mises\", mean = 30, kappa = {} }\n",
       "--kappa",
       "dfn[0].orientation.kappa",
       "expected a number >= 0 (von Mises concentration)",
       {"-1", "-1e300"}},
      {"baecher --count 3 --length 0.01 --margin {}",
       "kind = \"baecher\"\ncount = 3\nlength = 0.01\nmargin = {}\n",
       "--margin",
       "dfn[0].margin",
       "expected a number >= 0 (m)",
       {"-0.01"}},
      {"baecher --intensity {} --length 0.01",
       "kind = \"baecher\"\nintensity = {}\nlength = 0.01\n",
       "--intensity",
       "dfn[0].intensity",
       "expected a positive number (fracture centres per m^2)",
       {"0", "-5"}},
      {"baecher --p21 {} --length 0.01",
       "kind = \"baecher\"\np21 = {}\nlength = 0.01\n",
       "--p21",
       "dfn[0].p21",
       "expected a positive number (m of fracture per m^2)",
       {"0", "-1e300"}},
      {"baecher --count {} --length 0.01",
       "kind = \"baecher\"\ncount = {}\nlength = 0.01\n",
       "--count",
       "dfn[0].count",
       "expected an integer >= 1 (fractures)",
       {"0"}},
  };
  auto with = [](std::string text, const std::string& v) {
    return text.replace(text.find("{}"), 2, v);
  };
  const std::string out = " --domain 0 0 1 1 --out " + dir() + "/never.csv";
  const std::string spec = dir() + "/spec.toml";
  auto refused = [&](const std::string& options, const std::string& entry,
                     const std::string& option_rule, const std::string& key_rule) {
    std::string err;
    EXPECT_EQ(demdfn("dfn generate --kind " + options + out, nullptr, &err), 1) << options;
    EXPECT_NE(err.find("demdfn: error: " + option_rule), std::string::npos)
        << options << "\n  wanted: " << option_rule << "\n  got: " << err;
    std::ofstream(spec) << "[[dfn]]\n" << entry;
    EXPECT_EQ(demdfn("dfn generate " + spec + out, nullptr, &err), 1) << entry;
    EXPECT_NE(err.find(spec + ":"), std::string::npos) << err;
    EXPECT_NE(err.find(key_rule), std::string::npos)
        << entry << "\n  wanted: " << key_rule << "\n  got: " << err;
  };
  for (const Case& c : cases) {
    for (const std::string& v : c.bad) {
      const std::string got = fmt::format("{}, got {}", c.expected, std::stod(v));
      refused(with(c.options, v), with(c.entry, v), c.option + ": " + got, c.key + ": " + got);
    }
    // Not finite: TOML spells the values as the command line does; both readers refuse them
    // before any domain, by the reader's one rule for numbers.
    if (c.option != "--count")
      for (const std::string v : {"nan", "inf", "-inf"})
        refused(with(c.options, v), with(c.entry, v),
                c.option + ": expected a finite number, got " + v,
                c.key + ": expected a finite number, got " + v);
  }
  // Text that is no number is refused by the command line before it reaches the reader.
  std::string err;
  EXPECT_EQ(demdfn("dfn generate --kind single --length 1x" + out, nullptr, &err), 1);
  EXPECT_NE(err.find("--length: expected a number, got '1x'"), std::string::npos) << err;

  // On the edge of the domain, and huge: taken alike (the same file either way).
  const std::vector<std::pair<std::string, std::string>> taken = {
      {"double --arrangement collinear --length 0.01 --gap 0",
       "kind = \"double\"\narrangement = \"collinear\"\nlength = 0.01\ngap = 0\n"},
      {"double --arrangement distant --length 0.01 --normal-separation 0 --along-separation 0.02",
       "kind = \"double\"\narrangement = \"distant\"\nlength = 0.01\nnormal_separation = 0\n"
       "along_separation = 0.02\n"},
      {"baecher --count 5 --length-dist exponential --length-mean 0.01 --length-max 0 --margin 0",
       "kind = \"baecher\"\ncount = 5\nmargin = 0\n"
       "length = { distribution = \"exponential\", mean = 0.01, max = 0 }\n"},
      {"baecher --count 5 --length 0.01 --orientation von_mises --dip 30 --kappa 0",
       "kind = \"baecher\"\ncount = 5\nlength = 0.01\n"
       "orientation = { distribution = \"von_mises\", mean = 30, kappa = 0 }\n"},
      {"single --length 1e300", "kind = \"single\"\nlength = 1e300\n"},
      {"double --arrangement distant --length 0.01 --along-separation 1e300",
       "kind = \"double\"\narrangement = \"distant\"\nlength = 0.01\nalong_separation = 1e300\n"},
  };
  int k = 0;
  for (const auto& [options, entry] : taken) {
    const std::string a = fmt::format("{}/options{}.csv", dir(), k);
    const std::string b = fmt::format("{}/spec{}.csv", dir(), k++);
    std::ofstream(spec) << "[domain]\nrectangle = [0, 0, 1, 1]\n\n[[dfn]]\n" << entry;
    ASSERT_EQ(
        demdfn("dfn generate --kind " + options + " --domain 0 0 1 1 --out " + a, nullptr, &err), 0)
        << options << "\n"
        << err;
    ASSERT_EQ(demdfn("dfn generate " + spec + " --out " + b, nullptr, &err), 0) << entry << err;
    EXPECT_EQ(slurp(a), slurp(b)) << options;
  }
}

// --domain / --domain-circle are read as the [domain] table of a spec file, by the spec reader
// (config/dfn_spec_file.hpp): a bad domain is refused by the same rule either way, the command
// line naming the options where the spec file names the keys; a good one writes the same file.
TEST(DfnCli, DomainOptionsAndTheSpecFilesDomainTableFollowOneRule) {
  struct Case {
    std::string options;  // the domain options
    std::string table;    // the same [domain] table
    std::string option;   // named for the options
    std::string key;      // named for the spec file
    std::string rule;     // as both say it
  };
  const std::vector<Case> cases = {
      {"--domain 0 0 1 nan", "rectangle = [0, 0, 1, nan]", "--domain", "domain.rectangle",
       "expected a finite number, got nan"},
      {"--domain inf 0 1 1", "rectangle = [inf, 0, 1, 1]", "--domain", "domain.rectangle",
       "expected a finite number, got inf"},
      {"--domain 1 0 0 1", "rectangle = [1, 0, 0, 1]", "--domain", "domain.rectangle",
       "domain: rectangle [1, 0] x [0, 1] is empty: give x0 < x1 and y0 < y1"},
      {"--domain 0 0 1 0", "rectangle = [0, 0, 1, 0]", "--domain", "domain.rectangle",
       "domain: rectangle [0, 1] x [0, 0] is empty: give x0 < x1 and y0 < y1"},
      {"--domain-circle 0 nan 1", "circle = [0, nan, 1]", "--domain-circle", "domain.circle",
       "expected a finite number, got nan"},
      {"--domain-circle 0 0 inf", "circle = [0, 0, inf]", "--domain-circle", "domain.circle",
       "expected a finite number, got inf"},
      {"--domain-circle 0 0 0", "circle = [0, 0, 0]", "--domain-circle", "domain.circle",
       "domain: circle radius 0 must be positive and finite"},
  };
  const std::string entry = "\n[[dfn]]\nkind = \"single\"\nlength = 0.01\n";
  const std::string out = " --out " + dir() + "/never.csv";
  const std::string spec = dir() + "/spec.toml";
  std::string err;
  for (const Case& c : cases) {
    EXPECT_EQ(demdfn("dfn generate --kind single --length 0.01 " + c.options + out, nullptr, &err),
              1)
        << c.options;
    EXPECT_NE(err.find("demdfn: error: " + c.option + ": " + c.rule), std::string::npos)
        << c.options << "\n  got: " << err;
    std::ofstream(spec) << "[domain]\n" << c.table << "\n" << entry;
    EXPECT_EQ(demdfn("dfn generate " + spec + out, nullptr, &err), 1) << c.table;
    EXPECT_NE(err.find(spec + ":"), std::string::npos) << err;
    EXPECT_NE(err.find(c.key + ": " + c.rule), std::string::npos) << c.table << "\n  got: " << err;
  }
  // Both shapes: the one rule of the table, in the options' words.
  EXPECT_EQ(
      demdfn(
          "dfn generate --kind single --length 0.01 --domain 0 0 1 1 --domain-circle 0 0 1" + out,
          nullptr, &err),
      1);
  EXPECT_NE(err.find("demdfn: error: give exactly one of --domain x0 y0 x1 y1 or --domain-circle "
                     "cx cy r"),
            std::string::npos)
      << err;
  std::ofstream(spec) << "[domain]\nrectangle = [0, 0, 1, 1]\ncircle = [0, 0, 1]\n" << entry;
  EXPECT_EQ(demdfn("dfn generate " + spec + out, nullptr, &err), 1);
  EXPECT_NE(err.find("domain: give exactly one of rectangle = [x0, y0, x1, y1] or circle = "
                     "[cx, cy, r]"),
            std::string::npos)
      << err;
  // dfn stats reads its target area the same way, under its own option names.
  const std::string traces = dir() + "/traces.csv";
  std::ofstream(traces) << "0,0,1,1\n";
  EXPECT_EQ(demdfn("dfn stats " + traces + " --circle-area 0.5 0.5 0", nullptr, &err), 1);
  EXPECT_NE(err.find("demdfn: error: --circle-area: domain: circle radius 0 must be positive"),
            std::string::npos)
      << err;

  // Good domains: the same fractures either way.
  const std::vector<std::pair<std::string, std::string>> taken = {
      {"--domain 0 0 0.1 0.05", "rectangle = [0, 0, 0.1, 0.05]"},
      {"--domain 0.5 0.25 2.5 1.25", "rectangle = [0.5, 0.25, 2.5, 1.25]"},
      {"--domain-circle 0.05 0.05 0.05", "circle = [0.05, 0.05, 0.05]"},
  };
  int k = 0;
  for (const auto& [options, table] : taken) {
    const std::string a = fmt::format("{}/options{}.csv", dir(), k);
    const std::string b = fmt::format("{}/spec{}.csv", dir(), k++);
    std::ofstream(spec) << "[domain]\n" << table << "\n" << entry;
    ASSERT_EQ(demdfn("dfn generate --kind single --length 0.01 " + options + " --out " + a, nullptr,
                     &err),
              0)
        << options << "\n"
        << err;
    ASSERT_EQ(demdfn("dfn generate " + spec + " --out " + b, nullptr, &err), 0) << table << err;
    EXPECT_EQ(slurp(a), slurp(b)) << options;
  }
}

}  // namespace
}  // namespace demdfn
