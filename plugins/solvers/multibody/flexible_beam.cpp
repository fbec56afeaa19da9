#include "flexible_beam.h"

namespace tdsim::multibody {

namespace {
Eigen::Matrix3d to_eigen(const M3<double>& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}
// w . u summed in index order. Eigen's vectorised dot product of a Map peels the elements
// before the first 32-byte boundary of its data, so its rounding depended on where the heap
// had put the coordinates: two runs of one case differed in the last bits from the first
// step on (the engine's 1-thread / 2-thread test failed or passed by what ran before it).
double ordered_dot(const Eigen::Map<const Eigen::VectorXd>& w, const BeamVector& u) {
  double s = 0.0;
  for (Eigen::Index i = 0; i < w.size(); ++i) s += w[i] * u[i];
  return s;
}
Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}
}  // namespace

BeamElasticity::BeamElasticity(const BeamModes& modes, double stiffness_factor, double structural_damping)
    : stiffness(stiffness_factor * modes.stiffness()), damping(structural_damping * stiffness) {}

FlexibleBeam::FlexibleBeam(std::shared_ptr<const BeamModes> modes, std::shared_ptr<const BeamElasticity> elasticity,
                           const M3<double>& a_ref, double buoyed_weight_per_length)
    : modes_(std::move(modes)),
      a_ref_(a_ref),
      elastic_(std::move(elasticity)),
      axial_stiffness_(elastic_->stiffness(2, 2)),
      weight_per_length_(buoyed_weight_per_length) {}

FlexibleBeam::FlexibleBeam(std::shared_ptr<const BeamModes> modes, const M3<double>& a_ref, double stiffness_factor,
                           double structural_damping, double buoyed_weight_per_length)
    : FlexibleBeam(modes, std::make_shared<BeamElasticity>(*modes, stiffness_factor, structural_damping), a_ref,
                   buoyed_weight_per_length) {}

M3<double> FlexibleBeam::orientation(const double* q) const {
  return mul_ref(a_ref_, cardan_of(V3<double>{q[3], q[4], q[5]}));
}

// One pass over the mode samples for both; without the forces (a motionless beam, where
// they vanish) the velocity terms are skipped and the mass matrix is the same to the bit.
template <bool kForces>
void FlexibleBeam::inertia_terms(const double* q, const double* qd, const FrameRotation& frame,
                                 BeamInertia& out) const {
  const int H = modes_->count(), n = 6 + H;
  const Eigen::Map<const Eigen::VectorXd> w(q + 6, H);
  const Eigen::Matrix3d A = to_eigen(frame.A);
  const Eigen::Matrix3d G = to_eigen(frame.G);
  Eigen::Vector3d om = Eigen::Vector3d::Zero();
  V3<double> gdot{0.0, 0.0, 0.0};
  if constexpr (kForces) {
    const V3<double> rates{qd[3], qd[4], qd[5]};
    om = G * Eigen::Vector3d(rates[0], rates[1], rates[2]);
    // G' rates = sum_k rate_k (dG/dangle_k rates).
    for (int k = 1; k < 3; ++k) gdot = add(gdot, scale(rates[k], mul(frame.dG[k], rates)));
  }

  double m = 0.0;
  Eigen::Vector3d S = Eigen::Vector3d::Zero();
  Eigen::Matrix3d Jpp = inv().sum_j.asDiagonal();
  ModeRows Jpw = inv().sum_j_psi;
  BeamVector h = BeamVector::Zero(n);  // in xi
  for (const ModeSample& s : modes_->samples()) {
    const Eigen::Vector3d u = Eigen::Vector3d(0, 0, s.s) + s.phi.lazyProduct(w);
    const Eigen::Matrix3d ut = skew(u);
    m += s.mass;
    S += s.mass * u;
    Jpp += s.mass * ut.transpose() * ut;
    Jpw.noalias() += (s.mass * ut).lazyProduct(s.phi);
    if constexpr (kForces) {
      const Eigen::Vector3d pw = s.phi.lazyProduct(Eigen::Map<const Eigen::VectorXd>(qd + 6, H));
      const Eigen::Vector3d gamma = om.cross(om.cross(u)) + 2.0 * om.cross(pw);
      h.segment<3>(0) += s.mass * gamma;  // rotated by A below
      h.segment<3>(3) += s.mass * ut * gamma;
      h.segment(6, H).noalias() += s.phi.transpose().lazyProduct(s.mass * gamma);
    }
  }

  if constexpr (kForces) {
    h.segment<3>(0) = A * h.segment<3>(0).eval();
    const Eigen::Map<const Eigen::VectorXd> wd(qd + 6, H);
    const Eigen::Vector3d Om = inv().sum_j.asDiagonal() * om + Eigen::Vector3d(inv().sum_j_psi.lazyProduct(wd));
    h.segment<3>(3) += om.cross(Om);
  }

  BeamMatrix Mx = BeamMatrix::Zero(n, n);
  Mx.block<3, 3>(0, 0) = m * Eigen::Matrix3d::Identity();
  Mx.block<3, 3>(0, 3) = -A * skew(S);
  // A sum_m_phi by hand: Eigen's packet product reads a 4-wide packet across A's last
  // column, which GCC 12 reports (-Warray-bounds) wherever this function is inlined.
  for (int j = 0; j < H; ++j)
    for (int r = 0; r < 3; ++r)
      Mx(r, 6 + j) =
          A(r, 0) * inv().sum_m_phi(0, j) + A(r, 1) * inv().sum_m_phi(1, j) + A(r, 2) * inv().sum_m_phi(2, j);
  Mx.block<3, 3>(3, 3) = Jpp;
  Mx.block(3, 6, 3, H) = Jpw;
  Mx.block(6, 6, H, H) = inv().mww;
  Mx.block<3, 3>(3, 0) = Mx.block<3, 3>(0, 3).transpose();
  Mx.block(6, 0, H, 3) = Mx.block(0, 6, 3, H).transpose();
  Mx.block(6, 3, H, 3) = Mx.block(3, 6, 3, H).transpose();

  // xi = B qd: B = diag(I, G, I), so B^T Mx B only turns the angle rows and columns by G.
  out.mass = Mx;
  out.mass.middleRows<3>(3) = G.transpose().lazyProduct(Mx.middleRows<3>(3));
  out.mass.middleCols<3>(3) = out.mass.middleCols<3>(3).lazyProduct(G).eval();
  out.mass = 0.5 * (out.mass + out.mass.transpose()).eval();
  if constexpr (kForces) {
    // B^T (Mx B' qd + h), B' qd = (0, G' qd_angles, 0).
    BeamVector f = h;
    f.noalias() += Mx.middleCols<3>(3).lazyProduct(Eigen::Vector3d(gdot[0], gdot[1], gdot[2]));
    f.segment<3>(3) = G.transpose() * f.segment<3>(3).eval();
    out.forces = f;
  } else {
    out.forces = BeamVector::Zero(n);
  }
}

void FlexibleBeam::inertia(const double* q, const double* qd, const FrameRotation& frame, BeamInertia& out) const {
  inertia_terms<true>(q, qd, frame, out);
}

void FlexibleBeam::motionless_inertia(const double* q, const FrameRotation& frame, BeamInertia& out) const {
  inertia_terms<false>(q, nullptr, frame, out);
}

void FlexibleBeam::add_own_forces(const double* q, const double* qd, const FrameRotation& frame, double* f) const {
  const int H = modes_->count();
  const Eigen::Map<const Eigen::VectorXd> w(q + 6, H), wd(qd + 6, H);
  Eigen::Map<Eigen::VectorXd> fw(f + 6, H);
  fw -= elastic_->stiffness.lazyProduct(w) + elastic_->damping.lazyProduct(wd);
  {  // second-order axial strain: U += k_a (w2 g + g^2 / 2)
    const BeamVector Gw = inv().geometric.lazyProduct(w);
    const double g = 0.5 * ordered_dot(w, Gw), e = w[2] + g;
    fw -= axial_stiffness_ * (e * Gw);
    fw[2] -= axial_stiffness_ * g;
  }
  if (weight_per_length_ == 0.0) return;
  const Eigen::Matrix3d A = to_eigen(frame.A);
  const Eigen::Matrix3d G = to_eigen(frame.G);
  const double mu = modes_->section().mass_per_length;
  Eigen::Vector3d qpi = Eigen::Vector3d::Zero();
  BeamVector qw = BeamVector::Zero(H);
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (const ModeSample& s : modes_->samples()) {
    const Eigen::Vector3d F(0, 0, weight_per_length_ * s.mass / mu);
    const Eigen::Vector3d Fb = A.transpose() * F;
    const Eigen::Vector3d u = Eigen::Vector3d(0, 0, s.s) + s.phi.lazyProduct(w);
    total += F;
    qpi += u.cross(Fb);
    qw.noalias() += s.phi.transpose().lazyProduct(Fb);
  }
  const Eigen::Vector3d qth = G.transpose() * qpi;
  for (int i = 0; i < 3; ++i) {
    f[i] += total[i];
    f[3 + i] += qth[i];
  }
  fw += qw;
}

void FlexibleBeam::add_gravity_stiffness(const double* q, const FrameRotation& frame, double scale,
                                         Eigen::MatrixXd& D) const {
  if (weight_per_length_ == 0.0) return;
  const int H = modes_->count();
  const Eigen::Map<const Eigen::VectorXd> w(q + 6, H);
  const Eigen::Matrix3d A = to_eigen(frame.A);
  const Eigen::Matrix3d G = to_eigen(frame.G);
  const double mu = modes_->section().mass_per_length;
  // dFb/dtheta = [Fb]x G (A' = A [omega]x, omega = G theta'); u = rho + Phi w.
  Eigen::Vector3d qpi = Eigen::Vector3d::Zero();
  Eigen::Matrix3d dqpi_dth = Eigen::Matrix3d::Zero();
  ModeRows dqpi_dw = ModeRows::Zero(3, H);
  ModeColumns dfw_dth = ModeColumns::Zero(H, 3);
  for (const ModeSample& s : modes_->samples()) {
    const Eigen::Vector3d F(0, 0, weight_per_length_ * s.mass / mu);
    const Eigen::Vector3d Fb = A.transpose() * F;
    const Eigen::Vector3d u = Eigen::Vector3d(0, 0, s.s) + s.phi.lazyProduct(w);
    const Eigen::Matrix3d FbxG = skew(Fb) * G;
    qpi += u.cross(Fb);
    dqpi_dth += skew(u) * FbxG;
    dqpi_dw.noalias() -= skew(Fb).lazyProduct(s.phi);
    dfw_dth.noalias() += s.phi.transpose().lazyProduct(FbxG);
  }
  const Eigen::Matrix3d dG_db = to_eigen(frame.dG[1]), dG_dp = to_eigen(frame.dG[2]);
  Eigen::Matrix3d dfth_dth = G.transpose() * dqpi_dth;
  dfth_dth.col(1) += dG_db.transpose() * qpi;
  dfth_dth.col(2) += dG_dp.transpose() * qpi;
  D.block(3, 3, 3, 3) -= scale * dfth_dth;
  D.block(3, 6, 3, H) -= scale * G.transpose().lazyProduct(dqpi_dw);
  D.block(6, 3, H, 3) -= scale * dfw_dth;
}

double FlexibleBeam::strain_energy(const double* q) const {
  const Eigen::Map<const Eigen::VectorXd> w(q + 6, modes_->count());
  const double g = 0.5 * ordered_dot(w, inv().geometric * w);
  return 0.5 * ordered_dot(w, elastic_->stiffness * w) + axial_stiffness_ * (w[2] * g + 0.5 * g * g);
}

BeamMatrix FlexibleBeam::elastic_hessian(const double* q) const {
  const Eigen::Map<const Eigen::VectorXd> w(q + 6, modes_->count());
  const BeamVector Gw = inv().geometric.lazyProduct(w);
  const double g = 0.5 * ordered_dot(w, Gw), e = w[2] + g;
  BeamMatrix h = elastic_->stiffness + axial_stiffness_ * (e * inv().geometric + Gw * Gw.transpose());
  h.col(2) += axial_stiffness_ * Gw;
  h.row(2) += axial_stiffness_ * Gw.transpose();
  return h;
}

double FlexibleBeam::axial_force(const double* q) const {
  const Eigen::Map<const Eigen::VectorXd> w(q + 6, modes_->count());
  return axial_stiffness_ * (w[2] + 0.5 * ordered_dot(w, inv().geometric * w));
}

V3<double> FlexibleBeam::node2(const double* q) const {
  const M3<double> A = orientation(q);
  const V3<double> u{q[6], q[7], q[8] + length()};
  return add(V3<double>{q[0], q[1], q[2]}, mul(A, u));
}

}  // namespace tdsim::multibody
