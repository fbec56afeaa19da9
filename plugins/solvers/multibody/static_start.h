// The initial state of the three-step algorithm (paper section 3.2.2, README "Three-step
// start"): the multibody coordinates that reproduce the static chain's solution.
//
// The paper sets the frame positions from the chain's stretch and the first longitudinal
// and torsional modal coordinates from its axial forces and torques. A start that is in
// equilibrium only axially and in torsion still has to fall across the hole clearance and
// to bend into the well's curvature, a transient of its own that costs most of the
// integration. So here every node is also put where the chain presses it, on the wall, and
// every beam is bent along the hole:
// - node i at the wall point of md s_i: the centreline point plus the clearance (and the
//   contact law's penetration at the chain's normal force) along the chain's contact
//   direction; s_i such that the beam above carries exactly the chain's axial force. The
//   chain solves on the unstretched string, so its contact is taken at md s_i (between its
//   nodes), not at node i's nominal md: on erd-10km's trip out the two are 8.8 m apart at
//   the doglegs of md 9700, and the start's nodes crossed the hole there two beams late;
// - where the chain's contact jumps across the hole between two nodes (the end of a build
//   in tension), the nodes between start on the cable that crosses the gap under the
//   tension and the lateral loads on either side (cross_the_hole_as_a_cable in the source);
// - each frame along the hole tangent at its node, spun by the chain's twist;
// - node 2's elastic rotation the turn of the tangent over the beam, minus the part the
//   connection takes (the connection stands for a piece l_c of beam, README "Connections"),
//   so that beam and connection carry the same bending moment EI kappa;
// - node 2's elastic displacement whatever puts it at the next node (less the connection's
//   stress-free gap); its torsional mode -M / k_t from the chain's torque.
#pragma once

#include "aligned_vector.h"
#include <string>
#include <vector>

#include "system_model.h"

namespace tdsim::multibody {

struct StaticStart {
  AlignedVector tension;  // per beam, N: mean axial force (+ tension)
  AlignedVector torque;   // per beam, N*m (+ in the direction of rotation)
  AlignedVector stretch;  // per node, m: axial displacement downhole relative to the top
  AlignedVector twist;    // per node, rad: lag behind the top
  // Per node (may be empty): the displacement off the centreline, global, m (the wall
  // position where the chain's contact force presses the node).
  std::vector<V3<double>> lateral;
};

// Writes the coordinates of every beam but the held top frame into x (size model.size()).
void set_initial_from_static(const MultibodyModel& model, const StaticStart& start, AlignedVector& x);

// Step 1 of the three-step algorithm: the static chain on the model's segments, and x set
// from it as above (the held top keeps its frame). Returns a note for the run's message:
// empty, or why x was left at the plain start (a locked-up chain).
std::string start_from_static_chain(const Case& c, const Operation& op, const ModelSource& source,
                                    const MultibodyModel& model, double beams_per_joint, const FrictionModel& friction,
                                    const ContactLaw* contact, AlignedVector& x);

// Where a node pressed on the wall with normal force N sits off the centreline: the
// distance D / 2 - r_c + delta with delta the contact law's penetration at N. place: where
// the node is, for the law (and for the message that names a faulty plugin's md).
double wall_offset(const ContactLaw& law, double normal_force, double contact_radius, double hole_diameter,
                   const ContactPlace& place);

}  // namespace tdsim::multibody
