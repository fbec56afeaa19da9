// The normal force law of the paper's Circle-Cylinder contact (section 2.3, Figure 2):
// a compliant spring-damper in the direction of penetration,
//   N = max(0, k delta + c s(delta / delta_r) delta')   for delta > 0,   N = 0 otherwise,
// where s is a cubic smoothstep that blends the damper in over the first delta_r of
// penetration, so that the force is continuous when the circle first touches the wall.
// Optionally (stiffness_ramp delta_k > 0, off by default) the spring k delta is replaced
// by its C1 onset, k delta^2 / (2 delta_k) below delta_k and k (delta - delta_k / 2) beyond.
// The geometry (circle in the wellbore cylinder, nearest centreline point, offset,
// penetration) is the engine's.
#pragma once

#include "tdsim/contact_law.h"
#include "tdsim/parameter_set.h"

namespace tdsim::plugins {

struct CircleCylinderParameters {
  double stiffness = 1e8;     // N/m
  double damping = 1e4;       // N*s/m
  double damping_ramp = 1e-5; // m: penetration over which the damper is blended in
  double stiffness_ramp = 0.0;  // m: penetration over which the spring's stiffness is blended in
};

class CircleCylinder final : public ContactLaw {
 public:
  explicit CircleCylinder(const ParameterSet& parameters);
  explicit CircleCylinder(const CircleCylinderParameters& parameters);

  ContactOutput evaluate(const ContactInput& in) const override;

  const CircleCylinderParameters& parameters() const { return p_; }

 private:
  CircleCylinderParameters p_;
};

}  // namespace tdsim::plugins
