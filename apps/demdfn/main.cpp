// demdfn: coupled DEM-DFN modelling of fractured rock in 2D.
//
// Exit codes: 0 done; 1 bad input (a config, file or option value: the message says what and
// where); 2 an internal error (a bug: please report it). Every library error about the input
// is a demdfn::Error; anything else reaching main is a bug.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/closest_name.hpp"
#include "core/error.hpp"
#include "core/instruction_set.hpp"

namespace {

// The subcommands named on the command line, checked before CLI11 parses them: CLI11 reports
// an unknown one as "A subcommand is required" (or an unexpected argument) without naming
// it. Walks down while the command has subcommands and the next argument is not an option.
void check_command_names(const CLI::App& app, int argc, char** argv) {
  const CLI::App* at = &app;
  std::string path;  // "" at the top, then "dfn", ...
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    const auto subs = at->get_subcommands([](const CLI::App*) { return true; });
    if (subs.empty() || arg.empty()) return;
    if (arg.front() == '-') {
      // An option before the command: CLI11 would only say a command is required.
      const std::string name = arg.substr(0, arg.find('='));
      if (at->get_option_no_throw(name) == nullptr && name != "-h" && name != "--help" &&
          name != "--help-all" && name != "--version")
        throw demdfn::Error(fmt::format("{}unknown option '{}' (see demdfn {}--help)",
                                        path.empty() ? "" : path + ": ", name,
                                        path.empty() ? "" : path + " "));
      return;
    }
    std::vector<std::string> names;
    const CLI::App* next = nullptr;
    for (const CLI::App* s : subs) {
      names.push_back(s->get_name());
      if (s->check_name(arg)) next = s;
    }
    if (next == nullptr) {
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      const auto guess = demdfn::closest_name(arg, names);
      throw demdfn::Error(
          fmt::format("{}unknown command '{}'{}; the commands are: {} (see demdfn {}--help)",
                      path.empty() ? "" : path + ": ", arg,
                      guess ? fmt::format(" (did you mean '{}'?)", *guess) : "", list,
                      path.empty() ? "" : path + " "));
    }
    at = next;
    path += (path.empty() ? "" : " ") + next->get_name();
  }
}

// "run", "dfn import": the subcommands CLI11 had reached when it stopped.
std::string command_path(const CLI::App& app) {
  std::string path;
  const CLI::App* at = &app;
  for (;;) {
    const auto parsed = at->get_subcommands();
    if (parsed.empty()) return path;
    at = parsed.front();
    path += (path.empty() ? "" : " ") + at->get_name();
  }
}

}  // namespace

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
    check_command_names(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::string where = command_path(app);
    fmt::print(stderr, "demdfn: error: {}{}\n(see demdfn {}{}--help)\n",
               where.empty() ? "" : where + ": ", e.what(), where, where.empty() ? "" : " ");
    return 1;
  } catch (const demdfn::Error& e) {
    fmt::print(stderr, "demdfn: error: {}\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    fmt::print(stderr,
               "demdfn: internal error: out of memory although the estimate was within the "
               "memory limit (please report this, with the input)\n");
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "demdfn: internal error: {} (please report this, with the input)\n",
               e.what());
    return 2;
  }
  return 0;
}
