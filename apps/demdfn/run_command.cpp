// `demdfn run` and `demdfn validate`.
#include "commands.hpp"

namespace demdfn::cli {

void add_run_commands(CLI::App& app) {
  app.add_subcommand("validate", "check a run configuration file");
}

}  // namespace demdfn::cli
