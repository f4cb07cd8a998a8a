// Subcommand groups of the demdfn program. Each file registers its subcommands on the
// application; the callbacks parse options, call the library, and report errors as
// demdfn::Error (printed by main, exit code 1).
#pragma once
#include <CLI/CLI.hpp>

namespace demdfn::cli {

void add_run_commands(CLI::App& app);  // run, validate, docs config
void add_dfn_commands(CLI::App& app);  // dfn generate | import | stats | export | from-image
void add_dfn_from_image_command(CLI::App& dfn);  // dfn from-image
void add_measure_commands(CLI::App& app);        // measure, invert
void add_study_commands(CLI::App& app);          // study, recommend

}  // namespace demdfn::cli
