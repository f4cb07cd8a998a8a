// The FracPaQ sample files in ../shared/data/fracpaq: trace counts (checked independently
// with a separate script when the test was written: 2161, 445 and 13), topology of the
// I/Y/X test file, and corrupted copies failing with file, line and column.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "dfn/fracture_io.hpp"
#include "dfn/topology.hpp"
#include "dfn_test_support.hpp"

namespace demdfn {
namespace {

namespace fs = std::filesystem;

std::string fracpaq_dir() {
  return test::shared_dir() + "/data/fracpaq";
}

#define REQUIRE_SHARED_DATA()                                  \
  if (!fs::is_directory(fracpaq_dir()))                        \
  GTEST_SKIP() << "shared data not found at " << fracpaq_dir() \
               << " (the FracPaQ sample files live beside the repository, in ../shared)"

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Sample {
  const char* name;
  std::size_t traces;
};
constexpr Sample kSamples[] = {
    {"Fractures_H12Z.txt", 2161}, {"SD11A.txt", 445}, {"IYXtest1_converted.txt", 13}};

TEST(DfnFracPaq, EverySampleImportsWithItsTraceCount) {
  REQUIRE_SHARED_DATA();
  for (const Sample& s : kSamples) {
    ImportReport rep;
    const FractureSet set =
        read_fractures(fracpaq_dir() + "/" + s.name, FractureFormat::fracpaq, {}, &rep);
    EXPECT_EQ(set.size(), s.traces) << s.name;
    EXPECT_EQ(rep.records, s.traces) << s.name;
    EXPECT_EQ(rep.skipped, 0u) << s.name;
    for (const auto& f : set.fractures) ASSERT_GE(f.points.size(), 2u);
  }
  // The .txt extension selects the format by itself.
  EXPECT_EQ(read_fractures(fracpaq_dir() + "/SD11A.txt").size(), 445u);
}

TEST(DfnFracPaq, IyxTestFileHasFiveCrossingsAndNoAbutments) {
  REQUIRE_SHARED_DATA();
  // Four horizontal traces cross the vertical polyline at x = 41.5 and one long trace
  // (16..85 at y = 48.5) crosses it too; three stop 0.5 short of it (no contact) and four
  // are isolated: X = 5, Y = 0, I = 2 x 13.
  const FractureSet set = read_fractures(fracpaq_dir() + "/IYXtest1_converted.txt");
  const Topology t = build_topology(set, {0.0, std::nullopt, false});
  EXPECT_EQ(t.x_nodes, 5u);
  EXPECT_EQ(t.y_nodes, 0u);
  EXPECT_EQ(t.i_nodes, 26u);
  // With a tolerance of 0.6, the trace stopping 0.5 short of the vertical one (y = 60.5) and
  // the one overshooting it by 0.5 (y = 53.5) both abut it: Y = 2, that crossing is no
  // longer an X, and two ends are no longer free.
  const Topology loose = build_topology(set, {0.6, std::nullopt, false});
  EXPECT_EQ(loose.y_nodes, 2u);
  EXPECT_EQ(loose.x_nodes, 4u);
  EXPECT_EQ(loose.i_nodes, 24u);
}

// Splits keeping each line's ending, so that a corrupted copy keeps the file's style.
std::vector<std::pair<std::string, std::string>> lines_with_endings(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t start = 0;
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (text[k] != '\n' && text[k] != '\r') continue;
    std::size_t e = k + 1;
    if (text[k] == '\r' && e < text.size() && text[e] == '\n') ++e;
    out.emplace_back(text.substr(start, k - start), text.substr(k, e - k));
    start = e;
    k = e - 1;
  }
  if (start < text.size()) out.emplace_back(text.substr(start), "");
  return out;
}

// 1-based column of the n-th (0-based) token of a line split on tabs, spaces and commas.
std::size_t token_column(const std::string& line, int n, std::size_t* length) {
  int seen = -1;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const bool sep = line[k] == ' ' || line[k] == '\t' || line[k] == ',';
    const bool start =
        !sep && (k == 0 || line[k - 1] == ' ' || line[k - 1] == '\t' || line[k - 1] == ',');
    if (start && ++seen == n) {
      std::size_t e = k;
      while (e < line.size() && line[e] != ' ' && line[e] != '\t' && line[e] != ',') ++e;
      *length = e - k;
      return k + 1;
    }
  }
  return 0;
}

std::string join(const std::vector<std::pair<std::string, std::string>>& lines) {
  std::string s;
  for (const auto& [l, e] : lines) s += l + e;
  return s;
}

void expect_message(const std::string& path, const std::string& fragment) {
  try {
    read_fractures(path, FractureFormat::fracpaq);
    ADD_FAILURE() << path << " was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
        << "message: " << e.what() << "\nexpected: " << fragment;
  }
}

TEST(DfnFracPaq, CorruptedCopiesFailWithFileLineAndColumn) {
  REQUIRE_SHARED_DATA();
  fs::create_directories(test::output_dir());
  for (const Sample& s : kSamples) {
    const auto lines = lines_with_endings(slurp(fracpaq_dir() + "/" + s.name));
    ASSERT_GE(lines.size(), s.traces);
    const std::size_t target = s.traces / 2;  // 0-based line index to corrupt
    // 1. A coordinate that is not a number (the third value: x of point 2).
    {
      auto bad = lines;
      std::size_t len = 0;
      const std::size_t col = token_column(bad[target].first, 2, &len);
      ASSERT_GT(col, 0u);
      bad[target].first.replace(col - 1, len, "12.5q");
      const std::string path = test::output_dir() + "/corrupt_number_" + s.name;
      std::ofstream(path, std::ios::binary) << join(bad);
      expect_message(path, fmt::format("{}: line {}, column {}: expected a number (x coordinate "
                                       "of point 2), found '12.5q'",
                                       path, target + 1, col));
    }
    // 2. The last y of a trace removed: odd number of coordinates, reported at the last x.
    {
      auto bad = lines;
      std::string& l = bad[target].first;
      while (!l.empty() && (l.back() == '\t' || l.back() == ' ')) l.pop_back();
      l.erase(l.find_last_of("\t "));
      std::size_t values = 0, len = 0, last_col = 0;
      for (int n = 0;; ++n) {
        const std::size_t c = token_column(l, n, &len);
        if (!c) break;
        ++values;
        last_col = c;
      }
      const std::string path = test::output_dir() + "/corrupt_odd_" + s.name;
      std::ofstream(path, std::ios::binary) << join(bad);
      expect_message(path, fmt::format("{}: line {}, column {}: expected an even number of "
                                       "coordinates (x y pairs), found {}",
                                       path, target + 1, last_col, values));
    }
  }
}

}  // namespace
}  // namespace demdfn
