// One flexible beam as an element of the system: the beam owns its rows of the equations
// of motion. It evaluates its frame, its mass matrix and inertia forces, and its own
// generalised forces (elasticity, buoyed gravity, structural and artificial external
// damping, the dead loads at its node 2 if it carries the bit's); the assembly adds the
// other elements' forces to them (force_element.h) and forms the beam's residual
// M a + k - Q and its diagonal block of the Newton matrix from the beam's part below.
#pragma once

#include <Eigen/Dense>

#include "aligned_vector.h"
#include "beam_node.h"
#include "flexible_beam.h"

namespace tdsim::multibody {

// What every beam's evaluation shares.
struct BeamEvaluation {
  const double* x = nullptr;  // positions, all coordinates
  const double* v = nullptr;  // velocities
  // Motionless (v = a = 0, no damping reference): the inertia and damping forces vanish
  // and are skipped.
  bool at_rest = false;
  // The matrix has a mass term (alpha_m M, or beta_v c_ext M): the mass matrix is needed
  // even at rest (the static solver's pseudo-transient term lambda M).
  bool mass_in_matrix = true;
  double external_damping = 0.0;  // 1/s, mass proportional
  // The velocities the external damping acts relative to; empty: zero
  // (SystemAssembly::set_damping_reference).
  const AlignedVector* damping_reference = nullptr;
};

class BeamElement {
 public:
  // offset: the beam's first coordinate in the system.
  BeamElement(const FlexibleBeam& beam, int offset);

  const FlexibleBeam& beam() const { return *beam_; }
  int offset() const { return offset_; }
  int size() const { return beam_->size(); }

  // Dead loads (global force and moment) on node 2, included in the own forces: read at
  // each evaluation (the model's, which may change between evaluations).
  void set_node2_loads(const V3<double>& force, const V3<double>& moment);

  void evaluate(const BeamEvaluation& e);
  // Of the last evaluation.
  const FrameRotation& frame() const { return frame_; }
  const BeamInertia& inertia() const { return inertia_; }  // (not after a static one)
  const Eigen::VectorXd& own_forces() const { return own_; }

  // R = M a + k - Q on the beam's coordinates (R = -Q at rest); a, Q, R: the beam's.
  void residual(const double* a, const double* Q, bool at_rest, double* R) const;
  // The beam's own part of its diagonal block: alpha_m M + beta_v (c_ext M + C) + beta_x K
  // (C, K: the structural damping, the elastic and gravity stiffness), into D.
  void matrix(const BeamEvaluation& e, double alpha_m, double beta_v, double beta_x, Eigen::MatrixXd& D) const;
  // out += sign * c_ext M v (relative to the damping reference, on the frame only when
  // there is one), with no allocation; v: all coordinates.
  void add_external_damping(const BeamEvaluation& e, const double* v, double sign, Eigen::VectorXd& out) const;
  // Adds 1/2 v^T M v of the last evaluation's mass matrix to e, column by column (the
  // sum of the whole system runs on in one order); v: the beam's velocities.
  void add_kinetic_energy(const double* v, double& e) const;

 private:
  const FlexibleBeam* beam_;
  int offset_;
  const V3<double>* node2_force_ = nullptr;  // (with node2_moment_: none, or both)
  const V3<double>* node2_moment_ = nullptr;
  FrameRotation frame_;
  BeamInertia inertia_;
  Eigen::VectorXd own_;
};

// The evaluation is defined here and always inlined, so that it compiles inside the
// assembly's loop as it did when that loop held it: the compiler fuses multiply-adds
// (FMA) and vectorises depending on the code around them, so the same expressions
// compiled in a function of their own rounded a few frames' derivatives differently
// (erd-10km: 2 of 2189 beams, by an ulp), and the results of the engine must not move by
// a bit.
namespace beam_element_detail {

// S with S w = the rate of the node-2 coordinates (w[0..5]) of a shape fixed in space
// seen from a frame turning at unit rate about its z (the normal modes are left out).
inline Eigen::MatrixXd spin_shift(int H) {
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(H, H);
  s(0, 1) = s(3, 4) = 1.0;
  s(1, 0) = s(4, 3) = -1.0;
  return s;
}

inline bool has_reference(const BeamEvaluation& e) { return e.damping_reference && !e.damping_reference->empty(); }

}  // namespace beam_element_detail

[[gnu::always_inline]] inline void BeamElement::evaluate(const BeamEvaluation& e) {
  const FlexibleBeam& b = *beam_;
  const double* x = e.x + offset_;
  const double* v = e.v + offset_;
  frame_ = b.frame(x);
  // At rest the inertia forces vanish: without a mass term in the matrix the mass matrix,
  // a fifth of an evaluation, is not needed either, and with one only it is computed.
  if (!e.at_rest)
    b.inertia(x, v, frame_, inertia_);
  else if (e.mass_in_matrix)
    b.motionless_inertia(x, frame_, inertia_);
  own_.setZero();
  b.add_own_forces(x, v, frame_, own_.data());
  // Artificial external damping, mass proportional.
  if (!e.at_rest) add_external_damping(e, e.v, -1.0, own_);
  // Turning at the reference spin, a bent beam keeps its shape in space by node-2
  // displacements and rotations that turn backwards in its frame at that rate; the
  // structural damping acts on the modal rates relative to that.
  if (beam_element_detail::has_reference(e)) {
    const int H = b.mode_count();
    const Eigen::Map<const Eigen::VectorXd> w(x + 6, H);
    own_.segment(6, H) +=
        (*e.damping_reference)[offset_ + 5] * (b.damping() * (beam_element_detail::spin_shift(H) * w));
  }
  if (node2_force_) {
    double q[12] = {};
    node_generalized<2, double>(x, b.length(), frame_, *node2_force_, *node2_moment_, q);
    for (int k = 0; k < 12; ++k) own_[k] += q[k];
  }
}

[[gnu::always_inline]] inline void BeamElement::residual(const double* a, const double* Q, bool at_rest,
                                                         double* R) const {
  const int ni = size();
  const Eigen::Map<const Eigen::VectorXd> q(Q, ni);
  Eigen::Map<Eigen::VectorXd> r(R, ni);
  if (at_rest) {
    r = -q;
    return;
  }
  // M a into a beam-sized vector first: written straight into the heap's residual, Eigen
  // peels the rows before the destination's first 32-byte boundary and computes them
  // another way than the rest, so the rounding depended on where the heap had put the
  // residual (two runs of one case in one process differed from the first step).
  BeamVector ma(ni);
  ma.noalias() = inertia_.mass.lazyProduct(Eigen::Map<const Eigen::VectorXd>(a, ni));
  r = ma + inertia_.forces - q;
}

[[gnu::always_inline]] inline void BeamElement::matrix(const BeamEvaluation& e, double alpha_m, double beta_v,
                                                       double beta_x, Eigen::MatrixXd& D) const {
  const FlexibleBeam& b = *beam_;
  const int H = b.mode_count();
  const double* x = e.x + offset_;
  if (!e.mass_in_matrix) {
    D.setZero();
  } else {
    D = alpha_m * inertia_.mass;
    if (!beam_element_detail::has_reference(e))
      D += (beta_v * e.external_damping) * inertia_.mass;
    else
      D.topLeftCorner(6, 6) += (beta_v * e.external_damping) * inertia_.mass.topLeftCorner(6, 6);
  }
  D.block(6, 6, H, H) += beta_v * b.damping() + beta_x * b.elastic_hessian(x);
  if (beam_element_detail::has_reference(e))
    D.block(6, 6, H, H) -=
        beta_x * (*e.damping_reference)[offset_ + 5] * (b.damping() * beam_element_detail::spin_shift(H));
  b.add_gravity_stiffness(x, frame_, beta_x, D);
}

inline void BeamElement::add_external_damping(const BeamEvaluation& e, const double* v, double sign,
                                              Eigen::VectorXd& out) const {
  const int n = size();
  const double c = sign * e.external_damping;
  const Eigen::Map<const Eigen::VectorXd> vb(v + offset_, n);
  if (!beam_element_detail::has_reference(e)) {
    out.noalias() += c * inertia_.mass.lazyProduct(vb);
    return;
  }
  const Eigen::Matrix<double, 6, 1> rel =
      vb.head<6>() - Eigen::Map<const Eigen::VectorXd>(e.damping_reference->data() + offset_, 6);
  out.head<6>().noalias() += c * (inertia_.mass.topLeftCorner<6, 6>() * rel);
}

[[gnu::always_inline]] inline void BeamElement::add_kinetic_energy(const double* v, double& e) const {
  // Summed in a fixed order by hand: Eigen's vectorised dot product of a Map peels the
  // elements before the first 32-byte boundary of its data, so its rounding depends on
  // where the heap put the velocities (a run's rest test then passed a step earlier or
  // later with 1 thread than with 2, depending on what ran before in the process).
  const BeamMatrix& mass = inertia_.mass;
  for (int c = 0; c < mass.cols(); ++c) {
    double column = 0.0;
    for (int r = 0; r < mass.rows(); ++r) column += mass(r, c) * v[r];
    e += 0.5 * v[c] * column;
  }
}

}  // namespace tdsim::multibody
