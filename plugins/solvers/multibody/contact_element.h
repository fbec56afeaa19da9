// The wellbore contact of one beam node as an element of the system: it evaluates the
// contact law (wellbore_contact.h) at node 1 (the frame origin: 6 coordinates) or node 2
// (the far end: 12) of its beam and adds its generalised forces and Jacobian to that
// beam's row and diagonal block (force_element.h). It also keeps what the run reports of
// it (normal force, offset, md, penetration) and, with friction output on, the friction's
// part of its generalised forces.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "aligned_vector.h"
#include "beam_node.h"
#include "force_element.h"
#include "system_model.h"
#include "wellbore_contact.h"

namespace tdsim::multibody {

struct ContactResult {
  double normal_force = 0.0, offset = 0.0, md = 0.0, penetration = 0.0;
};

// What all the contacts of a system share (the assembly owns it).
struct ContactSettings {
  const ContactEnvironment* env = nullptr;
  bool friction_output = false;  // keep the friction's generalised forces
  // Friction states (friction_state_update.h), state_size per contact, contact-major.
  // Off: the friction's steady state. On: each evaluation solves every contact's states
  // for z = predictor + beta g into solved; the Jacobian carries their derivatives.
  int state_size = 0;
  bool states_on = false;
  double state_beta = 0.0;
  AlignedVector predictor, solved;
};

class ContactElement final : public ForceElement {
 public:
  // site: the model's (read at each evaluation); index: its place in the model's list
  // (its slice of the friction states); settings: the assembly's.
  ContactElement(const ContactSite& site, int index, ContactSettings& settings);

  int beam() const { return site_->beam; }
  int node() const { return site_->node; }
  int size() const { return site_->node == 1 ? 6 : 12; }  // the coordinates it couples

  void evaluate(const ElementInput& in) override;
  void add_forces(int beam, Eigen::Ref<Eigen::VectorXd> Q) const override;
  void subtract_diagonal_jacobian(int beam, Eigen::MatrixXd& D) const override;
  void subtract_coupling_jacobian(int, Eigen::MatrixXd&, Eigen::MatrixXd&) const override {}

  // Of the last evaluation: the generalised forces (size()), beta_v dQ/dv + beta_x dQ/dx
  // (when asked for), the contact's state and the friction's generalised forces (with
  // friction output on).
  const AlignedVector& forces() const { return q_; }
  const Eigen::MatrixXd& jacobian() const { return jacobian_; }
  const ContactResult& result() const { return result_; }
  const std::vector<double>& friction_forces() const { return friction_q_; }

 private:
  template <int n>
  void evaluate_dual(const ElementInput& in, const ContactStateStep* states, V3<double>& friction,
                     V3<double>& friction_moment);
  template <int node>
  void evaluate_double(const ElementInput& in, const ContactStateStep* states, V3<double>& friction,
                       V3<double>& friction_moment);

  const ContactSite* site_;  // the model's
  int index_;
  ContactSettings* settings_;
  // The last nearest md of the node (only this contact's evaluations touch it, so the
  // sequence of guesses never depends on the thread count).
  double md_guess_;
  AlignedVector q_;
  Eigen::MatrixXd jacobian_;
  ContactResult result_;
  std::vector<double> friction_q_;
};

// The evaluation is defined here, inline, so that it compiles inside the assembly's loop
// (see beam_element.h: the fused multiply-adds depend on what is inlined where).
// n: the node's coordinates (6 at node 1, 12 at node 2).
template <int n>
void ContactElement::evaluate_dual(const ElementInput& in, const ContactStateStep* states, V3<double>& friction,
                                   V3<double>& friction_moment) {
  const BeamElement& b = (*in.beams)[site_->beam];
  const double* x = in.x + b.offset();
  const double* v = in.v + b.offset();
  Dual<n> xd[n], vd[n];
  seed(xd, vd, x, v, n, 0, in.beta_x, in.beta_v);
  V3<Dual<n>> P, Pr, om;
  node_kinematics<n / 6>(xd, vd, b.beam().length(), b.frame(), P, Pr, om);
  const NodeContact<Dual<n>> c = node_contact(*settings_->env, site_->span, P, Pr, om, md_guess_, states);
  Dual<n> qd[n];
  node_generalized<n / 6>(xd, b.beam().length(), b.frame(), c.force, c.moment, qd);
  for (int i = 0; i < n; ++i) {
    q_[i] = qd[i].v;
    for (int k = 0; k < n; ++k) jacobian_(i, k) = qd[i].d[k];
  }
  result_ = {c.normal_force, c.offset, c.md, c.penetration};
  friction = c.friction;
  friction_moment = {c.moment[0].v, c.moment[1].v, c.moment[2].v};
}

template <int node>
void ContactElement::evaluate_double(const ElementInput& in, const ContactStateStep* states, V3<double>& friction,
                                     V3<double>& friction_moment) {
  const BeamElement& b = (*in.beams)[site_->beam];
  const double* x = in.x + b.offset();
  const double* v = in.v + b.offset();
  V3<double> P, Pr, om;
  node_kinematics<node, double>(x, v, b.beam().length(), b.frame(), P, Pr, om);
  const NodeContact<double> c = node_contact(*settings_->env, site_->span, P, Pr, om, md_guess_, states);
  node_generalized<node, double>(x, b.beam().length(), b.frame(), c.force, c.moment, q_.data());
  result_ = {c.normal_force, c.offset, c.md, c.penetration};
  friction = c.friction;
  friction_moment = c.moment;
}

[[gnu::always_inline]] inline void ContactElement::evaluate(const ElementInput& in) {
  ContactSettings& s = *settings_;
  ContactStateStep step;
  const ContactStateStep* states = nullptr;
  if (s.states_on) {
    step = {s.predictor.data() + index_ * s.state_size, s.state_beta, s.solved.data() + index_ * s.state_size};
    states = &step;
  }
  V3<double> friction, friction_moment;
  if (in.jacobian) {
    if (site_->node == 1)
      evaluate_dual<6>(in, states, friction, friction_moment);
    else
      evaluate_dual<12>(in, states, friction, friction_moment);
  } else {
    if (site_->node == 1)
      evaluate_double<1>(in, states, friction, friction_moment);
    else
      evaluate_double<2>(in, states, friction, friction_moment);
  }
  if (!s.friction_output) return;
  const BeamElement& b = (*in.beams)[site_->beam];
  const double* x = in.x + b.offset();
  if (site_->node == 1)
    node_generalized<1, double>(x, b.beam().length(), b.frame(), friction, friction_moment, friction_q_.data());
  else
    node_generalized<2, double>(x, b.beam().length(), b.frame(), friction, friction_moment, friction_q_.data());
}

}  // namespace tdsim::multibody
