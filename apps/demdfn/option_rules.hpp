// The domain of the numeric command-line options, checked in one place: each option gets
// one of these validators when it is declared, so a value outside its domain is refused
// before any work with a message naming the option, the rule and the value, worded as the
// configuration's "key: rule" messages (the options of a `dfn generate` entry are the keys of
// a [[dfn]] entry instead, whose descriptors check them: number_text()):
//   demdfn: error: measure: --spacing: expected a positive number (m), got 0
//   demdfn: error: run: --threads: expected an integer in [0, 8] (0: all cores), got 100000
// The value is parsed strictly here (the whole text, a finite number; integers without a
// fraction or exponent), so CLI11's own conversion never sees a bad one.
#pragma once
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "config/descriptor.hpp"

namespace demdfn::cli {

// A number in a configuration key's domain (config/descriptor.hpp), so an option and a key
// share one rule and one wording.
CLI::Validator number(NumberDomain domain, const std::string& what);
inline CLI::Validator finite(const std::string& what) {
  return number(NumberDomain::finite(), what);
}
inline CLI::Validator positive(const std::string& what) {
  return number(NumberDomain::positive(), what);
}
inline CLI::Validator non_negative(const std::string& what) {
  return number(NumberDomain::non_negative(), what);
}
// [lo, hi] by default; the flags open either end.
inline CLI::Validator in_range(double lo, double hi, const std::string& what, bool open_low = false,
                               bool closed_high = true) {
  return number(NumberDomain::range(lo, hi, open_low, closed_high), what);
}

// A number, any value: for options whose domain is checked where they are read (the options
// of a `dfn generate` entry, by the [[dfn]] descriptors: dfn_generate_options.hpp). The whole
// text must be a number (infinities and NaN pass, for that reader to refuse with the message
// it gives a spec file).
CLI::Validator number_text();

// An integer in [lo, hi] (no fraction, no exponent).
CLI::Validator integer(std::int64_t lo, std::int64_t hi, const std::string& what);

// --threads and --jobs: [0, max_threads()] (core/resources.hpp).
CLI::Validator thread_count(const std::string& what);
// --memory-limit: bytes, > 0; sets the limit (core/resources.hpp) once parsed.
void add_memory_limit_option(CLI::App* command);

}  // namespace demdfn::cli
