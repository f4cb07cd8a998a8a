// `demdfn dfn`: the fracture-network subcommand group. Placeholder holding only the group
// and from-image until the DFN subcommands (generate, import, stats) land.
#include "commands.hpp"

namespace demdfn::cli {

void add_dfn_commands(CLI::App& app) {
  CLI::App* dfn = app.add_subcommand("dfn", "discrete fracture networks");
  dfn->require_subcommand(1);
  add_dfn_from_image_command(*dfn);
}

}  // namespace demdfn::cli
