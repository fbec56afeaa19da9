// Component mode synthesis of one uniform beam (Craig-Bampton), from a finite-element
// model of the beam.
//
// The beam runs along the z axis of its frame from node 1 (s = 0, the frame origin) to
// node 2 (s = L). Its finite-element model has Euler-Bernoulli elements with six degrees of
// freedom per node (ux, uy, uz, theta_x, theta_y, theta_z; bending: ux' = theta_y,
// uy' = -theta_x). The Craig-Bampton basis of the two end nodes has 12 constraint modes and
// optional fixed-interface normal modes; the six constraint modes of node 1 are the rigid
// motion of the beam, which the floating frame already carries, so they are removed by
// clamping node 1 to the frame. What is left:
//   w[0..5]  the constraint modes of node 2: static shapes for a unit ux, uy, uz,
//            theta_x, theta_y, theta_z of node 2 (so w[0..5] ARE node 2's elastic
//            displacements and rotations in the frame),
//   w[6..]   the lowest fixed-interface normal modes (both end nodes clamped), mass
//            normalised; they vanish at both nodes.
// The mass and inertia forces are integrated over Gauss points (samples) of the elements:
// each sample is a slice of the beam with mass and rotary inertia and the modal shapes of
// its displacement and rotation, i.e. the inertia invariants in sampled form.
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace tdsim::multibody {

struct BeamSection {
  double length = 0.0;                      // m
  double EA = 0.0, GJ = 0.0, EI = 0.0;      // N, N*m2, N*m2: elastic stiffness of the beam
  double mass_per_length = 0.0;             // kg/m
  double polar_inertia_per_length = 0.0;    // kg*m (rotary inertia about the axis per length)
  double bending_inertia_per_length = 0.0;  // kg*m (about a diameter, per length)
};

// Beam-sized matrices with their storage inline (at most 12 normal modes: H <= 18 modal
// coordinates, n <= 24 coordinates per beam): the evaluations allocate nothing.
constexpr int kMaxModes = 18, kMaxBeamSize = 24;
using BeamMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxBeamSize, kMaxBeamSize>;
using BeamVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxBeamSize, 1>;
using ModeRows = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxModes>;     // 3 x H
using ModeColumns = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor, kMaxModes, 3>;  // H x 3

struct ModeSample {
  double s = 0.0;          // m, position along the beam axis
  double mass = 0.0;       // kg
  Eigen::Vector3d rotary;  // kg*m2: rotary inertia of the slice about x, y, z
  ModeRows phi;            // 3 x H: elastic displacement per modal coordinate
  ModeRows psi;            // 3 x H: elastic rotation per modal coordinate
};

// The inertia and geometric-stiffness integrals over the samples that do not depend on
// the modal coordinates: one set per distinct beam, shared by every beam of the section
// (a 10 km string has two thousand beams and a handful of sections).
struct ModeInvariants {
  BeamMatrix geometric;   // G (H x H): integral of the lateral slope shapes, ux'^2 + uy'^2
  ModeRows sum_m_phi;     // 3 x H: Sum m Phi
  BeamMatrix mww;         // H x H: Sum m Phi^T Phi + Psi^T J Psi
  ModeRows sum_j_psi;     // 3 x H: Sum J Psi
  Eigen::Vector3d sum_j;  // Sum J
};

class BeamModes {
 public:
  // normal_modes extra fixed-interface modes; elements of the finite-element model (0: a
  // sensible default: 1 element without normal modes, which is exact for the constraint
  // modes of a uniform beam).
  BeamModes(const BeamSection& section, int normal_modes, int elements = 0);

  int count() const { return static_cast<int>(stiffness_.rows()); }  // H = 6 + normal modes
  const BeamSection& section() const { return section_; }
  const Eigen::MatrixXd& stiffness() const { return stiffness_; }    // H x H modal stiffness
  const Eigen::MatrixXd& modal_mass() const { return modal_mass_; }  // H x H, elastic part only
  const std::vector<ModeSample>& samples() const { return samples_; }
  const ModeInvariants& invariants() const { return invariants_; }
  double mass() const { return section_.mass_per_length * section_.length; }

 private:
  BeamSection section_;
  Eigen::MatrixXd stiffness_, modal_mass_;
  std::vector<ModeSample> samples_;
  ModeInvariants invariants_;
};

}  // namespace tdsim::multibody
