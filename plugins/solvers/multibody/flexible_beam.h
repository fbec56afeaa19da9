// One flexible beam in its floating frame: coordinates q = (r, angles, w), the mass
// matrix and inertia forces, the elastic and structural-damping forces, buoyed gravity.
//
// A material point at s of the beam is at r + A (rho + Phi(s) w), rho = (0, 0, s), and a
// slice there turns by A (I + [Psi(s) w]x). With the body angular velocity omega = G q_angles'
// and xi = (r', omega, w') the kinetic energy is 1/2 xi^T M_xi xi with
//   M_xi = [ m I        -A [S]x         A Sum(m Phi)          ]
//          [ .     Sum(m [u]x^T[u]x)+J  Sum(m [u]x Phi)+J Psi ]
//          [ .          .               Sum(m Phi^T Phi)+Psi^T J Psi ]
// (u = rho + Phi w, S = Sum m u, J the slices' rotary inertia), and the quadratic
// velocity forces are Sum m L^T A gamma, gamma = omega x (omega x u) + 2 omega x Phi w',
// plus omega x (J (omega + Psi w')) on the angles. In q: M_q = B^T M_xi B, B = diag(I, G, I),
// k_q = B^T (M_xi (0, G' q', 0) + h). The sums run over the Gauss samples of BeamModes,
// so they are the inertia invariants evaluated exactly for the cubic modes.
//
// Geometric stiffening: the modes are linear, so a lateral deflection alone would not
// shorten the beam's chord, and a tensioned beam could lengthen for free by turning its
// frame against an equal elastic deflection (a spurious mechanism once T > ~4 EI / L^2).
// The axial strain is therefore taken to second order, e = w[2] + g(w) with
// g = 1/2 w^T G w, G = integral of (ux'^2 + uy'^2) shapes, and the axial energy is
// 1/2 k_a e^2 (k_a = EA / L): the usual geometric stiffness k_a e G of a beam under the
// axial force k_a e, consistent with an energy (so the free beam still conserves it).
#pragma once

#include <memory>

#include <Eigen/Dense>

#include "beam_modes.h"
#include "spatial_math.h"

namespace tdsim::multibody {

struct BeamInertia {
  BeamMatrix mass;    // n x n, M_q
  BeamVector forces;  // n, k_q (quadratic velocity terms)
};

// A beam's modal stiffness and structural damping (H x H), exactly sized: the beams of one
// section with the same compensation share one (the model builder's cache), so a 20 km
// string holds a few of them instead of 4303 pairs of 24 x 24 inline matrices (40 MB that
// every evaluation strided through).
struct BeamElasticity {
  Eigen::MatrixXd stiffness, damping;
  BeamElasticity(const BeamModes& modes, double stiffness_factor, double structural_damping);
};

class FlexibleBeam {
 public:
  FlexibleBeam(std::shared_ptr<const BeamModes> modes, std::shared_ptr<const BeamElasticity> elasticity,
               const M3<double>& a_ref, double buoyed_weight_per_length);
  // With its own elasticity (stiffness_factor: the connections' compensation).
  FlexibleBeam(std::shared_ptr<const BeamModes> modes, const M3<double>& a_ref, double stiffness_factor,
               double structural_damping, double buoyed_weight_per_length);

  int size() const { return 6 + modes_->count(); }
  int mode_count() const { return modes_->count(); }
  double length() const { return modes_->section().length; }
  double mass() const { return modes_->mass(); }
  const BeamModes& modes() const { return *modes_; }
  const M3<double>& a_ref() const { return a_ref_; }
  const Eigen::MatrixXd& stiffness() const { return elastic_->stiffness; }  // H x H, modal
  const Eigen::MatrixXd& damping() const { return elastic_->damping; }      // H x H, structural

  M3<double> orientation(const double* q) const;
  // The frame's rotation at q with its derivatives (spatial_math.h). The functions below
  // that take one use it instead of computing it again (it must be this beam's at q).
  FrameRotation frame(const double* q) const { return frame_rotation(a_ref_, {q[3], q[4], q[5]}); }
  // Mass matrix and quadratic-velocity forces at (q, qd).
  void inertia(const double* q, const double* qd, const FrameRotation& frame, BeamInertia& out) const;
  void inertia(const double* q, const double* qd, BeamInertia& out) const { inertia(q, qd, frame(q), out); }
  // The same at qd = 0: the mass matrix, and forces that vanish (written as zeros).
  void motionless_inertia(const double* q, const FrameRotation& frame, BeamInertia& out) const;
  // Generalised forces of buoyed gravity (+e_z), elasticity and structural damping, added to f.
  void add_own_forces(const double* q, const double* qd, const FrameRotation& frame, double* f) const;
  void add_own_forces(const double* q, const double* qd, double* f) const { add_own_forces(q, qd, frame(q), f); }
  double strain_energy(const double* q) const;
  // d^2 U / dw^2 at q (H x H): the modal stiffness plus the geometric terms.
  BeamMatrix elastic_hessian(const double* q) const;
  // k_a = EA / L (with the connections' compensation), N/m.
  double axial_stiffness() const { return axial_stiffness_; }
  // Adds -scale * d(gravity forces)/dq to D (n x n): the weight's generalised forces turn
  // with the frame (on the angles and, through A^T, on the modes) and its moment arm
  // grows with the modes. Small next to the beam's stiffness, but the only stiffness of
  // the spin against the bending modes: without it Newton converges only linearly.
  void add_gravity_stiffness(const double* q, const FrameRotation& frame, double scale, Eigen::MatrixXd& D) const;
  void add_gravity_stiffness(const double* q, double scale, Eigen::MatrixXd& D) const {
    add_gravity_stiffness(q, frame(q), scale, D);
  }
  // Axial force of the beam, k_a e (N, + in tension).
  double axial_force(const double* q) const;
  // Position of node 2.
  V3<double> node2(const double* q) const;

 private:
  std::shared_ptr<const BeamModes> modes_;
  M3<double> a_ref_;
  std::shared_ptr<const BeamElasticity> elastic_;
  double axial_stiffness_ = 0.0;  // k_a
  double weight_per_length_;
  // The integrals that do not depend on w: the section's, shared.
  const ModeInvariants& inv() const { return modes_->invariants(); }
  template <bool kForces>
  void inertia_terms(const double* q, const double* qd, const FrameRotation& frame, BeamInertia& out) const;
};

}  // namespace tdsim::multibody
