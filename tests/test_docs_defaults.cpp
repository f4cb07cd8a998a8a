// The defaults the prose of docs/ states because its explanation needs the number, read from
// the code that owns them: a changed default fails here until the page says the new value.
// Every other default is left to its owner's own statement: configuration keys to the
// generated docs/config.md (ConfigSchema.TheCommittedReferenceIsTheGeneratedOne), command-line
// options to `demdfn <command> --help`, which prints them from the same structs.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "config/descriptor.hpp"
#include "coupling/fracture_coupling.hpp"
#include "dfn/topology.hpp"
#include "imaging/image_pipeline.hpp"
#include "inversion/binarise.hpp"
#include "inversion/crack_matching.hpp"
#include "inversion/window_sweep.hpp"
#include "measure/window_layout.hpp"
#include "output/measure_params.hpp"

namespace demdfn {
namespace {

namespace fs = std::filesystem;

// A statement of a page: a pattern (whitespace in it matches any run of spaces and line
// breaks, as the prose wraps) whose groups are numbers ("0.25", "1e-6", "1/3"), and the
// values the code owns for them.
struct Statement {
  std::string page;
  std::string pattern;
  std::vector<double> owned;
};

double number_of(const std::string& text) {
  if (const auto slash = text.find('/'); slash != std::string::npos)
    return std::stod(text.substr(0, slash)) / std::stod(text.substr(slash + 1));
  return std::stod(text);
}

std::string page(const std::string& name) {
  return testing::read_file(fs::path(DEMDFN_SOURCE_DIR) / "docs" / name);
}

TEST(DocsDefaults, NumbersThePagesStateAreTheOwnersDefaults) {
  const ImagePipelineOptions image;
  const std::vector<double> ratios = default_window_ratios();
  const std::string num = R"(([0-9][0-9.e+-]*(?:/[0-9]+)?))";
  const std::vector<Statement> statements = {
      // dfn.md: the topology's snapping tolerance and the coupling's tolerances.
      {"dfn.md",
       R"(\*\*Snapping tolerance\*\* \(`--tolerance`, default )" + num + " of the diagonal",
       {kDefaultRelativeTolerance}},
      {"dfn.md",
       R"(-touch_tolerance \* mean radius` \(default )" + num + R"(\))",
       {CouplingOptions{}.touch_tolerance}},
      {"dfn.md",
       R"(`crossing_tolerance \* mean radius` \(default )" + num + R"(\))",
       {CouplingOptions{}.crossing_tolerance}},
      // coordination.md: window spacing, grid phases, the binarisation margin, matching and
      // the swept window sizes.
      {"coordination.md", "s = " + num + " R_w by default", {kDefaultSpacingFactor}},
      {"coordination.md",
       "The default K = " + num + " holds",
       {static_cast<double>(MeasureParams{}.grid_phases)}},
      {"coordination.md",
       "threshold = matrix value − " + num + R"(\.)",
       {ThresholdOptions{}.margin}},
      {"coordination.md", "`min_fraction` \\(default " + num, {MatchOptions{}.min_fraction}},
      {"coordination.md",
       "`ratios` \\(default " + num + ", " + num + ", …, " + num + R"(\))",
       {ratios.front(), ratios.at(1), ratios.back()}},
      // imaging.md: the pipeline's table.
      {"imaging.md",
       "`--adaptive-offset` " + num + " over `--adaptive-block` " + num + " px",
       {image.binarise.adaptive_offset, static_cast<double>(image.binarise.adaptive_block)}},
      {"imaging.md", "`graph.spur` `--spur` " + num + " px", {image.graph.spur}},
      {"imaging.md", "`graph.bridge_angle_deg` " + num + "°", {image.graph.bridge_angle_deg}},
      {"imaging.md",
       "`--junction-merge`, default −" + num + ": " + num + " x the local",
       {-image.graph.junction_merge, image.graph.junction_merge_factor}},
      {"imaging.md", "`--bridge` > 0 \\(default " + num + "\\)", {image.graph.bridge_gap}},
  };
  for (const Statement& s : statements) {
    const std::string text = page(s.page);
    ASSERT_FALSE(text.empty()) << s.page;
    // Any run of whitespace in the text reads as one space.
    const std::string flat = std::regex_replace(text, std::regex(R"(\s+)"), " ");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(flat, m, std::regex(s.pattern)))
        << "docs/" << s.page << " no longer says: " << s.pattern;
    ASSERT_EQ(m.size(), s.owned.size() + 1) << s.pattern;
    for (std::size_t k = 0; k < s.owned.size(); ++k)
      EXPECT_DOUBLE_EQ(number_of(m[k + 1].str()), s.owned[k])
          << "docs/" << s.page << " says " << m[0].str() << "; the code's default is "
          << s.owned[k];
  }
}

// The default of a configuration key as its descriptor has it, without the quotes of a string.
std::string key_default(const std::string& section, const std::string& key) {
  for (const SectionInfo& s : config_schema())
    if (s.path == section)
      for (const KeyInfo& k : s.keys)
        if (k.name == key) {
          std::string text = k.default_text;
          if (text.size() >= 2 && text.front() == '"') text = text.substr(1, text.size() - 2);
          return text;
        }
  ADD_FAILURE() << "no key " << section << "." << key;
  return {};
}

// Where a page calls a choice "the default" while it explains the choices, the choice is the
// key's descriptor's default.
TEST(DocsDefaults, ChoicesThePagesCallTheDefaultAreTheDescriptorsDefaults) {
  struct Choice {
    std::string page, pattern, section, key;
  };
  const std::vector<Choice> choices = {
      {"coordination.md", "`([a-z-]+)` \\(default: intact bonds", "measure", "rule"},
      {"coordination.md", "\\*\\*([a-z]+)\\*\\* \\(default\\): ceil", "measure", "layout"},
      {"coordination.md", "`([a-z-]+)` \\(default\\): the ends from the coordination deficit",
       "measure", "length_estimator"},
      {"dfn.md", "`([a-z]+)` \\(the default everywhere a map is fitted", "dfn", "flip_y"},
      {"dfn.md", "`([a-z]+)` \\(the default of `\\[material.joint\\] model`", "material.joint",
       "model"},
  };
  // The image pipeline's threshold (a command-line option and an entry key whose default is
  // "the pipeline's").
  const std::string imaging = std::regex_replace(page("imaging.md"), std::regex(R"(\s+)"), " ");
  std::smatch threshold;
  ASSERT_TRUE(
      std::regex_search(imaging, threshold, std::regex("`--threshold`: `([a-z]+)` \\(default;")));
  EXPECT_EQ(threshold[1].str(), to_string(ImagePipelineOptions{}.binarise.method));
  for (const Choice& c : choices) {
    const std::string flat = std::regex_replace(page(c.page), std::regex(R"(\s+)"), " ");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(flat, m, std::regex(c.pattern)))
        << "docs/" << c.page << " no longer says: " << c.pattern;
    EXPECT_EQ(m[1].str(), key_default(c.section, c.key))
        << "docs/" << c.page << ": " << m[0].str() << " (" << c.section << "." << c.key << ")";
  }
}

}  // namespace
}  // namespace demdfn
