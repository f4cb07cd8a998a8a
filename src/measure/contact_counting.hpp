// Per-particle contact counts M_i (SPEC section 5): which interactions count is an explicit,
// selectable rule. Everything is recomputed from the current positions and bond states, so
// a count never depends on when the contact list was last rebuilt or the forces evaluated.
//
// Definitions (the same tests the force stages use):
//   intact bond      a bond whose state is BondState::intact (broken and removed bonds never
//                    count as bonds);
//   touching pair    two disks with no intact bond between them whose overlap is positive:
//                    dx*dx + dy*dy < (r_i + r_j)^2 and r_i + r_j - sqrt(dx*dx + dy*dy) > 0
//                    (dx, dy from the lower to the higher index). A pair exactly at zero
//                    overlap is not touching. This is the condition under which the linear
//                    contact law gives a normal force fn > 0;
//   joint contact    a touching pair listed in the model's joint pairs (ContactKind::joint);
//                    every other touching pair is a regular contact;
//   wall contact     a disk whose distance d from the wall segment is below its radius
//                    (r - d > 0); each wall counts at most once per disk.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "contact/contact_list.hpp"
#include "contact/state_view.hpp"

namespace demdfn {

struct CountRule {
  bool intact_bonds = true;       // intact parallel bonds
  bool touching_contacts = true;  // touching regular (non-joint) unbonded contacts
  bool joint_contacts = false;    // touching contacts of joint pairs
  bool walls = false;             // disk-wall contacts

  // The paper's rule (the default): intact bonds and touching non-joint contacts.
  static constexpr CountRule paper() { return {true, true, false, false}; }
  static constexpr CountRule bonds_only() { return {true, false, false, false}; }
  static constexpr CountRule touching_only() { return {false, true, false, false}; }
  static constexpr CountRule with_joints() { return {true, true, true, false}; }
  static constexpr CountRule with_walls() { return {true, true, false, true}; }

  bool operator==(const CountRule&) const = default;
};

// Preset name ("paper", "bonds-only", "touching-only", "with-joints", "with-walls") for a
// rule that is a preset, otherwise the list of counted kinds ("bonds+touching+joints+walls",
// "none" for the empty rule).
std::string to_string(const CountRule& rule);
// Parses a preset name; nullopt when unknown.
std::optional<CountRule> count_rule_from_name(std::string_view name);
// The preset names, for help texts and error messages.
const std::vector<std::string>& count_rule_names();

struct TouchingPair {
  std::int32_t i = 0, j = 0;  // i < j
  ContactKind kind = ContactKind::regular;
  double overlap = 0.0;  // r_i + r_j - |x_j - x_i|, m (> 0)
};

struct TouchingWall {
  std::int32_t wall = 0, particle = 0;
  double overlap = 0.0;  // r - d, m (> 0)
};

// Unbonded touching disk pairs, sorted by (i, j).
std::vector<TouchingPair> touching_pairs(const StateView& model);
// Disk-wall contacts, sorted by (wall, particle).
std::vector<TouchingWall> touching_walls(const StateView& model);

// M_i for every particle under the rule.
std::vector<std::int32_t> contact_counts(const StateView& model, const CountRule& rule = {});

}  // namespace demdfn
