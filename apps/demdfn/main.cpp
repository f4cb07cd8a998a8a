// demdfn: coupled DEM-DFN modelling of fractured rock in 2D.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <exception>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/instruction_set.hpp"

int main(int argc, char** argv) {
  CLI::App app{"demdfn " DEMDFN_VERSION
               ": coupled DEM-DFN modelling of fractured rock in 2D (bonded disks, discrete "
               "fracture networks, coordination-number crack inversion)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(DEMDFN_VERSION));
  app.add_option_function<std::string>(
         "--isa",
         [](const std::string& name) { demdfn::set_kernel_instruction_set(name, "--isa"); },
         "Instruction set of the step kernels: portable, avx2 or avx512 (default: the best this "
         "processor runs, or the environment variable DEMDFN_ISA); results are the same bits")
      ->type_name("SET");
  demdfn::cli::add_run_commands(app);
  demdfn::cli::add_dfn_commands(app);
  demdfn::cli::add_measure_commands(app);
  demdfn::cli::add_study_commands(app);
  try {
    demdfn::kernel_instruction_set();  // a bad DEMDFN_ISA is an error before any work
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const demdfn::Error& e) {
    fmt::print(stderr, "demdfn: error: {}\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "demdfn: internal error: {}\n", e.what());
    return 2;
  }
  return 0;
}
