// `demdfn dfn from-image` end to end: the output folder (DFN in every format, report.json,
// stage pictures) and a clear message with a non-zero exit for bad values.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "dfn/fracture_io.hpp"
#include "imaging/synthetic_image.hpp"
#include "imaging_test_support.hpp"

namespace demdfn {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

struct CommandResult {
  int status = -1;
  std::string output;  // stdout and stderr
};

CommandResult run_demdfn(const std::string& args, const std::string& dir) {
  const std::string log = (fs::path(dir) / "command.log").string();
  const std::string cmd =
      std::string("\"") + DEMDFN_BINARY + "\" " + args + " > \"" + log + "\" 2>&1";
  CommandResult r;
  const int raw = std::system(cmd.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  r.output = ss.str();
  return r;
}

// Each test has its own folder (images, command log, outputs): ctest runs the tests of this
// suite as separate processes at the same time.
class FromImageCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = imaging_test::output_dir(std::string("cli_") + info->name());
    write_example_images(dir_);
  }
  std::string dir_;
  std::string image() const { return (fs::path(dir_) / "case1_crossed.png").string(); }
};

TEST_F(FromImageCli, WritesTheDfnReportAndPictures) {
  const std::string out = (fs::path(dir_) / "case1_out").string();
  const CommandResult r = run_demdfn(
      "dfn from-image \"" + image() + "\" --pixel-size 2e-4 --out \"" + out + "\"", dir_);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("7 traces"));
  for (const char* f :
       {"dfn.csv", "dfn.txt", "dfn.geojson", "dfn.json", "dfn.vtp", "report.json", "01-grey.png",
        "03-binary.png", "04-cleaned.png", "05-skeleton.png", "06-traces.png"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  std::ifstream in(fs::path(out) / "report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  EXPECT_EQ(report["traces"]["count"], 7);
  EXPECT_EQ(report["traces"]["unit"], "m");
  EXPECT_EQ(report["skeleton"]["nodes_by_degree"]["4"], 3);
  EXPECT_EQ(report["skeleton"]["nodes_by_degree"]["3"], 2);
  EXPECT_EQ(report["options"]["scale"]["pixel_size"], 2e-4);
  // The files read back through the DFN readers.
  const FractureSet csv = read_fractures((fs::path(out) / "dfn.csv").string());
  const FractureSet json = read_fractures((fs::path(out) / "dfn.json").string());
  EXPECT_EQ(csv.size(), 7u);
  EXPECT_NEAR(json.total_length(), report["traces"]["total_length"].get<double>(), 1e-9);
  ASSERT_TRUE(json.domain.has_value());
  EXPECT_NEAR(json.domain->x1, 0.1, 1e-12);
}

TEST_F(FromImageCli, DiscAndWidthScaling) {
  const std::string out = (fs::path(dir_) / "case2_out").string();
  const std::string img = (fs::path(dir_) / "case2_disc.png").string();
  const CommandResult r = run_demdfn(
      "dfn from-image \"" + img +
          "\" --width 0.112 --background-median 31 --disc 280 280 250 --out \"" + out + "\"",
      dir_);
  ASSERT_EQ(r.status, 0) << r.output;
  const FractureSet dfn = read_fractures((fs::path(out) / "dfn.json").string());
  ASSERT_TRUE(dfn.domain.has_value());
  EXPECT_EQ(dfn.domain->shape, Domain::Shape::circle);
  EXPECT_NEAR(dfn.domain->radius, 0.05, 1e-12);  // 250 px at 0.112 m / 560 px
  EXPECT_EQ(dfn.size(), 8u);
}

// A preset scaled to the 500 px image, with the options given over it.
TEST_F(FromImageCli, PresetScaledToTheImageWithOptionsOverIt) {
  const std::string out = (fs::path(dir_) / "preset_out").string();
  const CommandResult r = run_demdfn(
      "dfn from-image \"" + image() + "\" --preset thin-section --spur 3 --out \"" + out + "\"",
      dir_);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("preset thin-section for 500 x 500 px"));
  std::ifstream in(fs::path(out) / "report.json");
  const nlohmann::json o = nlohmann::json::parse(in)["options"];
  EXPECT_DOUBLE_EQ(o["binarise"]["ridge"].get<double>(), 1.5 * 500 / 512);
  EXPECT_DOUBLE_EQ(o["binarise"]["smooth"].get<double>(), 1.0 * 500 / 512);
  EXPECT_EQ(o["clean"]["close"], 5);      // 5 x 500 / 512 = 4.9, rounded to 5 (odd)
  EXPECT_EQ(o["clean"]["max_width"], 6);  // 6 x 500 / 512 = 5.9
  EXPECT_DOUBLE_EQ(o["graph"]["spur"].get<double>(), 3.0);  // given: over the preset
}

TEST_F(FromImageCli, BadValuesFailWithAClearMessage) {
  const std::string out = (fs::path(dir_) / "bad_out").string();
  const std::string base = "dfn from-image \"" + image() + "\" --out \"" + out + "\" ";
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           {"--threshold 300", "threshold 300: expected a grey level between 0 and 255"},
           {"--threshold bright",
            "--threshold: threshold 'bright': expected otsu, adaptive or a grey level"},
           {"--fractures grey", "fractures 'grey': expected dark or bright"},
           {"--pixel-size 0", "pixel size 0 m: expected a positive number"},
           {"--pixel-size 1e-4 --width 0.05", "either the pixel size or the image width"},
           {"--spur -2", "spur length -2 px"},
           {"--background-median 8", "background median kernel 8 px"},
           {"--disc 100 100 200", "not inside the 500 x 500 image"},
           {"--crop 10 10 5 50", "expected x0 < x1 and y0 < y1"},
           {"--crop 0 0 10 10 --disc 50 50 10", "either --crop or --disc"},
           {"--thinning fast", "thinning 'fast'"},
           {"--preset selfie", "unknown preset 'selfie': expected outcrop-photo"},
           {"--ridge -1", "line filter scale -1 px"},
           {"--max-width -3", "maximum width -3 px"},
       }) {
    const CommandResult r = run_demdfn(base + c.args, dir_);
    EXPECT_EQ(r.status, 1) << c.args << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr("demdfn: error: ")) << c.args;
    EXPECT_THAT(r.output, HasSubstr(c.message)) << c.args;
  }
  const std::string missing = (fs::path(dir_) / "missing.png").string();
  const CommandResult m =
      run_demdfn("dfn from-image \"" + missing + "\" --out \"" + out + "\"", dir_);
  EXPECT_EQ(m.status, 1);
  EXPECT_THAT(m.output, HasSubstr(missing + ": no such image file"));
  const CommandResult three = run_demdfn(base + "--crop 1 2 3", dir_);
  EXPECT_NE(three.status, 0);
}

}  // namespace
}  // namespace demdfn
