// The multibody model of one drill string in one operation: beams from the surface
// down, a connection element between each pair of neighbours, a wellbore contact at every
// connection and at the bit, the loads at the bit, and the held top.
//
// Unknowns: beam i owns q[offset(i) .. offset(i) + 6 + H) = (r, angles, w), beams ordered
// along md, so every force element couples one beam or two neighbours and the Jacobian is
// block-tridiagonal. The frame of beam 0 (node 1 = the top of the string) is held: its six
// coordinates stay at their initial values and the forces they would need are the
// reactions (hook load, surface torque).
#pragma once

#include "aligned_vector.h"
#include <memory>
#include <vector>

#include "connection_law.h"
#include "flexible_beam.h"
#include "wellbore_contact.h"
#include "tdsim/case.h"
#include "tdsim/parameter_table.h"
#include "tdsim/string_layout.h"

namespace tdsim::multibody {

struct ContactSite {
  int beam = 0;      // the beam whose node it is
  int node = 1;      // 1: the frame origin (a connection), 2: the far end (the bit)
  ContactSpan span;  // radius, the string length it stands for (side force = N / length), component
  double md = 0.0;   // m, initial md of the node
};

struct ModelOptions {
  double beams_per_joint = 2.0;
  double max_beam_length = 10.0;  // m: no beam longer (segment_string)
  int normal_modes = 0;
  double connection_length_ratio = 0.05;  // l_c / beam length
  double connection_damping_ratio = 1.0;
  double structural_damping = 1e-3;  // s, modal damping = this * modal stiffness
  double external_damping = -1.0;    // 1/s, mass proportional; < 0: automatic
  FrictionVelocity friction_velocity = FrictionVelocity::Operation;
  bool lateral_friction = false;  // ContactEnvironment::lateral_friction

  template <class Visitor> void Visit(Visitor& v) {
    v.number(TDSIM_PARAM(beams_per_joint), "", 0.01, 100.0, "beams per joint length (the shared segmentation)");
    v.number(TDSIM_PARAM(max_beam_length), "m", 0.1, 1000.0,
             "no beam longer: contacts are only at the beam ends, so a long joint-less component (collars laid as "
             "one piece) needs several beams to lie on the wall");
    v.integer(TDSIM_PARAM(normal_modes), 0, 12, "fixed-interface normal modes per beam beyond the 6 constraint modes");
    v.choice(TDSIM_PARAM(friction_velocity),
             {{"operation", FrictionVelocity::Operation}, {"motion", FrictionVelocity::Motion}},
             "sliding velocity from the operation (paper's second way) or the beams' motion (first way: the string "
             "driven at the top, run to steady motion)");
    v.flag(TDSIM_PARAM(lateral_friction),
           "the circumferential friction also pushes the string sideways (off: it only makes torque, as in soft "
           "string)");
    v.number(TDSIM_PARAM(external_damping), "", -1.0, 1e4,
             "artificial mass-proportional damping (1/s); -1: the lowest torsional frequency of the string");
    v.number(TDSIM_PARAM(structural_damping), "s", 0.0, 10.0,
             "artificial internal damping: modal damping = this * stiffness");
    v.number(TDSIM_PARAM(connection_length_ratio), "", 1e-4, 0.5,
             "l_c / beam length: connections are as stiff as a piece l_c of the weaker beam");
    v.number(TDSIM_PARAM(connection_damping_ratio), "", 0.0, 100.0, "damping ratio of the connection elements");
  }
};

struct MultibodyModel {
  std::vector<FlexibleBeam> beams;
  std::vector<int> offsets;                       // beams.size() + 1 entries
  std::vector<ConnectionParameters> connections;  // j joins beams j and j + 1
  std::vector<ContactSite> contacts;
  AlignedVector node_md;                    // beams.size() + 1: md of the nodes (surface down)
  std::vector<std::size_t> beam_component;  // index in StringLayout::components
  double external_damping = 0.0;            // 1/s
  V3<double> bit_force{}, bit_moment{};     // on node 2 of the last beam (dead loads)
  V3<double> top_axis{};                    // downhole axis of the held top (beam 0's z)
  ContactEnvironment env;
  AlignedVector initial_state;  // q0 (positions); velocities start at zero

  int size() const { return offsets.back(); }
  int beam_count() const { return static_cast<int>(beams.size()); }
};

// Everything the model reads from the case lives in its owner (the case, the layout).
struct ModelSource {
  const Case* kase = nullptr;
  StringLayout layout;
  std::vector<Segment> segments;
};

// Builds the model of the case's string for the operation: straight beams along the
// chords of the centreline, at rest, unstretched and untwisted (the paper's plain start).
// External damping < 0 becomes omega_1 of the lowest torsional mode of the string (that
// mode at half critical damping; the slower lateral modes of the string decay faster
// than with more).
MultibodyModel build_model(const ModelSource& source, const Operation& op, const ModelOptions& options,
                           const ContactLaw* contact, const FrictionModel* friction);

}  // namespace tdsim::multibody
