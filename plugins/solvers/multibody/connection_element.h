// The connection between beams j and j + 1 as an element of the system: it evaluates the
// connection's force law (connection_law.h) on beam j's 12 coordinates (r, angles,
// w[0..5]: its node 2) and beam j + 1's 6 frame coordinates, and adds its generalised
// forces to both beams' rows, its Jacobian to their diagonal blocks and to the coupling
// blocks (j, j + 1), (j + 1, j) (force_element.h).
#pragma once

#include <Eigen/Dense>

#include "connection_law.h"
#include "force_element.h"

namespace tdsim::multibody {

class ConnectionElement final : public ForceElement {
 public:
  // Joins beam j (a, the upper) and beam j + 1 (b).
  ConnectionElement(const ConnectionParameters& parameters, int j);

  void evaluate(const ElementInput& in) override;
  void add_forces(int beam, Eigen::Ref<Eigen::VectorXd> Q) const override;
  void subtract_diagonal_jacobian(int beam, Eigen::MatrixXd& D) const override;
  void subtract_coupling_jacobian(int beam, Eigen::MatrixXd& upper, Eigen::MatrixXd& lower) const override;

  // Of the last evaluation: the loads, and beta_v dQ/dv + beta_x dQ/dx on (beam a's 12
  // coordinates, beam b's 6) when the Jacobian was asked for.
  const ConnectionLoads<double>& loads() const { return loads_; }
  const Eigen::Matrix<double, 18, 18>& jacobian() const { return jacobian_; }

 private:
  const ConnectionParameters* p_;
  int a_;  // beam a = j; beam b = j + 1
  ConnectionLoads<double> loads_;
  Eigen::Matrix<double, 18, 18> jacobian_ = Eigen::Matrix<double, 18, 18>::Zero();
};

// The evaluation is defined here, inline, so that it compiles inside the assembly's loop
// (see beam_element.h: the fused multiply-adds depend on what is inlined where).
[[gnu::always_inline]] inline void ConnectionElement::evaluate(const ElementInput& in) {
  const BeamElement& a = (*in.beams)[a_];
  const BeamElement& b = (*in.beams)[a_ + 1];
  const double* x = in.x;
  const double* v = in.v;
  const int oa = a.offset(), ob = b.offset();
  const double length_a = a.beam().length();
  if (!in.jacobian) {
    loads_ = connection_loads<double>(*p_, a.frame(), length_a, b.frame(), x + oa, v + oa, x + ob, v + ob);
    return;
  }
  // The element sees r_a and r_b only as r_b - r_a (and their rates likewise), so the
  // derivatives by beam a's origin are minus those by beam b's: 15 seeds, not 18.
  // Slots: beam a's coordinates 3..11 at 0..8, beam b's 0..5 at 9..14; slot 15 stays
  // zero: 16 derivatives fill four AVX2 registers, and the element evaluates 15 % faster
  // than with 15 (erd-10km, bench_multibody_kernels: 15.5 / 14.3 ms against 12.5 ms).
  using D = Dual<16>;
  D xa[12], va[12], xb[6], vb[6];
  for (int k = 0; k < 3; ++k) {
    xa[k] = D(x[oa + k]);
    va[k] = D(v[oa + k]);
  }
  seed(xa + 3, va + 3, x + oa + 3, v + oa + 3, 9, 0, in.beta_x, in.beta_v);
  seed(xb, vb, x + ob, v + ob, 6, 9, in.beta_x, in.beta_v);
  const ConnectionLoads<D> L = connection_loads<D>(*p_, a.frame(), length_a, b.frame(), xa, va, xb, vb);
  Eigen::Matrix<double, 18, 18>& J = jacobian_;
  for (int i = 0; i < 18; ++i) {
    const D& q = i < 12 ? L.qa[i] : L.qb[i - 12];
    (i < 12 ? loads_.qa[i] : loads_.qb[i - 12]) = q.v;
    for (int k = 0; k < 3; ++k) J(i, k) = -q.d[9 + k];
    for (int k = 0; k < 15; ++k) J(i, 3 + k) = q.d[k];
  }
  for (int i = 0; i < 3; ++i) {
    loads_.force[i] = L.force[i].v;
    loads_.moment[i] = L.moment[i].v;
  }
}

}  // namespace tdsim::multibody
