// `demdfn dfn generate --kind ...`: the options are the keys of one [[dfn]] entry. They are
// written into the table a spec file's entry would be (--gap 0.004 -> gap = 0.004,
// --length-min 0.005 -> length = {min = 0.005, ...}) and read by the spec reader itself
// (config/dfn_spec_file.hpp: the entry's descriptors, their rules and the validator), so that
// which options apply to which kind or arrangement, the one stop rule of a Baecher entry and
// what each length or orientation distribution needs are stated once, in
// config/dfn_sections.cpp, with each option's number domain (its key's descriptor, checked
// by the spec reader's validator). The reader's errors are told in the command line's words:
// the key becomes its option, and so do the keys its rule names:
//   dfn[0].gap: applies to arrangement = "collinear" only
//     -> --gap: applies to --arrangement collinear only
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dfn/dfn_spec.hpp"
#include "dfn/fracture.hpp"

namespace demdfn::cli {

// The options of an entry; absent ones are absent keys (the spec's defaults).
struct EntryOptions {
  std::string kind;
  std::optional<std::int32_t> set;
  std::optional<std::uint64_t> seed;
  // single / double (and a Baecher entry's constant length and orientation dip)
  std::optional<double> length, dip;
  std::vector<double> centre;
  std::string arrangement;
  std::optional<double> gap, spacing, offset, normal_separation, along_separation;
  // baecher
  std::optional<std::uint64_t> count;
  std::optional<double> intensity, p20, p21;
  std::optional<std::string> length_dist, orientation;
  std::optional<double> length_min, length_max, length_mean, length_sd, length_exponent;
  std::optional<double> kappa, dip_min, dip_max, margin;
  bool no_truncate = false;
};

// The entry the options describe, read as a spec file's entry; throws demdfn::Error naming
// the options.
DfnSpec spec_from_options(const EntryOptions& options);

// The domain the options --domain x0 y0 x1 y1 / --domain-circle cx cy r give (none when
// neither is given), read as a spec file's [domain] table by the spec reader
// (config/dfn_spec_file.hpp: exactly one shape, finite numbers, a non-empty shape); its errors
// name the options. `rectangle_option` and `circle_option` are the options' names
// (dfn stats reads --area / --circle-area the same way).
std::optional<Domain> domain_from_options(const std::vector<double>& rectangle,
                                          const std::vector<double>& circle,
                                          const std::string& rectangle_option = "--domain",
                                          const std::string& circle_option = "--domain-circle");

// The default of an entry key as the docs state it (its descriptor's `absent`), for the help.
std::string entry_key_default(const std::string& key);

}  // namespace demdfn::cli
