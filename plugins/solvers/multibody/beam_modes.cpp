#include "beam_modes.h"

#include <algorithm>
#include <array>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace tdsim::multibody {

namespace {

// Shape functions of one element at xi in [0, 1]: translations (3 x 12), rotations
// (3 x 12) and the strain rows (axial strain, twist rate, curvatures in x-z and y-z).
struct ElementShape {
  Eigen::Matrix<double, 3, 12> trans = Eigen::Matrix<double, 3, 12>::Zero();
  Eigen::Matrix<double, 3, 12> rot = Eigen::Matrix<double, 3, 12>::Zero();
  Eigen::Matrix<double, 4, 12> strain = Eigen::Matrix<double, 4, 12>::Zero();
};

ElementShape element_shape(double xi, double le) {
  const double x2 = xi * xi, x3 = x2 * xi;
  const double n[4] = {1 - 3 * x2 + 2 * x3, le * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, le * (-x2 + x3)};
  const double d1[4] = {(-6 * xi + 6 * x2) / le, 1 - 4 * xi + 3 * x2, (6 * xi - 6 * x2) / le, -2 * xi + 3 * x2};
  const double d2[4] = {(-6 + 12 * xi) / (le * le), (-4 + 6 * xi) / le, (6 - 12 * xi) / (le * le), (-2 + 6 * xi) / le};
  // Hermite DOFs of the x-z plane: ux0, theta_y0, ux1, theta_y1 (ux' = theta_y);
  // of the y-z plane: uy0, -theta_x0, uy1, -theta_x1 (uy' = -theta_x).
  const int ux[2] = {0, 6}, uy[2] = {1, 7}, uz[2] = {2, 8}, tx[2] = {3, 9}, ty[2] = {4, 10}, tz[2] = {5, 11};
  ElementShape e;
  for (int k = 0; k < 2; ++k) {
    const double nv = n[2 * k], nr = n[2 * k + 1];
    const double dv = d1[2 * k], dr = d1[2 * k + 1];
    const double cv = d2[2 * k], cr = d2[2 * k + 1];
    e.trans(0, ux[k]) = nv;
    e.trans(0, ty[k]) = nr;
    e.trans(1, uy[k]) = nv;
    e.trans(1, tx[k]) = -nr;
    e.trans(2, uz[k]) = k == 0 ? 1 - xi : xi;
    // theta_y = ux', theta_x = -uy'
    e.rot(1, ux[k]) = dv;
    e.rot(1, ty[k]) = dr;
    e.rot(0, uy[k]) = -dv;
    e.rot(0, tx[k]) = dr;
    e.rot(2, tz[k]) = k == 0 ? 1 - xi : xi;
    e.strain(0, uz[k]) = k == 0 ? -1 / le : 1 / le;
    e.strain(1, tz[k]) = k == 0 ? -1 / le : 1 / le;
    e.strain(2, ux[k]) = cv;
    e.strain(2, ty[k]) = cr;
    e.strain(3, uy[k]) = cv;
    e.strain(3, tx[k]) = -cr;
  }
  return e;
}

// Gauss-Legendre points on [0, 1].
constexpr std::array<double, 4> kGauss4x = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281,
                                            0.9305681557970263};
constexpr std::array<double, 4> kGauss4w = {0.1739274225687269, 0.3260725774312731, 0.3260725774312731,
                                            0.1739274225687269};

}  // namespace

BeamModes::BeamModes(const BeamSection& sec, int normal_modes, int elements) : section_(sec) {
  if (!(sec.length > 0.0) || !(sec.EA > 0.0) || !(sec.GJ > 0.0) || !(sec.EI > 0.0) || !(sec.mass_per_length > 0.0))
    throw std::invalid_argument("beam: length, stiffness and mass must be positive");
  if (normal_modes < 0) throw std::invalid_argument("beam: negative number of normal modes");
  int ne = elements > 0 ? elements : (normal_modes == 0 ? 1 : std::max(4, 2 * normal_modes));
  if (6 * (ne - 1) < normal_modes) ne = normal_modes / 6 + 2;
  const double le = sec.length / ne;
  const int ndof = 6 * (ne + 1);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(ndof, ndof), M = Eigen::MatrixXd::Zero(ndof, ndof);
  const Eigen::Vector4d D(sec.EA, sec.GJ, sec.EI, sec.EI);
  const Eigen::Vector3d rotary(sec.bending_inertia_per_length, sec.bending_inertia_per_length,
                               sec.polar_inertia_per_length);
  for (int e = 0; e < ne; ++e) {
    Eigen::Matrix<double, 12, 12> ke = Eigen::Matrix<double, 12, 12>::Zero(), me = ke;
    for (int g = 0; g < 4; ++g) {  // 4 points: exact for the mass (degree 6) and stiffness
      const ElementShape sh = element_shape(kGauss4x[g], le);
      const double w = kGauss4w[g] * le;
      ke += w * sh.strain.transpose() * D.asDiagonal() * sh.strain;
      me += w *
            (sec.mass_per_length * sh.trans.transpose() * sh.trans + sh.rot.transpose() * rotary.asDiagonal() * sh.rot);
    }
    K.block(6 * e, 6 * e, 12, 12) += ke;
    M.block(6 * e, 6 * e, 12, 12) += me;
  }
  // Node 1 clamped to the frame: unknowns are nodes 1..ne (FE numbering), interior
  // nodes 1..ne-1 and the interface node ne.
  const int ni = 6 * (ne - 1);
  const int H = 6 + normal_modes;
  // Modal matrix over the free FE DOFs (interior then interface): columns w[0..5]
  // constraint modes, w[6..] normal modes.
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(ni + 6, H);
  T.block(ni, 0, 6, 6).setIdentity();
  if (ni > 0) {
    const Eigen::MatrixXd Kii = K.block(6, 6, ni, ni), Kib = K.block(6, 6 * ne, ni, 6);
    const Eigen::MatrixXd Mii = M.block(6, 6, ni, ni);
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(Kii);
    T.block(0, 0, ni, 6) = -ldlt.solve(Kib);
    if (normal_modes > 0) {
      Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(Kii, Mii);
      if (eig.info() != Eigen::Success) throw std::runtime_error("beam: normal-mode eigen solution failed");
      for (int j = 0; j < normal_modes; ++j) {
        Eigen::VectorXd v = eig.eigenvectors().col(j);
        v /= std::sqrt(v.dot(Mii * v));
        T.block(0, 6 + j, ni, 1) = v;
      }
    }
  }
  const Eigen::MatrixXd Kf = K.block(6, 6, ni + 6, ni + 6), Mf = M.block(6, 6, ni + 6, ni + 6);
  stiffness_ = T.transpose() * Kf * T;
  stiffness_ = 0.5 * (stiffness_ + stiffness_.transpose());
  modal_mass_ = T.transpose() * Mf * T;
  // Samples: Gauss points of every element with the modal shapes there.
  for (int e = 0; e < ne; ++e) {
    // Element DOFs (12) in terms of modal coordinates: node e and e+1; node 0 clamped.
    Eigen::MatrixXd Te = Eigen::MatrixXd::Zero(12, H);
    for (int k = 0; k < 2; ++k) {
      const int node = e + k;
      if (node == 0) continue;
      Te.block(6 * k, 0, 6, H) = T.block(6 * (node - 1), 0, 6, H);
    }
    for (int g = 0; g < 4; ++g) {
      const ElementShape sh = element_shape(kGauss4x[g], le);
      const double w = kGauss4w[g] * le;
      ModeSample smp;
      smp.s = (e + kGauss4x[g]) * le;
      smp.mass = sec.mass_per_length * w;
      smp.rotary = rotary * w;
      smp.phi = sh.trans * Te;
      smp.psi = sh.rot * Te;
      samples_.push_back(std::move(smp));
    }
  }
  ModeInvariants& inv = invariants_;
  inv.sum_m_phi = ModeRows::Zero(3, H);
  inv.mww = BeamMatrix::Zero(H, H);
  inv.sum_j_psi = ModeRows::Zero(3, H);
  inv.sum_j.setZero();
  inv.geometric = BeamMatrix::Zero(H, H);
  const double mu = sec.mass_per_length;
  for (const ModeSample& s : samples_) {
    // Slopes: ux' = theta_y, uy' = -theta_x.
    const double ds = s.mass / mu;
    inv.geometric += ds * (s.psi.row(0).transpose() * s.psi.row(0) + s.psi.row(1).transpose() * s.psi.row(1));
    inv.sum_m_phi += s.mass * s.phi;
    inv.mww += s.mass * s.phi.transpose() * s.phi + s.psi.transpose() * s.rotary.asDiagonal() * s.psi;
    inv.sum_j_psi += s.rotary.asDiagonal() * s.psi;
    inv.sum_j += s.rotary;
  }
}

}  // namespace tdsim::multibody
