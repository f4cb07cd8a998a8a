// Global coordination numbers of a set of per-particle counts M_i (SPEC section 5):
//   Itasca form   C = sum M_i / N                               (paper eq. 2)
//   Thornton form C = (2 M_c - N_1) / (N - N_1 - N_0)           (paper eq. 1)
// with M_c = sum M_i / 2 the number of contact pairs (so 2 M_c = sum M_i; a counted wall
// contact adds one to one particle), N_1 the particles with exactly one contact and N_0 those
// with none. A form whose denominator is zero is undefined: std::nullopt, never a division.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "measure/contact_counting.hpp"

namespace demdfn {

enum class CoordinationForm { itasca, thornton };

const char* to_string(CoordinationForm form);
std::optional<CoordinationForm> coordination_form_from_name(const std::string& name);

struct CoordinationTally {
  std::size_t particles = 0;     // N
  std::int64_t contact_sum = 0;  // sum M_i (= 2 M_c)
  std::size_t one_contact = 0;   // N_1
  std::size_t no_contact = 0;    // N_0

  void add(std::int32_t m) {  // inline: called once per window member
    ++particles;
    contact_sum += m;
    no_contact += m == 0;
    one_contact += m == 1;
  }
  std::optional<double> itasca() const;    // nullopt when N = 0
  std::optional<double> thornton() const;  // nullopt when N - N_1 - N_0 = 0
  std::optional<double> value(CoordinationForm form) const;
};

// Tally of every particle's count.
CoordinationTally tally_counts(const std::vector<std::int32_t>& counts);
// Tally of the counts of the listed particles only.
CoordinationTally tally_counts(const std::vector<std::int32_t>& counts,
                               const std::vector<std::uint32_t>& members);
// The model's global tally under a counting rule.
CoordinationTally global_coordination(const StateView& model, const CountRule& rule = {});

}  // namespace demdfn
