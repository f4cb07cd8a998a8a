// The layer check (scripts/check_layers.py): the repository passes it, and a tree with an
// include that runs up the layers, or a folder without a layer, fails it with the file, the
// line and the folders named.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cli_support.hpp"

namespace demdfn {
namespace {

namespace fs = std::filesystem;
using testing::test_dir;
using testing::write_file;

testing::CommandResult check_layers(const std::string& args) {
  const std::string cmd = "/usr/bin/python3 " + std::string(DEMDFN_SOURCE_DIR) +
                          "/scripts/check_layers.py " + args + " 2>&1";
  testing::CommandResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// A tree with one file per folder, each including `includes`.
fs::path tree(const std::string& name,
              const std::vector<std::pair<std::string, std::string>>& files) {
  const fs::path root = test_dir("layers_" + name);
  for (const auto& [path, text] : files) {
    fs::create_directories((root / path).parent_path());
    write_file(root / path, text);
  }
  return root;
}

TEST(Layers, TheRepositoryHasNoIncludeUpTheLayers) {
  const auto r = check_layers("");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(Layers, IncludesDownTheLayersAndWithinAFolderPass) {
  const fs::path root = tree("down", {{"src/core/a.hpp", "#pragma once\n"},
                                      {"src/bonds/b.hpp", "#include \"core/a.hpp\"\n"},
                                      {"src/solver/m.hpp",
                                       "#include \"bonds/b.hpp\"\n"
                                       "#include \"solver/x.hpp\"\n"},
                                      {"tests/t.cpp", "#include \"solver/m.hpp\"\n"}});
  const auto r = check_layers("--root " + root.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(Layers, AnIncludeUpTheLayersFailsWithItsFileAndLine) {
  const fs::path root =
      tree("up", {{"src/bonds/b.hpp", "#pragma once\n\n#include \"solver/model.hpp\"\n"},
                  {"src/solver/model.hpp", "#pragma once\n"}});
  const auto r = check_layers("--root " + root.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("src/bonds/b.hpp:3: includes solver/"), std::string::npos) << r.output;
}

TEST(Layers, FoldersOfOneLayerDoNotIncludeEachOther) {
  const fs::path root = tree("same", {{"src/io/a.cpp", "#include \"plot/figure.hpp\"\n"},
                                      {"src/plot/figure.hpp", "#pragma once\n"}});
  const auto r = check_layers("--root " + root.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("src/io/a.cpp:1: includes plot/"), std::string::npos) << r.output;
}

TEST(Layers, AFolderWithoutALayerFails) {
  const fs::path root = tree("unknown", {{"src/gadgets/g.hpp", "#pragma once\n"}});
  const auto r = check_layers("--root " + root.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("src/gadgets/: folder has no layer"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace demdfn
