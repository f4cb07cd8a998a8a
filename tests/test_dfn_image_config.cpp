// [[dfn]] kind = "image" in run configurations: the same fractures and removed links as
// `demdfn dfn from-image` followed by kind = "file"; placement by fit (rectangle and disc
// samples) and by pixel size; errors at the key with file and line; the resolved config
// parses back equal; and a small model with a DFN from FracPaQ's Orkney photograph.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.hpp"
#include "config/config_parser.hpp"
#include "config/config_writer.hpp"
#include "config/dfn_spec_file.hpp"
#include "core/error.hpp"
#include "dfn/dfn_spec.hpp"
#include "dfn/fracture_io.hpp"
#include "imaging/image_pipeline.hpp"
#include "imaging/image_reader.hpp"
#include "imaging/image_settings.hpp"
#include "imaging/synthetic_image.hpp"
#include "imaging_test_support.hpp"

namespace demdfn {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::read_file;
using testing::run_demdfn;
using testing::test_dir;
using testing::write_file;

// Two runs agree when their fractures agree to this (m): both come from the same pixel
// traces; only the fit's centring shift, computed as (W - w s) / 2, may differ from zero by
// rounding.
constexpr double kTolerance = 1e-12;

// A bonded sample of 0.5 mm disks without a test: the run inserts the DFN and takes a few
// steps. SHAPE is the [sample] table's body.
std::string run_config(const std::string& sample, const std::string& dfn, int steps = 10) {
  return "[sample]\n" + sample +
         "\n[packing]\ntype = \"hexagonal\"\nradius = 0.5e-3\n[solver]\nsteps = " +
         std::to_string(steps) + "\n[output]\nvtk_interval = 0\n\n" + dfn;
}
const char* kSquare20 = "width = 0.02\nheight = 0.02";
const char* kDisc20 = "shape = \"disc\"\ndiameter = 0.02";

// Writes one example image (case1_crossed.png: 500 x 500 px, case2_disc.png: 560 x 560 px,
// as shipped in examples/images) into `dir`/images (each test its own: ctest runs them in
// parallel processes) and returns the folder.
fs::path example_images(const fs::path& dir, bool disc = false) {
  const ExampleImage e = disc ? example_disc_map() : example_crossed_fractures();
  fs::create_directories(dir / "images");
  write_png(render_fracture_image(e.truth_px, e.render),
            (dir / "images" / (e.name + ".png")).string());
  return dir / "images";
}

std::string quoted(const fs::path& p) {
  std::string text = p.string();
  text.insert(text.begin(), '"');
  text.push_back('"');
  return text;
}

nlohmann::json run(const fs::path& cfg, const fs::path& out) {
  // One thread: on a loaded machine a team of two waits on its barriers far longer than
  // these small models take.
  const auto r = run_demdfn("run " + quoted(cfg) + " --out " + quoted(out) + " -q --threads 1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return nlohmann::json::parse(read_file(out / "summary.json"));
}

void expect_same_fractures(const fs::path& a, const fs::path& b) {
  const FractureSet x = read_fractures((a / "fractures.csv").string());
  const FractureSet y = read_fractures((b / "fractures.csv").string());
  ASSERT_EQ(x.size(), y.size());
  ASSERT_GT(x.size(), 3u);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const Fracture& f = x.fractures[k];
    const Fracture& g = y.fractures[k];
    EXPECT_EQ(f.id, g.id);
    EXPECT_NEAR(f.length(), g.length(), kTolerance) << "fracture " << k;
    ASSERT_EQ(f.points.size(), g.points.size()) << "fracture " << k;
    for (std::size_t i = 0; i < f.points.size(); ++i) {
      EXPECT_NEAR(f.points[i].x, g.points[i].x, kTolerance) << "fracture " << k << " point " << i;
      EXPECT_NEAR(f.points[i].y, g.points[i].y, kTolerance) << "fracture " << k << " point " << i;
    }
  }
}

// A shortest round-trip decimal, so that the command line gets exactly the double.
std::string exact(double v) {
  return nlohmann::json(v).dump();
}

TEST(DfnImageConfig, SameFracturesAndRemovedLinksAsFromImageThenFile) {
  const fs::path dir = test_dir("dfn_image_config/equal");
  const fs::path image = example_images(dir) / "case1_crossed.png";
  // Non-default settings throughout, written once as command-line flags and once as keys.
  const double pixel_size = 0.02 / 400.0;
  const auto cli =
      run_demdfn("dfn from-image " + quoted(image) + " --out " + quoted(dir / "cli") +
                 " --crop 50 60 450 460 --pixel-size " + exact(pixel_size) +
                 " --smooth 0.5 --threshold 120 --close 3 --min-component 20 --fill-holes 12"
                 " --thinning guo-hall --spur 12 --tolerance 0.8 --min-length 12 --join-angle 35");
  ASSERT_EQ(cli.exit_code, 0) << cli.output;
  write_file(dir / "file.toml",
             run_config(kSquare20, "[[dfn]]\nkind = \"file\"\npath = \"cli/dfn.csv\"\n"));
  write_file(dir / "image.toml",
             run_config(kSquare20,
                        "[[dfn]]\nkind = \"image\"\npath = " + quoted(image) +
                            "\ncrop = [50, 60, 450, 460]\npixel_size = " + exact(pixel_size) +
                            "\nsmooth = 0.5\nthreshold = 120\nclose = 3\nmin_component = 20\n"
                            "fill_holes = 12\nthinning = \"guo-hall\"\nspur = 12\ntolerance = 0.8\n"
                            "min_length = 12\njoin_angle = 35\n"));
  const auto from_file = run(dir / "file.toml", dir / "run_file");
  const auto from_image = run(dir / "image.toml", dir / "run_image");
  expect_same_fractures(dir / "run_file", dir / "run_image");
  EXPECT_EQ(from_image["removed_links"], from_file["removed_links"]);
  EXPECT_GT(from_image["removed_links"].get<int>(), 50);
  EXPECT_EQ(from_image["fractures"], from_file["fractures"]);
  // The pipeline ran with the same options, and its pictures and report are in the run folder.
  const auto cli_report = nlohmann::json::parse(read_file(dir / "cli" / "report.json"));
  const auto run_report =
      nlohmann::json::parse(read_file(dir / "run_image" / "dfn_image" / "report.json"));
  EXPECT_EQ(run_report["options"], cli_report["options"]);
  for (const char* f :
       {"01-grey.png", "03-binary.png", "04-cleaned.png", "05-skeleton.png", "06-traces.png"})
    EXPECT_TRUE(fs::exists(dir / "run_image" / "dfn_image" / f)) << f;
}

TEST(DfnImageConfig, FitPlacesTheImageOnARectangularSample) {
  // Default placement: the 500 x 500 px image fills the 20 mm square sample, as --width 0.02.
  const fs::path dir = test_dir("dfn_image_config/fit");
  const fs::path image = example_images(dir) / "case1_crossed.png";
  const auto cli =
      run_demdfn("dfn from-image " + quoted(image) + " --width 0.02 --out " + quoted(dir / "cli"));
  ASSERT_EQ(cli.exit_code, 0) << cli.output;
  write_file(dir / "file.toml",
             run_config(kSquare20, "[[dfn]]\nkind = \"file\"\npath = \"cli/dfn.csv\"\n"));
  write_file(dir / "image.toml", run_config(kSquare20, "[[dfn]]\nkind = \"image\"\npath = " +
                                                           quoted(image) + "\npictures = false\n"));
  const auto from_file = run(dir / "file.toml", dir / "run_file");
  const auto from_image = run(dir / "image.toml", dir / "run_image");
  expect_same_fractures(dir / "run_file", dir / "run_image");
  EXPECT_EQ(from_image["removed_links"], from_file["removed_links"]);
  EXPECT_FALSE(fs::exists(dir / "run_image" / "dfn_image"));
}

TEST(DfnImageConfig, FitCutsTheImageToADiscSample) {
  // A disc sample: the largest disc centred in the 560 x 560 px image, scaled to the 20 mm
  // disc, as --disc 280 280 280 --pixel-size 0.02/560.
  const fs::path dir = test_dir("dfn_image_config/disc");
  const fs::path image = example_images(dir, true) / "case2_disc.png";
  const auto cli =
      run_demdfn("dfn from-image " + quoted(image) + " --background-median 31 --disc 280 280 280 " +
                 "--pixel-size " + exact(0.02 / 560.0) + " --out " + quoted(dir / "cli"));
  ASSERT_EQ(cli.exit_code, 0) << cli.output;
  write_file(dir / "file.toml",
             run_config(kDisc20, "[[dfn]]\nkind = \"file\"\npath = \"cli/dfn.csv\"\n"));
  write_file(dir / "image.toml",
             run_config(kDisc20, "[[dfn]]\nkind = \"image\"\npath = " + quoted(image) +
                                     "\nbackground_median = 31\n"));
  const auto from_file = run(dir / "file.toml", dir / "run_file");
  const auto from_image = run(dir / "image.toml", dir / "run_image");
  expect_same_fractures(dir / "run_file", dir / "run_image");
  EXPECT_EQ(from_image["removed_links"], from_file["removed_links"]);
  // Every trace lies in the sample's disc (centre (0.01, 0.01), radius 0.01).
  for (const Fracture& f : read_fractures((dir / "run_image" / "fractures.csv").string()).fractures)
    for (const Vec2& p : f.points) EXPECT_LE(std::hypot(p.x - 0.01, p.y - 0.01), 0.01 + 1e-12);
}

TEST(DfnImageConfig, ResumedRunKeepsTheImageFractures) {
  const fs::path dir = test_dir("dfn_image_config/resume");
  const fs::path image = example_images(dir) / "case1_crossed.png";
  write_file(
      dir / "run.toml",
      run_config(kSquare20, "[[dfn]]\nkind = \"image\"\npath = " + quoted(image) + "\n", 300));
  const auto whole = run(dir / "run.toml", dir / "whole");
  const std::string parts = quoted(dir / "parts");
  ASSERT_EQ(run_demdfn("run " + quoted(dir / "run.toml") + " --out " + parts +
                       " -q --threads 1 --time-limit 1e-9")
                .exit_code,
            0);
  ASSERT_FALSE(fs::exists(dir / "parts" / "summary.json"));  // stopped before the end
  const auto resumed = run_demdfn("run --resume " + parts + " -q --threads 1");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  const auto summary = nlohmann::json::parse(read_file(dir / "parts" / "summary.json"));
  EXPECT_EQ(summary["state_hash"], whole["state_hash"]);
  EXPECT_EQ(summary["fractures"], whole["fractures"]);
  EXPECT_EQ(summary["removed_links"], whole["removed_links"]);
  EXPECT_EQ(summary["joint_contact_pairs"], whole["joint_contact_pairs"]);
  EXPECT_EQ(read_file(dir / "parts" / "fracture_coupling.csv"),
            read_file(dir / "whole" / "fracture_coupling.csv"));
  expect_same_fractures(dir / "whole", dir / "parts");
}

// ---------------------------------------------------------------------------------------
// Errors

struct ErrorCase {
  std::string dfn;      // the [[dfn]] table's body
  std::string message;  // expected in the error, after "cfg.toml:L:C: "
  int line;             // line of the offending key, counted in the whole config
  bool cli = false;     // also through `demdfn validate`
};

TEST(DfnImageConfig, ConfigErrorsNameFileLineKeyAndRule) {
  const fs::path dir = test_dir("dfn_image_config/errors");
  const std::string image = quoted(example_images(dir) / "case1_crossed.png");
  const std::string header = run_config(kSquare20, "[[dfn]]\nkind = \"image\"\n");
  const int first =
      static_cast<int>(std::count(header.begin(), header.end(), '\n')) + 1;  // line after kind
  const std::vector<ErrorCase> cases = {
      {"", "dfn[0].path: missing required key (the fracture file, or the image", first - 2, true},
      {"path = " + image + "\ntreshold = 200\n",
       "dfn[0].treshold: unknown key (did you mean 'threshold'?)", first + 1, true},
      {"path = " + image + "\nbackground-median = 41\n",
       "dfn[0].background-median: unknown key; TOML keys use '_' where the command line uses '-': "
       "write "
       "background_median",
       first + 1},
      {"path = \"nope.png\"\n",
       "dfn[0].path: no such image file '" + (dir / "nope.png").string() + "'", first, true},
      {"path = " + image + "\nthreshold = 300\n",
       "dfn[0].threshold: threshold 300: expected a grey level between 0 and 255", first + 1, true},
      {"path = " + image + "\nthreshold = \"bright\"\n",
       "dfn[0].threshold: threshold 'bright': expected otsu, adaptive or a grey level", first + 1},
      {"path = " + image + "\nthreshold = true\n", "dfn[0].threshold: expected \"otsu\"",
       first + 1},
      {"path = " + image + "\nthreshold = \"adaptive\"\nadaptive_block = 4\n",
       "dfn[0].adaptive_block: adaptive threshold block 4 px: expected an odd size from 3 to 4095",
       first + 2},
      {"path = " + image + "\nthinning = \"fast\"\n", "dfn[0].thinning: thinning 'fast'",
       first + 1},
      {"path = " + image + "\npreset = \"selfie\"\n",
       "dfn[0].preset: unknown preset 'selfie': expected outcrop-photo, drone-orthomosaic",
       first + 1, true},
      {"path = " + image + "\nridge = -1\n", "dfn[0].ridge: line filter scale -1 px", first + 1},
      {"path = " + image + "\nclose = 2.5\n", "dfn[0].close: expected an integer, got 2.5",
       first + 1},
      {"path = " + image + "\npixel_size = 1e-4\nfit = true\n",
       "dfn[0].fit: fit = true scales the image", first + 2},
      {"path = " + image + "\nfit = false\n", "dfn[0].fit: fit = false needs the scale", first + 1},
      {"path = " + image + "\ncrop = [0, 0, 10, 10]\ndisc = [50, 50, 10]\n",
       "dfn[0].disc: give either crop or disc, not both", first + 2},
      {"path = " + image + "\ncrop = [10, 10, 5, 50]\n",
       "dfn[0].crop: crop rectangle (10, 10) - (5, 50): expected x0 < x1", first + 1},
  };
  for (const ErrorCase& c : cases) {
    const std::string text = header + c.dfn;
    const fs::path cfg = write_file(dir / "cfg.toml", text);
    try {
      parse_config(text, cfg.string());
      ADD_FAILURE() << "no error for:\n" << c.dfn;
    } catch (const Error& e) {
      const std::string prefix = cfg.string() + ":" + std::to_string(c.line) + ":";
      EXPECT_THAT(e.what(), HasSubstr(prefix)) << c.dfn;
      EXPECT_THAT(e.what(), HasSubstr(c.message)) << c.dfn;
    }
    if (!c.cli) continue;  // the program for a few (each call costs a process start)
    const auto r = run_demdfn("validate " + quoted(cfg));
    EXPECT_EQ(r.exit_code, 1) << c.dfn << r.output;
    EXPECT_THAT(r.output,
                HasSubstr("demdfn: error: " + cfg.string() + ":" + std::to_string(c.line) + ":"))
        << r.output;
  }
}

TEST(DfnImageConfig, ImageErrorsAtRunTimeNameTheEntry) {
  // What only the image can tell: not an image, a region outside it, no traces at all.
  const fs::path dir = test_dir("dfn_image_config/run_errors");
  write_file(dir / "fake.png", "this is not a PNG file\n");
  const std::string header = run_config(kSquare20, "[[dfn]]\nkind = \"image\"\n");
  const int entry = static_cast<int>(std::count(header.begin(), header.end(), '\n')) - 1;
  const std::string image = quoted(example_images(dir) / "case1_crossed.png");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"path = \"fake.png\"\n", "dfn[0] (kind = \"image\"): path: " + (dir / "fake.png").string()},
      {"path = " + image + "\ncrop = [0, 0, 600, 400]\n",
       "dfn[0] (kind = \"image\"): crop: crop rectangle (0, 0) - "
       "(600, 400) px: not inside the 500 x 500 image"},
      {"path = " + image + "\nthreshold = 0\nfill_holes = 0\n",
       "dfn[0] (kind = \"image\"): no fracture traces found in"},
  };
  for (const auto& [dfn, message] : cases) {
    const fs::path cfg = write_file(dir / "cfg.toml", header + dfn);
    const auto r =
        run_demdfn("run " + quoted(cfg) + " --out " + quoted(dir / "out") + " -q --threads 1");
    EXPECT_EQ(r.exit_code, 1) << dfn << r.output;
    EXPECT_THAT(r.output, HasSubstr(cfg.string() + ":" + std::to_string(entry) + ":1: " + message))
        << r.output;
  }
}

TEST(DfnImageConfig, ResolvedConfigParsesBackEqualWithAnAbsolutePath) {
  const fs::path dir = test_dir("dfn_image_config/round_trip");
  fs::copy_file(example_images(dir) / "case1_crossed.png", dir / "map.png");
  const std::string text =
      run_config(kSquare20,
                 "[[dfn]]\nkind = \"image\"\npath = \"map.png\"\nset = 2\naperture = 1e-4\n"
                 "threshold = \"otsu\"\nfractures = \"dark\"\nclose = 3\nspur = 12.5\n"
                 "join = false\ncrop = [10, 20, 490, 480]\noffset = [0.001, -0.002]\n"
                 "clip = true\npictures = false\n");
  const Config c = parse_config(text, (dir / "cfg.toml").string());
  ASSERT_EQ(c.dfn.size(), 1u);
  EXPECT_EQ(c.dfn[0].image.path, (dir / "map.png").string());
  const std::string resolved = to_toml(c);
  const Config back = parse_config(resolved, (dir / "elsewhere" / "config.toml").string());
  EXPECT_EQ(back, c) << resolved;
  EXPECT_EQ(back.dfn, c.dfn);
  // The entry itself reads back to the same spec.
  const DfnSpec& spec = back.dfn.at(0);
  EXPECT_EQ(spec.kind, DfnSpec::Kind::image);
  EXPECT_EQ(spec.set, 2);
  EXPECT_TRUE(spec.image.fit);  // neither pixel_size nor width: fitted to the sample
  EXPECT_EQ(spec.image.settings.join, false);
  EXPECT_EQ(spec.image.settings.spur, 12.5);
}

TEST(DfnImageConfig, UnsetSettingsKeepThePipelineDefaults) {
  const ImagePipelineOptions d{};
  const ImagePipelineOptions o = image_pipeline_options(ImageSettings{});
  EXPECT_EQ(o.binarise.method, d.binarise.method);
  EXPECT_EQ(o.clean.fill_holes, d.clean.fill_holes);
  EXPECT_EQ(o.graph.spur, d.graph.spur);
  EXPECT_EQ(o.min_length, d.min_length);
  EXPECT_EQ(o.region.kind, ImageRegion::Kind::whole);
  EXPECT_FALSE(o.scale.physical());
}

TEST(DfnImageConfig, ImageEntriesInDfnSpecFiles) {
  // `dfn generate` builds image entries too, fitted to the spec file's domain.
  const fs::path dir = test_dir("dfn_image_config/generate");
  write_file(dir / "spec.toml",
             "[domain]\nrectangle = [0, 0, 0.1, 0.1]\n[[dfn]]\nkind = \"image\"\npath = " +
                 quoted(example_images(dir) / "case1_crossed.png") + "\n");
  const auto r =
      run_demdfn("dfn generate " + quoted(dir / "spec.toml") + " --out " + quoted(dir / "dfn.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const FractureSet truth = example_truth_model(example_crossed_fractures());
  const FractureSet got = read_fractures((dir / "dfn.csv").string());
  EXPECT_EQ(got.size(), truth.size());
  EXPECT_NEAR(got.total_length(), truth.total_length(), 0.05 * truth.total_length());
}

// ---------------------------------------------------------------------------------------
// Real data

TEST(DfnImageConfig, OrkneyPhotographInASmallModel) {
  const std::string jpg = imaging_test::fracpaq_file("Orkney1a.jpg");
  if (jpg.empty()) GTEST_SKIP() << "../shared/data/fracpaq/Orkney1a.jpg is not available";
  const fs::path dir = test_dir("dfn_image_config/orkney");
  // The settings of docs/imaging.md for this photograph; the 512 px image fills a 40 mm sample.
  write_file(dir / "run.toml",
             run_config("width = 0.04\nheight = 0.04",
                        "[[dfn]]\nkind = \"image\"\npath = " + quoted(fs::path(jpg)) +
                            "\nsmooth = 1.5\nbackground_median = 41\nthreshold = 221\nclose = 3\n"
                            "min_component = 100\nspur = 15\nbridge = 30\nmin_length = 25\n",
                        300));
  const auto summary = run(dir / "run.toml", dir / "out");
  EXPECT_EQ(summary["steps"].get<int>(), 300);
  const FractureSet inserted = read_fractures((dir / "out" / "fractures.csv").string());
  EXPECT_EQ(summary["fractures"].get<std::size_t>(), inserted.size());
  EXPECT_GE(inserted.size(), 20u);  // docs/imaging.md: 24 traces
  EXPECT_NEAR(inserted.total_length(), 1987.0 * 0.04 / 512.0, 0.05 * 1987.0 * 0.04 / 512.0);
  // A line crossing a hexagonal lattice of spacing d = 2R cuts on average 4 sqrt(3) / (pi d)
  // links per unit length (bond density 2 sqrt(3) / d^2 times mean projected length 2d / pi):
  // about 2.2 per millimetre here. Traces that cross or run close together share links.
  const double expected = 4.0 * std::sqrt(3.0) / (M_PI * 1e-3) * inserted.total_length();
  EXPECT_GT(summary["removed_links"].get<double>(), 0.75 * expected);
  EXPECT_LT(summary["removed_links"].get<double>(), 1.1 * expected);
  EXPECT_GT(summary["joint_particles"].get<int>(), 200);
  const auto report = nlohmann::json::parse(read_file(dir / "out" / "dfn_image" / "report.json"));
  EXPECT_EQ(report["traces"]["count"].get<std::size_t>(), inserted.size());
  EXPECT_TRUE(fs::exists(dir / "out" / "dfn_image" / "06-traces.png"));
}

}  // namespace
}  // namespace demdfn
