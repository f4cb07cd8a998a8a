#include "contact/contact_params.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace demdfn {

std::string_view name_of(JointParams::Law law) {
  return law == JointParams::Law::smooth ? "smooth" : "frictional";
}

double ContactStiffness::kn(double ri, double rj, double t) const {
  return by_modulus ? modulus * 2.0 * std::min(ri, rj) * t / (ri + rj) : normal;
}

double ContactStiffness::kn_wall(double /*r*/, double t) const {
  return by_modulus ? modulus * 2.0 * t : normal;
}

ContactStiffness contact_stiffness_from(const StiffnessInput& input) {
  ContactStiffness s;
  if (input.modulus) {
    s.by_modulus = true;
    s.modulus = *input.modulus;
    s.ratio = input.stiffness_ratio.value_or(*StiffnessInput{}.stiffness_ratio);
  } else if (input.normal && input.shear) {
    s.by_modulus = false;
    s.normal = *input.normal;
    s.shear = *input.shear;
  }
  return s;
}

JointLaw joint_law_from(const JointParams& joint) {
  JointLaw law;
  law.kind =
      joint.law == JointParams::Law::smooth ? JointLaw::Kind::smooth : JointLaw::Kind::frictional;
  if (joint.normal_stiffness && joint.shear_stiffness) {
    law.normal_stiffness = *joint.normal_stiffness;
    law.shear_stiffness = *joint.shear_stiffness;
  }
  law.tan_dilation =
      joint.dilation_deg == 0.0 ? 0.0 : std::tan(joint.dilation_deg * std::numbers::pi / 180.0);
  return law;
}

}  // namespace demdfn
