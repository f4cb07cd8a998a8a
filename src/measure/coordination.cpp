// Global coordination numbers (Itasca and Thornton forms).
#include "measure/coordination.hpp"

namespace demdfn {

const char* to_string(CoordinationForm form) {
  return form == CoordinationForm::itasca ? "itasca" : "thornton";
}

std::optional<CoordinationForm> coordination_form_from_name(const std::string& name) {
  if (name == "itasca") return CoordinationForm::itasca;
  if (name == "thornton") return CoordinationForm::thornton;
  return std::nullopt;
}

std::optional<double> CoordinationTally::itasca() const {
  if (particles == 0) return std::nullopt;
  return static_cast<double>(contact_sum) / static_cast<double>(particles);
}

std::optional<double> CoordinationTally::thornton() const {
  const std::size_t active = particles - one_contact - no_contact;
  if (active == 0) return std::nullopt;
  return static_cast<double>(contact_sum - static_cast<std::int64_t>(one_contact)) /
         static_cast<double>(active);
}

std::optional<double> CoordinationTally::value(CoordinationForm form) const {
  return form == CoordinationForm::itasca ? itasca() : thornton();
}

CoordinationTally tally_counts(const std::vector<std::int32_t>& counts) {
  CoordinationTally t;
  for (std::int32_t m : counts) t.add(m);
  return t;
}

CoordinationTally tally_counts(const std::vector<std::int32_t>& counts,
                               const std::vector<std::uint32_t>& members) {
  CoordinationTally t;
  for (std::uint32_t k : members) t.add(counts[k]);
  return t;
}

CoordinationTally global_coordination(const StateView& model, const CountRule& rule) {
  return tally_counts(contact_counts(model, rule));
}

}  // namespace demdfn
