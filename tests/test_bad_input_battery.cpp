// The configuration tables of the bad-input battery (tests/bad_input/config_*.tsv), run in
// process: each TOML text is written to a file and checked as `demdfn validate` checks it
// (job/run_check.hpp); a case with exit 1 must throw demdfn::Error whose message holds the
// table's words (the program prints that message and exits 1), a case with exit 0 must pass.
// The cli tables run through the program (tests/bad_input/battery.py, the BadInputBattery
// test). The table format is battery.py's.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "core/error.hpp"
#include "job/run_check.hpp"

namespace demdfn {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string where;  // table:line
  int exit_code = 0;
  std::vector<std::string> words;
  std::string toml;
};

std::vector<std::string> split(const std::string& s, const std::string& by) {
  std::vector<std::string> out;
  std::size_t at = 0;
  for (;;) {
    const std::size_t next = s.find(by, at);
    out.push_back(s.substr(at, next - at));
    if (next == std::string::npos) return out;
    at = next + by.size();
  }
}

std::string unescape_newlines(const std::string& s) {
  std::string out;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s[k] == '\\' && k + 1 < s.size() && s[k + 1] == 'n') {
      out += '\n';
      ++k;
    } else {
      out += s[k];
    }
  }
  return out;
}

std::vector<Case> read_table(const fs::path& table) {
  std::ifstream in(table);
  std::vector<Case> cases;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string> cols = split(line, "\t");
    const std::string where = table.filename().string() + ":" + std::to_string(number);
    if (cols.size() != 3) {
      ADD_FAILURE() << where << ": expected 3 tab-separated columns";
      continue;
    }
    Case c{where, std::stoi(cols[0]), {}, unescape_newlines(cols[2])};
    if (cols[1] != "-") c.words = split(cols[1], " ; ");
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<fs::path> config_tables() {
  std::vector<fs::path> tables;
  for (const auto& e : fs::directory_iterator(fs::path(DEMDFN_SOURCE_DIR) / "tests" / "bad_input"))
    if (e.path().extension() == ".tsv" && e.path().filename().string().rfind("config_", 0) == 0)
      tables.push_back(e.path());
  std::sort(tables.begin(), tables.end());
  return tables;
}

TEST(BadInputConfigTables, EveryCaseIsRefusedWithItsWordsOrAccepted) {
  const fs::path dir = testing::test_dir("bad_input_config");
  std::size_t count = 0;
  for (const fs::path& table : config_tables()) {
    for (const Case& c : read_table(table)) {
      ++count;
      const fs::path file = dir / (std::to_string(count) + ".toml");
      testing::write_file(file, c.toml);
      std::string message;
      bool refused = false;
      try {
        validate_config_file(file.string());
      } catch (const Error& e) {
        refused = true;
        message = e.what();
      }
      if (c.exit_code == 0) {
        EXPECT_FALSE(refused) << c.where << ": refused: " << message;
        continue;
      }
      EXPECT_TRUE(refused) << c.where << ": accepted:\n" << c.toml;
      for (const std::string& w : c.words)
        EXPECT_NE(message.find(w), std::string::npos)
            << c.where << ": the message lacks '" << w << "': " << message;
    }
  }
  EXPECT_GE(count, 300u) << "the config tables shrank";
}

}  // namespace
}  // namespace demdfn
