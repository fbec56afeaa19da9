// The analytic Jacobians of every force element against central finite differences of
// the forces themselves: connections, wellbore contacts with friction, beam elasticity,
// and the assembled block-tridiagonal matrix.
#include <gtest/gtest.h>
#include "aligned_vector.h"

#include <random>

#include "multibody_test_support.h"

namespace tdsim::multibody {
namespace {

using testing::Plugins;

using testing::kJacobianCase;

struct Perturbed {
  AlignedVector x, v, a;
};

Perturbed perturbed_state(const MultibodyModel& m, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Perturbed s{m.initial_state, AlignedVector(m.size()), AlignedVector(m.size(), 0.0)};
  for (int i = 0; i < m.beam_count(); ++i) {
    const int o = m.offsets[i];
    for (int k = 0; k < m.beams[i].size(); ++k) {
      const double amp = k < 3 ? 0.04 : (k < 6 ? 0.01 : 1e-3);
      if (i > 0 || k >= 6) s.x[o + k] += amp * u(gen);
      if (i > 0 || k >= 6) s.v[o + k] = (k < 3 ? 0.2 : (k < 6 ? 0.5 : 0.01)) * u(gen);
    }
  }
  return s;
}

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// Central differences of the residual with respect to the positions (v and a fixed).
Eigen::MatrixXd residual_derivative(SystemAssembly& sys, Perturbed& s, double h) {
  const int n = sys.size();
  Eigen::MatrixXd fd = Eigen::MatrixXd::Zero(n, n);
  for (int c = 0; c < n; ++c) {
    const double z0 = s.x[c];
    s.x[c] = z0 + h;
    sys.evaluate(s.x.data(), s.v.data(), s.a.data(), false, 0.0, 0.0, 0.0);
    const AlignedVector rp = sys.residual();
    s.x[c] = z0 - h;
    sys.evaluate(s.x.data(), s.v.data(), s.a.data(), false, 0.0, 0.0, 0.0);
    const AlignedVector rm = sys.residual();
    s.x[c] = z0;
    for (int r = 0; r < n; ++r) fd(r, c) = (rp[r] - rm[r]) / (2 * h);
  }
  return fd;
}

TEST(MultibodyJacobians, ConnectionMatchesFiniteDifferences) {
  Plugins plugins;
  ModelOptions opt;
  opt.beams_per_joint = 1;
  auto t = testing::make_model(kJacobianCase, opt, plugins);
  const MultibodyModel& m = t->model;
  ASSERT_GE(m.connections.size(), 3u);
  SystemAssembly sys(m, 1);
  Perturbed s = perturbed_state(m, 7);
  std::vector<Eigen::MatrixXd> jxs, jvs;
  sys.evaluate(s.x.data(), s.v.data(), s.a.data(), true, 1.0, 0.0, 1.0);
  for (std::size_t j = 0; j < m.connections.size(); ++j) jxs.push_back(sys.connection_jacobian(static_cast<int>(j)));
  sys.evaluate(s.x.data(), s.v.data(), s.a.data(), true, 1.0, 1.0, 0.0);
  for (std::size_t j = 0; j < m.connections.size(); ++j) jvs.push_back(sys.connection_jacobian(static_cast<int>(j)));
  // The combination the Newton matrix uses is the sum, term by term.
  sys.evaluate(s.x.data(), s.v.data(), s.a.data(), true, 1.0, 0.3, 0.09);
  for (std::size_t j = 0; j < m.connections.size(); ++j)
    EXPECT_LT(max_abs(sys.connection_jacobian(static_cast<int>(j)) - (0.3 * jvs[j] + 0.09 * jxs[j])),
              1e-12 * max_abs(jxs[j]));
  for (std::size_t j = 0; j < m.connections.size(); ++j) {
    const Eigen::MatrixXd jx = jxs[j], jv = jvs[j];
    Eigen::MatrixXd fx(18, 18), fv(18, 18);
    for (int l = 0; l < 18; ++l) {
      const int g = l < 12 ? m.offsets[j] + l : m.offsets[j + 1] + (l - 12);
      for (int which = 0; which < 2; ++which) {
        AlignedVector& z = which == 0 ? s.x : s.v;
        const double h = 1e-6, z0 = z[g];
        z[g] = z0 + h;
        sys.evaluate(s.x.data(), s.v.data(), s.a.data(), false, 1.0, 0.0, 0.0);
        const ConnectionLoads<double> p = sys.connection_loads()[j];
        z[g] = z0 - h;
        sys.evaluate(s.x.data(), s.v.data(), s.a.data(), false, 1.0, 0.0, 0.0);
        const ConnectionLoads<double> q = sys.connection_loads()[j];
        z[g] = z0;
        for (int i = 0; i < 18; ++i) {
          const double d = ((i < 12 ? p.qa[i] : p.qb[i - 12]) - (i < 12 ? q.qa[i] : q.qb[i - 12])) / (2 * h);
          (which == 0 ? fx : fv)(i, l) = d;
        }
      }
    }
    EXPECT_LT(max_abs(jx - fx), 1e-6 * max_abs(jx)) << "connection " << j;
    EXPECT_LT(max_abs(jv - fv), 1e-6 * max_abs(jv)) << "connection " << j;
    // Not trivially small: the geometric (force-dependent) part is in there too.
    EXPECT_GT(max_abs(jx), 1e6);
  }
}

TEST(MultibodyJacobians, ContactAndFrictionMatchFiniteDifferences) {
  Plugins plugins;
  ModelOptions opt;
  opt.beams_per_joint = 1;
  auto t = testing::make_model(kJacobianCase, opt, plugins);
  const MultibodyModel& m = t->model;
  SystemAssembly sys(m, 1);
  int active = 0;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    Perturbed s = perturbed_state(m, seed);
    std::vector<Eigen::MatrixXd> jxs, jvs;
    sys.evaluate(s.x.data(), s.v.data(), s.a.data(), true, 1.0, 0.0, 1.0);
    for (std::size_t k = 0; k < m.contacts.size(); ++k) jxs.push_back(sys.contact_jacobian(static_cast<int>(k)));
    sys.evaluate(s.x.data(), s.v.data(), s.a.data(), true, 1.0, 1.0, 0.0);
    for (std::size_t k = 0; k < m.contacts.size(); ++k) jvs.push_back(sys.contact_jacobian(static_cast<int>(k)));
    for (std::size_t k = 0; k < m.contacts.size(); ++k) {
      const ContactSite& site = m.contacts[k];
      if (!(sys.contact_results()[k].normal_force > 0.0)) continue;
      ++active;
      const int dim = site.node == 1 ? 6 : 12;
      const Eigen::MatrixXd jx = jxs[k], jv = jvs[k];
      Eigen::MatrixXd fx(dim, dim), fv(dim, dim);
      for (int l = 0; l < dim; ++l) {
        const int g = m.offsets[site.beam] + l;
        for (int which = 0; which < 2; ++which) {
          AlignedVector& z = which == 0 ? s.x : s.v;
          // Velocities enter through the penetration rate only (nearly linear): a larger
          // step keeps the nearest-md tolerance (~1e-12 m) out of the difference.
          const double h = which == 0 ? 1e-7 : 1e-3, z0 = z[g];
          z[g] = z0 + h;
          sys.evaluate(s.x.data(), s.v.data(), s.a.data(), false, 1.0, 0.0, 0.0);
          const AlignedVector p = sys.contact_q(static_cast<int>(k));
          z[g] = z0 - h;
          sys.evaluate(s.x.data(), s.v.data(), s.a.data(), false, 1.0, 0.0, 0.0);
          const AlignedVector q = sys.contact_q(static_cast<int>(k));
          z[g] = z0;
          for (int i = 0; i < dim; ++i) (which == 0 ? fx : fv)(i, l) = (p[i] - q[i]) / (2 * h);
        }
      }
      EXPECT_LT(max_abs(jx - fx), 1e-5 * max_abs(jx)) << "contact " << k << " seed " << seed;
      EXPECT_LT(max_abs(jv - fv), 1e-5 * std::max(max_abs(jv), 1.0)) << "contact " << k << " seed " << seed;
      EXPECT_GT(max_abs(jx), 1e6);  // the contact stiffness is in there
    }
  }
  EXPECT_GE(active, 3) << "the perturbed states should press some nodes into the wall";
}

TEST(MultibodyJacobians, BeamElasticForcesMatchTheirHessianAndDamping) {
  Plugins plugins;
  ModelOptions opt;
  opt.beams_per_joint = 1;
  opt.normal_modes = 2;
  auto t = testing::make_model(kJacobianCase, opt, plugins);
  const FlexibleBeam& b = t->model.beams[1];
  const int n = b.size(), H = b.mode_count();
  ASSERT_EQ(H, 8);
  Perturbed s = perturbed_state(t->model, 3);
  const double* q0 = s.x.data() + t->model.offsets[1];
  const double* v0 = s.v.data() + t->model.offsets[1];
  AlignedVector q(q0, q0 + n), v(v0, v0 + n);
  for (int l = 0; l < H; ++l)
    for (int which = 0; which < 2; ++which) {
      AlignedVector& z = which == 0 ? q : v;
      const double h = 1e-6, z0 = z[6 + l];
      AlignedVector fp(n, 0.0), fm(n, 0.0);
      z[6 + l] = z0 + h;
      b.add_own_forces(q.data(), v.data(), fp.data());
      z[6 + l] = z0 - h;
      b.add_own_forces(q.data(), v.data(), fm.data());
      z[6 + l] = z0;
      const Eigen::MatrixXd ref = which == 0 ? Eigen::MatrixXd(b.elastic_hessian(q.data())) : b.damping();
      for (int i = 0; i < H; ++i) {
        const double fd = (fp[6 + i] - fm[6 + i]) / (2 * h);
        // Gravity adds a term through the modal shapes of the samples: tiny next to EI/L^3.
        EXPECT_NEAR(fd, -ref(i, l), 1e-6 * ref.cwiseAbs().maxCoeff() + 1e-3) << i << "," << l;
      }
    }
}

TEST(MultibodyJacobians, AssembledMatrixIsTheDerivativeOfTheResidual) {
  Plugins plugins;
  ModelOptions opt;
  opt.beams_per_joint = 1;
  auto t = testing::make_model(kJacobianCase, opt, plugins);
  const MultibodyModel& m = t->model;
  SystemAssembly sys(m, 2);
  Perturbed s = perturbed_state(m, 5);
  std::fill(s.v.begin(), s.v.end(), 0.0);
  sys.evaluate(s.x.data(), s.v.data(), s.a.data(), true, 0.0, 0.0, 1.0);  // K only
  const Eigen::MatrixXd K = testing::dense_matrix(sys);
  const int n = m.size();
  Eigen::MatrixXd fd = residual_derivative(sys, s, 1e-7);
  // Entry by entry, each scaled by its row's and column's diagonal (sqrt(|K_rr K_cc|)): the
  // check against the largest entry below (a contact stiffness) would hide a missing term
  // between a soft coordinate (the spin) and the bending modes. The weight's turning with
  // the frame is such a term: without it Newton converges only linearly (a correction
  // halves per iteration) and the time steps stay small. Measured 1.5e-4 (central
  // differences of a function with contacts); 8e-3 without the gravity stiffness.
  double worst = 0.0;
  int worst_r = 0, worst_c = 0;
  for (int c = 6; c < n; ++c)
    for (int r = 6; r < n; ++r) {
      const double scaled = std::abs(K(r, c) - fd(r, c)) / std::sqrt(std::abs(K(r, r) * K(c, c)));
      if (scaled > worst) {
        worst = scaled;
        worst_r = r;
        worst_c = c;
      }
    }
  EXPECT_LT(worst, 1e-3) << "row " << worst_r << ", column " << worst_c;
  // Held coordinates: not unknowns (identity rows and columns).
  fd.topRows(6).setZero();
  fd.leftCols(6).setZero();
  for (int k = 0; k < 6; ++k) fd(k, k) = 1.0;
  // Against the largest entry (a contact stiffness); the next test scales entry by entry.
  EXPECT_LT(max_abs(K - fd), 1e-3 * max_abs(K));
  // Block-tridiagonal: nothing outside the pattern.
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r) {
      bool in = false;
      for (int p = sys.col_ptr()[c]; p < sys.col_ptr()[c + 1]; ++p) in = in || sys.row_index()[p] == r;
      if (!in) {
        EXPECT_LT(std::abs(fd(r, c)), 1e-8 * max_abs(K)) << r << "," << c;
      }
    }
}

}  // namespace
}  // namespace tdsim::multibody
